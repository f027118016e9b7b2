"""Transition vectors x = [s, one-hot(a), r, s'] and their projection onto physically valid values.

Every dimension is standardised (mean/std stored with the model, so sigma_data = 1); the action block is decoded by
argmax. Count-like features (kind `count` or `nonneg` in the observation spec) are zero-inflated (a running-vehicle
count is 0 most of the time): Gaussian diffusion puts mass below 0 where the data has a spike at 0. With
`count_transform` "log1p" (the default) or "sqrt" they are transformed before standardising and inverted after sampling
(sign(y) y^2, expm1(y)); with "hurdle" each count c becomes two dimensions, sqrt(c) and a +-1 indicator of c > 0
(a hurdle model: whether the count is zero is decided like the action, by a sign, and the magnitude only models
the non-zero part), so no generated count can fall below zero.

Validity (beyond the GODA paper): the observation spec says which features are one-hots, counts (integers, bounded
by lane capacity), non-negative or signed bounded reals; rewards here are negated pressures/queues, so r <= 0; the
phase one-hot of s' must equal the chosen action (the env shows the chosen phase after the step); and where the
dataset's `reward_spec` says the reward is a function of s' (amp + pressure, queue + queue), r must equal r_hat(s').
"""

from __future__ import annotations

import numpy as np

VALIDITY_MODES = ("project", "filter", "none")
COUNT_TRANSFORMS = ("hurdle", "sqrt", "log1p", "none")
COUNT_KINDS = ("count", "nonneg")


def count_columns(spec: list[dict] | None) -> np.ndarray:
    """Boolean mask over observation features: the count-like ones."""
    return np.array([f.get("kind") in COUNT_KINDS for f in (spec or [])], dtype=bool)


class TransitionCodec:
    def __init__(self, obs_dim: int, n_actions: int, mean: np.ndarray, std: np.ndarray,
                 transform: str = "none", counts: np.ndarray | None = None):
        self.obs_dim, self.n_actions = int(obs_dim), int(n_actions)
        self.mean, self.std = np.asarray(mean, np.float32), np.asarray(std, np.float32)
        if transform not in COUNT_TRANSFORMS:
            raise ValueError(f"unknown count transform '{transform}'; valid: {', '.join(COUNT_TRANSFORMS)}")
        self.transform = transform
        obs_counts = np.zeros(self.obs_dim, bool) if counts is None or not len(counts) else np.asarray(counts, bool)
        # mask over x = [s, a, r, s']
        self.count_mask = np.concatenate([obs_counts, np.zeros(self.n_actions + 1, bool), obs_counts])

    @property
    def base_dim(self) -> int:
        """[s, one-hot(a), r, s'] as stored."""
        return 2 * self.obs_dim + self.n_actions + 1

    @property
    def dim(self) -> int:
        """What the model generates: the base vector, plus under `hurdle` one zero / non-zero indicator per count
        feature of s and of s' (appended at the end)."""
        return self.base_dim + (int(self.count_mask.sum()) if self.transform == "hurdle" else 0)

    @classmethod
    def fit(cls, data: dict, n_actions: int, transform: str = "none",
            counts: np.ndarray | None = None) -> TransitionCodec:
        obs_dim = data["observations"].shape[1]
        probe = cls(obs_dim, n_actions, np.zeros(1), np.ones(1), transform, counts)
        raw = probe._forward(cls._raw(data, obs_dim, n_actions))
        std = raw.std(axis=0)
        return cls(obs_dim, n_actions, raw.mean(axis=0), np.where(std < 1e-6, 1.0, std), transform, counts)

    def _forward(self, raw: np.ndarray) -> np.ndarray:
        if self.transform == "none" or not self.count_mask.any():
            return raw
        out = raw.copy()
        c = np.maximum(out[:, self.count_mask], 0.0)
        out[:, self.count_mask] = np.log1p(c) if self.transform == "log1p" else np.sqrt(c)
        if self.transform == "hurdle":  # is it zero? a separate +-1 dimension, like the action's one-hot
            out = np.concatenate([out, np.where(c > 0, 1.0, -1.0).astype(np.float32)], axis=1)
        return out

    def _inverse(self, y: np.ndarray) -> np.ndarray:
        if self.transform == "none" or not self.count_mask.any():
            return y
        out = y[:, :self.base_dim].copy()
        c = out[:, self.count_mask]
        if self.transform == "hurdle":  # zero where the indicator says so, else the squared magnitude (>= 0)
            nonzero = y[:, self.base_dim:] > 0
            out[:, self.count_mask] = np.where(nonzero, np.maximum(c, 0.0) ** 2, 0.0)
        elif self.transform == "sqrt":
            out[:, self.count_mask] = np.sign(c) * c**2
        else:
            out[:, self.count_mask] = np.expm1(c)
        return out

    @staticmethod
    def _raw(data: dict, obs_dim: int, n_actions: int) -> np.ndarray:
        onehot = np.eye(n_actions, dtype=np.float32)[data["actions"]]
        return np.concatenate([data["observations"], onehot, data["rewards"][:, None], data["next_observations"]],
                              axis=1).astype(np.float32)

    def encode(self, data: dict) -> np.ndarray:
        return (self._forward(self._raw(data, self.obs_dim, self.n_actions)) - self.mean) / self.std

    def decode(self, x: np.ndarray) -> dict:
        raw = self._inverse(x * self.std + self.mean)
        o, a = self.obs_dim, self.n_actions
        return {"observations": raw[:, :o], "action_scores": raw[:, o:o + a], "actions": raw[:, o:o + a].argmax(1),
                "rewards": raw[:, o + a], "next_observations": raw[:, o + a + 1:]}

    def state(self) -> dict:
        import torch

        return {"obs_dim": self.obs_dim, "n_actions": self.n_actions, "mean": torch.from_numpy(self.mean),
                "std": torch.from_numpy(self.std), "transform": self.transform,
                "counts": torch.from_numpy(self.count_mask[:self.obs_dim].copy())}

    @classmethod
    def from_state(cls, s: dict) -> TransitionCodec:
        counts = s["counts"].numpy() if "counts" in s else None
        return cls(s["obs_dim"], s["n_actions"], s["mean"].numpy(), s["std"].numpy(), s.get("transform", "none"),
                   counts)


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


