"""How many training seeds a cell of the evidence grid needs before a difference of 1 % (or 3 %) can be told apart.

Usage: python results/statistics/seeds_needed.py [--results results/tsc_cpu/results.csv] [--out results/statistics]

Per (scenario, log, learner) of the whole-log runs: the pooled seed std s of its training sets (Original, SynthER,
GODA, GODA-paper; each set's own sample variance, averaged) and the mean travel time m. With n seeds a side, the
half-width of Welch's 95 % interval of a difference is about t(0.975, 2n - 2) * s * sqrt(2 / n) (equal spreads);
the smallest n that brings it to 1 % (3 %) of m is the seeds the cell needs to resolve a difference of that size.
Writes seeds_needed.md.
"""

import argparse
import math
import sys
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
from tsc_goda.report import headline_runs, learner_label, t_quantile  # noqa: E402


def seeds_for(share: float, s: float, m: float, cap: int = 200) -> int | None:
    for n in range(2, cap + 1):
        if t_quantile(0.975, 2 * n - 2) * s * math.sqrt(2 / n) <= share * m:
            return n
    return None


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--results", default=str(ROOT / "results" / "tsc_cpu" / "results.csv"))
    p.add_argument("--out", default=str(ROOT / "results" / "statistics"))
    args = p.parse_args()
    df = headline_runs(pd.read_csv(args.results))
    rows = ["| scenario | log | learner | mean (s) | pooled seed std (s) | seeds for 1 % | seeds for 3 % |",
            "|---|---|---|---|---|---|---|"]
    need = []
    for (scen, ctrl, ln), sub in df.groupby(["scenario", "controller", "learner"], sort=False):
        var = sub.groupby("augmentation")["average_travel_time"].var(ddof=1).dropna()
        if var.empty:
            continue
        s, m = math.sqrt(var.mean()), sub["average_travel_time"].mean()
        n1, n3 = seeds_for(0.01, s, m), seeds_for(0.03, s, m)
        need.append((ctrl, n1, n3))
        rows.append(f"| {scen} | {ctrl} | {learner_label(ln)} | {m:.1f} | {s:.1f} | {n1 or '> 200'} | "
                    f"{n3 or '> 200'} |")
    within = {c: sum(1 for cc, n1, _ in need if cc == c and n1 and n1 <= 3) for c, _, _ in need}
    total = {c: sum(1 for cc, _, _ in need if cc == c) for c, _, _ in need}
    summary = "; ".join(f"{c}: {within[c]} of {total[c]} cells resolve 1 % with 3 seeds" for c in total)
    md = ("# Seeds a cell needs\n\n`python results/statistics/seeds_needed.py`: per cell of the evidence grid "
          "(whole logs), the pooled seed std of its training sets and the seeds a side that bring Welch's 95 % "
          "interval of a difference to 1 % / 3 % of the cell's mean travel time (equal spreads assumed).\n\n"
          + "\n".join(rows) + f"\n\n{summary}.\n")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "seeds_needed.md").write_text(md)
    print(md)


if __name__ == "__main__":
    main()
