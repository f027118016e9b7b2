"""Observation and reward registries.

Every observation is a fixed-length float32 vector per intersection, documented feature by feature in
`feature_spec`, which the dataset stores as its observation spec (GODA projects generated samples onto it).
Feature kinds: `onehot` (a block summing to one), `count` (non-negative integer, bounded by lane capacity),
`nonneg` (non-negative real, bounded), `signed` (real, bounded on both sides).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tsc_goda.env.network import MOVEMENTS, IntersectionMap
from tsc_goda.errors import unknown

VEHICLE_SPACE = 7.5  # metres per queued vehicle: length 5 + minGap 2.5
SEGMENT_LENGTH = 50.0
N_SEGMENTS = 4


@dataclass
class IntersectionState:
    """Per-step measurements of one intersection, shared by observations, rewards and controllers."""

    phase: int
    queue_in: np.ndarray
    """halting vehicles (speed < 0.1 m/s) on the incoming lanes of each of the 12 movements"""
    queue_out_mean: np.ndarray
    """mean halting vehicles per lane of each movement's downstream road"""
    running: np.ndarray
    """effective running vehicles per movement: moving (> 0.1 m/s) and within v_max * delta_time of the stop line"""
    segments: np.ndarray
    """[12, 4, 3]: per movement and 50-m segment from the stop line: count, sum(1 - v/vmax), sum(v/vmax)"""
    queue_out: np.ndarray
    """halting vehicles on the whole downstream road of each movement (all its lanes)"""

    @property
    def pressure(self) -> np.ndarray:
        """Max-pressure weight per movement (Varaiya 2013): incoming queue minus the downstream road's queue."""
        return self.queue_in - self.queue_out

    @property
    def efficient_pressure(self) -> np.ndarray:
        """Advanced-MP efficient pressure per movement: incoming queue minus mean downstream queue per lane."""
        return self.queue_in - self.queue_out_mean


def capacity(length: float) -> float:
    return float(np.ceil(length / VEHICLE_SPACE) + 1)


def _movement_caps(imap: IntersectionMap) -> tuple[np.ndarray, np.ndarray]:
    cap_in = np.array([sum(capacity(imap.lane_length[ln]) for ln in imap.movement_lanes[m]) for m in MOVEMENTS])
    cap_out = np.array([max((capacity(imap.lane_length[ln]) for ln in imap.movement_out_lanes[m]), default=0.0)
                        for m in MOVEMENTS])
    return cap_in, cap_out


def _phase_features(imap: IntersectionMap) -> list[dict]:
    return [dict(name=f"phase_{p}", kind="onehot", group="phase", low=0.0, high=1.0) for p in imap.phases]


class Observation:
    name = ""

    def feature_spec(self, imap: IntersectionMap, delta_time: float) -> list[dict]:
        raise NotImplementedError

    def compute(self, state: IntersectionState, imap: IntersectionMap) -> np.ndarray:
        raise NotImplementedError

    @staticmethod
    def one_hot(state: IntersectionState, imap: IntersectionMap) -> np.ndarray:
        v = np.zeros(len(imap.phases), dtype=np.float32)
        v[state.phase] = 1.0
        return v


class AMPObservation(Observation):
    """Advanced-MP state (Zhang et al., ICML 2022): phase one-hot, efficient pressure and effective running
    vehicles per movement (12 movements N/E/S/W x L/T/R)."""

    name = "amp"

    def feature_spec(self, imap, delta_time):
        cap_in, cap_out = _movement_caps(imap)
        run_cap = capacity(imap.speed_limit * delta_time)
        spec = _phase_features(imap)
        spec += [dict(name=f"efficient_pressure_{m}", kind="signed", low=-float(cap_out[i]), high=float(cap_in[i]))
                 for i, m in enumerate(MOVEMENTS)]
        spec += [dict(name=f"running_{m}", kind="count", low=0.0,
                      high=float(min(run_cap * max(len(imap.movement_lanes[m]), 1), max(cap_in[i], 0.0))))
                 for i, m in enumerate(MOVEMENTS)]
        return spec

    def compute(self, state, imap):
        return np.concatenate([self.one_hot(state, imap), state.efficient_pressure, state.running]).astype(np.float32)


def serves(imap: IntersectionMap) -> np.ndarray:
    """[phases, 12] 0/1: the movements each of this TLS's phases serves (a phase it lacks: none)."""
    out = np.zeros((len(imap.phases), len(MOVEMENTS)), dtype=np.float32)
    for k, mv in enumerate(imap.phase_movements):
        out[k, mv] = 1.0
    return out


