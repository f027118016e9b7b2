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


def test_sampler_matches_a_gaussian_mixture():
    means, stds, weights = [[-2.0, 0.0], [2.0, 1.0]], [0.5, 0.3], [0.3, 0.7]
    n = 4000
    noise = per_sample_noise(0, range(n), (2,), 64)
    x = heun_sampler(None, noise, None, EDMConfig(), 64, denoiser=_gmm_denoiser(means, stds, weights)).double()
    right = x[:, 0] > 0
    assert right.double().mean().item() == pytest.approx(0.7, abs=0.03)
    expect_mean = 0.3 * np.array(means[0]) + 0.7 * np.array(means[1])
    np.testing.assert_allclose(x.mean(0).numpy(), expect_mean, atol=0.08)
    np.testing.assert_allclose(x[right].std(0).numpy(), [0.3, 0.3], atol=0.04)
    np.testing.assert_allclose(x[~right].std(0).numpy(), [0.5, 0.5], atol=0.05)
    np.testing.assert_allclose(x[right].mean(0).numpy(), means[1], atol=0.04)


def _toy_model(method="goda", conditioning="agc"):
    codec = TransitionCodec(3, 2, np.zeros(9), np.ones(9))
    cfg = ModelConfig(method, DenoiserConfig(data_dim=9, width=32, n_blocks=2, emb_dim=16,
                                             conditioning=conditioning), EDMConfig(num_steps=8))
    return TransitionDiffusion(cfg, codec, seed=0)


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
