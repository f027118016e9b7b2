"""Where one (scenario, log) cell of the evidence grid spends its time: `python results/throughput/cell_cost.py CELL`.

CELL is a folder `benchmarks/bench_grid.py --out CELL` wrote (grid.json and cache/<stage>/<key>/task.json). Writes
OUT/cell.md and OUT/cell.json (default OUT: results/throughput/<scenario>_<controller>/): the cell's wall seconds,
its CPU utilisation and the machine's, and per kind of task (a collection; a controller's or a policy's evaluation;
an augmentation per method and observation view; a training per learner) the number of tasks, their summed wall and
CPU seconds and the mean wall seconds of one, from each task's own record; with the grid's provenance (commit,
versions, CPU, command).
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import defaultdict
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1]))

from tsc_goda.experiment import PAPER_GODA  # noqa: E402

STAGES = ("collect", "augment", "train", "evaluate")


def augmentation_name(key: dict) -> str:
    """SynthER, GODA, or GODA-paper: the grid's GODA with every one of the paper's settings (its PAPER_GODA)."""
    if key["method"] == "synther":
        return "SynthER"
    return "GODA-paper" if all(key.get(k) == v for k, v in PAPER_GODA.items()) else "GODA"


def learner_name(key: dict) -> str:
    threshold = (key.get("params") or {}).get("bcq_threshold")
    return f"{key['algo']} tau {threshold}" if threshold is not None else key["algo"]


def tasks(cell: Path) -> list[dict]:
    """Every task of the cell: stage, kind (what it is, in words), wall and CPU seconds, threads."""
    records = {stage: {d.name: json.loads((d / "task.json").read_text())
                       for d in sorted((cell / "cache" / stage).glob("*")) if (d / "task.json").exists()}
               for stage in STAGES}
    out = []
    for stage, found in records.items():
        for name, t in found.items():
            key = t["key"]
            if stage == "collect":
                kind = f"collection ({key['controller']}, views {', '.join(key['observations'])})"
            elif stage == "augment":
                kind = f"{augmentation_name(key)}, {key['observation']} view"
            elif stage == "train":
                kind = f"training {learner_name(key)}"
            elif "policy" in key:
                trained = records["train"].get(key["policy"])
                kind = f"evaluation of a {learner_name(trained['key']) if trained else '?'} policy"
            else:
                kind = "evaluation of a controller"
            out.append({"stage": stage, "kind": kind, "key": name, "wall_seconds": t.get("wall_seconds"),
                        "cpu_seconds": t.get("cpu_seconds"), "threads": t.get("threads")})
    return out


def summarise(cell: Path) -> dict:
    grid = json.loads((cell / "grid.json").read_text())
    rows = tasks(cell)
    if not rows:
        raise SystemExit(f"{cell}: no finished task (task.json) under cache/")
    kinds: dict[tuple, dict] = defaultdict(lambda: {"tasks": 0, "wall_seconds": 0.0, "cpu_seconds": 0.0})
    for r in rows:
        k = kinds[(r["stage"], r["kind"])]
        k["tasks"] += 1
        k["wall_seconds"] += r["wall_seconds"] or 0.0
        k["cpu_seconds"] += r["cpu_seconds"] or 0.0
    by_kind = [{"stage": s, "kind": kind, **v, "mean_wall_seconds": v["wall_seconds"] / v["tasks"]}
               for (s, kind), v in sorted(kinds.items(), key=lambda kv: (STAGES.index(kv[0][0]), kv[0][1]))]
    # the listed tasks' CPU seconds, the shares' denominator (grid.json's cpu_seconds counts only what the grid's
    # last run computed: less than this in a resumed cell)
    busy = sum(r["cpu_seconds"] or 0.0 for r in rows)
    return {"cell": {k: grid.get(k) for k in ("only", "workers", "cores", "wall_seconds", "cpu_seconds",
                                              "cpu_utilisation", "machine_utilisation", "computed", "cached",
                                              "stage_seconds")},
            "tasks": len(rows), "busy_core_seconds": busy, "by_kind": by_kind,
            "provenance": grid.get("provenance", {})}


def markdown(s: dict) -> str:
    c, prov = s["cell"], s["provenance"]
    lines = [f"# One cell of the evidence grid, timed (`{c['only']}`)", "",
             f"`{' '.join(prov.get('command', []))}` at commit {prov.get('commit', '?')} "
             f"(uncommitted changes: {prov.get('uncommitted_changes', '?')}), on {prov.get('machine', '?')}, "
             f"CPU {prov.get('cpu', '?')}; versions {json.dumps(prov.get('versions', {}))}.", "",
             f"- cell_wall_s={c['wall_seconds']:.0f} with {c['workers']} workers on {c['cores']} cores; "
             f"{s['tasks']} tasks computed (cached {c['cached']})",
             f"- cpu_utilisation={c['cpu_utilisation']} (the stages' CPU seconds / wall x cores); "
             f"machine_utilisation={c['machine_utilisation']} (the whole machine's busy share meanwhile: above "
             "cpu_utilisation, something else shared the cores)",
             "- stage_s " + " ".join(f"{k}={v:.0f}" for k, v in (c["stage_seconds"] or {}).items())
             + " (summed wall seconds of each stage's tasks)", "",
             "| stage | task | tasks | wall s (sum) | CPU s (sum) | wall s per task | share of CPU |",
             "|---|---|---|---|---|---|---|"]
    for k in s["by_kind"]:
        lines.append(f"| {k['stage']} | {k['kind']} | {k['tasks']} | {k['wall_seconds']:.0f} | {k['cpu_seconds']:.0f} "
                     f"| {k['mean_wall_seconds']:.1f} | {k['cpu_seconds'] / s['busy_core_seconds']:.1%} |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("cell", type=Path)
    p.add_argument("--out", type=Path, default=None)
    args = p.parse_args(argv)
    s = summarise(args.cell)
    grid = json.loads((args.cell / "grid.json").read_text()).get("grid", {})  # the (sliced) grid it ran
    out = args.out or HERE / "_".join("+".join(grid.get(k) or ["all"]) for k in ("scenarios", "controllers"))
    out.mkdir(parents=True, exist_ok=True)
    (out / "cell.json").write_text(json.dumps(s, indent=2) + "\n")
    (out / "cell.md").write_text(markdown(s))
    print(f"wrote {out / 'cell.md'}: cell_wall_s={s['cell']['wall_seconds']:.0f} over {s['tasks']} tasks")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
