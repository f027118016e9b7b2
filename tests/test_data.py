import numpy as np
import pytest

from tsc_goda import data
from tsc_goda.errors import UsageError


def _toy(n_ep=2, n_int=3, T=5, obs_dim=4, seed=0):
    rng = np.random.default_rng(seed)
    n = n_ep * n_int * T
    ep = np.repeat(np.arange(n_ep), n_int * T).astype(np.int32)
    inter = np.tile(np.repeat(np.arange(n_int), T), n_ep).astype(np.int16)
    t = np.tile(np.arange(T), n_ep * n_int).astype(np.int32)
    rew = -rng.random(n).astype(np.float32)
    d = {
        "observations": rng.random((n, obs_dim)).astype(np.float32),
        "actions": rng.integers(0, 4, n).astype(np.int64),
        "rewards": rew,
        "next_observations": rng.random((n, obs_dim)).astype(np.float32),
        "terminations": np.zeros(n, bool),
        "truncations": t == T - 1,
        "episode_ids": ep,
        "timesteps": t,
        "intersection_ids": inter,
    }
    d["returns_to_go"] = data.returns_to_go(rew, ep, inter, t)
    return d


def test_returns_to_go_per_trajectory():
    d = _toy()
    for e in range(2):
        for i in range(3):
            m = (d["episode_ids"] == e) & (d["intersection_ids"] == i)
            r = d["rewards"][m][np.argsort(d["timesteps"][m])]
            expect = np.cumsum(r[::-1])[::-1]
            got = d["returns_to_go"][m][np.argsort(d["timesteps"][m])]
            np.testing.assert_allclose(got, expect, rtol=1e-5)


def test_save_load_roundtrip(tmp_path):
    d = _toy()
    data.save(tmp_path, d, {"note": "x"})
    back, meta = data.load(tmp_path / "dataset.npz")
    assert meta["note"] == "x" and meta["schema_version"] == data.SCHEMA_VERSION
    for k in data.SCHEMA:
        np.testing.assert_array_equal(back[k], d[k])
    assert not list(tmp_path.glob(".*tmp"))


@pytest.mark.parametrize("mutate, message", [
    (lambda d: d.pop("rewards"), "missing key"),
    (lambda d: d.__setitem__("actions", d["actions"].astype(np.int32)), "dtype"),
    (lambda d: d.__setitem__("rewards", d["rewards"][:-1]), "rows"),
    (lambda d: d["observations"].__setitem__((0, 0), np.nan), "NaN"),
])
def test_validate_rejects_bad_datasets(mutate, message):
    d = _toy()
    mutate(d)
    with pytest.raises(UsageError, match=message):
        data.validate(d)


def test_loading_never_unpickles(tmp_path):
    d = _toy()
    d["observations"] = np.array([object()] * len(d["actions"]))
    np.savez(tmp_path / "dataset.npz", **d)
    with pytest.raises(UsageError, match="cannot be read"):
        data.load(tmp_path / "dataset.npz")


def test_to_dataframe_names_features():
    d = _toy()
    df = data.to_dataframe(d, {"observation_features": ["a", "b", "c", "d"]})
    assert len(df) == len(d["actions"]) and "obs.a" in df and "next_obs.d" in df and "returns_to_go" in df


def test_subset_keeps_whole_trajectories_nested_across_fractions_with_views(tmp_path):
    from tests.conftest import run_cli

    d = _toy(n_ep=4, n_int=5, T=6)  # 20 trajectories
    log = tmp_path / "log"
    data.save(log, d, {"controller": {"controller": "fixed_time"}, "counts": {"episodes": 4}})
    view = dict(d, observations=d["observations"] * 2, next_observations=d["next_observations"] * 2)
    data.save(log / "views" / "datalight", view, {"observation": "datalight"})
    small, meta = data.subset(d, {}, 0.25, seed=3)
    pairs = set(zip(small["episode_ids"].tolist(), small["intersection_ids"].tolist(), strict=True))
    assert len(pairs) == 5 and meta["subset"]["trajectories"] == 5 and len(small["actions"]) == 5 * 6
    for e, i in pairs:  # whole trajectories, their returns-to-go untouched
        m = (d["episode_ids"] == e) & (d["intersection_ids"] == i)
        ms = (small["episode_ids"] == e) & (small["intersection_ids"] == i)
        np.testing.assert_array_equal(small["returns_to_go"][ms], d["returns_to_go"][m])
    larger, _ = data.subset(d, {}, 0.5, seed=3)
    assert pairs <= set(zip(larger["episode_ids"].tolist(), larger["intersection_ids"].tolist(), strict=True))
    other, _ = data.subset(d, {}, 0.25, seed=4)
    assert set(zip(other["episode_ids"].tolist(), other["intersection_ids"].tolist(), strict=True)) != pairs
    res = run_cli("tsc_goda.data", "subset", "--dataset", log / "dataset.npz", "--fraction", "0.25", "--seed", "3",
                  "--out", tmp_path / "small", check=True)
    assert "30 of 120 transitions (5 of 20 trajectories, views datalight)" in res.stdout
    back, bmeta = data.load(tmp_path / "small")
    np.testing.assert_array_equal(back["observations"], small["observations"])
    vback, _ = data.load(tmp_path / "small" / "views" / "datalight")
    np.testing.assert_array_equal(vback["observations"], small["observations"] * 2)  # the same rows
    assert bmeta["subset"]["fraction"] == 0.25 and bmeta["counts"]["transitions"] == 30
    assert bmeta["subset"]["source"] == str((log / "dataset.npz").resolve())
    bad = run_cli("tsc_goda.data", "subset", "--dataset", log, "--fraction", "1.5", "--out", tmp_path / "x")
    assert bad.returncode != 0 and "--fraction must be in (0, 1]" in bad.stderr
