"""Minari export / import: exact round trip, foreign datasets get a goal from their rewards, bad input exits 2."""

import json

import numpy as np
import pytest

from tests.conftest import ROOT, run_cli
from tsc_goda import data

minari = pytest.importorskip("minari")

DATASET_ID = "tsc_goda/single_intersection/fixed_time-v0"


def test_export_then_import_gives_the_same_arrays(single_log, tmp_path):
    run_cli("tsc_goda.data", "export", "--format", "minari", "--dataset", single_log / "dataset.npz", "--out",
            tmp_path / "root", check=True)
    ds_dir = tmp_path / "root" / "tsc_goda" / "single_intersection" / "fixed_time-v0"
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
            minari.create_dataset_from_buffers("other/toys/toy-random-v0", buffers,
                                               observation_space=spaces.Box(-np.inf, np.inf, (5,), np.float32),
                                               action_space=spaces.Discrete(3))
    finally:
        os.environ.pop("MINARI_DATASETS_PATH")
    # an id Minari accepts with a '/' in its namespace and a '-' in its name
    run_cli("tsc_goda.data", "import", "--dataset-id", "other/toys/toy-random-v0", "--root", tmp_path / "root", "--out",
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
    (["import", "--dataset-id", "nope/none", "--root", "/tmp", "--out", "z"], "is not a Minari dataset id"),
    (["export", "--dataset", "x", "--out", "y", "--reference-episodes", "-1"], "--reference-episodes must be >= 0"),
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


def _load(root, dataset_id):
    import os

    os.environ["MINARI_DATASETS_PATH"] = str(root)
    try:
        return minari.load_dataset(dataset_id)
    finally:
        os.environ.pop("MINARI_DATASETS_PATH")


def test_an_export_carries_what_minari_users_need(single_log, tmp_path):
    """Per-step infos and per-episode metadata, requirements, an author, no local paths, the env it came from and
    the one to evaluate in, and reference scores so that get_normalized_score puts fixed time at 0."""
    import json
    import warnings

    run_cli("tsc_goda.data", "export", "--dataset", single_log, "--out", tmp_path / "root", "--quiet",
            "--reference-episodes", "2", check=True)
    ds = _load(tmp_path / "root", DATASET_ID)
    raw = ds.storage.metadata
    a, _ = data.load(single_log)
    ep = next(ds.iterate_episodes())
    n = len(ep.actions)
    assert np.array_equal(ep.infos["timestep"], np.arange(n + 1)) and (ep.infos["intersection"] == 0).all()
    assert np.allclose(np.diff(ep.infos["sim_time"]), 15.0)
    assert [t.decode() for t in ep.infos["tls_id"]] == ["intersection_1_1"] * (n + 1)
    (em,) = ds.storage.get_episode_metadata([0])
    assert em["tls_id"] == "intersection_1_1" and int(em["sumo_seed"]) == 3 and int(em["first_step"]) == 0
    assert {r.split("==")[0] for r in raw["requirements"]} == {"eclipse-sumo", "libsumo", "tsc_goda"}
    assert raw["author"] and "epsilon 0.2" in raw["algorithm_name"]
    text = json.dumps({k: str(v) for k, v in raw.items()})
    assert str(tmp_path) not in text and str(single_log) not in text and "/work/" not in text  # no local paths
    refs = json.loads(raw["tsc_goda_reference_scores"])
    assert refs["returns"]["fixed_time"] == raw["ref_min_score"] and refs["episodes"] == 2
    assert raw["ref_max_score"] == max(refs["returns"].values()) > raw["ref_min_score"]
    assert minari.get_normalized_score(ds, np.array([raw["ref_min_score"], raw["ref_max_score"]])).tolist() == [0, 1]
    # one TLS: the env the data came from is recoverable, and evaluating in it gives the reference scale
    assert ds.env_spec is not None and ds.env_spec.kwargs["scenario"] == "single_intersection"
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        env = ds.recover_environment(eval_env=True)
    obs, _ = env.reset(seed=refs["seed"])
    assert env.observation_space.shape == obs.shape == (a["observations"].shape[1],)
    total, done = 0.0, False
    while not done:
        obs, r, term, trunc, info = env.step(0)
        total, done = total + r, term or trunc
    env.close()
    assert info["episode_metrics"]["throughput"] > 0 and total < 0


def test_the_gym_view_returns_the_mean_per_intersection_return_of_the_network():
    """On a 3-TLS corridor: one step per TLS a round, reward 0 inside a round and the mean of the TLSs' rewards when
    it completes; driven with the same phases, the parallel env's per-TLS returns average to the view's return."""
    import gymnasium as gym

    from tsc_goda.env import ENV_ID, parallel_env

    cfg = "scenarios/real_shaped/corridor/corridor.sumocfg"
    env = gym.make(ENV_ID, sumocfg=cfg, num_seconds=150)  # its TLSs' own program phases
    tls = env.unwrapped.tls_ids
    assert len(tls) >= 2
    obs, info = env.reset(seed=5)
    assert info["tls_id"] == tls[0]
    rng = np.random.default_rng(0)
    plan = rng.integers(0, env.action_space.n, (10, len(tls)))
    total, rewards_inside = 0.0, []
    for row in plan:
        for k, act in enumerate(row):
            obs, r, term, trunc, info = env.step(int(act))
            if k < len(tls) - 1:
                rewards_inside.append(r)
                assert info["tls_id"] == tls[k + 1] and not info["round_complete"]
            total += r
    assert trunc and info["round_complete"] and "episode_metrics" in info and rewards_inside == [0.0] * len(
        rewards_inside)
    env.close()
    par = parallel_env(sumocfg=cfg, num_seconds=150)
    par.reset(seed=5)
    returns = dict.fromkeys(tls, 0.0)
    for row in plan:
        _, rew, _, _, _ = par.step(dict(zip(tls, map(int, row), strict=True)))
        for a in tls:
            returns[a] += rew[a]
    par.close()
    assert total == pytest.approx(np.mean(list(returns.values())))


def test_combined_exports_import_with_their_metadata_restored_and_episodes_apart(single_log, tmp_path):
    import warnings

    root = tmp_path / "root"
    for version in (0, 1):
        run_cli("tsc_goda.data", "export", "--dataset", single_log, "--out", root, "--reference-episodes", "0",
                "--dataset-id", f"tsc_goda/single_intersection/fixed_time-v{version}", check=True)
    import os

    os.environ["MINARI_DATASETS_PATH"] = str(root)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            minari.combine_datasets([minari.load_dataset(f"tsc_goda/single_intersection/fixed_time-v{v}")
                                     for v in (0, 1)], "tsc_goda/single_intersection/both-v0")
            listed = minari.list_local_datasets()  # Minari's own listing finds the exports and their combination
    finally:
        os.environ.pop("MINARI_DATASETS_PATH")
    assert {f"tsc_goda/single_intersection/{n}" for n in ("fixed_time-v0", "fixed_time-v1", "both-v0")} <= set(listed)
    both = _load(root, "tsc_goda/single_intersection/both-v0")
    assert "tsc_goda_metadata" not in both.storage.metadata
    assert next(both.iterate_episodes()).infos["tls_id"][0].decode() == "intersection_1_1"  # per-step infos kept
    run_cli("tsc_goda.data", "import", "--dataset-id", "tsc_goda/single_intersection/both-v0", "--root", root,
            "--out", tmp_path / "both", check=True)
    a, meta_a = data.load(single_log)
    b, meta_b = data.load(tmp_path / "both")
    assert len(b["actions"]) == 2 * len(a["actions"])
    assert len(np.unique(b["episode_ids"])) == 2 * len(np.unique(a["episode_ids"]))  # the two logs kept apart
    assert np.array_equal(b["observations"][:len(a["actions"])], a["observations"])
    assert meta_b["observation_spec"] == meta_a["observation_spec"] and meta_b["reward_spec"] == meta_a["reward_spec"]
    # without the datasets it was made from, the import says what is missing instead of guessing
    import shutil

    shutil.rmtree(root / "tsc_goda" / "single_intersection" / "fixed_time-v1")
    res = run_cli("tsc_goda.data", "import", "--dataset-id", "tsc_goda/single_intersection/both-v0", "--root", root,
                  "--out", tmp_path / "both2")
    assert res.returncode == 2 and "tsc_goda_metadata" in res.stderr and "fixed_time-v1" in res.stderr, res.stderr


def test_the_benchmark_builds_datasets_minari_normalises_and_resumes(tmp_path):
    import json

    out = tmp_path / "bench"
    args = ["tsc_goda.data", "benchmark", "--out", out, "--scenarios", "single_intersection", "--controllers",
            "fixed_time,max_pressure", "--samples", "48", "--reference-episodes", "1", "--workers", "1", "--quiet"]
    run_cli(*args, check=True)
    rows = json.loads((out / "benchmark.json").read_text())
    assert [r["dataset_id"] for r in rows] == ["tsc_goda/single_intersection/fixed_time-v0",
                                               "tsc_goda/single_intersection/max_pressure-v0"]
    refs = json.loads((out / "references" / "single_intersection.json").read_text())
    for r in rows:
        ds = _load(out / "minari", r["dataset_id"])
        assert ds.total_steps == 48 and ds.storage.metadata["ref_min_score"] == refs["ref_min_score"]
        assert minari.get_normalized_score(ds, np.array([refs["returns"]["fixed_time"]])).tolist() == [0.0]
        text = (out / r["card"]).read_text()
        assert r["dataset_id"] in text and "ref_max_score" in text and str(tmp_path) not in text
    assert "tsc_goda/single_intersection/max_pressure-v0" in (out / "README.md").read_text()
    import os

    os.environ["MINARI_DATASETS_PATH"] = str(out / "minari")
    try:  # Minari's namespace files came along with the datasets
        from minari.namespace import list_local_namespaces

        assert "tsc_goda/single_intersection" in list_local_namespaces()
    finally:
        os.environ.pop("MINARI_DATASETS_PATH")
    # a second run continues: nothing collected or exported again
    stamps = {p: p.stat().st_mtime_ns for p in (out / "logs").rglob("dataset.npz")}
    stamps.update({p: p.stat().st_mtime_ns for p in (out / "minari").rglob("*.hdf5")})
    run_cli(*args, check=True)
    assert {p: p.stat().st_mtime_ns for p in stamps} == stamps
    res = run_cli(*args[:-1], "--epsilon", "0.3")  # other logs where these are
    assert res.returncode == 2 and "collected with" in res.stderr


def test_a_log_of_a_users_network_exports_and_its_eval_env_recovers_with_the_path_given(tmp_path):
    """The spec names the configuration by file only (no local paths); a Minari user passes the path again."""
    import json
    import warnings

    cfg = ROOT / "scenarios" / "real_shaped" / "corridor" / "corridor.sumocfg"
    run_cli("tsc_goda.collect", "--sumocfg", cfg, "--controller", "fixed_time", "--num-seconds", "150",
            "--samples", "30", "--out", tmp_path / "log", "--quiet", check=True)
    run_cli("tsc_goda.data", "subset", "--dataset", tmp_path / "log", "--fraction", "0.5", "--out", tmp_path / "half",
            "--quiet", check=True)
    run_cli("tsc_goda.data", "export", "--dataset", tmp_path / "half", "--out", tmp_path / "root",
            "--reference-episodes", "1", "--quiet", check=True)
    ds = _load(tmp_path / "root", "tsc_goda/corridor/fixed_time-v0")
    raw = ds.storage.metadata
    text = json.dumps({k: str(v) for k, v in raw.items()})
    assert str(tmp_path) not in text and str(ROOT) not in text  # the subset's source, the network: by name
    assert ds.env_spec is None and ds._eval_env_spec.kwargs["sumocfg"] == "corridor.sumocfg"  # 3 TLSs: eval only
    assert raw["ref_max_score"] > raw["ref_min_score"]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        env = ds.recover_environment(eval_env=True, sumocfg=str(cfg))
    obs, info = env.reset(seed=100)
    assert len(env.unwrapped.tls_ids) == 3 and obs.shape == env.observation_space.shape
    env.close()


def test_combined_foreign_datasets_import_as_foreign_ones(tmp_path):
    import os
    import warnings

    from gymnasium import spaces
    from minari.data_collector import EpisodeBuffer

    rng = np.random.default_rng(1)
    os.environ["MINARI_DATASETS_PATH"] = str(tmp_path / "root")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            made = []
            for name in ("a", "b"):
                buffers = [EpisodeBuffer(id=k, observations=list(rng.normal(size=(11, 3)).astype(np.float32)),
                                         actions=list(rng.integers(0, 2, 10)), rewards=list(rng.normal(size=10)),
                                         terminations=[False] * 10, truncations=[False] * 9 + [True])
                           for k in range(3)]
                made.append(minari.create_dataset_from_buffers(
                    f"other/{name}-v0", buffers, observation_space=spaces.Box(-np.inf, np.inf, (3,), np.float32),
                    action_space=spaces.Discrete(2)))
            minari.combine_datasets(made, "other/ab-v0")
    finally:
        os.environ.pop("MINARI_DATASETS_PATH")
    run_cli("tsc_goda.data", "import", "--dataset-id", "other/ab-v0", "--root", tmp_path / "root", "--out",
            tmp_path / "ab", check=True)
    arr, meta = data.load(tmp_path / "ab")
    assert len(arr["actions"]) == 60 and len(np.unique(arr["episode_ids"])) == 6 and meta["reward"] == "minari"
