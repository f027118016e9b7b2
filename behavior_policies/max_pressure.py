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
"""

from __future__ import annotations

import numpy as np


class MaxPressure:
    name = "max_pressure"
    key = "phase_varaiya_pressure"

    def reset(self, agents, n_phases, seed=None):
        pass

    def act(self, observations, infos):
        return {a: int(np.argmax(infos[a][self.key])) for a in observations}

    def params(self):
        return {"pressure": "incoming queue minus the whole downstream road's queue per movement (Varaiya 2013), "
                            "summed over the phase"}


class EfficientMaxPressure(MaxPressure):
    name = "efficient_max_pressure"
    key = "phase_pressure"

    def params(self):
        return {"pressure": "incoming queue minus the mean downstream queue per lane per movement (efficient "
                            "pressure), summed over the phase"}


class AdvancedMaxPressure:
    """Keep the current phase while its effective running-vehicle demand is at least the largest phase pressure,
    else switch to the max-efficient-pressure phase."""

    name = "advanced_max_pressure"

    def reset(self, agents, n_phases, seed=None):
        pass

    def act(self, observations, infos):
        actions = {}
        for a in observations:
            info = infos[a]
            pressure = info["phase_pressure"]
            current = int(info["phase"])
            if info["phase_running_demand"][current] >= pressure.max():
                actions[a] = current
            else:
                actions[a] = int(np.argmax(pressure))
        return actions

    def params(self):
        return {"running_distance": "v_max * delta_time", "pressure": "efficient pressure"}
