"""Behaviour controllers that cities run, usable with `tsc_goda.env` and `python -m tsc_goda.collect`."""

from __future__ import annotations

from behavior_policies.base import Controller, EpsilonGreedy
from behavior_policies.fixed_time import FixedTime
from behavior_policies.max_pressure import AdvancedMaxPressure, MaxPressure
from behavior_policies.random_policy import RandomController

CONTROLLERS: dict[str, type] = {c.name: c for c in (FixedTime, MaxPressure, AdvancedMaxPressure, RandomController)}


def make_controller(name: str, epsilon: float = 0.0, seed: int = 0, **kwargs) -> Controller:
    """A controller by name, optionally with epsilon-random exploration mixed in."""
    from tsc_goda.errors import unknown

    if name not in CONTROLLERS:
        raise unknown("controller", name, CONTROLLERS)
    ctrl = CONTROLLERS[name](seed=seed, **kwargs) if name == "random" else CONTROLLERS[name](**kwargs)
    return EpsilonGreedy(ctrl, epsilon, seed) if epsilon > 0 else ctrl


__all__ = ["CONTROLLERS", "AdvancedMaxPressure", "Controller", "EpsilonGreedy", "FixedTime", "MaxPressure",
           "RandomController", "make_controller"]
