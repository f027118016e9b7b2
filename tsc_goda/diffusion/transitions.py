"""Transition vectors x = [s, one-hot(a), r, s'] and their projection onto physically valid values.

Every dimension is standardised (mean/std stored with the model, so sigma_data = 1); the action block is decoded by
argmax. Validity (beyond the GODA paper): the observation spec says which features are one-hots, counts (integers,
bounded by lane capacity), non-negative or signed bounded reals; rewards here are negated pressures/queues, so
r <= 0; and the phase one-hot of s' must equal the chosen action (the env shows the chosen phase after the step).
"""

from __future__ import annotations

import numpy as np

VALIDITY_MODES = ("project", "filter", "none")


class TransitionCodec:
    def __init__(self, obs_dim: int, n_actions: int, mean: np.ndarray, std: np.ndarray):
        self.obs_dim, self.n_actions = int(obs_dim), int(n_actions)
        self.mean, self.std = np.asarray(mean, np.float32), np.asarray(std, np.float32)

    @property
    def dim(self) -> int:
        return 2 * self.obs_dim + self.n_actions + 1

    @classmethod
    def fit(cls, data: dict, n_actions: int) -> TransitionCodec:
        raw = cls._raw(data, data["observations"].shape[1], n_actions)
        std = raw.std(axis=0)
        return cls(data["observations"].shape[1], n_actions, raw.mean(axis=0), np.where(std < 1e-6, 1.0, std))

    @staticmethod
    def _raw(data: dict, obs_dim: int, n_actions: int) -> np.ndarray:
        onehot = np.eye(n_actions, dtype=np.float32)[data["actions"]]
        return np.concatenate([data["observations"], onehot, data["rewards"][:, None], data["next_observations"]],
                              axis=1).astype(np.float32)

    def encode(self, data: dict) -> np.ndarray:
        return (self._raw(data, self.obs_dim, self.n_actions) - self.mean) / self.std

    def decode(self, x: np.ndarray) -> dict:
        raw = x * self.std + self.mean
        o, a = self.obs_dim, self.n_actions
        return {"observations": raw[:, :o], "action_scores": raw[:, o:o + a], "actions": raw[:, o:o + a].argmax(1),
                "rewards": raw[:, o + a], "next_observations": raw[:, o + a + 1:]}

    def state(self) -> dict:
        import torch

        return {"obs_dim": self.obs_dim, "n_actions": self.n_actions, "mean": torch.from_numpy(self.mean),
                "std": torch.from_numpy(self.std)}

    @classmethod
    def from_state(cls, s: dict) -> TransitionCodec:
        return cls(s["obs_dim"], s["n_actions"], s["mean"].numpy(), s["std"].numpy())


def _project_obs(obs: np.ndarray, spec: list[dict]) -> tuple[np.ndarray, np.ndarray]:
    """Projected copy and a per-row 'was invalid' flag (beyond rounding of counts)."""
    out = obs.copy()
    invalid = np.zeros(len(obs), dtype=bool)
    groups: dict[str, list[int]] = {}
    for i, f in enumerate(spec):
        kind, lo, hi = f["kind"], f["low"], f["high"]
        if kind == "onehot":
            groups.setdefault(f.get("group", "onehot"), []).append(i)
            continue
        col = out[:, i]
        tol = 0.5 if kind == "count" else 1e-3 * max(hi - lo, 1.0)
        invalid |= (col < lo - tol) | (col > hi + tol)
        if kind == "count":
            col = np.round(col)
        out[:, i] = np.clip(col, lo, hi)
    for idx in groups.values():
        block = obs[:, idx]
        hot = block.argmax(1)
        clean = np.eye(len(idx), dtype=np.float32)[hot]
        invalid |= np.abs(block - clean).max(1) > 0.5
        out[:, idx] = clean
    return out, invalid


def phase_columns(spec: list[dict]) -> list[int]:
    return [i for i, f in enumerate(spec) if f["kind"] == "onehot" and f.get("group", "phase") == "phase"]


def check_consistency(data: dict, spec: list[dict], n_actions: int, reward_max: float | None = 0.0) -> dict:
    """Exact checks of a dataset: fractions of rows with a valid action index, next phase one-hot equal to the
    action, non-negative counts, and rewards within their bound."""
    counts = [i for i, f in enumerate(spec) if f["kind"] in ("count", "nonneg")]
    ph = phase_columns(spec)
    out = {"valid_action": float(np.mean((data["actions"] >= 0) & (data["actions"] < n_actions))),
           "counts_nonnegative": float(np.mean((data["observations"][:, counts] >= 0).all(1)
                                               & (data["next_observations"][:, counts] >= 0).all(1)))
           if counts else 1.0}
    if len(ph) == n_actions:
        nxt = data["next_observations"][:, ph]
        ok = (nxt.argmax(1) == data["actions"]) & (np.abs(nxt.sum(1) - 1) < 1e-3)
        out["phase_matches_action"] = float(ok.mean())
    if reward_max is not None:
        out["reward_within_bound"] = float(np.mean(data["rewards"] <= reward_max + 1e-6))
    return out


def make_valid(decoded: dict, spec: list[dict], mode: str, reward_max: float | None = 0.0) -> tuple[dict, dict]:
    """Project (or filter) decoded samples onto the observation spec; returns (arrays, report)."""
    n = len(decoded["actions"])
    obs, inv_o = _project_obs(decoded["observations"], spec)
    nxt, inv_n = _project_obs(decoded["next_observations"], spec)
    actions = decoded["actions"].astype(np.int64)
    scores = decoded["action_scores"]
    sorted_scores = np.sort(scores, axis=1)
    inv_a = (sorted_scores[:, -1] < 0.5) | (sorted_scores[:, -2] > 0.5)  # not a clear one-hot
    ph = phase_columns(spec)
    inv_phase = np.zeros(n, dtype=bool)
    if len(ph) == scores.shape[1]:
        inv_phase = decoded["next_observations"][:, ph].argmax(1) != actions
        nxt[:, ph] = np.eye(len(ph), dtype=np.float32)[actions]
    rewards = decoded["rewards"].astype(np.float32)
    inv_r = np.zeros(n, dtype=bool)
    if reward_max is not None:
        inv_r = rewards > reward_max + 1e-3 * max(float(np.abs(rewards).mean()), 1.0)
        rewards = np.minimum(rewards, reward_max)
    invalid = inv_o | inv_n | inv_a | inv_phase | inv_r
    report = {"mode": mode, "samples": n, "needed_projection": float(invalid.mean()),
              "invalid_observation": float(inv_o.mean()), "invalid_next_observation": float(inv_n.mean()),
              "unclear_action": float(inv_a.mean()), "phase_contradicts_action": float(inv_phase.mean()),
              "reward_out_of_bound": float(inv_r.mean())}
    if mode == "none":
        arrays = {"observations": decoded["observations"], "actions": actions, "rewards": decoded["rewards"],
                  "next_observations": decoded["next_observations"]}
        keep = np.ones(n, dtype=bool)
    else:
        arrays = {"observations": obs, "actions": actions, "rewards": rewards, "next_observations": nxt}
        keep = ~invalid if mode == "filter" else np.ones(n, dtype=bool)
    report["kept"] = int(keep.sum())
    return {k: v[keep] for k, v in arrays.items()}, report | {"keep_mask": keep}
