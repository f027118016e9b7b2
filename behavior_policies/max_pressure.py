"""Max-pressure control and its variants, read from the environment's per-step infos (so they work with any
observation):

- `max_pressure` — Varaiya, "Max pressure control of a network of signalized intersections", Transp. Res. C 2013:
  per movement the pressure is its incoming queue minus the queue of its whole downstream road
  (`infos["phase_varaiya_pressure"][p]` sums it over the phase's movements); the phase with the largest sum wins.
- `efficient_max_pressure` — Advanced-XLight's *efficient* max pressure (Wu et al., "Efficient pressure: improving
  efficiency for signalized intersections", 2021): the incoming queue minus the *mean* queue per lane of the
  downstream road (`infos["phase_pressure"]`).
- `advanced_max_pressure` — Advanced-MP (Zhang et al., "Expression might be enough", ICML 2022): keep the current
  phase while its effective running-vehicle demand is at least the largest efficient phase pressure, else switch to
  the max-efficient-pressure phase.

Queues are halting vehicles (speed < 0.1 m/s). Unavailable phases of a partial TLS have pressure -inf.

All three clear a joined cluster first: where vehicles stand halted inside the junction at a red or yellow link of the
same TLS (`infos["phase_trapped"]`: on the way into a road between two nodes of one traffic light, short or full), the
phase that releases the most of them is chosen, ties by pressure. Such a vehicle blocks the crossing it stands on,
so the queue behind it grows while its phase stays green and pressure alone would keep that phase until SUMO
teleports it (results/real_networks: the `cluster` network). A TLS without internal roads never has a trapped
vehicle, so the rule changes nothing there.
"""

from __future__ import annotations

import numpy as np


def _flag(value) -> bool:
    if not isinstance(value, bool):
        raise ValueError(f"clearance must be true or false; got {value!r}")
    return value


def clearance_phase(info: dict, pressure: np.ndarray) -> int | None:
    """The phase releasing the most vehicles trapped inside a joined cluster (ties by `pressure`), None if none is."""
    trapped = info.get("phase_trapped")
    if trapped is None or not np.any(trapped > 0):
        return None
    best = np.flatnonzero(trapped == trapped.max())
    return int(best[np.argmax(pressure[best])])


class MaxPressure:
    name = "max_pressure"
    key = "phase_varaiya_pressure"

    def __init__(self, clearance: bool = True):
        """`clearance=False`: pressure alone, even where vehicles are trapped inside a joined cluster."""
        self.clearance = _flag(clearance)

    def reset(self, agents, n_phases, seed=None):
        pass

    def act(self, observations, infos):
        actions = {}
        for a in observations:
            pressure = infos[a][self.key]
            clear = clearance_phase(infos[a], pressure) if self.clearance else None
            actions[a] = int(np.argmax(pressure)) if clear is None else clear
        return actions

    def params(self):
        return {"pressure": "incoming queue minus the whole downstream road's queue per movement (Varaiya 2013), "
                            "summed over the phase", "clearance": self.clearance}


class EfficientMaxPressure(MaxPressure):
    name = "efficient_max_pressure"
    key = "phase_pressure"

    def params(self):
        return {"pressure": "incoming queue minus the mean downstream queue per lane per movement (efficient "
                            "pressure), summed over the phase", "clearance": self.clearance}


class AdvancedMaxPressure:
    """Keep the current phase while its effective running-vehicle demand is at least the largest phase pressure,
    else switch to the max-efficient-pressure phase."""

    name = "advanced_max_pressure"

    def __init__(self, clearance: bool = True):
        self.clearance = _flag(clearance)

    def reset(self, agents, n_phases, seed=None):
        pass

    def act(self, observations, infos):
        actions = {}
        for a in observations:
            info = infos[a]
            pressure = info["phase_pressure"]
            current = int(info["phase"])
            clear = clearance_phase(info, pressure) if self.clearance else None
            if clear is not None:
                actions[a] = clear
            elif info["phase_running_demand"][current] >= pressure.max():
                actions[a] = current
            else:
                actions[a] = int(np.argmax(pressure))
        return actions

    def params(self):
        return {"running_distance": "v_max * delta_time", "pressure": "efficient pressure",
                "clearance": self.clearance}
