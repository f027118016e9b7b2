"""Does a rerun on another machine give the committed numbers? Compares a rerun grid's results.csv and behavior.csv
with the committed results/tsc_cpu/ row by row (same scenario, log, augmentation, learner, seed) and writes
comparison.md: each metric's largest absolute difference, and every run side by side.

Usage: python results/tsc_cpu/reproduced/compare.py RERUN_GRID_DIR [--committed results/tsc_cpu] [--out DIR]
"""

import argparse
import json
import sys
from pathlib import Path

import pandas as pd

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[2]
sys.path.insert(0, str(HERE.parent))
from merge_grid import join_committed  # noqa: E402

KEY = ["scenario", "controller", "log_fraction", "augmentation", "variant", "learner", "seed"]
METRICS = ["average_travel_time", "delay_inclusive_travel_time", "throughput", "episode_return", "mean_queue"]


def compare(rerun: Path, committed: Path) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(runs, controllers): the rerun's rows beside the committed ones, with a diff column per metric."""
    out = []
    for name, key, metrics in (("results.csv", KEY, METRICS),
                               ("behavior.csv", ["scenario", "controller"], ["average_travel_time",
                                                                             "delay_inclusive_travel_time"])):
        new, old = pd.read_csv(rerun / name), pd.read_csv(committed / name)
        metrics = [m for m in metrics if m in new and m in old]
        both, missing = join_committed(new[[k for k in key if k in new] + metrics],
                                       old[[k for k in key if k in old] + metrics], key, ("_rerun", "_committed"))
        if missing:
            raise SystemExit(f"{name}: rerun rows not in the committed results: {missing}")
        for m in metrics:
            both[f"{m}_diff"] = both[f"{m}_rerun"] - both[f"{m}_committed"]
        out.append(both)
    return out[0], out[1]


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("rerun")
    p.add_argument("--committed", default=str(ROOT / "results" / "tsc_cpu"))
    p.add_argument("--out", default=str(Path(__file__).resolve().parent))
    args = p.parse_args()
    rerun, out = Path(args.rerun), Path(args.out)
    runs, ctrl = compare(rerun, Path(args.committed))
    prov = json.loads((rerun / "grid.json").read_text()).get("provenance", {})
    lines = ["# The committed table rerun on another machine", "",
             f"Rerun: `{' '.join(prov.get('command', []))}` at commit {prov.get('commit', '?')}, "
             f"on {prov.get('machine', '?')}; versions {json.dumps(prov.get('versions', {}))}.", "",
             "Largest absolute difference from the committed value (0 = reproduced to the last digit):", "",
             "| what | rows | " + " | ".join(METRICS) + " |", "|---|---|" + "---|" * len(METRICS)]
    for what, df in (("learned policies (results.csv)", runs), ("controllers (behavior.csv)", ctrl)):
        cells = [f"{df[f'{m}_diff'].abs().max():.3g}" if f"{m}_diff" in df else "" for m in METRICS]
        lines.append(f"| {what} | {len(df)} | " + " | ".join(cells) + " |")
    lines += ["", "| scenario | log | augmentation | learner | seed | travel time, rerun | committed |",
              "|---|---|---|---|---|---|---|"]
    for r in runs.itertuples():
        lines.append(f"| {r.scenario} | {r.controller} | {r.augmentation} | {r.learner} | {r.seed} | "
                     f"{r.average_travel_time_rerun:.6f} | {r.average_travel_time_committed:.6f} |")
    lines += ["", "| scenario | controller | travel time, rerun | committed |", "|---|---|---|---|"]
    for r in ctrl.itertuples():
        lines.append(f"| {r.scenario} | {r.controller} | {r.average_travel_time_rerun:.6f} | "
                     f"{r.average_travel_time_committed:.6f} |")
    out.mkdir(parents=True, exist_ok=True)
    (out / "comparison.md").write_text("\n".join(lines) + "\n")
    print(f"wrote {out / 'comparison.md'}: largest travel-time difference "
          f"{runs['average_travel_time_diff'].abs().max():.3g} s over {len(runs)} runs")


if __name__ == "__main__":
    main()
