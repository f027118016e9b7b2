"""Fixed-time control: a cyclic plan over the four main phases (WT+ET, NT+ST, WL+EL, NL+SL).

Default: each phase held for two 15-s decision steps, as Advanced-XLight's FixedTime runs it (`FIXED_TIME = [15, 15,
15, 15]` with 15-s actions and 5-s yellow: its phase clock restarts after the yellow, so each phase shows 5 s of
yellow for the previous phase's links and then 25 s of green; a 120-s cycle). The old one-step plan (10 s green per
phase, a 60-s cycle in which a third of the time is yellow) is `--controller-params '{"steps": [1, 1, 1, 1]}'`.

At a partial TLS (`--partial-tls subset`) the phases that do not exist there are skipped in its cycle.

On program phases (a user's network, `--phases program`) fixed time without a plan of its own is the network's own
program, with the timings of the net file: the plan the city deploys, the baseline every comparison starts from. The
env then runs each TLS's program itself (`RUN_PROGRAM`); `order` / `steps` / `offset` given explicitly set a cyclic
plan over the program's green phases instead.
"""

from __future__ import annotations

import numpy as np


class FixedTime:
    name = "fixed_time"

    def __init__(self, order: list[int] | tuple[int, ...] = (0, 1, 2, 3),
                 steps: list[int] | tuple[int, ...] | None = None, offset: int = 0):
        """`order`: phase indices of the cycle; `steps`: decision steps each phase is held (default 2 each);
        `offset`: decision steps by which the cycle is shifted."""
        if isinstance(order, str | int) or (steps is not None and isinstance(steps, str | int)):
            raise ValueError("fixed_time: `order` and `steps` are lists of integers")
        self.order = tuple(_as_int(p, "order") for p in order)
        self.steps = tuple(_as_int(s, "steps") for s in (steps or (2,) * len(self.order)))
        if not self.order:
            raise ValueError("fixed_time: `order` needs at least one phase")
        if len(self.steps) != len(self.order) or min(self.steps) < 1:
            raise ValueError("fixed_time: `steps` needs one positive entry per phase in `order`")
        if min(self.order) < 0:
            raise ValueError(f"fixed_time: phase {min(self.order)} in `order` is negative")
        self.offset = _as_int(offset, "offset")
        self.explicit = order != (0, 1, 2, 3) or steps is not None or offset != 0
        self.run_program = False

    def bind(self, env) -> None:
        from tsc_goda.env.network import PROGRAM

        self.run_program = env.phase_source == PROGRAM and not self.explicit

    def reset(self, agents, n_phases, seed=None):
        if self.run_program:
            return
        if max(self.order) >= n_phases:
            raise ValueError(f"fixed_time plan uses phase {max(self.order)} but the env has {n_phases} phases "
                             f"(0..{n_phases - 1})")
        self.k = self.offset - 1
        self._plans: dict[str, list[int]] = {}

    def _plan(self, agent: str, infos: dict) -> list[int]:
        if agent not in self._plans:
            mask = (infos.get(agent) or {}).get("action_mask")
            pairs = [(p, s) for p, s in zip(self.order, self.steps, strict=True) if mask is None or mask[p]]
            if not pairs:
                raise ValueError(f"fixed_time: none of the plan's phases {list(self.order)} exists at TLS '{agent}'")
            self._plans[agent] = [p for p, s in pairs for _ in range(s)]
        return self._plans[agent]

    def act(self, observations, infos):
        if self.run_program:
            from tsc_goda.env.tsc_env import RUN_PROGRAM

            return {a: RUN_PROGRAM for a in observations}
        # the first decision (at t = 0) takes the plan's first entry
        self.k += 1
        out = {}
        for a in observations:
            plan = self._plan(a, infos)
            out[a] = plan[self.k % len(plan)]
        return out

    def params(self):
        if self.run_program:
            return {"plan": "each TLS's own program, with the net file's timings"}
        return {"order": list(self.order), "steps": list(self.steps), "offset": self.offset}


def _as_int(x, what: str) -> int:
    if isinstance(x, bool) or not isinstance(x, int | np.integer):
        raise ValueError(f"fixed_time: `{what}` must hold integers; got {x!r}")
    return int(x)
