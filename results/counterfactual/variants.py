"""The counterfactual set on the fixed-time epsilon-0 logs (8 of 64 switches) in its three forms, beside the log alone
and SynthER: every phase asked (`--support all`), the log's switches with the states first drawn (5 000 pairs asked
for 20 000), and the log's switches with states drawn until 20 000 pairs (`fill`, the default).

    python results/counterfactual/variants.py [--out results/counterfactual/variants.md]

Reads support_all/, unfilled/ and grid/'s grid_results.csv (this folder); mean ± std over every run (training seeds
x augmentation draws), s, and the mean teleports per evaluation episode.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd

HERE = Path(__file__).resolve().parent
FORMS = [("every phase (`--support all`)", "support_all"), ("the log's switches, 5 000 pairs", "unfilled"),
         ("the log's switches, filled to 20 000 pairs", "grid")]


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--out", type=Path, default=HERE / "variants.md")
    a = p.parse_args(argv)
    lines = ["Fixed-time logs without exploration: average travel time, mean ± std over every run (s; runs = training "
             "seeds × augmentation draws), and teleports per evaluation episode.", "",
             "| log | learner | set | runs | travel time | teleports |", "|---|---|---|---|---|---|"]
    grid = pd.read_csv(HERE / "grid" / "grid_results.csv")
    rows = [("Original", grid[grid["augmentation"] == "none"]), ("SynthER", grid[grid["augmentation"] == "synther"])]
    for name, folder in FORMS:
        d = pd.read_csv(HERE / folder / "grid_results.csv")
        rows.append((f"counterfactual: {name}", d[d["augmentation"] == "counterfactual"]))
    for (sc, ln), _ in grid[(grid["epsilon"] == 0) & (grid["controller"] == "fixed_time")].groupby(
            ["scenario", "learner"]):
        for name, d in rows:
            g = d[(d["epsilon"] == 0) & (d["controller"] == "fixed_time") & (d["scenario"] == sc)
                  & (d["learner"] == ln)]
            t = g["average_travel_time"]
            lines.append(f"| {sc} | {ln} | {name} | {len(g)} | {t.mean():.1f} ± {t.std(ddof=1):.1f} | "
                         f"{g['teleports'].mean():.0f} |")
    a.out.write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
