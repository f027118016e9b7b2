import numpy as np
import pytest
import torch

from tsc_goda.diffusion.denoiser import DenoiserConfig, build_denoiser
from tsc_goda.diffusion.edm import (
    EDMConfig,
    heun_sampler,
    karras_sigmas,
    loss_weight,
    per_sample_noise,
    preconditioning,
)
from tsc_goda.diffusion.goals import goal_pool, sample_goals, scale_goals
from tsc_goda.diffusion.model import ModelConfig, TransitionDiffusion
from tsc_goda.diffusion.transitions import TransitionCodec, make_valid
from tsc_goda.errors import UsageError


def test_preconditioning_identities():
    sd = 0.5
    sigma = torch.logspace(-3, 2, 50, dtype=torch.float64)
    c_skip, c_out, c_in, c_noise = preconditioning(sigma, sd)
    torch.testing.assert_close(c_in**2 * (sigma**2 + sd**2), torch.ones_like(sigma))
    # the network's training target (x - c_skip (x + n)) / c_out has unit variance
    target_var = ((1 - c_skip) ** 2 * sd**2 + c_skip**2 * sigma**2) / c_out**2
    torch.testing.assert_close(target_var, torch.ones_like(sigma))
    torch.testing.assert_close(loss_weight(sigma, sd), 1 / c_out**2)
    torch.testing.assert_close(c_noise, sigma.log() / 4)
    assert c_skip[0] > 0.999 and c_skip[-1] < 1e-4  # D ~ identity at low noise, ~ network at high noise


def test_karras_schedule():
    cfg = EDMConfig()
    s = karras_sigmas(cfg, 128)
    assert len(s) == 129 and s[-1] == 0
    assert s[0] == pytest.approx(80.0) and s[-2] == pytest.approx(0.002)
    assert torch.all(s[:-1] > s[1:])


def _gmm_denoiser(means, stds, weights):
    means, stds, w = (torch.tensor(v, dtype=torch.float64) for v in (means, stds, weights))

    def d(x, sigma, cond):
        x = x.double()
        s2 = float(sigma.reshape(-1)[0]) ** 2
        var = stds**2 + s2  # [K]
        diff = x[:, None, :] - means[None]  # [B, K, D]
        logp = torch.log(w) - 0.5 * (diff**2).sum(-1) / var - 0.5 * x.shape[1] * torch.log(var)
        r = torch.softmax(logp, dim=1)
        post = means[None] + (stds**2 / var)[None, :, None] * diff
        return (r[..., None] * post).sum(1)

    return d


def _as_network(d, sigma_data):
    """The analytic D as the network F that `denoise()` preconditions: F(c_in x; c_noise) = (D(x) - c_skip x) / c_out,
    with sigma recovered from c_noise = ln(sigma) / 4 and x from c_in x. A swapped c_in, c_skip or c_out in
    `denoise()` no longer gives back D."""

    def net(x_in, c_noise, cond):
        sigma = torch.exp(4 * c_noise.double())
        c_skip, c_out, c_in, _ = preconditioning(sigma, sigma_data)
        x = x_in.double() / c_in[:, None]
        return ((d(x, sigma[:1], cond) - c_skip[:, None] * x) / c_out[:, None]).float()

    return net


def test_sampler_matches_a_gaussian_mixture():
    means, stds, weights = [[-2.0, 0.0], [2.0, 1.0]], [0.5, 0.3], [0.3, 0.7]
    n = 4000
    noise = per_sample_noise(0, range(n), (2,), 64)
    cfg = EDMConfig(sigma_data=1.5)  # != 1, so that the preconditioning is exercised in full
    net = _as_network(_gmm_denoiser(means, stds, weights), cfg.sigma_data)
    x = heun_sampler(net, noise, None, cfg, 64).double()  # through denoise(): D = c_skip x + c_out F(c_in x)
    right = x[:, 0] > 0
    assert right.double().mean().item() == pytest.approx(0.7, abs=0.03)
    expect_mean = 0.3 * np.array(means[0]) + 0.7 * np.array(means[1])
    np.testing.assert_allclose(x.mean(0).numpy(), expect_mean, atol=0.08)
    np.testing.assert_allclose(x[right].std(0).numpy(), [0.3, 0.3], atol=0.04)
    np.testing.assert_allclose(x[~right].std(0).numpy(), [0.5, 0.5], atol=0.05)
    np.testing.assert_allclose(x[right].mean(0).numpy(), means[1], atol=0.04)


