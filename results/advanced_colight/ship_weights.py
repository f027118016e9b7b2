"""Copy a trained Advanced-CoLight run into the repository: its best weights into behavior_policies/weights/ (with
index.json), its learning curve, summary and config into results/advanced_colight/<scenario>/.

Usage: python results/advanced_colight/ship_weights.py RUNS_DIR [SCENARIO ...]   (RUNS_DIR/<scenario>/ from
`python -m tsc_goda.online --algo advanced_colight --scenario S --workers 2 --out RUNS_DIR/S`)

`seeds.py --ship` calls `ship` with the best-by-validation run of a scenario's training seeds.
"""

from __future__ import annotations

import json
import shutil
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
WEIGHTS = ROOT / "behavior_policies" / "weights"
HERE = Path(__file__).resolve().parent
RUN_FILES = ("learning_curve.csv", "learning_curve.png", "summary.json", "config.json")


def copy_run_file(run: Path, name: str, dest: Path) -> None:
    """A run's file into `dest`; config.json with its --out as RUNS/<run folder>, not this machine's path."""
    if name != "config.json":
        shutil.copyfile(run / name, dest / name)
        return
    cfg = json.loads((run / name).read_text())
    cfg["args"]["out"] = f"RUNS/{run.name}"
    (dest / name).write_text(json.dumps(cfg, indent=2) + "\n")


def command(args: dict) -> str:
    """The `tsc_goda.online` command line that trains a run with these arguments (its config.json's `args`)."""
    cmd = (f"python -m tsc_goda.online --algo advanced_colight --scenario {args['scenario']} "
           f"--episodes {args['episodes']}")
    if args.get("until_flat") is not None:
        cmd += f" --until-flat {args['until_flat']}"
    if args.get("seed", 0):
        cmd += f" --seed {args['seed']}"
    return cmd + f" --workers {args['workers']}"


def ship(scenario: str, run: Path, **extra) -> dict:
    """Ship `run` (a `tsc_goda.online` output folder) as `scenario`'s weights; `extra` goes into its index entry.
    Returns the entry."""
    import torch

    payload = torch.load(run / "advanced_colight.pt", weights_only=True)
    target = WEIGHTS / f"advanced_colight_{scenario}.pt"
    shutil.copyfile(run / "advanced_colight.pt", target)
    out = HERE / scenario
    out.mkdir(exist_ok=True)
    for f in RUN_FILES:
        copy_run_file(run, f, out)
    summary = json.loads((run / "summary.json").read_text())
    args = json.loads((run / "config.json").read_text())["args"]
    entry = {"file": target.name, "validation_seed": payload["training"]["validation_seed"],
             "validation_travel_time": payload["training"]["validation_travel_time"],
             "episodes_at_best": payload["training"]["episodes"], "episodes_trained": summary["episodes"],
             "training_seed": args.get("seed", 0), **extra, "command": command(args)}
    index_file = WEIGHTS / "index.json"
    index = json.loads(index_file.read_text()) if index_file.is_file() else {}
    index[scenario] = entry
    index_file.write_text(json.dumps(dict(sorted(index.items())), indent=2) + "\n")
    return entry


def main(argv: list[str]) -> None:
    runs = Path(argv[0])
    names = argv[1:] or sorted(p.name for p in runs.iterdir() if (p / "advanced_colight.pt").is_file())
    for name in names:  # the scenario is the run's own, whatever its folder is called
        scenario = json.loads((runs / name / "config.json").read_text())["args"]["scenario"]
        print(scenario, ship(scenario, runs / name))


if __name__ == "__main__":
    main(sys.argv[1:])
