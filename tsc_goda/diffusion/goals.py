"""Sampling goals (GODA Sec. 4.2-4.3): selection mechanisms over (RTG, timestep) pairs and goal scaling.

A trajectory is one (episode, intersection). `return` (return-prior): rank trajectories by their return and take
the (RTG, t) pairs of the top-n; `rtg` (RTG-prior): per timestep, the top-n RTGs; `random`: pairs drawn from all
the data. Goal scaling (Eq. 6): positive RTG x lambda, negative RTG / lambda.

Rankings (`--goal-ranking`, beyond the paper). In a TSC log one trajectory is one (episode, intersection), and
intersections differ in demand far more than episodes differ in control, so a global ranking by return picks the
quietest intersections, not the best-controlled hours:
- `global`: the paper's ranking over all trajectories;
- `within`: each intersection's own top-n trajectories (n = top_n of that intersection's trajectories, or the
  count), goals drawn per intersection in proportion to its share of the log;
- `relative`: RTG minus a baseline b(i, t) = the mean RTG of intersection i at timestep t over the log's episodes;
  trajectories ranked by their relative return (return minus the intersection's mean return), the model conditioned
  on (relative RTG, t) *and* the baseline b(i, t) (which carries the intersection's demand), and lambda scales only
  the relative part, so a scaled goal never moves onto another intersection's demand.
"""

from __future__ import annotations

import math

import numpy as np

from tsc_goda.data import trajectory_keys
from tsc_goda.errors import UsageError

GOAL_SELECTIONS = ("return", "rtg", "random")
GOAL_RANKINGS = ("global", "within", "relative")


def rtg_baseline(data: dict) -> np.ndarray:
    """b(i, t) per row: the mean RTG of the row's intersection at the row's timestep over the log's episodes."""
    inter = data["intersection_ids"].astype(np.int64)
    t = data["timesteps"].astype(np.int64)
    key = inter * (int(t.max()) + 1) + t
    uniq, inv = np.unique(key, return_inverse=True)
    sums = np.bincount(inv, weights=data["returns_to_go"].astype(np.float64), minlength=len(uniq))
    counts = np.bincount(inv, minlength=len(uniq))
    return (sums / counts)[inv].astype(np.float32)


def _pairs(data: dict, traj_idx: np.ndarray) -> list[list[int]]:
    """(episode, intersection) of the given trajectory indices."""
    traj = trajectory_keys(data)
    first = np.unique(traj, return_index=True)[1]
    return [[int(data["episode_ids"][first[k]]), int(data["intersection_ids"][first[k]])] for k in traj_idx]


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


def goal_pool(data: dict, selection: str, top_n: float, ranking: str = "global",
              return_rows: bool = False) -> tuple:
    """(rtg, timesteps) candidate goals and a description of what was selected (with `return_rows`, also the row
    indices of the pool). Under `relative` ranking the pool's rtg is the *relative* RTG (RTG - b(i, t))."""
    if ranking not in GOAL_RANKINGS:
        raise UsageError(f"unknown goal ranking '{ranking}'; valid: {', '.join(GOAL_RANKINGS)}")
    rtg, t = data["returns_to_go"], data["timesteps"]
    traj = trajectory_keys(data)
    n_traj = int(traj.max()) + 1
    if ranking == "relative":
        rtg = (rtg - rtg_baseline(data)).astype(np.float32)

    def done(rows, info):
        info["ranking"] = ranking
        return (rtg[rows], t[rows], info, rows) if return_rows else (rtg[rows], t[rows], info)

    if selection == "random":
        return done(np.arange(len(rtg)), {"selection": "random", "pool": len(rtg)})
    if selection == "return":
        if n_traj < 2:
            raise UsageError("return-prior goal selection needs several trajectories; the dataset has 1 "
                             "(use --goal-selection rtg or random)")
        returns = np.bincount(traj, weights=data["rewards"].astype(np.float64), minlength=n_traj)
        inter_of = np.zeros(n_traj, np.int64)
        inter_of[traj] = data["intersection_ids"]
        if ranking == "relative":  # return minus the intersection's mean return
            mean_of = {i: returns[inter_of == i].mean() for i in np.unique(inter_of)}
            score = returns - np.array([mean_of[i] for i in inter_of])
        else:
            score = returns
        if ranking == "within":
            top, n = [], 0
            for i in np.unique(inter_of):
                own = np.flatnonzero(inter_of == i)
                k = resolve_top_n(top_n, len(own), f"trajectories of intersection {i}")
                top += own[np.argsort(-score[own], kind="stable")[:k]].tolist()
                n += k
            top = np.array(top)
        else:
            n = resolve_top_n(top_n, n_traj)
            top = np.argsort(-score, kind="stable")[:n]
        mask = np.isin(traj, top)
        info = {"selection": "return", "top_n": n, "trajectories": n_traj, "selected_trajectories": top.tolist(),
                "selected_pairs": _pairs(data, top), "selected_returns": returns[top].tolist(),
                "pool": int(mask.sum())}
        if ranking == "relative":
            info["selected_relative_returns"] = score[top].tolist()
        return done(np.flatnonzero(mask), info)
    if selection == "rtg":
        steps = np.unique(t)
        per_step = min(len(np.flatnonzero(t == s)) for s in steps)
        n = resolve_top_n(top_n, per_step, "samples per timestep")
        idx = []
        for s in steps:
            rows = np.flatnonzero(t == s)
            idx.append(rows[np.argsort(-rtg[rows], kind="stable")[:n]])
        idx = np.concatenate(idx)
        return done(idx, {"selection": "rtg", "top_n": n, "pool": len(idx)})
    raise UsageError(f"unknown goal selection '{selection}'; valid: {', '.join(GOAL_SELECTIONS)}")


def sample_goals(data: dict, n_samples: int, selection: str, top_n: float, goal_scale: float,
                 seed: int, ranking: str = "global") -> tuple[np.ndarray, np.ndarray, dict]:
    """`n_samples` scaled goals drawn (seeded) from the selected pool: uniformly over the pool's rows, or under
    `within` ranking per intersection in proportion to its share of the log. Under `relative` ranking the goal is
    the scaled relative RTG and `info["baseline"]` holds each goal's b(i, t) (a model input too)."""
    pool_rtg, pool_t, info, rows = goal_pool(data, selection, top_n, ranking, return_rows=True)
    scaled = scale_goals(pool_rtg, goal_scale)  # validates goal_scale before any drawing
    rng = np.random.default_rng([seed, 1])
    if ranking == "within" and selection == "return":
        inter = data["intersection_ids"][rows]
        share = np.bincount(data["intersection_ids"].astype(np.int64))[inter].astype(np.float64)
        per_row = share / np.bincount(inter.astype(np.int64), minlength=int(inter.max()) + 1)[inter]
        pick = rng.choice(len(rows), size=n_samples, p=per_row / per_row.sum())
    else:
        pick = rng.integers(0, len(pool_rtg), size=n_samples)
    info.update(goal_scale=goal_scale, pool_mean_rtg=float(pool_rtg.mean()), scaled_mean_rtg=float(scaled.mean()))
    info["goal_intersections"] = np.bincount(data["intersection_ids"][rows][pick].astype(np.int64)).tolist()
    if ranking == "relative":
        info["baseline"] = rtg_baseline(data)[rows][pick]
    return scaled[pick], pool_t[pick].astype(np.int32), info
