"""Webster's fixed-time plan: the plan a traffic engineer would deploy from counted demand.

Webster (1958), "Traffic signal settings", Road Research Technical Paper 39:

    y_p = max over the phase's movements m of q_m / (s * n_m)      (critical flow ratio; right turns are always
                                                                     permitted here and do not take part)
    Y   = sum_p y_p,    L = sum_p l_p                                 (lost time per phase l_p = yellow_time: HCM's
                                                                     2 s start-up loss, 2 s of the yellow used)
    C0  = (1.5 L + 5) / (1 - Y),  clamped to [min_cycle, max_cycle]   (max_cycle when Y >= 1)
    g_p = (C0 - L) * y_p / Y                                          (effective green, split by flow ratio)

q_m: the movement's flow rate (veh/h) in the intersection's peak 15 minutes (the HCM's analysis period;
`peak_minutes`, None = the hourly mean), counted from the scenario's own route file (`tsc_goda.env.demand`);
n_m: lanes serving it (a shared lane counted as a share); s: saturation flow per lane, 3600 / headway with
headway = tau + (length + minGap) / v_max of the route file's drivers (1 346 veh/h for the embedded scenarios'
tau 2 s, 7.5 m, 11.1 m/s; a queue discharging in SUMO measured 2.75 s headways, 1 310 veh/h), or
`saturation_flow` if given. Measured on jinan_1/2, hangzhou_1: peak-15-minute flows beat hourly means on two of
three (see README).

Decision grid: the env decides every `delta_time` (15 s) seconds, so each phase is held for
k_p = max(1, round((g_p + l_p) / delta_time)) steps (its first step begins with the previous phase's yellow).
The plan is therefore Webster's to the nearest 15 s; datasets stay on the one decision grid every learner uses.
"""

from __future__ import annotations

import numpy as np

from behavior_policies.fixed_time import FixedTime
from tsc_goda.env.network import MOVEMENTS, PROGRAM


def webster_plan(flows: np.ndarray, lanes: np.ndarray, phase_movements: list[list[int]], saturation_flow: float,
                 lost_per_phase: float, delta_time: float, min_cycle: float = 40.0,
                 max_cycle: float = 180.0) -> dict:
    """Webster's cycle and splits for one intersection, rounded to the decision grid."""
    ratios = []
    for movs in phase_movements:
        movs = [i for i in movs if not MOVEMENTS[i].endswith("R") and lanes[i] > 0]
        ratios.append(max((flows[i] / (saturation_flow * lanes[i]) for i in movs), default=0.0))
    y = np.array(ratios)
    big_y = float(y.sum())
    lost = lost_per_phase * len(phase_movements)
    if big_y >= 1.0:
        cycle = max_cycle
    else:
        cycle = float(np.clip((1.5 * lost + 5.0) / (1.0 - big_y), min_cycle, max_cycle))
    green = (cycle - lost) * (y / big_y if big_y > 0 else np.full(len(y), 1.0 / len(y)))
    steps = [max(1, int(round((g + lost_per_phase) / delta_time))) for g in green]
    return {"flow_ratios": [round(float(v), 4) for v in y], "Y": round(big_y, 4), "cycle": round(cycle, 1),
            "effective_green": [round(float(g), 1) for g in green], "steps": steps,
            "grid_cycle": int(sum(steps) * delta_time)}


class Webster(FixedTime):
    """A fixed-time plan per TLS from Webster's formula; see the module docstring."""

    name = "webster"

    def __init__(self, order: list[int] | tuple[int, ...] = (0, 1, 2, 3), saturation_flow: float | None = None,
                 min_cycle: float = 40.0, max_cycle: float = 180.0, peak_minutes: float | None = 15.0,
                 offset: int = 0):
        super().__init__(order, None, offset)
        for key, v in (("saturation_flow", saturation_flow), ("min_cycle", min_cycle), ("max_cycle", max_cycle),
                       ("peak_minutes", peak_minutes)):
            if v is not None and (isinstance(v, bool) or not isinstance(v, int | float) or v <= 0):
                raise ValueError(f"webster: `{key}` must be a positive number; got {v!r}")
        if min_cycle > max_cycle:
            raise ValueError(f"webster: min_cycle {min_cycle} is above max_cycle {max_cycle}")
        self.saturation_flow = saturation_flow
        self.min_cycle, self.max_cycle = float(min_cycle), float(max_cycle)
        self.peak_minutes = peak_minutes
        self.plans: dict[str, dict] = {}

    def bind(self, env) -> None:
        from tsc_goda.env.demand import read_demand

        demand = read_demand(env.scenario.route_files, env.maps, env.num_seconds, self.peak_minutes, env.begin,
                             env.scenario.net_file if env.scenario.own_network else None)
        sat = self.saturation_flow or 3600.0 / demand.headway
        self.plans = {}
        program = env.phase_source == PROGRAM
        for m in env.maps:
            # program phases: every green phase of the TLS's own program, in its order, unless an order is given
            order = range(len(m.available)) if program and self.order == (0, 1, 2, 3) else self.order
            phases = [p for p in order if p < len(m.available) and m.available[p]]
            lanes = np.zeros(len(MOVEMENTS))
            served = {}
            for mv in MOVEMENTS:
                for ln in m.movement_lanes[mv]:
                    served[ln] = served.get(ln, 0) + 1
            for i, mv in enumerate(MOVEMENTS):
                lanes[i] = sum(1.0 / served[ln] for ln in m.movement_lanes[mv])
            movs = [m.phase_movements[p] for p in phases]
            plan = webster_plan(demand.flows[m.tls_id], lanes, movs, sat, env.yellow_time + m.red_time,
                                env.delta_time, self.min_cycle, self.max_cycle)
            plan["phases"] = phases
            self.plans[m.tls_id] = plan
        self.saturation_used = round(sat, 1)

    def reset(self, agents, n_phases, seed=None):
        if not self.plans:
            super().reset(agents, n_phases, seed)  # checks the order against the phase count
            raise RuntimeError("webster: bind(env) must be called before the first episode")
        self.k = self.offset - 1  # the plans hold phases that exist (a program's own, or the order's)
        self._plans = {}

    def _plan(self, agent, infos):
        if agent not in self._plans:
            plan = self.plans[agent]
            self._plans[agent] = [p for p, s in zip(plan["phases"], plan["steps"], strict=True) for _ in range(s)]
        return self._plans[agent]

    def params(self):
        return {"order": list(self.order), "saturation_flow": self.saturation_flow,
                "saturation_flow_used": getattr(self, "saturation_used", None), "min_cycle": self.min_cycle,
                "max_cycle": self.max_cycle, "peak_minutes": self.peak_minutes, "offset": self.offset,
                "plans": self.plans}
