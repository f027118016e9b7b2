"""Denoiser networks F(x; c_noise, goal).

`AGCDenoiser` — GODA's adaptive gated conditioning (Huang, Wu & Boulet, TMLR 2025, Sec. 4.4):
- conditioning vector = noise-level embedding (random Fourier features of c_noise) + goal embedding, where the goal
  embedding is concat(Linear(RTG), sinusoidal(timestep));
- gated residual MLP blocks: adaLN (LayerNorm with scale gamma and shift beta regressed from the conditioning,
  DiT-style), an MLP with SiLU, and the condition-adaptive gated residual x_out = (1 - nu) F(x) + nu x,
  nu = sigmoid(MLP(cond)) per dimension;
- U-Net-like adaptive gated long skip connections between shallow and deep blocks:
  x_out = (1 - omega) x_skip + omega x, omega = sigmoid(MLP(cond)).
Ablation switches (`conditioning`, `gated_skip`, `gated_residual`, `skip_gate`, `residual_gate`) follow the
paper's ablations; see `DenoiserConfig`.

`ResidualMLPDenoiser` — SynthER's unconditional residual MLP (Lu et al., NeurIPS 2023): the noise embedding is
concatenated to the input, then residual MLP blocks. Two configurations (`--synther-config`):
- `published`: SynthER's own — width 2048, 6 blocks x + Linear(ReLU(x)), no LayerNorm, noise embedding 128 from
  random Fourier features, batch 1024, 100 K steps, 128 Heun steps;
- `matched`: width, depth and embedding matched to GODA's denoiser (pre-LayerNorm blocks with a two-layer SiLU MLP),
  so that the goal conditioning is the only difference.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch
import torch.nn.functional as F
from torch import nn

CONDITIONINGS = ("agc", "adaln", "in_context", "none")


@dataclass
class DenoiserConfig:
    data_dim: int
    width: int = 512
    """MLP width"""
    n_blocks: int = 4
    """gated residual MLP blocks (even: half shallow, half deep for the long skips)"""
    emb_dim: int = 128
    """noise and goal embedding size"""
    conditioning: str = "agc"
    """agc (adaLN + gates + gated long skips), adaln (adaLN only), in_context (condition appended to the input),
    none (no goal: noise level only)"""
    gated_skip: bool = True
    """use the long skip connections (--no-gated-skip removes them)"""
    skip_gate: bool = True
    """gate the long skips (--skip-without-gate: fixed omega = 1/2)"""
    gated_residual: bool = True
    """use the residual connection in each block (--no-gated-residual removes it)"""
    residual_gate: bool = True
    """gate the residual (--residual-without-gate: plain x + F(x))"""
    max_timestep: int = 10_000
    """period scale of the sinusoidal timestep embedding"""
    architecture: str = "agc"
    """agc or residual_mlp (SynthER)"""
    activation: str = "silu"
    """residual_mlp: silu (matched) or relu (SynthER published)"""
    layer_norm: bool = True
    """residual_mlp: pre-LayerNorm in each block and before the output (matched) or none (published)"""
    goal_inputs: int = 1
    """goal scalars fed to the RTG projection: 1 (RTG) or 2 (relative RTG and its baseline, `relative` ranking)"""
    block_linears: int = 2
    """residual_mlp: linear layers per block: 2 (matched: Linear-act-Linear) or 1 (published: x + Linear(act(x)))"""

    def __post_init__(self):
        check_emb_dim(self.emb_dim)


def check_emb_dim(emb_dim: int) -> None:
    """The noise and goal embeddings are half cosines, half sines (and the goal's half RTG, half timestep)."""
    if emb_dim < 2 or emb_dim % 2:
        raise ValueError(f"the embedding size must be even and at least 2 (half Fourier cosines, half sines): "
                         f"got {emb_dim}")


def sinusoidal(t: torch.Tensor, dim: int, max_period: float) -> torch.Tensor:
    half = dim // 2
    freqs = torch.exp(-math.log(max_period) * torch.arange(half, device=t.device, dtype=torch.float32) / half)
    args = t.float().reshape(-1, 1) * freqs
    return torch.cat([args.cos(), args.sin()], dim=-1)


class FourierFeatures(nn.Module):
    """Random Fourier features of the noise level (fixed random frequencies)."""

    def __init__(self, dim: int, scale: float = 16.0):
        super().__init__()
        self.register_buffer("freqs", torch.randn(dim // 2) * scale)

    def forward(self, c_noise: torch.Tensor) -> torch.Tensor:
        f = 2 * math.pi * c_noise.reshape(-1, 1) * self.freqs
        return torch.cat([f.cos(), f.sin()], dim=-1)


class NoiseEmbedding(nn.Module):
    def __init__(self, emb_dim: int):
        super().__init__()
        self.fourier = FourierFeatures(emb_dim)
        self.mlp = nn.Sequential(nn.Linear(emb_dim, emb_dim), nn.SiLU(), nn.Linear(emb_dim, emb_dim))

    def forward(self, c_noise):
        return self.mlp(self.fourier(c_noise))


class GoalEmbedding(nn.Module):
    """concat(Linear(RTG) -> emb/2, sinusoidal(timestep) -> emb/2)."""

    def __init__(self, emb_dim: int, max_timestep: int, goal_inputs: int = 1):
        super().__init__()
        self.goal_inputs = goal_inputs
        self.rtg = nn.Linear(goal_inputs, emb_dim // 2)
        self.t_dim = emb_dim - emb_dim // 2
        self.max_timestep = max_timestep
        self.out = nn.Sequential(nn.SiLU(), nn.Linear(emb_dim, emb_dim))

    def forward(self, rtg: torch.Tensor, timestep: torch.Tensor) -> torch.Tensor:
        e = torch.cat([self.rtg(rtg.reshape(-1, self.goal_inputs).float()),
                       sinusoidal(timestep, self.t_dim, self.max_timestep)], -1)
        return self.out(e)


class GatedResidualBlock(nn.Module):
    """LayerNorm (modulated by gamma, beta when adaLN is on) -> MLP -> residual, gated or not.

    The condition-dependent gamma, beta and nu are computed outside (one fused projection for all blocks)."""

    def __init__(self, width: int, adaln: bool, residual: bool, residual_gate: bool, layer_norm: bool = True,
                 act: type[nn.Module] = nn.SiLU):
        super().__init__()
        self.norm = nn.LayerNorm(width, elementwise_affine=not adaln) if layer_norm else nn.Identity()
        self.mlp = nn.Sequential(nn.Linear(width, width), act(), nn.Linear(width, width))
        self.adaln, self.residual, self.residual_gate = adaln, residual, residual and residual_gate

    def forward(self, x: torch.Tensor, gamma=None, beta=None, nu=None) -> torch.Tensor:
        h = self.norm(x)
        if self.adaln:
            h = torch.addcmul(beta, h, 1 + gamma)  # DiT adaLN: h (1 + gamma) + beta
        f = self.mlp(h)
        if not self.residual:
            return f
        if not self.residual_gate:
            return x + f
        return torch.lerp(f, x, torch.sigmoid(nu))  # (1 - nu) F(x) + nu x


class AGCDenoiser(nn.Module):
    def __init__(self, cfg: DenoiserConfig):
        super().__init__()
        if cfg.conditioning not in CONDITIONINGS:
            raise ValueError(f"unknown conditioning '{cfg.conditioning}'; valid: {', '.join(CONDITIONINGS)}")
        self.cfg = cfg
        w, e = cfg.width, cfg.emb_dim
        self.noise_emb = NoiseEmbedding(e)
        self.goal_emb = GoalEmbedding(e, cfg.max_timestep, cfg.goal_inputs) if cfg.conditioning != "none" else None
        in_context = cfg.conditioning == "in_context"
        self.use_adaln = cfg.conditioning in ("agc", "adaln", "none")
        gates = cfg.conditioning in ("agc", "none")
        self.inp = nn.Linear(cfg.data_dim + (e if in_context else 0), w)
        residual_gate = gates and cfg.gated_residual and cfg.residual_gate
        self.blocks = nn.ModuleList([
            GatedResidualBlock(w, self.use_adaln, residual=cfg.gated_residual or not gates,
                               residual_gate=residual_gate) for _ in range(cfg.n_blocks)])
        self.use_skips = gates and cfg.gated_skip
        self.gate_skips = self.use_skips and cfg.skip_gate
        half = cfg.n_blocks // 2
        # condition projections of SiLU(cond), one Linear per modulated quantity (contiguous outputs: no slicing)
        def proj(n):
            return nn.ModuleList([nn.Linear(e, w) for _ in range(n)])

        self.gamma = proj(cfg.n_blocks if self.use_adaln else 0)
        self.beta = proj(cfg.n_blocks if self.use_adaln else 0)
        self.nu = proj(cfg.n_blocks if residual_gate else 0)
        self.omega = proj(half if self.gate_skips else 0)
        for lin in [*self.gamma, *self.beta, *self.nu, *self.omega]:  # start: plain LayerNorm, gates at 1/2
            nn.init.zeros_(lin.weight)
            nn.init.zeros_(lin.bias)
        self.out_norm = nn.LayerNorm(w)
        self.out = nn.Linear(w, cfg.data_dim)
        nn.init.zeros_(self.out.weight)
        nn.init.zeros_(self.out.bias)

    def condition(self, c_noise: torch.Tensor, goal: dict | None) -> torch.Tensor:
        cond = self.noise_emb(c_noise)
        if self.goal_emb is not None:
            if goal is None:
                raise ValueError("this denoiser is goal-conditioned: pass goal={'rtg': ..., 'timestep': ...}")
            cond = cond + self.goal_emb(goal["rtg"], goal["timestep"])
        return cond

    def forward(self, x: torch.Tensor, c_noise: torch.Tensor, goal: dict | None = None) -> torch.Tensor:
        cond = self.condition(c_noise, goal)
        act = F.silu(cond)
        if self.cfg.conditioning == "in_context":
            x = torch.cat([x, cond], dim=-1)
        h = self.inp(x)
        n = len(self.blocks)
        half = n // 2
        skips = []
        for i, block in enumerate(self.blocks):
            if self.use_skips and i >= n - half:
                j = n - 1 - i  # deep block i pairs with shallow block j
                if self.gate_skips:
                    h = torch.lerp(skips[j], h, torch.sigmoid(self.omega[j](act)))  # (1 - omega) x_skip + omega x
                else:  # long skip without a gate: fixed omega = 1/2
                    h = 0.5 * (skips[j] + h)
            gamma = self.gamma[i](act) if self.use_adaln else None
            beta = self.beta[i](act) if self.use_adaln else None
            nu = self.nu[i](act) if block.residual_gate else None
            h = block(h, gamma, beta, nu)
            if self.use_skips and i < half:
                skips.append(h)
        return self.out(self.out_norm(h))


class PlainResidualBlock(nn.Module):
    """x + Linear(act(x)) (SynthER's published block, no normalisation)."""

    def __init__(self, width: int, act: type[nn.Module]):
        super().__init__()
        self.act, self.linear = act(), nn.Linear(width, width)

    def forward(self, x):
        return x + self.linear(self.act(x))


class ResidualMLPDenoiser(nn.Module):
    """SynthER's unconditional denoiser: [x, noise embedding] -> Linear -> residual MLP blocks -> Linear."""

    def __init__(self, cfg: DenoiserConfig):
        super().__init__()
        self.cfg = cfg
        w, e = cfg.width, cfg.emb_dim
        act = {"silu": nn.SiLU, "relu": nn.ReLU}[cfg.activation]
        self.noise_emb = NoiseEmbedding(e)
        self.inp = nn.Linear(cfg.data_dim + e, w)
        if cfg.block_linears == 1:
            self.blocks = nn.ModuleList([PlainResidualBlock(w, act) for _ in range(cfg.n_blocks)])
        else:
            self.blocks = nn.ModuleList([GatedResidualBlock(w, adaln=False, residual=True, residual_gate=False,
                                                            layer_norm=cfg.layer_norm, act=act)
                                         for _ in range(cfg.n_blocks)])
        self.out_norm = nn.LayerNorm(w) if cfg.layer_norm else nn.Identity()
        self.out_act = nn.Identity() if cfg.layer_norm else act()
        self.out = nn.Linear(w, cfg.data_dim)
        nn.init.zeros_(self.out.weight)
        nn.init.zeros_(self.out.bias)

    def forward(self, x, c_noise, goal=None):
        cond = self.noise_emb(c_noise)
        h = self.inp(torch.cat([x, cond], dim=-1))
        for block in self.blocks:
            h = block(h)
        return self.out(self.out_act(self.out_norm(h)))


def build_denoiser(cfg: DenoiserConfig) -> nn.Module:
    if cfg.architecture == "residual_mlp":
        return ResidualMLPDenoiser(cfg)
    return AGCDenoiser(cfg)


def count_parameters(net: nn.Module) -> int:
    return sum(p.numel() for p in net.parameters())
