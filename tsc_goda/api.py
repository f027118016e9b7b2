"""The Python API: each stage of the pipeline as one function, without argv.

```python
import tsc_goda

log = tsc_goda.collect("single_intersection", "max_pressure", epsilon=0.1, samples=2000)
synthetic = tsc_goda.augment(log, method="goda", profile="test")
policy = tsc_goda.train([log, synthetic], algo="cql", steps=500)
print(tsc_goda.evaluate(policy, scenario="single_intersection")["average_travel_time"])
```

A function's keyword options are its stage's command-line options with `_` for `-` (`samples=2000` is
`--samples 2000`, `quiet=True` is `--quiet`), and they go through that stage's own parser and checks, so a value the
command line refuses is refused here too (`UsageError`, naming it). Defaults are the command line's, including where
outputs go: without `out`, a new folder under `runs/<stage>/` (`$TSC_GODA_RUNS`). The command lines
(`python -m tsc_goda.<stage>`) are a thin layer over the same `run` functions.
"""

from __future__ import annotations

import argparse
import json
from dataclasses import dataclass, field
from pathlib import Path
from types import ModuleType

import numpy as np

from tsc_goda.errors import UsageError


@dataclass
class Dataset:
    """An offline log or a synthetic set: `arrays` (the schema of `tsc_goda.data.SCHEMA`, one row per
    intersection-transition), `metadata` (its `metadata.json`) and the `path` of its `dataset.npz`."""

    arrays: dict[str, np.ndarray]
    metadata: dict = field(repr=False)
    path: Path

    def __len__(self) -> int:
        return len(self.arrays["actions"])

    def __getitem__(self, key: str) -> np.ndarray:
        return self.arrays[key]

    def to_dataframe(self):
        """One row per transition, one column per observation feature (pandas)."""
        from tsc_goda.data import to_dataframe

        return to_dataframe(self.arrays, self.metadata)


def parallel_env(scenario: str | None = "jinan_1", **kwargs):
    """The PettingZoo `ParallelEnv` over SUMO, one agent per signalised intersection (`TrafficSignalEnv`): the
    scenario by name, or `sumocfg=`, `net_file=` + `route_file=`, `scenario_dir=` (and `begin=`); the other keyword
    arguments as `tsc_goda.env.TrafficSignalEnv` (`observation`, `reward`, `delta_time`, `phases`, ...)."""
    from tsc_goda.env import parallel_env as make

    return make(scenario, **kwargs)


def load_dataset(path: str | Path) -> Dataset:
    """Read a `dataset.npz` (or the folder holding one) and its `metadata.json`; never executes code from the
    files (`allow_pickle=False`, JSON)."""
    from tsc_goda.data import load

    path = Path(path)
    file = path / "dataset.npz" if path.is_dir() else path
    arrays, metadata = load(file)
    return Dataset(arrays, metadata, file)


def collect(scenario: str | None = "jinan_1", controller: str = "fixed_time", **options) -> Path | None:
    """Run a behaviour `controller` in SUMO on `scenario` and write an offline log; returns its `dataset.npz`
    (None with `dry_run=True`, which prints the resolved configuration only).

    Options: those of `python -m tsc_goda.collect` (`samples`, `epsilon`, `seed`, `controller_params` as a dict,
    `workers`, `observation`, `net`/`routes` or `scenario_dir` instead of `scenario`, `out`, `quiet`, ...)."""
    from tsc_goda import collect as stage

    args = _stage_args(stage, dict(_scenario_option(scenario, options), controller=controller, **options))
    out = stage.run(args)
    return None if out is None else out / "dataset.npz"


def augment(dataset: str | Path | Dataset, method: str = "goda", **options) -> Path | None:
    """Train a diffusion model on `dataset` and write `samples` synthetic transitions: `method` "goda"
    (conditioned on high return-to-go goals) or "synther" (unconditioned); returns the synthetic `dataset.npz`
    (None with `dry_run=True`).

    Options: those of `python -m tsc_goda.augment` (`profile` "test", "cpu" or "paper", `samples`, `goal_scale`,
    `top_n`, `steps`, `seed`, `out`, `quiet`, ...)."""
    from tsc_goda import augment as stage

    args = _stage_args(stage, dict(options, dataset=_dataset_file(dataset), method=method))
    out = stage.run(args)
    return None if out is None else out / "dataset.npz"


