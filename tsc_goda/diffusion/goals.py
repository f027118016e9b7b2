"""Sampling goals (GODA Sec. 4.2-4.3): selection mechanisms over (RTG, timestep) pairs and goal scaling.

A trajectory is one (episode, intersection). `return` (return-prior): rank trajectories by their return and take
the (RTG, t) pairs of the top-n; `rtg` (RTG-prior): per timestep, the top-n RTGs; `random`: pairs drawn from all
the data. Goal scaling (Eq. 6): positive RTG x lambda, negative RTG / lambda.
"""

from __future__ import annotations

import math

import numpy as np

from tsc_goda.data import trajectory_keys
from tsc_goda.errors import UsageError

GOAL_SELECTIONS = ("return", "rtg", "random")


def resolve_top_n(top_n: float, n_available: int, what: str = "trajectories") -> int:
    """`top_n` >= 1 is a count; 0 < top_n < 1 is a fraction of the available trajectories (at least 1)."""
    if top_n <= 0:
        raise UsageError(f"--top-n must be positive; got {top_n}")
    n = max(1, math.ceil(top_n * n_available)) if top_n < 1 else int(top_n)
    if top_n >= 1 and top_n != int(top_n):
        raise UsageError(f"--top-n must be a whole count or a fraction in (0, 1); got {top_n}")
    if n > n_available:
        raise UsageError(f"--top-n {int(top_n)} is larger than the number of {what} ({n_available})")
    return n


def scale_goals(rtg: np.ndarray, goal_scale: float) -> np.ndarray:
    """Eq. 6: g >= 0 -> lambda g; g < 0 -> g / lambda."""
    if not goal_scale > 0:
        raise UsageError(f"--goal-scale must be positive; got {goal_scale}")
    rtg = np.asarray(rtg, dtype=np.float64)
    return np.where(rtg >= 0, rtg * goal_scale, rtg / goal_scale).astype(np.float32)


def goal_pool(data: dict, selection: str, top_n: float) -> tuple[np.ndarray, np.ndarray, dict]:
    """(rtg, timesteps) candidate goals and a description of what was selected."""
    rtg, t = data["returns_to_go"], data["timesteps"]
    traj = trajectory_keys(data)
    n_traj = int(traj.max()) + 1
    if selection == "random":
        return rtg, t, {"selection": "random", "pool": len(rtg)}
    if selection == "return":
        if n_traj < 2:
            raise UsageError("return-prior goal selection needs several trajectories; the dataset has 1 "
                             "(use --goal-selection rtg or random)")
        n = resolve_top_n(top_n, n_traj)
        returns = np.bincount(traj, weights=data["rewards"].astype(np.float64), minlength=n_traj)
        top = np.argsort(-returns, kind="stable")[:n]
        mask = np.isin(traj, top)
        return rtg[mask], t[mask], {"selection": "return", "top_n": n, "trajectories": n_traj,
                                    "selected_trajectories": top.tolist(), "selected_returns": returns[top].tolist(),
                                    "pool": int(mask.sum())}
    if selection == "rtg":
        steps = np.unique(t)
        per_step = min(len(np.flatnonzero(t == s)) for s in steps)
        n = resolve_top_n(top_n, per_step, "samples per timestep")
        idx = []
        for s in steps:
            rows = np.flatnonzero(t == s)
            idx.append(rows[np.argsort(-rtg[rows], kind="stable")[:n]])
        idx = np.concatenate(idx)
        return rtg[idx], t[idx], {"selection": "rtg", "top_n": n, "pool": len(idx)}
    raise UsageError(f"unknown goal selection '{selection}'; valid: {', '.join(GOAL_SELECTIONS)}")


def sample_goals(data: dict, n_samples: int, selection: str, top_n: float, goal_scale: float,
                 seed: int) -> tuple[np.ndarray, np.ndarray, dict]:
    """`n_samples` scaled goals drawn uniformly (seeded) from the selected pool."""
    pool_rtg, pool_t, info = goal_pool(data, selection, top_n)
    scaled = scale_goals(pool_rtg, goal_scale)  # validates goal_scale before any drawing
    rng = np.random.default_rng([seed, 1])
    pick = rng.integers(0, len(pool_rtg), size=n_samples)
    info.update(goal_scale=goal_scale, pool_mean_rtg=float(pool_rtg.mean()), scaled_mean_rtg=float(scaled.mean()))
    return scaled[pick], pool_t[pick].astype(np.int32), info