def test_training_loss_is_the_weighted_denoising_error():
    """training_loss = mean of lambda(sigma) (D(x + n; sigma) - x)^2 with ln sigma ~ N(P_mean, P_std^2): checked
    against a hand computation with the same draws and a network whose D is known (F = 0: D = c_skip (x + n))."""
    from tsc_goda.diffusion.edm import training_loss

    cfg = EDMConfig(sigma_data=0.7)
    x = torch.randn(512, 3, generator=torch.Generator().manual_seed(1))
    loss = training_loss(lambda xi, cn, c: torch.zeros_like(xi), x, None, cfg, torch.Generator().manual_seed(5))
    g = torch.Generator().manual_seed(5)
    sigma = (torch.randn(512, generator=g) * cfg.p_std + cfg.p_mean).exp()
    n = torch.randn(x.shape, generator=g) * sigma[:, None]
    c_skip = cfg.sigma_data**2 / (sigma**2 + cfg.sigma_data**2)
    lam = (sigma**2 + cfg.sigma_data**2) / (sigma * cfg.sigma_data) ** 2
    expect = (lam[:, None] * (c_skip[:, None] * (x + n) - x) ** 2).mean()
    torch.testing.assert_close(loss, expect)
    # and the ideal denoiser of a point mass at 0 has (near) zero loss, far below F = 0
    at_zero = torch.zeros(512, 3)
    ideal = _as_network(lambda xx, s, c: torch.zeros_like(xx), cfg.sigma_data)
    assert training_loss(ideal, at_zero, None, cfg, torch.Generator().manual_seed(5)).item() < 1e-8


def test_train_then_sample_recovers_a_two_dimensional_distribution():
    """End to end on a known 2-D distribution: two well-separated Gaussians, 25 % / 75 %."""
    from tsc_goda.diffusion.edm import training_loss

    torch.manual_seed(0)
    g = torch.Generator().manual_seed(0)
    n = 4096
    left = torch.rand(n, generator=g) < 0.25
    data = torch.where(left[:, None], torch.tensor([-1.5, 0.0]), torch.tensor([1.5, 0.5]))
    data = data + 0.2 * torch.randn(n, 2, generator=g)
    cfg = EDMConfig(sigma_data=float(data.std()))
    net = build_denoiser(DenoiserConfig(data_dim=2, width=128, n_blocks=2, emb_dim=32, conditioning="none",
                                        architecture="residual_mlp"))
    opt = torch.optim.Adam(net.parameters(), lr=2e-3)
    for _ in range(1500):
        idx = torch.randint(0, n, (256,), generator=g)
        loss = training_loss(net, data[idx], None, cfg, g)
        opt.zero_grad()
        loss.backward()
        opt.step()
    net.eval()
    x = heun_sampler(net, per_sample_noise(1, range(2000), (2,), 32), None, cfg, 32)
    is_left = x[:, 0] < 0
    assert is_left.float().mean().item() == pytest.approx(0.25, abs=0.06)
    assert x[is_left].mean(0).tolist() == pytest.approx([-1.5, 0.0], abs=0.15)
    assert x[~is_left].mean(0).tolist() == pytest.approx([1.5, 0.5], abs=0.15)
    assert x[~is_left].std(0).tolist() == pytest.approx([0.2, 0.2], abs=0.1)


def _toy_model(method="goda", conditioning="agc"):
    codec = TransitionCodec(3, 2, np.zeros(9), np.ones(9))
    cfg = ModelConfig(method, DenoiserConfig(data_dim=9, width=32, n_blocks=2, emb_dim=16,
                                             conditioning=conditioning), EDMConfig(num_steps=8))
    return TransitionDiffusion(cfg, codec, seed=0)


def test_the_trainers_step_is_adam_then_the_ema_whichever_kernel_runs_it():
    """TrainConfig.fused_adam: the fused Adam kernel and the per-parameter loop take the same steps (to float
    rounding) from the same start and batches, and the EMA after each step is ema + (1 - decay) (net - ema), checked
    against the weights the step left."""
    from tsc_goda.diffusion.model import TrainConfig

    rtg, ts = np.linspace(-5, 0, 64).astype(np.float32), np.arange(64)
    runs = {}
    for fused in (True, False):
        m = _toy_model()
        tcfg = TrainConfig(steps=30, batch_size=64, lr=1e-2, ema_decay=0.9, fused_adam=fused)
        opt, sched = m.optimiser(tcfg)
        assert opt.defaults["fused"] is (True if fused else None)
        x = torch.randn(64, m.codec.dim, generator=torch.Generator().manual_seed(1))
        gen = torch.Generator().manual_seed(2)
        for _ in range(30):
            ema_before = [p.detach().clone() for p in m.ema.parameters()]
            m.train_step(x, m.goal(rtg, ts), opt, sched, tcfg, gen)
            for e, e0, p in zip(m.ema.parameters(), ema_before, m.net.parameters(), strict=True):
                torch.testing.assert_close(e, e0 + 0.1 * (p.detach() - e0), rtol=1e-6, atol=1e-7)
        runs[fused] = [p.detach() for p in m.net.parameters()]
    moved = max((a - b).abs().max().item() for a, b in zip(runs[True], _toy_model().net.parameters(), strict=True))
    assert moved > 1e-2  # 30 steps at lr 1e-2 moved the weights ...
    for a, b in zip(runs[True], runs[False], strict=True):  # ... the same way with either kernel
        torch.testing.assert_close(a, b, rtol=1e-4, atol=1e-5)


