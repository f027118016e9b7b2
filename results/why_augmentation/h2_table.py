"""The H2 / H1b table: each control set against SynthER (and resampled SynthER against GODA), per log and learner.

Reads the h2_*.csv files `h2_regulariser.py` wrote and the grid's results.csv with the same logs (Original, SynthER,
GODA: the grid's augmentation draw 0, the draw the control sets were built from, and the same training seeds).
Differences: Welch's t interval over training seeds, Bonferroni-corrected over every comparison in the table.

Usage: python results/why_augmentation/h2_table.py --grid GRID/results.csv [--grid ...]
       --h2 results/why_augmentation/h2_*.csv [--out results/why_augmentation/h2.md]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
from tsc_goda.report import learner_label, welch_diff  # noqa: E402

GRID_SETS = {"none": "Original", "synther": "SynthER", "goda": "GODA"}
CONTROL_SETS = {"permuted": "SynthER, actions permuted", "jittered": "jittered real rows",
                "resampled": "SynthER resampled to GODA's rewards"}
CONTROLLERS = {"advanced_mp": "advanced_max_pressure"}
"""an h2 log's name (`advanced_mp_eps0`) -> the grid's controller, where they differ"""
COMPARISONS = [("permuted", "synther"), ("jittered", "synther"), ("resampled", "synther"), ("resampled", "goda"),
               ("synther", "none")]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--grid", action="append", required=True)
    ap.add_argument("--h2", nargs="+", required=True)
    ap.add_argument("--out", default=str(Path(__file__).resolve().parent / "h2.md"))
    ap.add_argument("--scenario", default="jinan_1", help="the grid rows' scenario (the h2 sets' logs are its)")
    args = ap.parse_args()
    grid = pd.concat([pd.read_csv(g) for g in args.grid])
    if "scenario" in grid:
        grid = grid[grid["scenario"] == args.scenario]
    if "augment_seed" in grid:
        grid = grid[grid["augment_seed"].isna() | (grid["augment_seed"] == 0)]
    h2 = pd.concat([pd.read_csv(p) for p in args.h2])
    logs = list(dict.fromkeys(h2["log"]))
    values = {}
    for log in logs:
        ctrl = log.rsplit("_eps", 1)[0]  # fixed_time_eps0 -> the grid's controller
        ctrl = CONTROLLERS.get(ctrl, ctrl)
        for ln, g in h2[h2["log"] == log].groupby("learner", sort=False):
            for s, x in g.groupby("set"):
                values[(log, ln, s)] = x.sort_values("seed")["average_travel_time"].to_numpy(float)
            for s in GRID_SETS:
                x = grid[(grid["controller"] == ctrl) & (grid["learner"] == ln) & (grid["augmentation"] == s)]
                if len(x):
                    values[(log, ln, s)] = x.sort_values("seed")["average_travel_time"].to_numpy(float)
    keys = sorted({(k[0], k[1]) for k in values}, key=lambda k: (logs.index(k[0]), k[1]))
    comps = [(log, ln, a, b) for log, ln in keys for a, b in COMPARISONS
             if (log, ln, a) in values and (log, ln, b) in values]
    level = 1 - 0.05 / max(len(comps), 1)
    names = {**GRID_SETS, **CONTROL_SETS}
    sets = [s for s in (*GRID_SETS, *CONTROL_SETS) if any(k[2] == s for k in values)]
    lines = ["| log | learner | " + " | ".join(names[s] for s in sets) + " |", "|---|---|" + "---|" * len(sets)]
    for log, ln in keys:
        cells = [f"{values[(log, ln, s)].mean():.1f} ± {values[(log, ln, s)].std(ddof=1):.1f}"
                 if (log, ln, s) in values else "" for s in sets]
        lines.append(f"| {log} | {learner_label(ln)} | " + " | ".join(cells) + " |")
    lines += ["", f"Differences (s; Welch's t interval over training seeds, Bonferroni over the {len(comps)} "
              f"comparisons: each at {100 * level:.2f} %):", "", "| log | learner | comparison | difference |",
              "|---|---|---|---|"]
    for log, ln, a, b in comps:
        d, lo, hi = welch_diff([values[(log, ln, a)]], [values[(log, ln, b)]], level)
        lines.append(f"| {log} | {learner_label(ln)} | {names[a]} − {names[b]} | {d:+.1f} [{lo:+.1f}, {hi:+.1f}] |")
    Path(args.out).write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
