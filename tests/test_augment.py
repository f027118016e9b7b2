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


def _pressure_log(folder, n_ep=8, n_int=4, T=24, seed=0):
    """An amp-like log whose reward is a function of s', as in SUMO: r = -|efficient_pressure(s')|. Trajectory
    quality q sets the pressure level (good control: low pressure); `running` is a zero-inflated count (0 in ~70 %
    of rows); the phase one-hot of s' is the action."""
    rng = np.random.default_rng(seed)
    n_traj = n_ep * n_int
    rows = n_traj * (T + 1)
    q = np.repeat(rng.random(n_traj), T + 1)
    pressure = (8 * (1 - q) + 0.7 * rng.standard_normal(rows)).astype(np.float32)
    running = np.where(rng.random(rows) < 0.7, 0, rng.poisson(2, rows) + 1).astype(np.float32)
    actions_all = rng.integers(0, 2, rows)
    phase = np.eye(2, dtype=np.float32)[np.roll(actions_all, 1)]  # the phase shown is the previous action
    states = np.concatenate([phase, pressure[:, None], running[:, None]], 1).reshape(n_traj, T + 1, 4)
    obs, nxt = states[:, :-1].reshape(-1, 4), states[:, 1:].reshape(-1, 4)
    actions = actions_all.reshape(n_traj, T + 1)[:, :-1].reshape(-1)
    nxt[:, :2] = np.eye(2, dtype=np.float32)[actions]
    rew = -np.abs(nxt[:, 2])
    traj = np.repeat(np.arange(n_traj), T)
    ep, inter = (traj // n_int).astype(np.int32), (traj % n_int).astype(np.int16)
    t = np.tile(np.arange(T), n_traj).astype(np.int32)
    return _save_pressure_log(folder, obs, actions, rew, nxt, ep, inter, t, running_high=20.0)


def _save_pressure_log(folder, obs, actions, rew, nxt, ep, inter, t, running_high: float, **meta):
    """An amp-like log of features [phase_A, phase_B, efficient_pressure_NT, running_NT], actions A / B and the
    reward a function of s', saved with its spec (`meta`: more metadata)."""
    d = {"observations": obs, "actions": actions.astype(np.int64), "rewards": rew.astype(np.float32),
         "next_observations": nxt, "terminations": np.zeros(len(t), bool), "truncations": t == t.max(),
         "episode_ids": ep, "timesteps": t, "intersection_ids": inter}
    d["returns_to_go"] = data.returns_to_go(d["rewards"], ep, inter, t)
    names = ["phase_A", "phase_B", "efficient_pressure_NT", "running_NT"]
    spec = [dict(name="phase_A", kind="onehot", group="phase", low=0.0, high=1.0),
            dict(name="phase_B", kind="onehot", group="phase", low=0.0, high=1.0),
            dict(name="efficient_pressure_NT", kind="signed", low=-10.0, high=20.0),
            dict(name="running_NT", kind="count", low=0.0, high=running_high)]
    data.save(folder, d, {"observation": "amp", "reward": "pressure", "observation_spec": spec,
                          "observation_features": names, "action_phases": ["A", "B"], **meta})
    return folder / "dataset.npz"


@pytest.fixture(scope="module")
def pressure_log(tmp_path_factory):
    return _pressure_log(tmp_path_factory.mktemp("plog"))


def _rhat(d):
    from tsc_goda.env.observations import reward_from_next

    spec = {"form": "neg_abs_sum", "features": ["efficient_pressure_NT"]}
    return reward_from_next(d["next_observations"], spec, ["phase_A", "phase_B", "efficient_pressure_NT",
                                                            "running_NT"])


def test_synthetic_rewards_agree_with_their_next_state(pressure_log, tmp_path):
    common = ["--dataset", pressure_log, "--profile", "test", "--samples", "400", "--top-n", "0.25", "--quiet"]
    run_cli("tsc_goda.augment", *common, "--out", tmp_path / "p", check=True)
    syn, meta = data.load(tmp_path / "p")
    np.testing.assert_allclose(syn["rewards"], _rhat(syn), atol=1e-5)  # r := r_hat(projected s')
    v = meta["validity"]
    assert v["reward_from_next_observation"] == "neg_abs_sum" and v["mean_abs_r_minus_rhat_before_projection"] > 0
    q = json.loads((tmp_path / "p" / "quality.json").read_text())
    assert q["goda"]["consistency"]["reward_matches_next_observation"] == 1.0
    assert q["real"]["consistency"]["reward_matches_next_observation"] == 1.0
    assert q["goda"]["mean_reward_is"] == "r_hat(s')" and "before_projection" in q["goda"]
    assert "running_NT" in q["goda"]["projection_change_std_units"]
    assert {"goal_returns_to_go", "goal_timesteps"} <= set(syn) and (syn["returns_to_go"] == 0).all()
    # switched off, the model's own r stays, and disagrees with its s'
    run_cli("tsc_goda.augment", *common, "--validity", "none", "--no-quality", "--out", tmp_path / "n", check=True)
    raw, _ = data.load(tmp_path / "n")
    assert np.abs(raw["rewards"] - _rhat(raw)).mean() > 0.05
    # filter: only samples within the tolerance are kept
    run_cli("tsc_goda.augment", *common, "--validity", "filter", "--reward-tolerance", "0.5", "--no-quality",
            "--out", tmp_path / "f", check=True)
    kept, _ = data.load(tmp_path / "f")
    assert len(kept["actions"]) < 400 and (np.abs(kept["rewards"] - _rhat(kept)) <= 0.5 + 1e-5).all()


def test_count_transform_lets_the_model_represent_zero_counts(pressure_log, tmp_path):
    """Gaussian diffusion on a zero-inflated count: without the transform many generated counts sit a vehicle or
    more below zero and the projection has to move them."""
    moved = {}
    for tr in ("none", "hurdle"):
        run_cli("tsc_goda.augment", "--dataset", pressure_log, "--method", "synther", "--profile", "test",
                "--samples", "1000", "--count-transform", tr, "--no-quality", "--quiet", "--out", tmp_path / tr,
                check=True)
        moved[tr] = json.loads((tmp_path / tr / "metadata.json").read_text())["validity"][
            "count_changed_by_more_than_half"]
    assert moved["hurdle"] < 0.25 * moved["none"], moved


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


def test_goal_effect_on_a_small_dataset(pressure_log, tmp_path):
    """GODA's synthetic reward r_hat(s') beats SynthER's and the real data's, and grows with the goal scale."""
    common = ["--dataset", pressure_log, "--profile", "test", "--steps", "1500", "--width", "128", "--samples", "2000",
              "--quiet", "--no-quality", "--seed", "1"]
    run_cli("tsc_goda.augment", *common, "--method", "synther", "--synther-config", "matched",
            "--out", tmp_path / "synther", check=True)
    run_cli("tsc_goda.augment", *common, "--top-n", "0.25", "--goal-scale", "1.0", "--out", tmp_path / "g10",
            check=True)
    means = {}
    for lam in ("1.0", "1.1", "1.2"):
        out = tmp_path / f"l{lam}"
        if lam != "1.0":
            run_cli("tsc_goda.augment", "--dataset", pressure_log, "--samples", "2000", "--quiet", "--no-quality",
                    "--seed", "1", "--top-n", "0.25", "--goal-scale", lam, "--from-model",
                    tmp_path / "g10" / "model.pt", "--out", out, check=True)
        else:
            out = tmp_path / "g10"
        means[lam] = _rhat(data.load(out)[0]).mean()
    real = data.load(pressure_log)[0]["rewards"].mean()
    synther = _rhat(data.load(tmp_path / "synther")[0]).mean()
    assert means["1.0"] > synther and means["1.0"] > real, (means, synther, real)
    assert means["1.0"] < means["1.1"] < means["1.2"], means


@pytest.mark.parametrize("extra, message", [
    (["--method", "synther", "--top-n", "0.2"], "--top-n applies to --method goda"),
    (["--method", "synther", "--goal-scale", "1.5"], "--goal-scale applies to --method goda"),
    (["--method", "synther", "--conditioning", "adaln"], "--conditioning applies to GODA's denoiser"),
    (["--conditioning", "adaln", "--no-gated-skip"], "--no-gated-skip applies to --conditioning agc only"),
    (["--synther-config", "published"], "--synther-config applies to --method synther"),
    (["--top-n", "1.0"], "neither a whole count"),
    (["--top-n", "0"], "neither a whole count"),
    (["--emb-dim", "33"], "--emb-dim: the embedding size must be even"),
    (["--method", "synther", "--synther-config", "published", "--emb-dim", "64"], "--emb-dim set the matched"),
])
def test_options_that_cannot_apply_are_refused(toy, tmp_path, extra, message):
    res = run_cli("tsc_goda.augment", "--dataset", toy, "--profile", "test", "--out", tmp_path / "o", *extra)
    assert res.returncode == 2 and message in res.stderr and not (tmp_path / "o").exists(), res.stderr


def test_emb_dim_sets_the_denoisers_embedding(toy, tmp_path):
    out = tmp_path / "aug"
    run_cli("tsc_goda.augment", "--dataset", toy, "--profile", "test", "--samples", "50", "--emb-dim", "16",
            "--no-quality", "--out", out, "--quiet", check=True)
    meta = json.loads((out / "metadata.json").read_text())
    assert meta["settings"]["profile_settings"]["emb_dim"] == 16
    net = torch.load(out / "model.pt", weights_only=True)["net"]
    assert net["noise_emb.fourier.freqs"].shape == (8,) and net["gamma.0.weight"].shape[1] == 16


def test_top_n_accepts_counts_fractions_and_percentages():
    from tsc_goda.augment import parse_top_n

    assert parse_top_n("11") == 11 and isinstance(parse_top_n("11"), int)
    assert parse_top_n("0.1") == pytest.approx(0.1) and parse_top_n("10%") == pytest.approx(0.1)


def test_from_model_samples_with_the_loaded_settings(pressure_log, tmp_path):
    run_cli("tsc_goda.augment", "--dataset", pressure_log, "--profile", "test", "--samples", "64", "--quiet",
            "--no-quality", "--count-transform", "log1p", "--out", tmp_path / "m", check=True)
    res = run_cli("tsc_goda.augment", "--dataset", pressure_log, "--from-model", tmp_path / "m" / "model.pt",
                  "--steps", "10", "--out", tmp_path / "bad")
    assert res.returncode == 2 and "--steps is a training option" in res.stderr
    run_cli("tsc_goda.augment", "--dataset", pressure_log, "--from-model", tmp_path / "m" / "model.pt", "--samples",
            "64", "--heun-steps", "4", "--quiet", "--no-quality", "--profile", "paper", "--out", tmp_path / "s",
            check=True)
    meta = json.loads((tmp_path / "s" / "metadata.json").read_text())
    trained = json.loads((tmp_path / "m" / "metadata.json").read_text())["settings"]["model"]
    st = meta["settings"]
    assert st["heun_steps_used"] == 4 and st["model"] == trained and st["count_transform"] == "log1p"
    assert st["train"] is None  # nothing was trained


@pytest.mark.parametrize("ranking", ["within", "relative"])
def test_goal_rankings_end_to_end(pressure_log, tmp_path, ranking):
    run_cli("tsc_goda.augment", "--dataset", pressure_log, "--profile", "test", "--samples", "300", "--top-n", "2",
            "--goal-ranking", ranking, "--quiet", "--out", tmp_path / "a", check=True)
    meta = json.loads((tmp_path / "a" / "metadata.json").read_text())
    assert meta["goals"]["ranking"] == ranking and meta["settings"]["goal_ranking"] == ranking
    pairs = meta["goals"]["selected_pairs"]
    assert all(len(p) == 2 for p in pairs) and len(pairs) == (8 if ranking == "within" else 2)
    if ranking == "within":
        assert sorted({p[1] for p in pairs}) == [0, 1, 2, 3]  # two per intersection
    model = torch.load(tmp_path / "a" / "model.pt", weights_only=True)
    assert model["config"]["goal_ranking"] == ranking
    assert model["config"]["denoiser"]["goal_inputs"] == (2 if ranking == "relative" else 1)
    q = json.loads((tmp_path / "a" / "quality.json").read_text())["goda"]["per_intersection"]
    assert sum(v["synthetic_share"] for v in q.values()) == pytest.approx(1.0)
    assert sum(v["real_share"] for v in q.values()) == pytest.approx(1.0)
    # a relative model samples again from its own file with its own ranking
    run_cli("tsc_goda.augment", "--dataset", pressure_log, "--from-model", tmp_path / "a" / "model.pt", "--samples",
            "50", "--top-n", "2", "--quiet", "--no-quality", "--out", tmp_path / "b", check=True)


JINAN_TLS = [f"intersection_{i}_{j}" for i in range(1, 5) for j in range(1, 4)]


def _action_log(folder, n_ep=4, T=30, seed=0):
    """jinan_1's 12 intersections, two phases: phase A serves the pressure (the next pressure is about 1), phase B
    does not (about 6); r = -|pressure(s')|, the phase one-hot of s' the action, actions uniformly random."""
    rng = np.random.default_rng(seed)
    n_int = len(JINAN_TLS)
    rows = n_ep * n_int * T
    ep = np.repeat(np.arange(n_ep), n_int * T).astype(np.int32)
    inter = np.tile(np.repeat(np.arange(n_int), T), n_ep).astype(np.int16)
    t = np.tile(np.arange(T), n_ep * n_int).astype(np.int32)
    act = rng.integers(0, 2, rows)
    obs = np.concatenate([np.eye(2, dtype=np.float32)[rng.integers(0, 2, rows)],
                          (3 + rng.standard_normal((rows, 1))).astype(np.float32),
                          rng.poisson(3, (rows, 1)).astype(np.float32)], 1)
    nxt = obs.copy()
    nxt[:, :2] = np.eye(2, dtype=np.float32)[act]
    nxt[:, 2] = np.where(act == 0, 1.0, 6.0) + 0.3 * rng.standard_normal(rows)
    return _save_pressure_log(folder, obs, act, -np.abs(nxt[:, 2]), nxt, ep, inter, t, running_high=40.0,
                              intersections=JINAN_TLS, scenario={"name": "jinan_1"})


@pytest.fixture(scope="module")
def action_log(tmp_path_factory):
    return _action_log(tmp_path_factory.mktemp("alog"))


def test_counterfactual_context_joins_each_neighbours_state_at_the_same_episode_and_step(action_log):
    from behavior_policies.advanced_colight import neighbour_graph
    from tsc_goda.diffusion.dynamics import NEIGHBOURS, Context, log_network

    d, meta = data.load(action_log)
    ctx = Context.fit(d, meta, 2, log_network(meta))
    index, _ = neighbour_graph(log_network(meta), JINAN_TLS, NEIGHBOURS, metric="road")
    assert ctx.dim == 4 + 2 + 12 + 2 * (NEIGHBOURS - 1)
    rows = np.array([5, 777, 1400])
    got = ctx._neighbour_features(d, rows).reshape(len(rows), NEIGHBOURS - 1, 2)
    for r, g in zip(rows, got, strict=True):
        for slot, j in enumerate(index[d["intersection_ids"][r], 1:]):
            same = np.flatnonzero((d["episode_ids"] == d["episode_ids"][r]) & (d["timesteps"] == d["timesteps"][r])
                                  & (d["intersection_ids"] == j))
            assert len(same) == 1 and g[slot] == pytest.approx([d["observations"][same[0], 2],
                                                                d["observations"][same[0], 3]])
    cond = ctx.rows(d, rows, np.array([1, 0, 1]))
    assert cond[:, 4:6].tolist() == [[0, 1], [1, 0], [0, 1]]  # the action asked for, not the logged one


def test_counterfactual_model_learns_what_each_phase_does_and_writes_every_phase_at_logged_states(action_log,
                                                                                                  tmp_path):
    from tsc_goda.diffusion.dynamics import DynamicsDiffusion, draw_next_states

    out = tmp_path / "cf"
    run_cli("tsc_goda.augment", "--dataset", action_log, "--method", "counterfactual", "--profile", "test",
            "--steps", "2000", "--samples", "400", "--agreement", "100", "--no-quality", "--quiet", "--out", out,
            check=True)
    real, meta = data.load(action_log)
    syn, smeta = data.load(out / "dataset.npz")
    src = np.load(out / "sources.npz", allow_pickle=False)
    assert smeta["settings"]["method"] == "counterfactual" and len(syn["actions"]) == 400
    assert syn["is_synthetic"].all() and sorted(set(syn["actions"].tolist())) == [0, 1]
    # each state drawn once per phase, at rows of the log, with the log's own state
    assert np.array_equal(syn["observations"], real["observations"][src["source_rows"]])
    assert (np.bincount(src["source_rows"], minlength=len(real["actions"]))[src["source_rows"]] == 2).all()
    assert (syn["next_observations"][:, :2].argmax(1) == syn["actions"]).all()  # the phase shown is the action
    assert syn["rewards"] == pytest.approx(-np.abs(syn["next_observations"][:, 2]), abs=1e-5)  # r := r_hat(s')
    # the model learned what each phase does: serving (A) leaves ~1 vehicle of pressure, not serving (B) ~6
    model, _ = DynamicsDiffusion.load(out / "model.pt")
    idx = np.arange(0, len(real["actions"]), 7)
    arrays = {a: draw_next_states(model, real, idx, np.full(len(idx), a), meta["observation_spec"],
                                  {"form": "neg_abs_sum", "features": ["efficient_pressure_NT"]}, seed=0,
                                  num_steps=16)[0] for a in (0, 1)}
    assert np.median(arrays[0]["next_observations"][:, 2]) == pytest.approx(1.0, abs=0.8)
    assert np.median(arrays[1]["next_observations"][:, 2]) == pytest.approx(6.0, abs=0.8)
    assert (arrays[0]["rewards"] > arrays[1]["rewards"]).mean() > 0.9


@pytest.mark.parametrize("extra, message", [
    (["--method", "counterfactual", "--goal-scale", "2"], "--goal-scale does not apply to --method counterfactual"),
    (["--method", "counterfactual", "--validity", "none"], "--validity does not apply to --method counterfactual"),
    (["--method", "goda", "--agreement", "1"], "--agreement applies to --method counterfactual"),
])
def test_counterfactual_options_are_scoped(action_log, tmp_path, extra, message):
    res = run_cli("tsc_goda.augment", "--dataset", action_log, *extra, "--profile", "test", "--out", tmp_path / "x")
    assert res.returncode == 2 and message in res.stderr


def test_counterfactual_samples_only_the_phases_a_tls_has():
    from tsc_goda.diffusion.dynamics import available_phases

    # a: a program of 2 green phases; b: a partial TLS whose 2nd phase is missing (its state still shows a
    # permissive right turn, g); c: nothing said
    meta = {"intersections": ["a", "b", "c"],
            "tls_phases": {"a": {"states": ["GGrr", "rrGG"]},
                           "b": {"states": ["Grrr", "rrrg", "rrgG"], "available": [True, False, True]}}}
    assert available_phases(meta, 3).tolist() == [[True, True, False], [True, False, True], [True, True, True]]


def test_counterfactual_draws_states_until_the_supported_pairs_asked_for():
    """Under support "log" a state of a fixed-time log is asked about one switch, not about every phase: the states
    drawn for --samples pairs at the phase count hold an eighth of them, so more are drawn until they hold enough (or
    the log runs out); a log holding every switch keeps the states it drew."""
    from tsc_goda.diffusion import dynamics

    spec = [{"name": "phase_A", "group": "phase"}, {"name": "phase_B", "group": "phase"}, {"name": "q"}]
    shown = np.arange(40) % 2
    obs = np.c_[np.eye(2)[shown], np.arange(40.0)].astype(np.float32)
    one_switch = {"observations": obs, "actions": 1 - shown, "intersection_ids": np.zeros(40, int)}
    available = np.ones((1, 2), bool)
    pairs = dynamics.supported_pairs(one_switch, spec, available, 2, "log")
    assert pairs.tolist() == [1] * 40 and dynamics.supported_pairs(one_switch, spec, available, 2, "all").sum() == 80
    idx = np.sort(np.random.default_rng(0).choice(40, 10, replace=False))  # 20 pairs wanted at 2 phases a state
    filled = dynamics.fill_states(idx, pairs, 20, seed=0)
    assert len(filled) == 20 and set(idx) <= set(filled) and len(set(filled)) == 20
    assert pairs[filled].sum() == 20
    assert len(dynamics.fill_states(idx, pairs, 500, seed=0)) == 40  # the log runs out: every state
    both = dict(one_switch, actions=np.r_[1 - shown[:20], shown[20:]])  # every switch seen: states kept as drawn
    assert dynamics.fill_states(idx, dynamics.supported_pairs(both, spec, available, 2, "log"), 20, 0) is idx


def test_counterfactual_asks_only_for_switches_the_log_holds(monkeypatch):
    """A fixed-time log without exploration shows each phase followed by one action only: asked about every phase,
    the model would extrapolate to switches it never saw; with support "log" those pairs are not asked."""
    from types import SimpleNamespace

    from tsc_goda.diffusion import dynamics

    spec = [{"name": "phase_A", "group": "phase"}, {"name": "phase_B", "group": "phase"}, {"name": "q"}]
    obs = np.array([[1, 0, 3.0], [1, 0, 4.0], [0, 1, 5.0], [0, 1, 6.0]], np.float32)
    d = {"observations": obs, "actions": np.array([1, 1, 1, 1]), "intersection_ids": np.zeros(4, int)}
    shown, seen = dynamics.observed_switches(d, spec, 2)
    assert shown.tolist() == [0, 0, 1, 1] and seen.tolist() == [[False, True], [False, True]]

    def fake_draw(model, data, rows, acts, *args, **kw):
        return {"rewards": np.zeros(len(rows)), "actions": acts, "rows": rows}, {}

    monkeypatch.setattr(dynamics, "draw_next_states", fake_draw)
    model = SimpleNamespace(context=SimpleNamespace(n_actions=2))
    available = np.ones((1, 2), bool)
    out, _, report = dynamics.counterfactuals(model, d, np.arange(4), available, spec, {}, 0, 4, 1.0)
    assert out["actions"].tolist() == [1, 1, 1, 1] and report["pairs_outside_support"] == 4
    everything, _, report = dynamics.counterfactuals(model, d, np.arange(4), available, spec, {}, 0, 4, 1.0,
                                                     support="all")
    assert sorted(everything["actions"].tolist()) == [0, 0, 0, 0, 1, 1, 1, 1] and report["pairs_outside_support"] == 0
