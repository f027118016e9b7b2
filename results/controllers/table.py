"""Markdown table of the behaviour controllers' travel times from the JSON files `run.sh` wrote."""

import json
import sys
from pathlib import Path

SCENARIOS = ["jinan_1", "jinan_2", "jinan_3", "hangzhou_1", "hangzhou_2"]
CONTROLLERS = ["fixed_time", "webster", "max_pressure", "efficient_max_pressure", "advanced_max_pressure"]

raw = Path(sys.argv[1] if len(sys.argv) > 1 else "results/controllers/raw")
rows = ["| controller | " + " | ".join(SCENARIOS) + " |", "|---|" + "---|" * len(SCENARIOS)]
for c in CONTROLLERS:
    cells = []
    for s in SCENARIOS:
        m = json.loads((raw / f"{s}__{c}.json").read_text())
        cells.append(f"{m['average_travel_time']:.1f} / {m['delay_inclusive_travel_time']:.1f} "
                     f"({m['insertion_backlog']:.0f})")
    rows.append(f"| `{c}` | " + " | ".join(cells) + " |")
print("\n".join(rows))
