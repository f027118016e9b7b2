"""EDM (Karras, Aittala, Aila & Laine, "Elucidating the Design Space of Diffusion-Based Generative Models",
NeurIPS 2022), written from the paper: preconditioning (Table 1), training noise distribution and loss weighting
(Sec. 5), the sigma schedule (Eq. 5) and the stochastic Heun sampler (Algorithm 2). Shape-agnostic: x is [B, ...].
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import torch


@dataclass
class EDMConfig:
    sigma_data: float = 1.0
    """standard deviation of the (standardised) data"""
    p_mean: float = -1.2
    """mean of ln(sigma) during training"""
    p_std: float = 1.2
    """std of ln(sigma) during training"""
    sigma_min: float = 0.002
    sigma_max: float = 80.0
    rho: float = 7.0
    num_steps: int = 128
    s_churn: float = 80.0
    s_tmin: float = 0.05
    s_tmax: float = 50.0
    s_noise: float = 1.003


def preconditioning(sigma: torch.Tensor, sigma_data: float) -> tuple[torch.Tensor, ...]:
    """Table 1: c_skip = s_d^2/(s^2+s_d^2), c_out = s s_d/sqrt(s^2+s_d^2), c_in = 1/sqrt(s^2+s_d^2),
    c_noise = ln(s)/4."""
    var = sigma**2 + sigma_data**2
    c_skip = sigma_data**2 / var
    c_out = sigma * sigma_data / var.sqrt()
    c_in = 1.0 / var.sqrt()
    c_noise = sigma.log() / 4.0
    return c_skip, c_out, c_in, c_noise


def _bcast(v: torch.Tensor, x: torch.Tensor) -> torch.Tensor:
    return v.reshape(-1, *([1] * (x.ndim - 1)))


def denoise(net: Callable, x: torch.Tensor, sigma: torch.Tensor, cond, sigma_data: float) -> torch.Tensor:
    """D(x; sigma) = c_skip x + c_out F(c_in x; c_noise, cond)."""
    sigma = sigma.reshape(-1).expand(x.shape[0]) if sigma.numel() == 1 else sigma.reshape(-1)
    c_skip, c_out, c_in, c_noise = preconditioning(sigma, sigma_data)
    f = net(_bcast(c_in, x) * x, c_noise, cond)
    return _bcast(c_skip, x) * x + _bcast(c_out, x) * f


def loss_weight(sigma: torch.Tensor, sigma_data: float) -> torch.Tensor:
    """lambda(sigma) = (sigma^2 + sigma_data^2) / (sigma sigma_data)^2."""
    return (sigma**2 + sigma_data**2) / (sigma * sigma_data) ** 2


def training_loss(net: Callable, x: torch.Tensor, cond, cfg: EDMConfig, generator=None) -> torch.Tensor:
    """E_sigma,n [ lambda(sigma) || D(x + n; sigma) - x ||^2 ] with ln(sigma) ~ N(P_mean, P_std^2)."""
    rnd = torch.randn(x.shape[0], device=x.device, generator=generator)
    sigma = (rnd * cfg.p_std + cfg.p_mean).exp()
    noise = torch.randn(x.shape, device=x.device, generator=generator) * _bcast(sigma, x)
    d = denoise(net, x + noise, sigma, cond, cfg.sigma_data)
    per_elem = _bcast(loss_weight(sigma, cfg.sigma_data), x) * (d - x) ** 2
    return per_elem.mean()


def karras_sigmas(cfg: EDMConfig, num_steps: int | None = None, device=None) -> torch.Tensor:
    """Eq. 5: sigma_i = (s_max^(1/rho) + i/(N-1) (s_min^(1/rho) - s_max^(1/rho)))^rho, plus sigma_N = 0."""
    n = num_steps or cfg.num_steps
    i = torch.arange(n, dtype=torch.float64, device=device)
    inv = 1.0 / cfg.rho
    sig = (cfg.sigma_max**inv + i / max(n - 1, 1) * (cfg.sigma_min**inv - cfg.sigma_max**inv)) ** cfg.rho
    return torch.cat([sig, torch.zeros(1, dtype=torch.float64, device=device)])


def per_sample_noise(seed: int, indices: range | list[int], shape: tuple[int, ...], num_steps: int,
                     device=None) -> torch.Tensor:
    """[num_steps + 1, B, *shape] standard normals; sample j's values depend only on (seed, j), so a generated set
    is identical for any sampling batch size. Index 0 is the initial noise, index i+1 the churn noise of step i."""
    out = torch.empty((num_steps + 1, len(indices), *shape))
    g = torch.Generator()
    for b, j in enumerate(indices):
        g.manual_seed((int(seed) * 1_000_003 + int(j)) % (2**63 - 1))
        out[:, b] = torch.randn((num_steps + 1, *shape), generator=g)
    return out.to(device) if device is not None else out


@torch.no_grad()
def heun_sampler(net: Callable, noise: torch.Tensor, cond, cfg: EDMConfig, num_steps: int | None = None,
                 denoiser: Callable | None = None) -> torch.Tensor:
    """Algorithm 2 (stochastic sampler with Heun's 2nd-order correction).

    `noise` is [N + 1, B, ...] from `per_sample_noise`; `denoiser(x, sigma, cond)` overrides D (used by the tests
    with an analytic ideal denoiser)."""
    n = num_steps or cfg.num_steps
    sigmas = karras_sigmas(cfg, n, device=noise.device)
    if denoiser is None:
        def denoiser(x, s, c):
            return denoise(net, x, s, c, cfg.sigma_data)
    x = noise[0].to(torch.float64) * sigmas[0]
    gamma_max = min(cfg.s_churn / n, 2**0.5 - 1)
    for i in range(n):
        s_cur, s_next = sigmas[i], sigmas[i + 1]
        gamma = gamma_max if cfg.s_tmin <= float(s_cur) <= cfg.s_tmax else 0.0
        s_hat = s_cur * (1 + gamma)
        eps = noise[i + 1].to(torch.float64) * cfg.s_noise
        x_hat = x + (s_hat**2 - s_cur**2).clamp(min=0).sqrt() * eps
        d = (x_hat - denoiser(x_hat.float(), s_hat.float().reshape(1), cond).double()) / s_hat
        x = x_hat + (s_next - s_hat) * d
        if float(s_next) > 0:
            d2 = (x - denoiser(x.float(), s_next.float().reshape(1), cond).double()) / s_next
            x = x_hat + (s_next - s_hat) * (0.5 * d + 0.5 * d2)
    return x.float()
