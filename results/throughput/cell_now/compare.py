"""Are a rerun cell's policies statistically the committed ones? `python results/throughput/cell_now/compare.py CELL
[--committed results/tsc_cpu/results.csv] [--out DIR]`.

CELL is a `benchmarks/bench_grid.py --out CELL` folder (its results.csv). For every (augmentation, learner) of its
scenario and log, the committed rows of `results/tsc_cpu/results.csv` with the same scenario, log, augmentation and
learner at the full log: the difference of the 3-seed means of average travel time (rerun − committed) with Welch's
t interval (it resamples training seeds; the same evaluation episodes 100-102 on both sides), Bonferroni-corrected
over the pairs, and the difference in % of the committed mean. A pair is "within seed noise" when its interval holds
0 or the difference is below 1 %. Writes DIR/comparison.md and DIR/comparison.json (default DIR: beside this file).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[2]
sys.path.insert(0, str(ROOT))

from tsc_goda.report import t_quantile, welch_diff  # noqa: E402

CONFIDENCE = 0.95
LEARNERS = {"bcq": "BCQ", "bcq_tau0.1": "BCQ τ 0.1", "cql": "CQL", "datalight": "DataLight"}
AUGMENTATIONS = {"none": "original", "synther": "SynthER", "goda": "GODA", "goda_paper": "GODA-paper"}


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("cell", type=Path)
    p.add_argument("--committed", type=Path, default=ROOT / "results" / "tsc_cpu" / "results.csv")
    p.add_argument("--out", type=Path, default=HERE)
    a = p.parse_args(argv)
    new, old = pd.read_csv(a.cell / "results.csv"), pd.read_csv(a.committed)
    new = new[new.log_fraction == 1.0]
    old = old[old.log_fraction == 1.0]
    pairs = []
    for (scenario, controller, aug, learner), n in new.groupby(["scenario", "controller", "augmentation", "learner"]):
        o = old[(old.scenario == scenario) & (old.controller == controller) & (old.augmentation == aug)
                & (old.learner == learner)]
        if len(n) >= 2 and len(o) >= 2:
            pairs.append((scenario, controller, aug, learner, n.sort_values("seed"), o.sort_values("seed")))
    if not pairs:
        raise SystemExit(f"{a.cell}: no (augmentation, learner) with >= 2 seeds on both sides")
    order = {k: i for i, k in enumerate([*AUGMENTATIONS, *LEARNERS])}
    pairs.sort(key=lambda t: (order.get(t[3], 99), order.get(t[2], 99)))
    level = 1 - (1 - CONFIDENCE) / len(pairs)
    scenario, controller = pairs[0][0], pairs[0][1]
    lines = [f"Rerun cell ({scenario}, {controller} log) against the committed `results/tsc_cpu/results.csv`: average "
             "travel time (s), mean ± std over training seeds (SUMO seeds 100-102, 3 episodes each); rerun − "
             f"committed with Welch's t interval at {CONFIDENCE:.0%} Bonferroni-corrected over the {len(pairs)} "
             f"pairs (each {level:.4f}; it resamples training seeds).", "",
             "| learner | training set | rerun | committed | rerun − committed (s) | in % | within noise |",
             "|---|---|---|---|---|---|---|"]
    found = []
    for scenario, controller, aug, learner, n, o in pairs:
        tn, to = n.average_travel_time.to_numpy(), o.average_travel_time.to_numpy()
        d, lo, hi = welch_diff([tn], [to], level)
        pct = 100 * d / to.mean()
        ok = bool((lo <= 0 <= hi) or abs(pct) < 1)
        found.append({"scenario": scenario, "controller": controller, "augmentation": aug, "learner": learner,
                      "rerun": tn.tolist(), "committed": to.tolist(), "diff": d, "interval": [lo, hi], "pct": pct,
                      "within_noise": ok, "train_seconds_rerun": n.train_seconds.tolist(),
                      "train_seconds_committed": o.train_seconds.tolist()})
        lines.append(f"| {LEARNERS.get(learner, learner)} | {AUGMENTATIONS.get(aug, aug)} | "
                     f"{tn.mean():.1f} ± {tn.std(ddof=1):.1f} | {to.mean():.1f} ± {to.std(ddof=1):.1f} | "
                     f"{d:+.1f} [{lo:+.1f}, {hi:+.1f}] | {pct:+.1f} % | {'yes' if ok else '**no**'} |")
    inside = sum(f["within_noise"] for f in found)
    pct = np.array([f["pct"] for f in found])
    half = t_quantile(0.5 + CONFIDENCE / 2, len(pct) - 1) * pct.std(ddof=1) / np.sqrt(len(pct))
    shift = {"mean_pct": float(pct.mean()), "interval": [float(pct.mean() - half), float(pct.mean() + half)]}
    lines += ["", f"Within seed noise (interval holds 0, or |difference| < 1 %): {inside} of {len(found)} pairs.",
              "", f"A shift common to all pairs: the mean of the {len(pct)} differences in % is "
              f"{shift['mean_pct']:+.2f} % [{shift['interval'][0]:+.2f}, {shift['interval'][1]:+.2f}] (95 % t "
              "interval over the pairs, which share one log and so are not independent: a rough check)."]
    a.out.mkdir(parents=True, exist_ok=True)
    (a.out / "comparison.md").write_text("\n".join(lines) + "\n")
    (a.out / "comparison.json").write_text(json.dumps({"pairs": found, "confidence": CONFIDENCE,
                                                        "bonferroni_pairs": len(found),
                                                        "common_shift_pct": shift}, indent=2) + "\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
