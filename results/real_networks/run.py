"""Controllers on the real-shaped networks (scenarios/real_shaped/): each network's own program against the adaptive
controllers over its program's phases, and the env's run of the own program against `sumo -c` on the same files.

Writes raw/<network>__<controller>.json (evaluate's metrics, SUMO seeds 100-102), raw/<network>__sumo.json (what
`sumo -c`'s tripinfo says on the same seeds), online/<network>/ (Advanced-CoLight trained online there: its weights,
learning curve and summary), table.md and provenance.json.

Usage: python results/real_networks/run.py [--out results/real_networks] [--workers 2]
       python results/real_networks/run.py --table-only   # table.md again from raw/
"""

from __future__ import annotations

import argparse
import json
import platform
import shutil
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT))

from tsc_goda._sumo import sumo_binary, sumo_version  # noqa: E402
from tsc_goda.env.metrics import tripinfo_summary  # noqa: E402
from tsc_goda.experiment import changed_since, code_identity  # noqa: E402

NETWORKS = ("corridor", "cluster", "star")
CONTROLLERS = ("fixed_time", "webster", "max_pressure", "max_pressure_alone", "efficient_max_pressure",
               "advanced_max_pressure", "advanced_colight", "random")
LABELS = {"fixed_time": "own program (fixed time)", "webster": "Webster", "max_pressure": "max pressure",
          "max_pressure_alone": "max pressure, no clearance", "efficient_max_pressure": "efficient MP",
          "advanced_max_pressure": "Advanced-MP", "advanced_colight": "Advanced-CoLight (trained here)",
          "random": "random"}
# a row that is a controller with parameters: max pressure without its cluster-clearance rule (pressure alone)
VARIANTS = {"max_pressure_alone": ("max_pressure", {"clearance": False})}
SEED, EPISODES = 100, 3
COLUMNS = (("time_loss", "time loss (s)"), ("mean_waiting_time", "waiting (s)"),
           ("average_travel_time", "travel time (s)"), ("full_trip_travel_time", "trip duration (s)"),
           ("insertion_backlog", "not inserted"), ("teleports", "teleports"))


def sumocfg(name: str) -> Path:
    return ROOT / "scenarios" / "real_shaped" / name / f"{name}.sumocfg"


def train_online(name: str, run: Path, out: Path) -> Path:
    """Advanced-CoLight trained online on the network (`python -m tsc_goda.online --sumocfg`, its defaults: 40
    episodes, seeds 0-39, validation seed 1000), into `run` (kept: a second call reuses it); its weights, learning
    curve and summary copied to `out`."""
    if not (run / "summary.json").exists():
        subprocess.run([sys.executable, "-m", "tsc_goda.online", "--sumocfg", str(sumocfg(name)), "--out", str(run),
                        "--threads", "1", "--quiet", "--overwrite"], check=True, cwd=ROOT, capture_output=True)
    out.mkdir(parents=True, exist_ok=True)
    for f in ("advanced_colight.pt", "learning_curve.csv", "summary.json"):
        shutil.copy(run / f, out / f)
    return out / "advanced_colight.pt"


def evaluate(name: str, row: str, out: Path, workers: int) -> None:
    controller, params = VARIANTS.get(row, (row, {}))
    if row == "advanced_colight":
        params = {"weights": str(HERE / "online" / name / "advanced_colight.pt")}
    extra = ["--controller-params", json.dumps(params)] if params else []
    subprocess.run([sys.executable, "-m", "tsc_goda.evaluate", "--sumocfg", str(sumocfg(name)), "--controller",
                    controller, *extra, "--episodes", str(EPISODES), "--seed", str(SEED), "--workers", str(workers),
                    "--quiet", "--json", str(out)], check=True, cwd=ROOT, capture_output=True)


def sumo_itself(name: str, depart_offset: float) -> dict:
    """`sumo -c` on the network's files, per seed, with the env's random departure offset: its tripinfo."""
    cfg = sumocfg(name)
    end = float(ET.parse(cfg).getroot().find(".//end").get("value"))
    episodes = []
    for k in range(EPISODES):
        with tempfile.TemporaryDirectory() as tmp:
            ti, st = Path(tmp) / "tripinfo.xml", Path(tmp) / "stats.xml"
            subprocess.run([sumo_binary("sumo"), "-c", str(cfg), "--seed", str(SEED + k), "--no-step-log", "true",
                            "--no-warnings", "true", "--random-depart-offset", str(depart_offset),
                            "--tripinfo-output", str(ti), "--tripinfo-output.write-unfinished", "true",
                            "--tripinfo-output.write-undeparted", "true", "--statistic-output", str(st)],
                           check=True, capture_output=True)
            stats = ET.parse(st).getroot()
            tele, safety = stats.find("teleports"), stats.find("safety")
            episodes.append(dict(tripinfo_summary(ti, end), seed=SEED + k,
                                 teleports=int(tele.get("total")) if tele is not None else 0,
                                 collisions=int(safety.get("collisions")) if safety is not None else 0))
    return {"episodes": episodes}


