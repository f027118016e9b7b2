"""The offline-dataset contract: flat per-intersection transitions in one `.npz` + `metadata.json`.

Files never execute code when loaded: arrays are read with `np.load(..., allow_pickle=False)`, metadata is JSON.
"""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path

import numpy as np

from tsc_goda.errors import UsageError

SCHEMA_VERSION = 1
SCHEMA: dict[str, tuple[str, int]] = {
    "observations": ("float32", 2),
    "actions": ("int64", 1),
    "rewards": ("float32", 1),
    "next_observations": ("float32", 2),
    "terminations": ("bool", 1),
    "truncations": ("bool", 1),
    "episode_ids": ("int32", 1),
    "timesteps": ("int32", 1),
    "intersection_ids": ("int16", 1),
    "returns_to_go": ("float32", 1),
}
OPTIONAL: dict[str, tuple[str, int]] = {"is_synthetic": ("bool", 1), "goal_returns_to_go": ("float32", 1),
                                         "goal_timesteps": ("int32", 1)}


def returns_to_go(rewards: np.ndarray, episode_ids: np.ndarray, intersection_ids: np.ndarray,
                  timesteps: np.ndarray) -> np.ndarray:
    """Undiscounted sum of rewards from t to the episode end, per (episode, intersection) trajectory."""
    traj = trajectory_keys({"episode_ids": episode_ids, "intersection_ids": intersection_ids})
    order = np.lexsort((-timesteps.astype(np.int64), traj))  # per trajectory, latest step first
    r = rewards[order].astype(np.float64)
    csum = np.cumsum(r)
    first = np.r_[True, traj[order][1:] != traj[order][:-1]]
    base = np.maximum.accumulate(np.where(first, np.arange(len(r)), 0))
    offset = np.where(base > 0, csum[base - 1], 0.0)
    rtg = np.empty(len(r))
    rtg[order] = csum - offset
    return rtg.astype(np.float32)


def trajectory_keys(data: dict) -> np.ndarray:
    """Trajectory index per row: one trajectory = one (episode, intersection)."""
    keys = np.stack([data["episode_ids"], data["intersection_ids"]], axis=1)
    _, traj = np.unique(keys, axis=0, return_inverse=True)
    return traj.ravel()


def validate(data: dict, name: str = "dataset") -> None:
    """Raise UsageError with one clear message on missing keys, wrong dtypes or lengths, or NaN."""
    missing = [k for k in SCHEMA if k not in data]
    if missing:
        raise UsageError(f"{name}: missing key(s) {', '.join(missing)}; a dataset needs {', '.join(SCHEMA)}")
    n = len(data["actions"])
    if n == 0:
        raise UsageError(f"{name}: holds no transitions")
    for key, (dtype, ndim) in {**SCHEMA, **{k: v for k, v in OPTIONAL.items() if k in data}}.items():
        arr = data[key]
        if str(arr.dtype) != dtype:
            raise UsageError(f"{name}: '{key}' has dtype {arr.dtype}, expected {dtype}")
        if arr.ndim != ndim:
            raise UsageError(f"{name}: '{key}' has {arr.ndim} dimension(s), expected {ndim}")
        if len(arr) != n:
            raise UsageError(f"{name}: '{key}' has {len(arr)} rows, expected {n} (the length of 'actions')")
        if arr.dtype.kind == "f" and not np.isfinite(arr).all():
            raise UsageError(f"{name}: '{key}' contains NaN or infinite values")
    if data["observations"].shape != data["next_observations"].shape:
        raise UsageError(f"{name}: observations {data['observations'].shape} and next_observations "
                         f"{data['next_observations'].shape} differ in shape")
    if (data["actions"] < 0).any():
        raise UsageError(f"{name}: negative action index")


def load(path: str | Path, metadata: bool = True) -> tuple[dict, dict]:
    """(arrays, metadata) of a dataset; metadata from `metadata.json` beside the file (empty if absent)."""
    path = Path(path)
    if path.is_dir():
        path = path / "dataset.npz"
    if not path.is_file():
        raise UsageError(f"dataset '{path}' does not exist")
    try:
        with np.load(path, allow_pickle=False) as f:
            data = {k: f[k] for k in f.files}
    except Exception as exc:  # noqa: BLE001 - zip/npy errors differ by failure
        raise UsageError(f"dataset '{path}' cannot be read as .npz: {exc}") from exc
    validate(data, str(path))
    meta_path = path.with_name("metadata.json")
    meta = json.loads(meta_path.read_text()) if metadata and meta_path.exists() else {}
    return data, meta


