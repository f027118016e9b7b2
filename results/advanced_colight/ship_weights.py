"""Copy trained Advanced-CoLight runs into the repository: the best weights into behavior_policies/weights/ (with
index.json), the learning curves, summaries and configs into results/advanced_colight/<scenario>/.

Usage: python results/advanced_colight/ship_weights.py RUNS_DIR [SCENARIO ...]   (RUNS_DIR/<scenario>/ from
`python -m tsc_goda.online --scenario S --episodes 40 --workers 2 --out RUNS_DIR/S`)
"""

import json
import shutil
import sys
from pathlib import Path

import torch

ROOT = Path(__file__).resolve().parents[2]
WEIGHTS = ROOT / "behavior_policies" / "weights"
HERE = Path(__file__).resolve().parent

runs = Path(sys.argv[1])
names = sys.argv[2:] or sorted(p.name for p in runs.iterdir() if (p / "advanced_colight.pt").is_file())
index_file = WEIGHTS / "index.json"
index = json.loads(index_file.read_text()) if index_file.is_file() else {}
for s in names:
    run = runs / s
    payload = torch.load(run / "advanced_colight.pt", weights_only=True)
    target = WEIGHTS / f"advanced_colight_{s}.pt"
    shutil.copyfile(run / "advanced_colight.pt", target)
    out = HERE / s
    out.mkdir(exist_ok=True)
    for f in ("learning_curve.csv", "learning_curve.png", "summary.json", "config.json"):
        shutil.copyfile(run / f, out / f)
    summary = json.loads((run / "summary.json").read_text())
    index[s] = {"file": target.name, "validation_seed": payload["training"]["validation_seed"],
                "validation_travel_time": payload["training"]["validation_travel_time"],
                "episodes_at_best": payload["training"]["episodes"], "episodes_trained": summary["episodes"],
                "command": f"python -m tsc_goda.online --scenario {s} --episodes {summary['episodes']} --workers 2"}
    print(s, index[s])
index_file.write_text(json.dumps(dict(sorted(index.items())), indent=2) + "\n")