class DataLightObservation(Observation):
    """DataLight state (Zhang & Deng 2023): phase one-hot plus, per movement lane group and each of the 4 segments
    of 50 m nearest the stop line, the vehicle count, velocity saturation sum(1 - v/vmax) and unsaturation
    sum(v/vmax). Under a network's own program phases, whose phase k serves other movements at each TLS, it also
    says which: `serves_{phase}_{movement}` (1 where the phase has a green link of the movement; constant per TLS),
    so that a model shared by the TLSs can tell each one's phases apart."""

    name = "datalight"

    def feature_spec(self, imap, delta_time):
        spec = _phase_features(imap)
        seg_cap = capacity(SEGMENT_LENGTH)
        for m in MOVEMENTS:
            n_lanes = max(len(imap.movement_lanes[m]), 1)
            for s in range(N_SEGMENTS):
                hi = seg_cap * n_lanes
                spec.append(dict(name=f"count_{m}_seg{s}", kind="count", low=0.0, high=hi))
                spec.append(dict(name=f"saturation_{m}_seg{s}", kind="nonneg", low=0.0, high=hi))
                spec.append(dict(name=f"unsaturation_{m}_seg{s}", kind="nonneg", low=0.0, high=hi))
        if imap.program is not None:
            spec += [dict(name=f"serves_{p}_{m}", kind="count", low=0.0, high=1.0)
                     for p in imap.phases for m in MOVEMENTS]
        return spec

    def compute(self, state, imap):
        parts = [self.one_hot(state, imap), state.segments.reshape(-1)]
        if imap.program is not None:
            parts.append(serves(imap).reshape(-1))
        return np.concatenate(parts).astype(np.float32)


class QueueObservation(Observation):
    """Phase one-hot plus halting vehicles on the incoming lanes of each of the 12 movements."""

    name = "queue"

    def feature_spec(self, imap, delta_time):
        cap_in, _ = _movement_caps(imap)
        return _phase_features(imap) + [dict(name=f"queue_{m}", kind="count", low=0.0, high=float(cap_in[i]))
                                        for i, m in enumerate(MOVEMENTS)]

    def compute(self, state, imap):
        return np.concatenate([self.one_hot(state, imap), state.queue_in]).astype(np.float32)


OBSERVATIONS: dict[str, type[Observation]] = {c.name: c for c in (AMPObservation, DataLightObservation,
                                                                   QueueObservation)}


def pressure_reward(state: IntersectionState) -> float:
    """Negated intersection pressure: r = -| sum_m (q_in(m) - mean_q_out(m)) | over the 12 movements, with q the
    halting vehicles (PressLight's pressure on queues, the variant used with Advanced-MP). Always <= 0."""
    return -abs(float(state.efficient_pressure.sum()))


def queue_reward(state: IntersectionState) -> float:
    """Negated total queue on the incoming lanes: r = -sum_m q_in(m). Always <= 0."""
    return -float(state.queue_in.sum())


REWARDS = {"pressure": pressure_reward, "queue": queue_reward}


def get_observation(name: str) -> Observation:
    if name not in OBSERVATIONS:
        raise unknown("observation", name, OBSERVATIONS)
    return OBSERVATIONS[name]()


def get_reward(name: str):
    if name not in REWARDS:
        raise unknown("reward", name, REWARDS)
    return REWARDS[name]


# --- rewards as functions of the next observation ---------------------------------------------------------------
# For some observation/reward pairs the reward is exactly a function of s' (the env computes both from the same
# measurement after the step): amp + pressure gives r = -|sum of the efficient pressures in s'|, queue + queue gives
# r = -(sum of the queues in s'). Datasets carry this as `reward_spec` in their metadata, so that generated samples
# can be checked, and made consistent, against their own s'.
REWARD_FORMS = ("neg_abs_sum", "neg_sum")
_REWARD_FROM_NEXT = {("amp", "pressure"): ("neg_abs_sum", "efficient_pressure_"),
                     ("queue", "queue"): ("neg_sum", "queue_")}


def reward_spec(observation: str | None, reward: str | None, feature_names: list[str]) -> dict | None:
    """How r follows from s' for this pair ({"form", "features"}), or None where it does not."""
    rule = _REWARD_FROM_NEXT.get((observation, reward))
    if rule is None:
        return None
    form, prefix = rule
    feats = [n for n in feature_names if n.startswith(prefix)]
    return {"form": form, "features": feats, "doc": f"r = {'-|sum|' if form == 'neg_abs_sum' else '-sum'} of "
            f"the {len(feats)} '{prefix}*' features of the next observation"} if feats else None


def reward_from_next(next_obs: np.ndarray, spec: dict, feature_names: list[str]) -> np.ndarray:
    """r_hat(s') for every row of `next_obs` under a `reward_spec`."""
    if spec["form"] not in REWARD_FORMS:
        raise ValueError(f"unknown reward form '{spec['form']}'; valid: {', '.join(REWARD_FORMS)}")
    pos = {n: i for i, n in enumerate(feature_names)}
    total = next_obs[:, [pos[n] for n in spec["features"]]].astype(np.float64).sum(1)
    return (-np.abs(total) if spec["form"] == "neg_abs_sum" else -total).astype(np.float32)


def dataset_reward_spec(meta: dict) -> dict | None:
    """A dataset's reward_spec: stored in its metadata, or derived from its observation and reward names."""
    if "reward_spec" in meta:
        return meta["reward_spec"]
    return reward_spec(meta.get("observation"), meta.get("reward"), meta.get("observation_features") or [])
