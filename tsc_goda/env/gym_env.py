"""A single-agent Gymnasium view of the traffic-signal env: one shared policy drives every TLS of a network.

`gymnasium.make("tsc_goda/TrafficSignal-v0", scenario="jinan_1")` (registered when `tsc_goda.env` is imported, and
recoverable from a Minari dataset's `eval_env_spec`). Each `step` takes the phase of one TLS, in the network's TLS
order: the observation returned is the next TLS's; after the last TLS's action the simulation advances one decision
step (`delta_time` seconds) and the round starts again. The reward is zero inside a round; the step that completes
it returns the **mean over TLSs** of their rewards for that decision step. An episode's return is therefore the mean
per-intersection return, the scale of the returns of the episodes of a tsc_goda Minari dataset (one episode per
intersection trajectory) and of its `ref_min_score` / `ref_max_score`, so `minari.get_normalized_score` compares
them directly. On a network with one TLS every step is a round: the view is the env itself. `info` holds `tls_id`
(whose observation is returned), `round_complete`, the simulation time and, at the end, the episode's travel-time
metrics (`episode_metrics`).

Built for evaluation (a learner's policy maps one intersection's observation to a phase; no other intersection's
observation enters), not for fast online training: a round costs as many `step` calls as the network has TLSs.
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
from gymnasium import spaces

ENV_ID = "tsc_goda/TrafficSignal-v0"
ENTRY_POINT = "tsc_goda.env.gym_env:TrafficSignalGymEnv"


class TrafficSignalGymEnv(gym.Env):
    """Keyword arguments are `tsc_goda.env.parallel_env`'s (scenario or sumocfg / net_file + route_file, observation,
    reward, delta_time, ...); the seed of `reset` is the SUMO seed."""

    metadata = {"render_modes": []}

    def __init__(self, **env_kwargs):
        from tsc_goda.env import parallel_env

        self.env_kwargs = dict(env_kwargs)
        self._env = parallel_env(**self.env_kwargs)  # no simulation starts before reset
        self.tls_ids = list(self._env.possible_agents)
        spec = self._env.observation_spec()  # the widest bounds over the TLSs
        self.observation_space = spaces.Box(np.array([f["low"] for f in spec], np.float32),
                                            np.array([f["high"] for f in spec], np.float32), dtype=np.float32)
        self.action_space = spaces.Discrete(self._env.n_phases)
        self._obs: dict | None = None
        self._k = 0
        self._actions: dict = {}

    def _info(self, **extra) -> dict:
        return {"tls_id": self.tls_ids[self._k], "sim_time": float(self._env.begin + self._env.t), **extra}

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        self._obs, _ = self._env.reset(seed=seed)
        self._k, self._actions = 0, {}
        return self._obs[self.tls_ids[0]], self._info(round_complete=False)

    def step(self, action):
        if self._obs is None:
            raise RuntimeError("step() called before reset() or after the episode ended; call reset()")
        self._actions[self.tls_ids[self._k]] = int(action)
        self._k += 1
        if self._k < len(self.tls_ids):
            return self._obs[self.tls_ids[self._k]], 0.0, False, False, self._info(round_complete=False)
        obs, rewards, _, truncations, infos = self._env.step(self._actions)
        self._k, self._actions = 0, {}
        reward = float(np.mean([rewards[a] for a in self.tls_ids]))
        done = bool(truncations[self.tls_ids[0]])
        info = self._info(round_complete=True)
        if done:
            info["episode_metrics"] = infos[self.tls_ids[0]].get("episode")
            self._obs = None
        else:
            self._obs = obs
        return obs[self.tls_ids[0]], reward, False, done, info

    def close(self):
        self._env.close()


def register() -> None:
    """Register `tsc_goda/TrafficSignal-v0` with Gymnasium (idempotent)."""
    if ENV_ID not in gym.registry:
        gym.register(id=ENV_ID, entry_point=ENTRY_POINT)
