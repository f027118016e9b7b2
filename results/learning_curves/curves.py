"""Travel-time learning curves of one (scenario, log) cell: each training set's policies, snapshot by snapshot.

    python results/learning_curves/curves.py --log LOG/dataset.npz --set synther=AUG/dataset.npz \
        --set goda=AUG2/dataset.npz --learner cql --work WORK --out results/learning_curves

For every training set (`none`, the log alone, always; each `--set NAME=PATH` the log + that set) and training seed,
`tsc_goda.train` writes a policy snapshot every `--snapshot-every` steps (WORK/<learner>/<name>_s<seed>/), and
`tsc_goda.curve` evaluates each snapshot on `--episodes` SUMO episodes from `--eval-seed`. Both skip what is done,
so the same command continues after a crash. Give each cell its own WORK folder. Two runs go side by side
(`--jobs`); each trains on one thread.

Writes OUT/travel_time_curves_<scenario>_<log>_eps<ε>_<learner>.json: the cell (scenario, log, ε, learner), the
controllers' levels, and per set its steps, mean, std, each seed's values, the evaluation and the training set's
folder name. Then OUT/travel_time_curves_<scenario>_<log>_eps<ε>.png, drawn from every learner's values file of the
cell in OUT (`tsc_goda.report.draw_learning_curves`: mean over the seeds, a band of ±1 std, lines for the log's
controller and max pressure on the same episodes). `summary.py` compares the sets from the values files.

`--add` grows a committed cell without its earlier runs: it trains and evaluates only the `--set`s named and adds
them to the cell's values files (a set of the same name is replaced), then redraws the figure from them. Runs
already in WORK are reused as they are (a set replaced with another file wants a new WORK).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pandas as pd

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
from tsc_goda import data  # noqa: E402
from tsc_goda.curve import read_curve  # noqa: E402
from tsc_goda.report import AUG_LABELS, aug_order, curve_matrix, draw_learning_curves  # noqa: E402

# the evidence grid's learners and budgets (experiments/paper_tsc_cpu.toml)
# (DataLight reads the datalight observation: give it a log collected with --observation datalight, or the grid's
# log/views/datalight/dataset.npz, and sets made from that log)
LEARNERS = {"cql": (["--algo", "cql"], 10000), "bcq_tau0.1": (["--algo", "bcq", "--bcq-threshold", "0.1"], 5000),
            "bcq": (["--algo", "bcq"], 5000), "datalight": (["--algo", "datalight"], 5000)}


def set_name(path: str | None) -> str | None:
    """A training set's name in the values file: a grid cache's augment/<key>/aug/dataset.npz by its key, another
    dataset.npz by its folder; None for the log alone."""
    if not path:
        return None
    folder = Path(path).parent
    return folder.parent.name if folder.name == "aug" else folder.name


def run_one(learner: str, log: str, extra: str | None, seed: int, run: Path, args) -> Path:
    algo, steps = LEARNERS[learner]
    steps = args.steps or steps
    if not (run / "policy.pt").is_file():
        cmd = [sys.executable, "-m", "tsc_goda.train", *algo, "--dataset", log,
               *(["--dataset", extra] if extra else []),
               "--steps", str(steps), "--seed", str(seed), "--snapshot-every", str(args.snapshot_every or steps // 5),
               "--threads", "1", "--quiet", "--overwrite", "--out", str(run)]
        subprocess.run(cmd, check=True, cwd=ROOT)
    subprocess.run([sys.executable, "-m", "tsc_goda.curve", str(run), "--episodes", str(args.episodes), "--seed",
                    str(args.eval_seed), "--quiet"], check=True, cwd=ROOT)
    return run


def controller_levels(scenario: str, controller: str, args) -> pd.DataFrame:
    """The log's controller and max pressure on the snapshots' own episodes (WORK/controllers/, kept): the lines
    the figure draws for reference, as behavior.csv's rows."""
    rows = []
    for c in dict.fromkeys((controller, "max_pressure")):
        path = args.work / "controllers" / f"{scenario}_{c}_seed{args.eval_seed}_episodes{args.episodes}.json"
        if not path.is_file():
            path.parent.mkdir(parents=True, exist_ok=True)
            subprocess.run([sys.executable, "-m", "tsc_goda.evaluate", "--scenario", scenario, "--controller", c,
                            "--episodes", str(args.episodes), "--seed", str(args.eval_seed), "--quiet", "--json",
                            str(path)], check=True, cwd=ROOT)
        rows.append({"scenario": scenario, "controller": c,
                     "average_travel_time": json.loads(path.read_text())["average_travel_time"]})
    return pd.DataFrame(rows)


def values_path(out: Path, scenario: str, controller: str, epsilon: float, learner: str) -> Path:
    return out / f"travel_time_curves_{scenario}_{controller}_eps{epsilon:g}_{learner}.json"


def set_values(work: Path, learner: str, name: str, path: str | None, a) -> dict:
    """One training set's entry in a values file, from its runs' travel_time_curve.csv."""
    steps, ys = curve_matrix([read_curve(work / learner / f"{name}_s{s}") for s in a.seeds])
    return {"steps": steps, "mean": np.round(ys.mean(0), 1).tolist(),
            "std": np.round(ys.std(0, ddof=1), 1).tolist() if len(a.seeds) > 1 else None,
            "seeds": a.seeds, "per_seed": np.round(ys, 3).tolist(), "evaluation": evaluation(a),
            "training_set": set_name(path)}


def evaluation(a) -> str:
    more = a.episodes > 1
    return f"{a.episodes} episode{'s' if more else ''}, SUMO seed {a.eval_seed}{'+' if more else ''}, per snapshot"


