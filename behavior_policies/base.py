"""The shared controller protocol: `act(observations, infos) -> actions`, one phase index per agent.

Controllers that need the network or the demand (Webster) also have `bind(env)`, called once before the first
episode. Every controller respects `infos[agent]["action_mask"]` (phases that do not exist at a partial TLS).
"""

from __future__ import annotations

from typing import Protocol

import numpy as np


class Controller(Protocol):
    name: str

    def reset(self, agents: list[str], n_phases: int, seed: int | None = None) -> None:
        """Called at the start of every episode."""

    def act(self, observations: dict, infos: dict) -> dict[str, int]:
        """Phase index per agent for the next decision step."""

    def params(self) -> dict:
        """Plain parameters, recorded in dataset metadata."""


def available_phases(infos: dict, agent: str, n_phases: int) -> np.ndarray:
    """Indices of the phases that exist at `agent` (all of them unless the env marks some unavailable)."""
    mask = (infos.get(agent) or {}).get("action_mask")
    return np.arange(n_phases) if mask is None else np.flatnonzero(mask)


class EpsilonGreedy:
    """Mixes uniformly random (available) phases into any controller with probability `epsilon` (seeded)."""

    def __init__(self, inner: Controller, epsilon: float, seed: int = 0):
        if not 0.0 <= epsilon <= 1.0:
            raise ValueError(f"epsilon must be in [0, 1]; got {epsilon}")
        self.inner, self.epsilon = inner, float(epsilon)
        self.name = inner.name
        self.rng = np.random.default_rng(seed)
        self.n_phases = 0

    def bind(self, env) -> None:
        if hasattr(self.inner, "bind"):
            self.inner.bind(env)

    def reset(self, agents, n_phases, seed=None):
        self.inner.reset(agents, n_phases, seed)
        self.n_phases = n_phases
        if seed is not None:
            self.rng = np.random.default_rng([seed, 7919])

    def act(self, observations, infos):
        actions = self.inner.act(observations, infos)
        for a in actions:
            if self.rng.random() < self.epsilon:
                actions[a] = int(self.rng.choice(available_phases(infos, a, self.n_phases)))
        return actions

    def params(self):
        return dict(self.inner.params(), epsilon=self.epsilon)
