"""Before -> after table for the learner changes of issue "GODA samples ... DataLight as published": DataLight
(self-attention + positional encoding, gamma 0.8, rewards x 0.25) and CQL (reward scale 1 / std(r) vs raw).
Per policy the mean travel time over SUMO seeds 100-102; mean ± std over training seeds 0-2; bootstrap 95 % CI.
Usage: python results/learners/learner_changes_table.py RUNS_DIR"""

import json
import sys
from pathlib import Path

import numpy as np

from tsc_goda.report import mean_diff_ci

runs = Path(sys.argv[1])


def tt(label, algo):
    out = []
    for k in range(3):
        d = runs / f"{label}__{algo}__seed{k}"
        eps = [json.loads((d / "metrics.json").read_text())["average_travel_time"]]
        more = d / "metrics_101_102.json"
        if more.exists():
            eps += [e["average_travel_time"] for e in json.loads(more.read_text())["episodes"]]
        out.append(np.mean(eps))
    return np.array(out)


rows = ["| learner | before (s), seeds 0/1/2 | mean ± std | after (s), seeds 0/1/2 | mean ± std | "
        "after - before [95 % CI] |", "|---|---|---|---|---|---|"]
summary = {}
for algo, before, after, what in (("datalight", "before", "after", "DataLight: additive pooling, gamma 0.95, raw r -> "
                                    "self-attention + PE, gamma 0.8, r x 0.25"),
                                   ("cql", "before", "cql_auto", "CQL: raw r -> r / std(r) (alpha 1)")):
    b, a = tt(before, algo), tt(after, algo)
    d = mean_diff_ci(a, b)
    summary[algo] = {"what": what, "before": b.tolist(), "after": a.tolist(), "diff_ci": d}
    rows.append(f"| {what} | {' / '.join(f'{x:.1f}' for x in b)} | {b.mean():.1f} ± {b.std(ddof=1):.1f} | "
                f"{' / '.join(f'{x:.1f}' for x in a)} | {a.mean():.1f} ± {a.std(ddof=1):.1f} | "
                f"{d[0]:+.1f} [{d[1]:+.1f}, {d[2]:+.1f}] |")
print("\n".join(rows))
(runs / "learners_summary.json").write_text(json.dumps(summary, indent=2))
