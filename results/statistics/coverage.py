"""How often the report's 95 % intervals hold the true difference, with as few seeds as the evidence grid has.

Usage: python results/statistics/coverage.py [--sims 2000] [--out results/statistics]

Simulates training-seed outcomes of two training sets with the same true mean (normal, per-cell spreads drawn like
the evidence grid's: std 0.5-10 s, the two sets' spreads independent), 3 seeds a side, one cell or the mean over
K cells (a city average), and counts how often each interval of `tsc_goda.report` holds 0: the percentile bootstrap
(seeds resampled within each cell, the report's *) and Welch's t interval (the report's †). Writes coverage.md.
"""

import argparse
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
from tsc_goda.report import _diff, welch_diff  # noqa: E402


def coverage(k: int, seeds: int, sims: int, rng) -> tuple[float, float]:
    hit_b = hit_t = 0
    for i in range(sims):
        sd = rng.uniform(0.5, 10.0, (2, k))
        a = [rng.normal(0.0, sd[0, j], seeds) for j in range(k)]
        b = [rng.normal(0.0, sd[1, j], seeds) for j in range(k)]
        _, lo, hi, _ = _diff(a, b, n_boot=2000, seed=i)
        hit_b += lo <= 0 <= hi
        _, lo, hi = welch_diff(a, b)
        hit_t += lo <= 0 <= hi
    return hit_b / sims, hit_t / sims


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--sims", type=int, default=2000)
    p.add_argument("--out", default=str(ROOT / "results" / "statistics"))
    args = p.parse_args()
    rng = np.random.default_rng(0)
    rows = ["| cells pooled | seeds a side | percentile bootstrap (*) | Welch t (†) |", "|---|---|---|---|"]
    for k, seeds in ((1, 3), (2, 3), (4, 3), (7, 3), (1, 5), (1, 10)):
        b, t = coverage(k, seeds, args.sims, rng)
        rows.append(f"| {k} | {seeds} | {b:.3f} | {t:.3f} |")
        print(rows[-1], flush=True)
    md = ("# Coverage of the report's 95 % intervals\n\n"
          f"`python results/statistics/coverage.py --sims {args.sims}`: the share of {args.sims} simulated "
          "comparisons with no true difference whose interval holds 0 (nominal 0.95; 1 − coverage is the rate of "
          "false stars). Normal seed outcomes, each cell's two spreads drawn from 0.5-10 s.\n\n" + "\n".join(rows)
          + "\n")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "coverage.md").write_text(md)
    print(f"wrote {out / 'coverage.md'}")


if __name__ == "__main__":
    main()
