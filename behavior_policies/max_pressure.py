"""Max-pressure (Varaiya 2013) and Advanced Max-Pressure (Zhang et al., "Expression might be enough", ICML 2022).

Both read the environment's per-step infos, so they work with any observation:
`phase_pressure[p]` = sum over the phase's movements of the efficient pressure (incoming queue minus mean
downstream queue per lane); `phase_running_demand[p]` = effective running vehicles of the phase's movements.
"""

from __future__ import annotations

import numpy as np


class MaxPressure:
    name = "max_pressure"

    def reset(self, agents, n_phases, seed=None):
        pass

    def act(self, observations, infos):
        return {a: int(np.argmax(infos[a]["phase_pressure"])) for a in observations}

    def params(self):
        return {"pressure": "queue-based efficient pressure per movement, summed over the phase"}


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
        return {"running_distance": "v_max * delta_time"}