def cell(values: list[float], digits: int = 1) -> str:
    v = np.asarray(values, float)
    return f"{v.mean():.{digits}f} ± {v.std(ddof=1):.{digits}f}"


def table(raw: Path) -> str:
    lines = ["| network | controller | " + " | ".join(label for _, label in COLUMNS) + " |",
             "|---|---|" + "---|" * len(COLUMNS)]
    for name in NETWORKS:
        for ctrl in CONTROLLERS:
            m = json.loads((raw / f"{name}__{ctrl}.json").read_text())
            cells = [cell([e[k] for e in m["episodes"]]) for k, _ in COLUMNS]
            lines.append(f"| {name} | {LABELS[ctrl]} | " + " | ".join(cells) + " |")
    lines += ["", "The env's run of the own program against `sumo -c` on the same files and seeds (the same random "
              "departure offset of up to 10 s), env / sumo -c:",
              "", "| network | inserted | trip duration (s) | time loss (s) | waiting (s) | teleports | collisions |",
              "|---|---|---|---|---|---|---|"]
    for name in NETWORKS:
        env = json.loads((raw / f"{name}__fixed_time.json").read_text())["episodes"]
        ref = json.loads((raw / f"{name}__sumo.json").read_text())["episodes"]
        pair = [f"{np.mean([e['inserted'] for e in env]):.1f} / {np.mean([r['inserted'] for r in ref]):.1f}"]
        for ours, theirs in (("full_trip_travel_time", "duration"), ("time_loss", "time_loss"),
                             ("mean_waiting_time", "waiting"), ("teleports", "teleports"),
                             ("collisions", "collisions")):
            a, b = np.mean([e[ours] for e in env]), np.mean([r[theirs] for r in ref])
            pair.append(f"{a:.2f} / {b:.2f}")
        lines.append(f"| {name} | " + " | ".join(pair) + " |")
    return "\n".join(lines) + "\n"


def figure(raw: Path, path: Path) -> None:
    """Time loss per controller on each network: mean over the evaluation seeds, whiskers ± 1 std."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(NETWORKS), figsize=(4.2 * len(NETWORKS), 3.8), sharey=True)
    for ax, name in zip(axes, NETWORKS, strict=True):
        vals = [[e["time_loss"] for e in json.loads((raw / f"{name}__{c}.json").read_text())["episodes"]]
                for c in CONTROLLERS]
        means, sds = [np.mean(v) for v in vals], [np.std(v, ddof=1) for v in vals]
        ax.bar(range(len(CONTROLLERS)), means, yerr=sds, capsize=3,
               color=["0.45" if c == "fixed_time" else f"C{i}" for i, c in enumerate(CONTROLLERS)])
        ax.axhline(means[0], color="0.45", lw=0.8, ls="--")
        ax.set_xticks(range(len(CONTROLLERS)), [LABELS[c] for c in CONTROLLERS], rotation=35, ha="right",
                      fontsize=8)
        ax.set_title(name, fontsize=10)
        ax.grid(axis="y", alpha=0.3)
    axes[0].set_ylabel("mean time loss per vehicle (s)")
    fig.suptitle(f"Time loss on the real-shaped networks; mean over {EPISODES} SUMO seeds, whiskers ± 1 std; "
                 "dashed: the network's own program", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", default=str(HERE))
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--table-only", action="store_true", help="only write table.md from the raw files")
    p.add_argument("--online-runs", default=str(ROOT / "runs" / "real_networks_online"),
                   help="where Advanced-CoLight trains on each network (kept, reused)")
    args = p.parse_args(argv)
    out = Path(args.out)
    raw = out / "raw"
    t0, code = time.perf_counter(), code_identity()  # the code as the run starts (it writes into the tree)
    if not args.table_only:
        raw.mkdir(parents=True, exist_ok=True)
        for name in NETWORKS:
            train_online(name, Path(args.online_runs) / name, HERE / "online" / name)
            for ctrl in CONTROLLERS:
                evaluate(name, ctrl, raw / f"{name}__{ctrl}.json", args.workers)
            env = json.loads((raw / f"{name}__fixed_time.json").read_text())
            (raw / f"{name}__sumo.json").write_text(json.dumps(sumo_itself(name, env["env"]["depart_offset"]),
                                                               indent=1))
    (out / "table.md").write_text(table(raw))
    figure(raw, out / "time_loss.png")
    if not args.table_only:
        (out / "provenance.json").write_text(json.dumps({
            **code, **changed_since(code), "command": ["python", *sys.argv],
            "sumo_version": sumo_version("libsumo"), "python": platform.python_version(),
            "cpu": platform.processor() or platform.machine(), "wall_seconds": round(time.perf_counter() - t0, 1),
            "networks": {n: str(sumocfg(n).relative_to(ROOT)) for n in NETWORKS}, "controllers": list(CONTROLLERS),
            "variants": VARIANTS,
            "evaluation": {"seed": SEED, "episodes": EPISODES}}, indent=2) + "\n")
    print(out / "table.md")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