def train(datasets: str | Path | Dataset | list, algo: str = "cql", **options) -> Path:
    """Train an offline learner (`algo`: "bc", "bcq", "cql", "datalight") on the union of `datasets` (a log,
    or a log and synthetic sets); returns the `policy.pt` (tensors and plain config: `weights_only` loading).

    Options: those of `python -m tsc_goda.train` (`steps`, `seed`, `synthetic_weight`, `synthetic_only`,
    `out`, `quiet`, ...)."""
    from tsc_goda import train as stage

    many = datasets if isinstance(datasets, list | tuple) else [datasets]
    _own(options, "dataset")  # `datasets` is the argument
    args = _stage_args(stage, dict(options, dataset=[_dataset_file(d) for d in many], algo=algo))
    return stage.run(args)


def evaluate(policy_or_controller: str | Path, scenario: str | None = "jinan_1", episodes: int = 1,
             **options) -> dict:
    """Score a learned policy (a `policy.pt` path) or a behaviour controller (its name) on full SUMO episodes
    (episode k seeded `seed + k`); returns the metrics (`average_travel_time`, `delay_inclusive_travel_time`,
    `throughput`, ... as means, and `episodes`), also written as JSON (`json=PATH`, default under `runs/`).

    Options: those of `python -m tsc_goda.evaluate` (`seed`, `workers`, `controller_params` as a dict, `epsilon`,
    `json`, `quiet`, ...)."""
    from behavior_policies import CONTROLLERS
    from tsc_goda import evaluate as stage

    which = str(policy_or_controller)
    source = {"controller": which} if which in CONTROLLERS else {"policy": which}
    if "policy" in source and not Path(which).is_file():
        raise UsageError(f"'{which}' is neither a controller ({', '.join(sorted(CONTROLLERS))}) nor a policy file")
    _own(options, "controller", "policy")  # `policy_or_controller` is the argument
    args = _stage_args(stage, dict(_scenario_option(scenario, options), episodes=episodes, **source, **options))
    return stage.run(args)


def _scenario_option(scenario: str | None, options: dict) -> dict:
    """`scenario` unless the options name the network another way (`net`/`routes`, `scenario_dir`)."""
    other = any(options.get(k) for k in ("net", "routes", "scenario_dir"))
    return {} if other or scenario is None else {"scenario": scenario}


def _dataset_file(dataset: str | Path | Dataset) -> str:
    path = dataset.path if isinstance(dataset, Dataset) else Path(dataset)
    return str(path / "dataset.npz" if path.is_dir() else path)


def _own(options: dict, *names: str) -> None:
    """Refuse options the function takes as its own arguments (given twice, one would be lost)."""
    for name in names:
        if name in options:
            raise UsageError(f"'{name}' is an argument of the function, not an option: pass it once")


def _stage_args(stage: ModuleType, options: dict) -> argparse.Namespace:
    """The namespace the stage's command line would give for `options` (keyword = option's dest), parsed by the
    stage's own parser, so its types, choices and errors hold here too."""
    from tsc_goda import cli

    parser = stage.build_parser()
    actions = {a.dest: a for a in parser._actions if a.option_strings}
    argv: list[str] = []
    for key, value in options.items():
        action = actions.get(key)
        if action is None:
            valid = sorted(k for k, a in actions.items() if a.help != argparse.SUPPRESS and k != "help")
            raise UsageError(f"{stage.__name__.rsplit('.', 1)[-1]}: unknown option '{key}'; valid: {', '.join(valid)}")
        flag = action.option_strings[-1]
        if value is None:
            continue
        if isinstance(action, argparse._StoreTrueAction):
            argv += [flag] if value else []
        elif isinstance(action, argparse._AppendAction):
            for item in value:
                argv += [flag, str(item)]
        elif isinstance(value, dict):
            argv += [flag, json.dumps(value)]
        elif isinstance(value, list | tuple):
            argv += [flag, ",".join(map(str, value))]
        else:
            argv += [f"{flag}={value}"]  # '=' keeps a negative number from reading as a flag
    with cli.parse_errors_raise():
        return parser.parse_args(argv)
