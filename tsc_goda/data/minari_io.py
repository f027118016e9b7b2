"""Datasets in Minari format (Farama's offline-RL dataset standard; optional: `pip install "tsc_goda[minari]"`).

Export: one Minari episode per **intersection trajectory** (one intersection over one SUMO episode). Minari is
single-agent, and every learner and augmenter here treats an intersection as the agent (shared parameters over the
network), so this is the unit both sides already use; a per-network episode would need a Dict space per TLS that
generic Minari tools could not feed to a single-agent learner. Observations are the intersection's feature vector
(Box with the env's bounds, widened to any measured value outside them: observations are not clipped), actions
Discrete(phases). The tsc_goda metadata (scenario, controller, observation spec, reward spec, ...) and each
episode's (SUMO episode, intersection, first timestep) travel in the dataset's metadata as JSON, so import restores
the dataset exactly.

Import: any Minari dataset with a 1-D Box observation space and a Discrete action space. A dataset that did not come
from tsc_goda gets one trajectory per episode (intersection 0), observation features `obs_0..` of kind `signed`
with the space's bounds (or the data's range where the space is unbounded), and returns-to-go computed from its
rewards — the goal GODA conditions on.
"""

from __future__ import annotations

import json
import os
import warnings
from contextlib import contextmanager
from pathlib import Path

import numpy as np

import tsc_goda
from tsc_goda import data as tdata
from tsc_goda.errors import UsageError

META_KEY = "tsc_goda_metadata"
EPISODES_KEY = "tsc_goda_episodes"


def _minari():
    try:
        import minari
    except ImportError as exc:
        raise UsageError('Minari is not installed: pip install "tsc_goda[minari]" (or minari[hdf5])') from exc
    return minari


@contextmanager
def _datasets_root(root: str | Path | None):
    """Point Minari at `root` (its MINARI_DATASETS_PATH) for the duration."""
    if root is None:
        yield
        return
    old = os.environ.get("MINARI_DATASETS_PATH")
    os.environ["MINARI_DATASETS_PATH"] = str(Path(root).resolve())
    try:
        yield
    finally:
        if old is None:
            os.environ.pop("MINARI_DATASETS_PATH", None)
        else:
            os.environ["MINARI_DATASETS_PATH"] = old


def default_dataset_id(meta: dict) -> str:
    scen = (meta.get("scenario") or {}).get("name", "dataset")
    ctrl = (meta.get("controller") or {}).get("controller", "log")
    clean = "".join(c if c.isalnum() or c == "_" else "_" for c in f"{scen}-{ctrl}").replace("-", "_")
    return f"tsc_goda/{clean}-v0"


def _check_id(dataset_id: str) -> None:
    import re

    if not re.fullmatch(r"[A-Za-z0-9_]+/[A-Za-z0-9_]+-v\d+", dataset_id):
        raise UsageError(f"Minari dataset id '{dataset_id}' must look like NAMESPACE/NAME-vN (letters, digits, _)")


def _exists(dataset_id: str) -> bool:
    """Is there a Minari dataset `dataset_id` under the current datasets root (without scanning the whole root,
    which fails on folders that are not Minari datasets)?"""
    from minari.storage import get_dataset_path

    return (get_dataset_path(dataset_id) / "data" / "metadata.json").is_file()


def export_minari(dataset: str | Path, out: str | Path, dataset_id: str | None = None) -> tuple[str, Path]:
    """Write the log `dataset` as a Minari dataset under the datasets root `out`; returns (id, its folder)."""
    minari = _minari()
    from gymnasium import spaces
    from minari.data_collector import EpisodeBuffer

    arrays, meta = tdata.load(dataset)
    if "is_synthetic" in arrays and arrays["is_synthetic"].any():
        raise UsageError(f"'{dataset}' holds {int(arrays['is_synthetic'].sum())} synthetic transitions, which are not "
                         "trajectories: export the real log (Minari episodes are sequences of steps)")
    dataset_id = dataset_id or default_dataset_id(meta)
    _check_id(dataset_id)
    traj = tdata.trajectory_keys(arrays)
    obs, nxt = arrays["observations"], arrays["next_observations"]
    buffers, episodes = [], []
    for k in range(int(traj.max()) + 1):
        rows = np.flatnonzero(traj == k)
        rows = rows[np.argsort(arrays["timesteps"][rows], kind="stable")]
        ts = arrays["timesteps"][rows]
        if np.any(np.diff(ts) != 1) or not np.array_equal(obs[rows[1:]], nxt[rows[:-1]]):
            raise UsageError(f"'{dataset}': trajectory (episode {int(arrays['episode_ids'][rows[0]])}, intersection "
                             f"{int(arrays['intersection_ids'][rows[0]])}) is not contiguous (missing steps or "
                             "next_observations that are not the following observations): it cannot be a Minari "
                             "episode")
        buffers.append(EpisodeBuffer(
            id=k, observations=list(np.concatenate([obs[rows], nxt[rows[-1:]]])),
            actions=list(arrays["actions"][rows]), rewards=list(arrays["rewards"][rows].astype(np.float64)),
            terminations=list(arrays["terminations"][rows]), truncations=list(arrays["truncations"][rows])))
        episodes.append([int(arrays["episode_ids"][rows[0]]), int(arrays["intersection_ids"][rows[0]]), int(ts[0])])
    spec = meta.get("observation_spec")
    if spec and len(spec) == obs.shape[1]:
        low = np.array([f["low"] for f in spec], np.float32)
        high = np.array([f["high"] for f in spec], np.float32)
    else:
        low, high = np.full(obs.shape[1], -np.inf, np.float32), np.full(obs.shape[1], np.inf, np.float32)
    both = np.concatenate([obs, nxt])
    low, high = np.minimum(low, both.min(0)), np.maximum(high, both.max(0))
    n_actions = len(meta.get("action_phases") or []) or int(arrays["actions"].max() + 1)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    with _datasets_root(out):
        if _exists(dataset_id):
            raise UsageError(f"Minari dataset '{dataset_id}' already exists under {out}; choose another --dataset-id "
                             "or --out")
        with warnings.catch_warnings():  # Minari's advice about permalinks, e-mails and env specs
            warnings.simplefilter("ignore", UserWarning)
            ds = minari.create_dataset_from_buffers(
                dataset_id=dataset_id, buffer=buffers,
                algorithm_name=(meta.get("controller") or {}).get("controller") or "unknown",
                observation_space=spaces.Box(low, high, dtype=np.float32), action_space=spaces.Discrete(n_actions),
                author="tsc_goda", code_permalink=f"tsc_goda {tsc_goda.__version__}",
                description=f"tsc_goda offline traffic-signal log exported from {Path(dataset)}; one episode per "
                "intersection trajectory", data_format="hdf5")
        ds.storage.update_metadata({META_KEY: json.dumps(meta, default=tdata._json_default),
                                    EPISODES_KEY: json.dumps(episodes)})
        path = Path(ds.storage.data_path).parent
    return dataset_id, path


