"""Minari export / import: exact round trip, foreign datasets get a goal from their rewards, bad input exits 2."""

import json

import numpy as np
import pytest

from tests.conftest import run_cli
from tsc_goda import data

minari = pytest.importorskip("minari")

DATASET_ID = "tsc_goda/single_intersection_fixed_time-v0"


def test_export_then_import_gives_the_same_arrays(single_log, tmp_path):
    run_cli("tsc_goda.data", "export", "--format", "minari", "--dataset", single_log / "dataset.npz", "--out",
            tmp_path / "root", check=True)
    ds_dir = tmp_path / "root" / "tsc_goda" / "single_intersection_fixed_time-v0"
    assert (ds_dir / "data" / "metadata.json").is_file()
    run_cli("tsc_goda.data", "import", "--format", "minari", "--dataset-id", DATASET_ID, "--root", tmp_path / "root",
            "--out", tmp_path / "back", check=True)
    a, meta_a = data.load(single_log)
    b, meta_b = data.load(tmp_path / "back")
    for key in data.SCHEMA:
        assert a[key].dtype == b[key].dtype and np.array_equal(a[key], b[key]), key
    for key in ("observation_features", "observation_spec", "reward_spec", "controller", "action_phases"):
        assert meta_a[key] == meta_b[key], key
    # generic Minari tools see one episode per intersection trajectory with the env's spaces
    import os

    os.environ["MINARI_DATASETS_PATH"] = str(tmp_path / "root")
    try:
        ds = minari.load_dataset(DATASET_ID)
        assert ds.total_episodes == len(np.unique(a["episode_ids"])) * len(np.unique(a["intersection_ids"]))
        assert ds.total_steps == len(a["actions"]) and ds.action_space.n == 8
        ep = next(ds.iterate_episodes())
        assert np.array_equal(ep.observations[:-1], a["observations"][:len(ep.actions)])
    finally:
        os.environ.pop("MINARI_DATASETS_PATH")


def test_a_foreign_discrete_dataset_imports_with_returns_to_go_and_augments(tmp_path):
    from gymnasium import spaces
    from minari.data_collector import EpisodeBuffer

    rng = np.random.default_rng(0)
    buffers = []
    for k in range(6):
        n = 20
        obs = rng.normal(size=(n + 1, 5)).astype(np.float32)
        buffers.append(EpisodeBuffer(id=k, observations=list(obs), actions=list(rng.integers(0, 3, n)),
                                     rewards=list(-np.abs(obs[1:, 0]).astype(np.float64)),
                                     terminations=[False] * (n - 1) + [True], truncations=[False] * n))
    import os
    import warnings

    os.environ["MINARI_DATASETS_PATH"] = str(tmp_path / "root")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            minari.create_dataset_from_buffers("other/toy-v0", buffers, observation_space=spaces.Box(-np.inf, np.inf,
                                               (5,), np.float32), action_space=spaces.Discrete(3))
    finally:
        os.environ.pop("MINARI_DATASETS_PATH")
    run_cli("tsc_goda.data", "import", "--dataset-id", "other/toy-v0", "--root", tmp_path / "root", "--out",
            tmp_path / "toy", check=True)
    arr, meta = data.load(tmp_path / "toy")
    assert len(arr["actions"]) == 120 and set(np.unique(arr["episode_ids"])) == set(range(6))
    first = arr["episode_ids"] == 0
    assert arr["returns_to_go"][first][0] == pytest.approx(arr["rewards"][first].sum(), rel=1e-5)
    assert meta["phases"] == 3 and len(meta["observation_spec"]) == 5
    assert all(np.isfinite([f["low"], f["high"]]).all() for f in meta["observation_spec"])
    run_cli("tsc_goda.augment", "--dataset", tmp_path / "toy" / "dataset.npz", "--method", "goda", "--profile", "test",
            "--samples", "64", "--no-quality", "--out", tmp_path / "aug", "--quiet", check=True)
    syn, syn_meta = data.load(tmp_path / "aug")
    assert len(syn["actions"]) >= 32 and syn["actions"].max() < 3
    assert json.dumps(syn_meta)  # plain JSON metadata


@pytest.mark.parametrize("argv, message", [
    (["export", "--format", "parquet", "--dataset", "x", "--out", "y"], "unknown dataset format 'parquet'"),
    (["export", "--dataset", "/nonexistent/dataset.npz", "--out", "y"], "does not exist"),
    (["import", "--dataset-id", "nope/none-v0", "--root", "/tmp", "--out", "z"], "no Minari dataset 'nope/none-v0'"),
])
def test_bad_input_exits_2(argv, message, tmp_path):
    res = run_cli("tsc_goda.data", *argv)
    assert res.returncode == 2 and message in res.stderr and len(res.stderr.strip().splitlines()) == 1, res.stderr


def test_synthetic_or_broken_datasets_are_refused(single_log, tmp_path):
    arrays, meta = data.load(single_log)
    arrays["is_synthetic"] = np.zeros(len(arrays["actions"]), bool)
    arrays["is_synthetic"][:3] = True
    data.save(tmp_path / "aug", arrays, meta)
    res = run_cli("tsc_goda.data", "export", "--dataset", tmp_path / "aug", "--out", tmp_path / "r")
    assert res.returncode == 2 and "synthetic transitions" in res.stderr
    arrays, meta = data.load(single_log)
    arrays["next_observations"][2] += 1.0  # no longer the following observation
    data.save(tmp_path / "gap", arrays, meta)
    res = run_cli("tsc_goda.data", "export", "--dataset", tmp_path / "gap", "--out", tmp_path / "r2")
    assert res.returncode == 2 and "not contiguous" in res.stderr