def test_bf16_precision_runs_the_denoisers_products_in_bf16_and_keeps_the_training_float32():
    """TrainConfig.precision bf16: inside the step the network's linear layers compute in bfloat16, while the
    weights, Adam's state and the EMA stay float32, and the steps follow fp32's to bf16's rounding; fp32 computes in
    float32."""
    from tsc_goda.diffusion.model import TrainConfig

    rtg, ts = np.linspace(-5, 0, 64).astype(np.float32), np.arange(64)
    x = torch.randn(64, _toy_model().codec.dim, generator=torch.Generator().manual_seed(1))
    runs = {}
    for precision, dtype in (("bf16", torch.bfloat16), ("fp32", torch.float32)):
        m = _toy_model()
        seen = set()
        hooks = [mod.register_forward_hook(lambda _m, _i, out, seen=seen: seen.add(out.dtype))
                 for mod in m.net.modules() if isinstance(mod, torch.nn.Linear)]
        tcfg = TrainConfig(steps=30, batch_size=64, lr=1e-2, ema_decay=0.9, precision=precision)
        opt, sched = m.optimiser(tcfg)
        gen = torch.Generator().manual_seed(2)
        losses = [m.train_step(x, m.goal(rtg, ts), opt, sched, tcfg, gen) for _ in range(30)]
        for h in hooks:
            h.remove()
        assert seen == {dtype}, precision
        assert all(v.dtype == torch.float32 for v in losses)
        assert all(p.dtype == torch.float32 for p in [*m.net.parameters(), *m.ema.parameters()])
        assert all(v.dtype == torch.float32 for st in opt.state.values() for v in st.values() if v.is_floating_point())
        runs[precision] = torch.cat([p.detach().flatten() for p in m.net.parameters()])
    start = torch.cat([p.detach().flatten() for p in _toy_model().net.parameters()])
    moved, apart = (runs["fp32"] - start).norm(), (runs["bf16"] - runs["fp32"]).norm()
    assert moved > 0.1 and 0 < apart < 0.2 * moved, (moved, apart)


def test_generated_set_does_not_depend_on_batch_size():
    m = _toy_model()
    rtg = np.linspace(-5, 0, 50).astype(np.float32)
    t = np.arange(50)
    a = m.sample(50, rtg, t, seed=3, num_steps=8, batch_size=7, quiet=True)
    b = m.sample(50, rtg, t, seed=3, num_steps=8, batch_size=64, quiet=True)
    np.testing.assert_array_equal(a, b)
    c = m.sample(50, rtg, t, seed=4, num_steps=8, batch_size=64, quiet=True)
    assert not np.allclose(a, c)


@pytest.mark.parametrize("switch", [
    {}, {"conditioning": "adaln"}, {"conditioning": "in_context"}, {"conditioning": "none"},
    {"gated_skip": False}, {"gated_residual": False}, {"skip_gate": False}, {"residual_gate": False},
    {"architecture": "residual_mlp"},
])
def test_ablation_switches_change_the_network(switch):
    torch.manual_seed(0)
    base = build_denoiser(DenoiserConfig(data_dim=6, width=32, n_blocks=4, emb_dim=16))
    net = build_denoiser(DenoiserConfig(data_dim=6, width=32, n_blocks=4, emb_dim=16, **switch))
    names = {(n, tuple(p.shape)) for n, p in net.named_parameters()}
    base_names = {(n, tuple(p.shape)) for n, p in base.named_parameters()}
    assert (names == base_names) == (switch == {})
    with torch.no_grad():
        for p in net.parameters():  # non-zero output layer so that the conditioning shows
            p.add_(0.1 * torch.randn_like(p))
    x, c_noise = torch.randn(5, 6), torch.zeros(5)
    g1 = {"rtg": torch.zeros(5), "timestep": torch.zeros(5, dtype=torch.long)}
    g2 = {"rtg": torch.full((5,), 3.0), "timestep": torch.full((5,), 100, dtype=torch.long)}
    y1, y2 = net(x, c_noise, g1), net(x, c_noise, g2)
    assert y1.shape == x.shape
    goal_free = switch.get("conditioning") == "none" or switch.get("architecture") == "residual_mlp"
    assert torch.allclose(y1, y2) == goal_free


