import json

import numpy as np
import pytest
import torch

from tests.conftest import run_cli
from tsc_goda import data


def _toy_log(folder, n_ep=8, n_int=4, T=24, seed=0):
    """Trajectories of varying quality q: observations reveal q, rewards -(5 (1 - q)) + noise (<= 0)."""
    rng = np.random.default_rng(seed)
    rows = n_ep * n_int * T
    ep = np.repeat(np.arange(n_ep), n_int * T).astype(np.int32)
    inter = np.tile(np.repeat(np.arange(n_int), T), n_ep).astype(np.int16)
    t = np.tile(np.arange(T), n_ep * n_int).astype(np.int32)
    q = rng.random(n_ep * n_int)[ep * n_int + inter]
    obs = np.stack([q + 0.05 * rng.standard_normal(rows), t / T, rng.random(rows)], 1).astype(np.float32)
    nxt = np.roll(obs, -1, axis=0)
    rew = np.minimum(-5 * (1 - q) - 0.1 * np.abs(rng.standard_normal(rows)), 0).astype(np.float32)
    d = {"observations": obs, "actions": rng.integers(0, 2, rows).astype(np.int64), "rewards": rew,
         "next_observations": nxt, "terminations": np.zeros(rows, bool), "truncations": t == T - 1,
         "episode_ids": ep, "timesteps": t, "intersection_ids": inter}
    d["returns_to_go"] = data.returns_to_go(rew, ep, inter, t)
    spec = [dict(name=n, kind="signed", low=-2.0, high=2.0) for n in ("q", "time", "noise")]
    data.save(folder, d, {"observation_spec": spec, "observation_features": ["q", "time", "noise"],
                          "action_phases": ["A", "B"], "reward": "pressure"})
    return folder / "dataset.npz"


@pytest.fixture(scope="module")
def toy(tmp_path_factory):
    return _toy_log(tmp_path_factory.mktemp("toy"))


def test_augment_writes_every_output(toy, tmp_path):
    out = tmp_path / "aug"
    run_cli("tsc_goda.augment", "--dataset", toy, "--profile", "test", "--samples", "300", "--out", out, "--quiet",
            check=True)
    syn, meta = data.load(out / "dataset.npz")
    assert syn["is_synthetic"].all() and len(syn["actions"]) == 300
    assert set(np.unique(syn["actions"])) <= {0, 1} and (syn["rewards"] <= 0).all()
    assert meta["settings"]["goal_scale"] == 1.2 and meta["source_sha256"]
    state = torch.load(out / "model.pt", weights_only=True)
    assert {"config", "codec", "net", "ema"} <= set(state)
    q = json.loads((out / "quality.json").read_text())
    assert {"real", "goda", "validity"} <= set(q) and "dynamics_error" in q["goda"]
    assert (out / "quality.png").stat().st_size > 10_000
    assert not (out / "checkpoint.pt").exists()


def test_nan_keeps_the_last_checkpoint_and_resume_finishes(toy, tmp_path):
    out = tmp_path / "nan"
    res = run_cli("tsc_goda.augment", "--dataset", toy, "--profile", "test", "--out", out, "--quiet",
                  "--inject-nan-at-step", "150")
    assert res.returncode == 2 and "NaN" in res.stderr and "step 100" in res.stderr
    assert torch.load(out / "checkpoint.pt", weights_only=True)["step"] == 100
    assert not (out / "dataset.npz").exists()
    run_cli("tsc_goda.augment", "--dataset", toy, "--profile", "test", "--out", out, "--quiet", "--resume",
            "--samples", "64", check=True)
    meta = json.loads((out / "metadata.json").read_text())
    assert meta["training_history"][0]["step"] > 100  # continued, not restarted
    assert (out / "dataset.npz").exists()


def test_resumed_training_equals_uninterrupted(toy, tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    args = ["--dataset", toy, "--profile", "test", "--samples", "32", "--quiet", "--no-quality"]
    run_cli("tsc_goda.augment", *args, "--out", a, check=True)
    run_cli("tsc_goda.augment", *args, "--out", b, "--inject-nan-at-step", "250")
    run_cli("tsc_goda.augment", *args, "--out", b, "--resume", check=True)
    sa, sb = torch.load(a / "model.pt", weights_only=True), torch.load(b / "model.pt", weights_only=True)
    for k in sa["ema"]:
        torch.testing.assert_close(sa["ema"][k], sb["ema"][k])


@pytest.mark.parametrize("extra, message", [
    (["--top-n", "1000"], "larger than the number of trajectories"),
    (["--goal-scale", "0"], "goal-scale must be positive"),
    (["--goal-selection", "best"], "unknown goal selection"),
])
def test_bad_goal_settings(toy, tmp_path, extra, message):
    out = tmp_path / "o"
    res = run_cli("tsc_goda.augment", "--dataset", toy, "--profile", "test", "--out", out, *extra)
    assert res.returncode == 2 and message in res.stderr
    assert not out.exists()


def test_bad_datasets(tmp_path):
    d, _ = data.load(_toy_log(tmp_path / "src"))
    single = {k: v[(d["episode_ids"] == 0) & (d["intersection_ids"] == 0)] for k, v in d.items()}
    np.savez(tmp_path / "single.npz", **single)
    res = run_cli("tsc_goda.augment", "--dataset", tmp_path / "single.npz", "--profile", "test", "--out",
                  tmp_path / "o1")
    assert res.returncode == 2 and "single trajectory" in res.stderr and not (tmp_path / "o1").exists()
    broken = dict(d)
    broken.pop("returns_to_go")
    np.savez(tmp_path / "broken.npz", **broken)
    res = run_cli("tsc_goda.augment", "--dataset", tmp_path / "broken.npz", "--profile", "test", "--out",
                  tmp_path / "o2")
    assert res.returncode == 2 and "returns_to_go" in res.stderr and not (tmp_path / "o2").exists()


def test_goal_effect_on_a_small_dataset(toy, tmp_path):
    """GODA's mean reward beats SynthER's and the real data's, and grows with the goal scale 1.0 -> 1.2."""
    common = ["--dataset", toy, "--profile", "test", "--steps", "1500", "--width", "128", "--samples", "2000",
              "--top-n", "0.25", "--quiet", "--no-quality", "--seed", "1"]
    run_cli("tsc_goda.augment", *common, "--method", "synther", "--out", tmp_path / "synther", check=True)
    run_cli("tsc_goda.augment", *common, "--goal-scale", "1.0", "--out", tmp_path / "g10", check=True)
    means = {}
    for lam in ("1.0", "1.1", "1.2"):
        out = tmp_path / f"l{lam}"
        if lam != "1.0":
            run_cli("tsc_goda.augment", *common, "--goal-scale", lam, "--from-model", tmp_path / "g10" / "model.pt",
                    "--out", out, check=True)
        else:
            out = tmp_path / "g10"
        means[lam] = data.load(out)[0]["rewards"].mean()
    real = data.load(toy)[0]["rewards"].mean()
    synther = data.load(tmp_path / "synther")[0]["rewards"].mean()
    assert means["1.0"] > synther and means["1.0"] > real
    assert means["1.0"] < means["1.1"] < means["1.2"]
