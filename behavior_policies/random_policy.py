"""Uniformly random (available) phases, seeded."""

from __future__ import annotations

import numpy as np

from behavior_policies.base import available_phases


class RandomController:
    name = "random"

    def __init__(self, seed: int = 0):
        self.seed = int(seed)
        self.rng = np.random.default_rng(self.seed)

    def reset(self, agents, n_phases, seed=None):
        self.n_phases = n_phases
        self.rng = np.random.default_rng(self.seed if seed is None else seed)

    def act(self, observations, infos):
        return {a: int(self.rng.choice(available_phases(infos, a, self.n_phases))) for a in observations}

    def params(self):
        return {"seed": self.seed}