def atomic_write_bytes(path: Path, writer) -> None:
    """Write through `writer(file_obj)` into a temporary file beside `path`, then rename over it."""
    path = Path(path)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            writer(f)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def atomic_torch_save(path: Path, obj) -> None:
    """torch.save through a temporary file and a rename (checkpoints survive a crash mid-write)."""
    import io

    import torch

    buf = io.BytesIO()
    torch.save(obj, buf)
    atomic_write_bytes(path, lambda f: f.write(buf.getvalue()))


def safe_torch_load(path: str | Path, what: str) -> object:
    """torch.load with weights_only=True (tensors and plain values: nothing in the file can run code); a missing or
    unsafe / broken file is a one-line UsageError naming `what` it should have been."""
    import torch

    path = Path(path)
    if not path.is_file():
        raise UsageError(f"{what} '{path}' does not exist")
    try:
        return torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # noqa: BLE001 - unpickling and zip errors differ by failure
        first = (str(exc).strip().splitlines() or [type(exc).__name__])[0]
        raise UsageError(f"{what} '{path}' cannot be loaded safely: {first}") from exc


def atomic_write_json(path: Path, obj) -> None:
    atomic_write_bytes(path, lambda f: f.write((json.dumps(obj, indent=2, default=_json_default) + "\n").encode()))


def _json_default(o):
    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, Path):
        return str(o)
    raise TypeError(f"not JSON serialisable: {type(o)}")


def save(folder: str | Path, data: dict, metadata: dict) -> Path:
    """Validate, then write `folder/dataset.npz` and `folder/metadata.json` atomically."""
    folder = Path(folder)
    validate(data, str(folder / "dataset.npz"))
    folder.mkdir(parents=True, exist_ok=True)
    meta = dict(metadata, schema_version=SCHEMA_VERSION)
    meta.setdefault("counts", {})["transitions"] = len(data["actions"])
    atomic_write_bytes(folder / "dataset.npz", lambda f: np.savez_compressed(f, **data))
    atomic_write_json(folder / "metadata.json", meta)
    return folder / "dataset.npz"


def subset(data: dict, metadata: dict, fraction: float, seed: int = 0) -> tuple[dict, dict]:
    """A smaller log of whole trajectories (one (episode, intersection) each): the first ceil(fraction x T) of a
    permutation of the T trajectories drawn with `seed`, so that for one seed a smaller fraction's log is part of
    every larger one's (nested, as a user's log that grows). Rows keep their order; returns-to-go are unchanged
    (every kept trajectory is complete). The metadata records what it was taken from."""
    if not 0 < fraction <= 1:
        raise UsageError(f"--fraction must be in (0, 1]; got {fraction}")
    traj = trajectory_keys(data)
    n_traj = int(traj.max()) + 1
    k = max(1, int(np.ceil(round(fraction * n_traj, 9))))
    keep = np.random.default_rng(seed).permutation(n_traj)[:k]
    rows = np.isin(traj, keep)
    out = {key: arr[rows] for key, arr in data.items()}
    meta = dict(metadata)
    meta["counts"] = dict(metadata.get("counts", {}), transitions=int(rows.sum()), trajectories=k)
    meta["subset"] = {"fraction": float(fraction), "seed": int(seed), "trajectories": k,
                      "of_trajectories": n_traj, "transitions": int(rows.sum()), "of_transitions": int(len(rows)),
                      "source": metadata.get("subset", {}).get("source") or metadata.get("source"),
                      "note": "whole (episode, intersection) trajectories; behavior_travel_time is the full log's"}
    return out, meta


def to_dataframe(data: dict, metadata: dict | None = None):
    """One row per transition; observation features as columns named from the metadata's feature names."""
    import pandas as pd

    names = (metadata or {}).get("observation_features") or [
        f"obs_{i}" for i in range(data["observations"].shape[1])]
    frame = pd.DataFrame(data["observations"], columns=[f"obs.{n}" for n in names])
    nxt = pd.DataFrame(data["next_observations"], columns=[f"next_obs.{n}" for n in names])
    scalars = {k: data[k] for k in data if data[k].ndim == 1}
    return pd.concat([pd.DataFrame(scalars), frame, nxt], axis=1)
