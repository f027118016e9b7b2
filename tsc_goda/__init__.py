"""tsc_goda: offline traffic-signal control in SUMO with goal-conditioned diffusion data augmentation (GODA).

The Python API (`tsc_goda.api`), one function per stage of the pipeline:

- `tsc_goda.parallel_env(scenario, ...)`: the PettingZoo environment over SUMO;
- `tsc_goda.collect(scenario, controller, ...)`: an offline log from a behaviour controller -> `dataset.npz`;
- `tsc_goda.load_dataset(path)`: a log or a synthetic set as a `Dataset` (arrays + metadata);
- `tsc_goda.augment(dataset, method="goda", ...)`: synthetic transitions (GODA or SynthER) -> `dataset.npz`;
- `tsc_goda.train(datasets, algo="cql", ...)`: an offline learner on the union of datasets -> `policy.pt`;
- `tsc_goda.evaluate(policy_or_controller, scenario, ...)`: travel times and the other metrics on SUMO episodes.

`collect`, `augment`, `train` and `evaluate` are also the modules behind `python -m tsc_goda.<stage>`; calling
the module calls its API function, so `tsc_goda.collect(...)` works however the module was imported.
"""

from __future__ import annotations

import importlib

from tsc_goda.api import Dataset, load_dataset, parallel_env

__version__ = "0.2.0"

_STAGES = ("collect", "augment", "train", "evaluate")
__all__ = ["Dataset", "__version__", "load_dataset", "parallel_env", *_STAGES]


def __getattr__(name: str):
    if name in _STAGES:  # imported on first use: the stage modules import torch
        return importlib.import_module(f"tsc_goda.{name}")
    raise AttributeError(f"module 'tsc_goda' has no attribute '{name}'")
