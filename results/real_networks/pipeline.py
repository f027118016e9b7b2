"""The whole pipeline on a real-shaped network: `python -m tsc_goda.pipeline --sumocfg` on the corridor (a log of
its own program with exploration, GODA and SynthER, BCQ, CQL and DataLight at the quick profile), then every learned
policy, random and the own program evaluated on the same SUMO seeds, and each policy's time loss against random's,
paired by seed.

Writes pipeline/results.csv (the pipeline's grid rows), pipeline/raw/<label>.json (evaluate's metrics, seeds
100-109), pipeline/table.md and pipeline/provenance.json. The pipeline's run folder (`--run`, resumable) holds the
logs and policies.

Usage: python results/real_networks/pipeline.py [--run runs/real_pipeline_corridor] [--workers 2]
       python results/real_networks/pipeline.py --table-only
"""

from __future__ import annotations

import argparse
import csv
import json
import platform
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT))

from tsc_goda._sumo import sumo_version  # noqa: E402
from tsc_goda.experiment import changed_since, code_identity  # noqa: E402
from tsc_goda.report import t_quantile  # noqa: E402

NETWORK = "corridor"
SEED, EPISODES = 100, 10
CONFIDENCE = 0.95
REFERENCES = {"random": "random", "own_program": "fixed_time"}


def sumocfg() -> Path:
    return ROOT / "scenarios" / "real_shaped" / NETWORK / f"{NETWORK}.sumocfg"


def evaluate(target: list[str], out: Path, workers: int) -> None:
    subprocess.run([sys.executable, "-m", "tsc_goda.evaluate", "--sumocfg", str(sumocfg()), *target,
                    "--episodes", str(EPISODES), "--seed", str(SEED), "--workers", str(workers), "--quiet",
                    "--json", str(out)], check=True, cwd=ROOT, capture_output=True)


def policies(rows: list[dict]) -> dict[str, str]:
    """label (learner on augmentation) -> policy file, from the pipeline's results rows."""
    return {f"{r['learner']} on {r['augmentation']}": r["policy"] for r in rows if r.get("policy")}


def paired(a: list[float], b: list[float], comparisons: int) -> tuple[float, float, float]:
    """Mean of a - b over paired seeds and its Bonferroni-corrected t interval (the seeds resampled)."""
    d = np.asarray(a, float) - np.asarray(b, float)
    half = t_quantile(1 - (1 - CONFIDENCE) / (2 * comparisons), len(d) - 1) * d.std(ddof=1) / np.sqrt(len(d))
    return float(d.mean()), float(d.mean() - half), float(d.mean() + half)


def episodes(raw: Path, label: str) -> list[dict]:
    return json.loads((raw / f"{label.replace(' ', '_')}.json").read_text())["episodes"]


def table(raw: Path, labels: list[str]) -> str:
    rand = episodes(raw, "random")
    lines = [f"Time loss and travel time on `{NETWORK}` (mean ± std over SUMO seeds {SEED}-{SEED + EPISODES - 1}); "
             f"the difference to random paired by seed, with its {CONFIDENCE:.0%} t interval Bonferroni-corrected "
             f"over the {len(labels)} learned policies (it resamples evaluation seeds of one trained policy each):",
             "", "| policy | time loss (s) | travel time (s) | teleports | time loss − random (s) |",
             "|---|---|---|---|---|"]
    for label in ["own_program", "random", *labels]:
        ep = episodes(raw, label)
        tl = [e["time_loss"] for e in ep]
        tt = [e["average_travel_time"] for e in ep]
        tp = [e["teleports"] for e in ep]
        diff = "" if label == "random" else "{:+.1f} [{:+.1f}, {:+.1f}]".format(
            *paired(tl, [e["time_loss"] for e in rand], len(labels)))
        name = {"own_program": "own program (fixed time)"}.get(label, label)
        lines.append(f"| {name} | {np.mean(tl):.1f} ± {np.std(tl, ddof=1):.1f} | {np.mean(tt):.1f} ± "
                     f"{np.std(tt, ddof=1):.1f} | {np.mean(tp):.1f} | {diff} |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--run", default=str(ROOT / "runs" / f"real_pipeline_{NETWORK}"),
                   help="the pipeline's output folder (re-use it to resume)")
    p.add_argument("--out", default=str(HERE / "pipeline"))
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--table-only", action="store_true", help="only write table.md from the raw files")
    args = p.parse_args(argv)
    out, run = Path(args.out), Path(args.run)
    raw = out / "raw"
    t0, code = time.perf_counter(), code_identity()  # the code as the run starts (it writes into the tree)
    if not args.table_only:
        cmd = [sys.executable, "-m", "tsc_goda.pipeline", "--sumocfg", str(sumocfg()), "--out", str(run),
               "--workers", str(args.workers), "--quiet"]
        subprocess.run(cmd, check=True, cwd=ROOT)
        raw.mkdir(parents=True, exist_ok=True)
        shutil.copy(run / "experiment" / "results.csv", out / "results.csv")
    with open(out / "results.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    found = policies(rows)
    labels = sorted(found)
    if not args.table_only:
        for label, controller in REFERENCES.items():
            evaluate(["--controller", controller], raw / f"{label}.json", args.workers)
        for label in labels:
            evaluate(["--policy", found[label]], raw / f"{label.replace(' ', '_')}.json", args.workers)
    (out / "table.md").write_text(table(raw, labels))
    if not args.table_only:
        (out / "provenance.json").write_text(json.dumps({
            **code, **changed_since(code), "command": ["python", *sys.argv],
            "pipeline_command": ["python", *cmd[1:]], "sumo_version": sumo_version("libsumo"),
            "python": platform.python_version(), "cpu": platform.processor() or platform.machine(),
            "wall_seconds": round(time.perf_counter() - t0, 1), "network": str(sumocfg().relative_to(ROOT)),
            "evaluation": {"seed": SEED, "episodes": EPISODES}, "policies": labels}, indent=2) + "\n")
    print(out / "table.md")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