def import_minari(dataset_id: str, root: str | Path | None = None) -> tuple[dict, dict]:
    """(arrays, metadata) in tsc_goda's schema from the Minari dataset `dataset_id` (under `root`, else Minari's
    own datasets folder)."""
    minari = _minari()
    from gymnasium import spaces

    with _datasets_root(root):
        _check_id(dataset_id)
        if not _exists(dataset_id):
            where = root or "Minari's datasets folder"
            raise UsageError(f"no Minari dataset '{dataset_id}' under {where}")
        try:
            ds = minari.load_dataset(dataset_id)
        except Exception as exc:  # noqa: BLE001 - minari raises assorted errors on broken files
            raise UsageError(f"Minari dataset '{dataset_id}' cannot be read: "
                             f"{(str(exc).strip().splitlines() or [type(exc).__name__])[0]}") from exc
        if not isinstance(ds.observation_space, spaces.Box) or len(ds.observation_space.shape) != 1:
            raise UsageError(f"Minari dataset '{dataset_id}' has observation space {ds.observation_space}; tsc_goda "
                             "needs a 1-D Box")
        if not isinstance(ds.action_space, spaces.Discrete):
            raise UsageError(f"Minari dataset '{dataset_id}' has action space {ds.action_space}; tsc_goda needs "
                             "Discrete (one phase index per step)")
        raw = ds.storage.metadata
        meta = json.loads(raw[META_KEY]) if META_KEY in raw else {}
        ep_info = json.loads(raw[EPISODES_KEY]) if EPISODES_KEY in raw else None
        parts = {k: [] for k in ("observations", "actions", "rewards", "next_observations", "terminations",
                                 "truncations", "episode_ids", "timesteps", "intersection_ids")}
        for k, ep in enumerate(ds.iterate_episodes()):
            o = np.asarray(ep.observations, np.float32)
            n = len(ep.actions)
            e_id, i_id, t0 = ep_info[k] if ep_info is not None else (k, 0, 0)
            parts["observations"].append(o[:-1])
            parts["next_observations"].append(o[1:])
            parts["actions"].append(np.asarray(ep.actions, np.int64).reshape(n))
            parts["rewards"].append(np.asarray(ep.rewards, np.float32))
            parts["terminations"].append(np.asarray(ep.terminations, bool))
            parts["truncations"].append(np.asarray(ep.truncations, bool))
            parts["episode_ids"].append(np.full(n, e_id, np.int32))
            parts["timesteps"].append(np.arange(t0, t0 + n, dtype=np.int32))
            parts["intersection_ids"].append(np.full(n, i_id, np.int16))
        space, n_actions = ds.observation_space, int(ds.action_space.n)
    if not parts["actions"]:
        raise UsageError(f"Minari dataset '{dataset_id}' has no episodes")
    arrays = {k: np.concatenate(v) for k, v in parts.items()}
    arrays["returns_to_go"] = tdata.returns_to_go(arrays["rewards"], arrays["episode_ids"],
                                                  arrays["intersection_ids"], arrays["timesteps"])
    if ep_info is not None:  # a tsc_goda export: restore the original row order (episode, intersection, time)
        order = np.lexsort((arrays["timesteps"], arrays["intersection_ids"], arrays["episode_ids"]))
        arrays = {k: v[order] for k, v in arrays.items()}
    arrays = {k: arrays[k] for k in tdata.SCHEMA}
    if not meta:
        both = np.concatenate([arrays["observations"], arrays["next_observations"]])
        low = np.where(np.isfinite(space.low), space.low, both.min(0))
        high = np.where(np.isfinite(space.high), space.high, both.max(0))
        spec = [dict(name=f"obs_{i}", kind="signed", low=float(lo), high=float(hi))
                for i, (lo, hi) in enumerate(zip(low, high, strict=True))]
        meta = {"source": {"format": "minari", "dataset_id": dataset_id}, "observation": "minari",
                "observation_features": [f["name"] for f in spec], "observation_spec": spec,
                "phases": n_actions, "action_phases": [str(a) for a in range(n_actions)], "reward": "minari"}
    else:
        meta = dict(meta, source={"format": "minari", "dataset_id": dataset_id})
    tdata.validate(arrays, f"Minari dataset '{dataset_id}'")
    return arrays, meta