def check_consistency(data: dict, spec: list[dict], n_actions: int, reward_max: float | None = 0.0,
                      reward_spec: dict | None = None) -> dict:
    """Exact checks of a dataset: fractions of rows with a valid action index, next phase one-hot equal to the
    action, non-negative counts, rewards within their bound and (with a reward_spec) equal to r_hat(s')."""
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
    if reward_spec is not None:
        from tsc_goda.env.observations import reward_from_next

        r_hat = reward_from_next(data["next_observations"], reward_spec, [f["name"] for f in spec])
        out["reward_matches_next_observation"] = float(np.mean(np.abs(data["rewards"] - r_hat) < 1e-3))
    return out


def make_valid(decoded: dict, spec: list[dict], mode: str, reward_max: float | None = 0.0,
               reward_spec: dict | None = None, reward_tolerance: float = 0.5) -> tuple[dict, dict]:
    """Project (or filter) decoded samples onto the observation spec; returns (arrays, report).

    With a `reward_spec` (the reward is a function of s'): `project` sets r := r_hat(projected s'), `filter` drops
    samples with |r - r_hat(projected s')| > `reward_tolerance`; the report gives the mismatch before projection
    (model r vs r_hat of the model's own s') and after it."""
    from tsc_goda.env.observations import reward_from_next

    n = len(decoded["actions"])
    obs, inv_o = _project_obs(decoded["observations"], spec)
    nxt, inv_n = _project_obs(decoded["next_observations"], spec)
    names = [f["name"] for f in spec]
    counts = count_columns(spec)
    changed = np.zeros(n, bool)
    if counts.any():
        for raw_o, proj_o in ((decoded["observations"], obs), (decoded["next_observations"], nxt)):
            changed |= (np.abs(raw_o[:, counts] - proj_o[:, counts]) > 0.5).any(1)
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
    consistency = {}
    inv_c = np.zeros(n, dtype=bool)
    if reward_spec is not None:
        r_model = decoded["rewards"].astype(np.float32)
        r_hat_raw = reward_from_next(decoded["next_observations"], reward_spec, names)
        r_hat = reward_from_next(nxt, reward_spec, names)
        gap_raw, gap = np.abs(r_model - r_hat_raw), np.abs(r_model - r_hat)
        inv_c = gap > reward_tolerance
        consistency = {"reward_from_next_observation": reward_spec["form"],
                       "mean_abs_r_minus_rhat_before_projection": float(gap_raw.mean()),
                       "share_off_by_more_than_one_before_projection": float((gap_raw > 1.0).mean()),
                       "mean_abs_r_minus_rhat_after_projection": float(gap.mean()),
                       "share_off_by_more_than_tolerance": float(inv_c.mean()), "tolerance": reward_tolerance,
                       "mean_model_reward": float(r_model.mean()), "mean_rhat": float(r_hat.mean())}
        if mode == "project":
            rewards = r_hat
    invalid = inv_o | inv_n | inv_a | inv_phase | inv_r | (inv_c if mode == "filter" else False)
    report = {"mode": mode, "samples": n, "needed_projection": float(invalid.mean()),
              "count_changed_by_more_than_half": float(changed.mean()), **consistency,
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
