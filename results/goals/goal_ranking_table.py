"""Table of the goal-scheme measurements (issue "GODA goals"): CQL travel times per augmentation (3 seeds),
differences against SynthER and the original data with bootstrap 95 % intervals, and the synthetic data's quality.

Each policy is evaluated on SUMO seeds 100-102 (disjoint from the collection seeds 0-8) where all three exist.

Usage: python results/goals/goal_ranking_table.py RUNS_DIR ORIGINAL_RUNS_DIR AUG_DIR > results/goals/table.md
(RUNS_DIR/<aug>__cql__seed<k>/metrics.json, ORIGINAL_RUNS_DIR/before__cql__seed<k>/metrics.json,
AUG_DIR/<aug>/quality.json)."""

import json
import sys
from pathlib import Path

import numpy as np

from tsc_goda.report import mean_diff_ci

runs, orig, augs = (Path(p) for p in sys.argv[1:4])
NAMES = {"synther_matched": "SynthER (matched)", "goda_sqrt": "GODA global (paper)", "goda_within": "GODA within",
         "goda_relative": "GODA relative"}


def tt(pattern, folder):
    """Per policy: the mean travel time over its evaluation episodes (seed 100 in metrics.json, seeds 101-102 in
    metrics_101_102.json where present)."""
    out = []
    for p in sorted(folder.glob(pattern)):
        eps = [json.loads(p.read_text())["average_travel_time"]]
        more = p.with_name("metrics_101_102.json")
        if more.exists():
            eps += [e["average_travel_time"] for e in json.loads(more.read_text())["episodes"]]
        out.append(np.mean(eps))
    return np.array(out)


original = tt("before__cql__seed*/metrics.json", orig)
synther = tt("synther_matched__cql__seed*/metrics.json", runs)
out = {"original": original.tolist()}
lines = ["| data | CQL travel time (s), training seeds 0/1/2 | mean ± std | vs original: diff [95 % CI] | "
         "vs SynthER: diff [95 % CI] | synthetic r_hat | min L2 | largest intersection share |",
         "|---|---|---|---|---|---|---|---|"]
lines.append(f"| original | {' / '.join(f'{x:.1f}' for x in original)} | {original.mean():.1f} ± "
             f"{original.std(ddof=1):.1f} | | | | | |")
for aug, label in NAMES.items():
    x = tt(f"{aug}__cql__seed*/metrics.json", runs)
    if len(x) == 0:
        continue
    q = json.loads((augs / aug / "quality.json").read_text())
    key = "synther" if aug.startswith("synther") else "goda"
    qs = q[key]
    shares = sorted((v["synthetic_share"] for v in qs.get("per_intersection", {}).values()), reverse=True)
    d_o = mean_diff_ci(x, original)
    d_s = mean_diff_ci(x, synther) if aug != "synther_matched" else None
    out[aug] = {"travel_times": x.tolist(), "vs_original": d_o, "vs_synther": d_s, "rhat": qs["mean_reward"],
                "min_l2": qs["min_l2"], "intersection_shares": shares}
    vs_s = f"{d_s[0]:+.1f} [{d_s[1]:+.1f}, {d_s[2]:+.1f}]" if d_s else ""
    top_share = f"{shares[0]:.2f}" if shares else ""
    lines.append(f"| {label} | {' / '.join(f'{v:.1f}' for v in x)} | {x.mean():.1f} ± {x.std(ddof=1):.1f} | "
                 f"{d_o[0]:+.1f} [{d_o[1]:+.1f}, {d_o[2]:+.1f}] | {vs_s} | {qs['mean_reward']:.2f} | "
                 f"{qs['min_l2']:.2f} | {top_share} |")
print("\n".join(lines))
Path(runs / "summary.json").write_text(json.dumps(out, indent=2))
