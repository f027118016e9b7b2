"""Markdown table of the behaviour controllers' travel times (mean ± std over the evaluation episodes) from the JSON
files `evaluate_controllers.sh` wrote."""

import json
import sys
from pathlib import Path

import numpy as np

SCENARIOS = ["jinan_1", "jinan_2", "jinan_3", "hangzhou_1", "hangzhou_2"]
CONTROLLERS = ["fixed_time", "webster", "max_pressure", "efficient_max_pressure", "advanced_max_pressure",
               "advanced_colight"]


def cell(m: dict) -> str:
    eps = m.get("episodes") or [m]
    att = np.array([e["average_travel_time"] for e in eps])
    di = np.array([e["delay_inclusive_travel_time"] for e in eps])
    backlog = np.mean([e["insertion_backlog"] for e in eps])
    if len(eps) == 1:
        return f"{att[0]:.1f} / {di[0]:.1f} ({backlog:.0f})"
    return f"{att.mean():.1f} ± {att.std(ddof=1):.1f} / {di.mean():.1f} ± {di.std(ddof=1):.1f} ({backlog:.0f})"


raw = Path(sys.argv[1] if len(sys.argv) > 1 else "results/controllers/raw")
rows = ["| controller | " + " | ".join(SCENARIOS) + " |", "|---|" + "---|" * len(SCENARIOS)]
for c in CONTROLLERS:
    files = [raw / f"{s}__{c}.json" for s in SCENARIOS]
    if not any(f.exists() for f in files):
        continue
    cells = [cell(json.loads(f.read_text())) if f.exists() else "–" for f in files]
    rows.append(f"| `{c}` | " + " | ".join(cells) + " |")
print("\n".join(rows))
