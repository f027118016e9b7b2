"""Fixed-time control: a cyclic plan over the four main phases (WT+ET, NT+ST, WL+EL, NL+SL).

Default: one decision step per phase, i.e. 15-s phases and a 60-s cycle as in the Advanced-XLight code base.
"""

from __future__ import annotations


class FixedTime:
    name = "fixed_time"

    def __init__(self, order: tuple[int, ...] = (0, 1, 2, 3), steps: tuple[int, ...] | None = None,
                 offset: int = 0):
        """`order`: phase indices of the cycle; `steps`: decision steps each phase is held (default 1 each)."""
        self.order = tuple(int(p) for p in order)
        self.steps = tuple(int(s) for s in (steps or (1,) * len(self.order)))
        if len(self.steps) != len(self.order) or min(self.steps) < 1:
            raise ValueError("fixed_time: `steps` needs one positive entry per phase in `order`")
        self.offset = int(offset)
        self.plan = [p for p, s in zip(self.order, self.steps, strict=True) for _ in range(s)]

    def reset(self, agents, n_phases, seed=None):
        if max(self.order) >= n_phases:
            raise ValueError(f"fixed_time plan uses phase {max(self.order)} but the env has {n_phases} phases")
        self.k = self.offset

    def act(self, observations, infos):
        # the env starts every episode in phase 0; the plan's next entry applies to the coming step
        self.k += 1
        phase = self.plan[self.k % len(self.plan)]
        return {a: phase for a in observations}

    def params(self):
        return {"order": list(self.order), "steps": list(self.steps), "offset": self.offset}