def held(path: Path, a) -> dict:
    """A cell's values file that --add extends: it must be there and evaluated as this command evaluates."""
    if not path.is_file():
        raise SystemExit(f"--add extends a cell's values file, and {path} is not there: run the cell without --add")
    cell = json.loads(path.read_text())
    other = {v["evaluation"] for v in cell["sets"].values()} - {evaluation(a)}
    if other:
        raise SystemExit(f"{path} holds sets evaluated on {sorted(other)}, not on {evaluation(a)!r}: give its "
                         "--episodes and --eval-seed")
    seeds = {tuple(v["seeds"]) for v in cell["sets"].values()} - {tuple(a.seeds)}
    if seeds:
        raise SystemExit(f"{path} holds sets of training seeds {sorted(seeds)}, not {a.seeds}: give its --seeds")
    return cell


def same_cell(cell: dict, other: dict, a) -> bool:
    """Whether another learner's values file belongs in this cell's figure: the same cell, evaluated alike, with the
    same reference levels."""
    return (all(other.get(k) == cell[k] for k in ("scenario", "controller", "epsilon", "controllers"))
            and all(v.get("evaluation") == evaluation(a) for v in other.get("sets", {}).values()))


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--log", required=True)
    p.add_argument("--set", action="append", default=[], metavar="NAME=PATH", help="a training set beside the log "
                   "(NAME: one of the grid's augmentations, e.g. synther, goda, goda_paper, counterfactual)")
    p.add_argument("--learner", action="append", choices=sorted(LEARNERS), help="default: cql")
    p.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    p.add_argument("--steps", type=int, default=None, help="default: the evidence grid's budget of the learner")
    p.add_argument("--snapshot-every", type=int, default=None, help="default: a fifth of the steps")
    p.add_argument("--episodes", type=int, default=1)
    p.add_argument("--eval-seed", type=int, default=100)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--add", action="store_true", help="run the --set(s) only, not the log alone, and add them to the "
                   "cell's values files in --out (which must be there): the sets those hold are kept, one of the "
                   "same name is replaced, and the figure is redrawn from the files, so a cell grows without its "
                   "earlier runs")
    p.add_argument("--work", type=Path, required=True)
    p.add_argument("--out", type=Path, required=True)
    a = p.parse_args(argv)
    sets = {} if a.add else {"none": None}
    for s in a.set:
        name, _, path = s.partition("=")
        if not path:
            p.error(f"--set wants NAME=PATH; got {s!r}")
        if name not in AUG_LABELS or name == "none":  # the figure draws the grid's training sets only
            p.error(f"--set name {name!r} is none of {', '.join(n for n in AUG_LABELS if n != 'none')} (the log "
                    "alone is always there)")
        sets[name] = path
    if a.add and not sets:
        p.error("--add wants at least one --set")
    _, meta = data.load(a.log)
    scenario, controller = meta["scenario"]["name"], meta["controller"]["controller"]
    epsilon = float(meta["controller"].get("epsilon", 0.0))
    learners = a.learner or ["cql"]
    cells = {ln: held(values_path(a.out, scenario, controller, epsilon, ln), a) for ln in learners} if a.add else {}
    jobs = [(ln, name, s) for ln in learners for name in sets for s in a.seeds]
    with ThreadPoolExecutor(a.jobs) as pool:
        list(pool.map(lambda j: run_one(j[0], a.log, sets[j[1]], j[2], a.work / j[0] / f"{j[1]}_s{j[2]}", a), jobs))
    a.out.mkdir(parents=True, exist_ok=True)
    if a.add:  # the levels the cell was drawn with (the same evaluation, checked above)
        levels = next(iter(cells.values()))["controllers"]
        if any(c["controllers"] != levels for c in cells.values()):
            raise SystemExit(f"the cell's values files in {a.out} hold different controller levels: rerun the cell")
    else:
        levels = {r.controller: round(float(r.average_travel_time), 1)
                  for r in controller_levels(scenario, controller, a).itertuples()}
    for ln in learners:
        values = dict(cells[ln]["sets"]) if ln in cells else {}
        values.update({name: set_values(a.work, ln, name, sets[name], a) for name in sets})
        values = dict(sorted(values.items(), key=lambda kv: aug_order(kv[0])))
        cells[ln] = {"scenario": scenario, "controller": controller, "epsilon": epsilon, "learner": ln,
                     "sets": values, "controllers": levels}
        path = values_path(a.out, scenario, controller, epsilon, ln)
        path.write_text(json.dumps(cells[ln], indent=1) + "\n")
        print("wrote", path)
    for path in a.out.glob(values_path(Path(), scenario, controller, epsilon, "*").name):
        other = json.loads(path.read_text())  # the cell's other learners (another view's log: DataLight) too
        if other.get("learner") in LEARNERS and other["learner"] not in cells:
            if same_cell(cells[learners[0]], other, a):
                cells[other["learner"]] = other
            else:
                print(f"left out of the figure: {path} (another evaluation or other controller levels)")
    curves = {(ln, name): (cells[ln]["sets"][name]["steps"], np.array(cells[ln]["sets"][name]["per_seed"]))
              for ln in LEARNERS if ln in cells for name in cells[ln]["sets"]}
    beh = pd.DataFrame([{"scenario": scenario, "controller": c, "average_travel_time": v} for c, v in levels.items()])
    print("wrote", draw_learning_curves(scenario, controller, curves, a.out, epsilon=epsilon, beh=beh))


if __name__ == "__main__":
    main()