def _trajectories():
    # 3 episodes x 2 intersections x 4 steps; trajectory return = -(k+1) * 4 for k = 0..5
    rows = []
    k = 0
    for e in range(3):
        for i in range(2):
            for t in range(4):
                rows.append((e, i, t, -(k + 1.0)))
            k += 1
    e, i, t, r = (np.array(c) for c in zip(*rows, strict=True))
    from tsc_goda.data import returns_to_go

    d = {"episode_ids": e.astype(np.int32), "intersection_ids": i.astype(np.int16), "timesteps": t.astype(np.int32),
         "rewards": r.astype(np.float32)}
    d["returns_to_go"] = returns_to_go(d["rewards"], d["episode_ids"], d["intersection_ids"], d["timesteps"])
    return d


def test_return_prior_takes_the_best_trajectories():
    d = _trajectories()
    rtg, t, info = goal_pool(d, "return", 2)
    assert info["selected_returns"] == [-4.0, -8.0] and len(rtg) == 8
    assert set(rtg.tolist()) == {-4.0, -3.0, -2.0, -1.0, -8.0, -6.0, -4.0, -2.0}
    _, _, info = goal_pool(d, "return", 0.5)  # fraction of 6 trajectories
    assert info["top_n"] == 3


def test_rtg_prior_and_random():
    d = _trajectories()
    rtg, t, info = goal_pool(d, "rtg", 1)
    assert sorted(zip(t.tolist(), rtg.tolist(), strict=True)) == [(0, -4.0), (1, -3.0), (2, -2.0), (3, -1.0)]
    rtg, t, info = goal_pool(d, "random", 1)
    assert len(rtg) == len(d["rewards"])


def test_goal_scaling_rule():
    np.testing.assert_allclose(scale_goals(np.array([10.0, -10.0, 0.0]), 1.25), [12.5, -8.0, 0.0])
    with pytest.raises(UsageError, match="goal-scale"):
        scale_goals(np.array([1.0]), 0.0)
    g, t, _ = sample_goals(_trajectories(), 100, "return", 1, 2.0, seed=0)
    assert set(np.round(g, 3).tolist()) <= {-2.0, -1.5, -1.0, -0.5}


def test_goal_selection_bad_inputs():
    d = _trajectories()
    with pytest.raises(UsageError, match="larger than the number of trajectories"):
        goal_pool(d, "return", 7)
    single = {k: v[:4] for k, v in d.items()}
    with pytest.raises(UsageError, match="several trajectories"):
        goal_pool(single, "return", 1)


def test_projection_onto_the_observation_spec():
    spec = [dict(name="phase_0", kind="onehot", group="phase", low=0, high=1),
            dict(name="phase_1", kind="onehot", group="phase", low=0, high=1),
            dict(name="q", kind="count", low=0, high=10), dict(name="p", kind="signed", low=-5, high=5)]
    decoded = {"observations": np.array([[0.9, 0.2, 3.4, 1.0], [0.1, 0.8, -3.0, 9.0]], np.float32),
               "next_observations": np.array([[0.1, 0.9, 2.0, 0.0], [0.0, 1.0, 1.2, 0.0]], np.float32),
               "action_scores": np.array([[0.0, 1.0], [0.0, 1.0]], np.float32),
               "actions": np.array([1, 1]), "rewards": np.array([-1.0, 2.0], np.float32)}
    out, rep = make_valid(decoded, spec, "project", reward_max=0.0)
    np.testing.assert_array_equal(out["observations"], [[1, 0, 3, 1], [0, 1, 0, 5]])
    assert out["rewards"].tolist() == [-1.0, 0.0]
    assert rep["needed_projection"] == 0.5 and rep["kept"] == 2
    out, rep = make_valid(decoded, spec, "filter", reward_max=0.0)
    assert rep["kept"] == 1 and out["observations"].shape == (1, 4)


