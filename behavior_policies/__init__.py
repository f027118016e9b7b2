"""Behaviour controllers that cities run, usable with `tsc_goda.env` and `python -m tsc_goda.collect`."""

from __future__ import annotations

import inspect

from behavior_policies.advanced_colight import AdvancedCoLight
from behavior_policies.base import Controller, EpsilonGreedy
from behavior_policies.fixed_time import FixedTime
from behavior_policies.max_pressure import AdvancedMaxPressure, EfficientMaxPressure, MaxPressure
from behavior_policies.random_policy import RandomController
from behavior_policies.webster import Webster

CONTROLLERS: dict[str, type] = {c.name: c for c in (FixedTime, Webster, MaxPressure, EfficientMaxPressure,
                                                    AdvancedMaxPressure, AdvancedCoLight, RandomController)}


def make_controller(name: str, epsilon: float = 0.0, seed: int = 0, env=None, **kwargs) -> Controller:
    """A controller by name, optionally with epsilon-random exploration mixed in; `env` binds controllers that plan
    from the network or its demand (Webster)."""
    from tsc_goda.errors import unknown

    if name not in CONTROLLERS:
        raise unknown("controller", name, CONTROLLERS)
    ctrl = CONTROLLERS[name](seed=seed, **kwargs) if name == "random" else CONTROLLERS[name](**kwargs)
    if env is not None and hasattr(ctrl, "bind"):
        ctrl.bind(env)
    return EpsilonGreedy(ctrl, epsilon, seed) if epsilon > 0 else ctrl


def check_controller(name: str, params: dict, n_phases: int) -> None:
    """Refuse unknown names, unknown or mistyped parameters and phases outside 0..n_phases-1, as a UsageError
    (one line, exit 2), before any simulation starts."""
    from tsc_goda.errors import UsageError, unknown

    if name not in CONTROLLERS:
        raise unknown("controller", name, CONTROLLERS)
    if not isinstance(params, dict):
        raise UsageError(f"--controller-params must be a JSON object; got {type(params).__name__}")
    cls = CONTROLLERS[name]
    valid = [n for n, p in inspect.signature(cls.__init__).parameters.items()
             if n not in ("self", "seed") and p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)]
    for key in params:
        if key not in valid:
            raise UsageError(f"unknown parameter '{key}' for controller {name}; valid: "
                             f"{', '.join(valid) if valid else 'none'}")
    try:
        ctrl = cls(**params)
        if isinstance(n_phases, int):  # a program's phase count is known once the network is read
            ctrl.reset([], n_phases)
    except (TypeError, ValueError) as exc:
        raise UsageError(f"--controller-params for {name}: {exc}") from exc
    except RuntimeError:  # needs bind(env): parameters are valid, the plan is made when the env exists
        pass


def check_controller_scenario(name: str, params: dict, scenario: str) -> dict:
    """Controllers that need a file per scenario (Advanced-CoLight's weights) refuse a missing one here, in the
    main process, before any simulation or worker starts. Returns what to record about the file (its resolved path
    and sha256), empty for other controllers."""
    if name != "advanced_colight":
        return {}
    import hashlib

    from behavior_policies.advanced_colight import read_weights, resolve_weights

    path = resolve_weights(scenario, params.get("weights"))
    read_weights(path)
    return {"weights": str(path.resolve()), "weights_sha256": hashlib.sha256(path.read_bytes()).hexdigest()}


__all__ = ["CONTROLLERS", "AdvancedCoLight", "AdvancedMaxPressure", "Controller", "EfficientMaxPressure",
           "EpsilonGreedy", "FixedTime", "MaxPressure", "RandomController", "Webster", "check_controller",
           "check_controller_scenario", "make_controller"]
