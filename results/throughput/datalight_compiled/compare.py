"""Is compiled DataLight (`train --compile`, issue "Speed") the same learner? Its travel times on jinan_1's
fixed-time and Advanced-MP logs (3 training seeds each, the evidence grid's settings) against the committed eager
ones in results/tsc_cpu/results.csv: per cell the difference of the seed means with Welch's t interval (it resamples
training seeds), Bonferroni-corrected over the cells, and the difference in % of the committed mean.

Writes comparison.md and provenance.json here.
Usage: python results/throughput/datalight_compiled/compare.py RERUN_GRID_DIR
Regenerate the rerun: python -m tsc_goda.experiment experiments/paper_tsc_cpu.toml --only
    "scenarios=jinan_1;controllers=fixed_time,advanced_max_pressure;learners=datalight;augmentations=none"
    --workers 2 --out RERUN_GRID_DIR
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import pandas as pd

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[2]
sys.path.insert(0, str(ROOT))

from tsc_goda.report import welch_diff  # noqa: E402

CELLS = [("jinan_1", "fixed_time"), ("jinan_1", "advanced_max_pressure")]
CONFIDENCE = 0.95


def rows(df: pd.DataFrame, scenario: str, controller: str) -> pd.DataFrame:
    sel = (df.scenario == scenario) & (df.controller == controller) & (df.learner == "datalight") & \
        (df.augmentation == "none") & (df.log_fraction == 1.0)
    return df[sel].sort_values("seed")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("rerun")
    args = p.parse_args(argv)
    rerun = Path(args.rerun)
    new, old = pd.read_csv(rerun / "results.csv"), pd.read_csv(ROOT / "results" / "tsc_cpu" / "results.csv")
    level = 1 - (1 - CONFIDENCE) / len(CELLS)
    lines = ["Compiled DataLight (`train --compile`) against the committed eager DataLight "
             "(`results/tsc_cpu/results.csv`): average travel time (s), mean ± std over training seeds 0-2 (SUMO "
             f"seeds 100-102, 3 episodes each); the difference with Welch's t interval at {CONFIDENCE:.0%} "
             f"Bonferroni-corrected over the {len(CELLS)} cells (each {level:.3f}; it resamples training seeds).",
             "", "| scenario | log | compiled | eager (committed) | compiled − eager (s) | in % |",
             "|---|---|---|---|---|---|"]
    found = {}
    for scenario, controller in CELLS:
        a, b = rows(new, scenario, controller), rows(old, scenario, controller)
        if len(a) < 2 or len(b) < 2:
            raise SystemExit(f"{scenario}/{controller}: {len(a)} rerun and {len(b)} committed seeds; need >= 2 each")
        ta, tb = a.average_travel_time.to_numpy(), b.average_travel_time.to_numpy()
        d, lo, hi = welch_diff([ta], [tb], level)
        found[f"{scenario}/{controller}"] = {"compiled": ta.tolist(), "eager": tb.tolist(), "diff": d,
                                             "interval": [lo, hi], "pct": 100 * d / tb.mean(),
                                             "train_seconds_compiled": a.train_seconds.tolist(),
                                             "train_seconds_eager": b.train_seconds.tolist()}
        lines.append(f"| {scenario} | {controller} | {ta.mean():.1f} ± {ta.std(ddof=1):.1f} | "
                     f"{tb.mean():.1f} ± {tb.std(ddof=1):.1f} | {d:+.1f} [{lo:+.1f}, {hi:+.1f}] | "
                     f"{100 * d / tb.mean():+.1f} % |")
    same = all(f["interval"][0] <= 0 <= f["interval"][1] or abs(f["pct"]) < 1 for f in found.values())
    lines += ["", f"Within seed noise in every cell (interval contains 0, or |difference| < 1 %): {same}."]
    (HERE / "comparison.md").write_text("\n".join(lines) + "\n")
    grid = json.loads((rerun / "grid.json").read_text())
    (HERE / "provenance.json").write_text(json.dumps({
        "rerun": grid.get("provenance", {}), "compare_command": ["python", *sys.argv], "cells": found,
        "within_noise": same, "confidence": CONFIDENCE, "bonferroni_cells": len(CELLS)}, indent=2) + "\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