def _two_intersections():
    """Intersection 0 is busy (reward -10 per step), intersection 1 quiet (-1 per step); 4 episodes; in episode 2
    intersection 0 is controlled better (-8 per step), in episode 3 intersection 1 slightly better (-0.9)."""
    rows = []
    for ep in range(4):
        for i, base in ((0, -10.0), (1, -1.0)):
            r = base
            if (ep, i) == (2, 0):
                r = -8.0
            if (ep, i) == (3, 1):
                r = -0.9
            rows += [(ep, i, t, r) for t in range(10)]
    ep, inter, t, r = (np.array(c) for c in zip(*rows, strict=True))
    d = {"episode_ids": ep.astype(np.int32), "intersection_ids": inter.astype(np.int16),
         "timesteps": t.astype(np.int32), "rewards": r.astype(np.float32)}
    from tsc_goda.data import returns_to_go

    d["returns_to_go"] = returns_to_go(d["rewards"], d["episode_ids"], d["intersection_ids"], d["timesteps"])
    return d


def test_goal_rankings_on_a_log_with_known_answers():
    d = _two_intersections()
    # global: the quiet intersection's trajectories win, whatever the control was
    _, _, g = goal_pool(d, "return", 1, "global")
    assert g["selected_pairs"] == [[3, 1]]
    # within: each intersection's own best episode
    _, _, w = goal_pool(d, "return", 1, "within")
    assert sorted(w["selected_pairs"]) == [[2, 0], [3, 1]]
    # relative: the better-controlled busy hour stands out most against its own intersection's mean (+15 vs +0.75)
    rel, _, r = goal_pool(d, "return", 1, "relative")
    assert r["selected_pairs"] == [[2, 0]]
    assert r["selected_relative_returns"][0] == pytest.approx(-80 - (-95.0))
    assert rel[0] == pytest.approx(15.0)  # the relative RTG at t = 0 is the relative return


def test_within_ranking_draws_goals_per_intersection_share():
    d = _two_intersections()
    rtg, t, info = sample_goals(d, 4000, "return", 1, 1.2, seed=0, ranking="within")
    assert info["goal_intersections"][0] == pytest.approx(2000, abs=150)  # equal shares of the log
    assert set(np.round(rtg / 1.0, 3)) <= set(np.round(d["returns_to_go"] / 1.2, 3))  # scaled negative goals


def test_relative_goals_scale_only_the_relative_part_and_carry_the_baseline():
    from tsc_goda.diffusion.goals import rtg_baseline

    d = _two_intersections()
    b = rtg_baseline(d)
    row = np.flatnonzero((d["intersection_ids"] == 0) & (d["timesteps"] == 0))[0]
    assert b[row] == pytest.approx(-95.0)  # mean of -100, -100, -80, -100
    rtg, t, info = sample_goals(d, 500, "return", 1, 1.2, seed=0, ranking="relative")
    assert (info["baseline"] <= -9.0).all()  # goals stay on the busy intersection's demand level
    np.testing.assert_allclose(rtg[t == 0], 15.0 * 1.2, rtol=1e-5)  # positive relative part x lambda


@pytest.mark.parametrize("transform", ["hurdle", "sqrt", "log1p", "none"])
def test_count_transforms_round_trip_and_hurdle_never_goes_below_zero(transform):
    rng = np.random.default_rng(0)
    n = 500
    counts = np.where(rng.random((n, 2)) < 0.7, 0, rng.poisson(3, (n, 2)) + 1).astype(np.float32)
    obs = np.concatenate([rng.standard_normal((n, 1)).astype(np.float32), counts], 1)
    d = {"observations": obs, "next_observations": np.roll(obs, 1, 0), "actions": rng.integers(0, 2, n),
         "rewards": -counts.sum(1)}
    mask = np.array([False, True, True])
    codec = TransitionCodec.fit(d, 2, transform, mask)
    assert codec.dim == 2 * 3 + 2 + 1 + (4 if transform == "hurdle" else 0)
    back = codec.decode(codec.encode(d))
    np.testing.assert_allclose(back["observations"], obs, atol=1e-4)
    again = TransitionCodec.from_state(codec.state())
    assert again.dim == codec.dim and again.transform == transform
    # whatever the model generates, a hurdle count is >= 0 (zero when its indicator is negative)
    noise = codec.decode(rng.standard_normal((2000, codec.dim)).astype(np.float32) * 2)
    if transform == "hurdle":
        assert (noise["observations"][:, 1:] >= 0).all() and (noise["observations"][:, 1:] == 0).mean() > 0.2
    elif transform == "none":
        assert (noise["observations"][:, 1:] < -0.5).mean() > 0.1
