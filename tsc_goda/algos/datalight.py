"""DataLight-style learner — after Zhang & Deng, "Data Might be Enough: Bridge Real-World Traffic Signal Control
Using Offline Reinforcement Learning" (2023), re-implemented from the paper's description (no code copied).

On the `datalight` observation (per movement lane and 50-m segment: count, velocity saturation, unsaturation):
multi-head self-attention with positional encoding over a lane's 4 segments -> lane embedding; the same over the
lanes of each phase -> phase embedding (plus a learned flag for the current phase); self-attention across phases;
dueling head
Q(s, p) = V(s) + A(s, p) - mean_p' A(s, p'). Trained like CQL (double-DQN TD + alpha * conservative term):

L = E_D[(Q(s,a) - y)^2] + alpha * E_s~D[ logsumexp_a Q(s,a) - Q(s,a_data) ]

The conservative term is computed per sample and averaged, and it is non-zero (the public code's regulariser was
always zero and its CQL term summed over the batch).
"""

from __future__ import annotations

import sys

import torch
import torch.nn.functional as F
from torch import nn

from tsc_goda.algos.common import Normalise
from tsc_goda.algos.cql import CQL
from tsc_goda.env.network import MOVEMENTS
from tsc_goda.errors import UsageError


def datalight_structure(feature_names: list[str], phase_names: list[str], tls_phases: dict | None = None) -> dict:
    """Indices of the phase one-hot, of each movement's segment features, and each phase's movements.

    A movement-set phase serves the movements it names, the same at every TLS. A network's own program phases serve
    other movements at each TLS: where the observation says which (`serves_{phase}_{movement}`, the datalight
    observation under program phases), `serve_idx` holds those features' indices and each phase pools all 12 lanes,
    masked per sample to the ones it serves; a log without them (collected before they existed) falls back to the
    movements phase k serves at any of its TLSs (`tls_phases` of the log's metadata), each list cycled to the
    longest one's length (the phase attention pools a fixed number of lane tokens)."""
    pos = {n: i for i, n in enumerate(feature_names)}
    try:
        phase_idx = [pos[f"phase_{p}"] for p in phase_names]
        seg_idx = [[[pos[f"{k}_{m}_seg{s}"] for k in ("count", "saturation", "unsaturation")] for s in range(4)]
                   for m in MOVEMENTS]
    except KeyError as exc:
        raise UsageError(f"the datalight learner needs the 'datalight' observation (missing feature {exc}); "
                         "collect with --observation datalight") from exc
    if all(f"serves_{p}_{m}" in pos for p in phase_names for m in MOVEMENTS):
        return {"phase_idx": phase_idx, "seg_idx": seg_idx,
                "phase_movements": [list(range(len(MOVEMENTS))) for _ in phase_names],
                "serve_idx": [[pos[f"serves_{p}_{m}"] for m in MOVEMENTS] for p in phase_names]}
    if tls_phases and not all(set(p.split("+")) <= set(MOVEMENTS) for p in phase_names):
        served = [sorted({MOVEMENTS.index(m) for t in tls_phases.values() if k < len(t["movements"])
                          for m in t["movements"][k]}) for k in range(len(phase_names))]
        served = [mv or list(range(len(MOVEMENTS))) for mv in served]  # a slot no TLS has: all lanes
        width = max(map(len, served))  # the lane attention takes as many tokens per phase: cycle the shorter ones
        phase_movements = [[mv[i % len(mv)] for i in range(width)] for mv in served]
    else:
        phase_movements = [[MOVEMENTS.index(m) for m in p.split("+")] for p in phase_names]
    return {"phase_idx": phase_idx, "seg_idx": seg_idx, "phase_movements": phase_movements}


def sinusoidal_positions(n: int, dim: int) -> torch.Tensor:
    """Fixed sinusoidal positional encoding [n, dim] (Vaswani et al. 2017)."""
    pos = torch.arange(n, dtype=torch.float32)[:, None]
    i = torch.arange(0, dim, 2, dtype=torch.float32)
    angle = pos / torch.pow(10_000.0, i / dim)
    pe = torch.zeros(n, dim)
    pe[:, 0::2] = torch.sin(angle)
    pe[:, 1::2] = torch.cos(angle[:, : dim // 2])
    return pe


def short_attention(q: torch.Tensor, k: torch.Tensor, v: torch.Tensor, keep: torch.Tensor | None = None):
    """softmax(q kᵀ / √e) v over [..., T, e] (`keep` broadcast to [..., T, T]: the keys each query may see), written
    with broadcasts and sums instead of matrix products. Compiled (`DataLight.compile`), it becomes one fused loop
    over all sequences, where the flash kernel pays per sequence: DataLight's sequences hold 2 to 12 tokens, and a
    step runs ~16 000 of them per head (benchmarks/bench_learners.py). The same function to float rounding."""
    s = (q.unsqueeze(-2) * k.unsqueeze(-3)).sum(-1) * q.shape[-1] ** -0.5
    if keep is not None:
        s = s.masked_fill(~keep, float("-inf"))
    return (s.softmax(-1).unsqueeze(-1) * v.unsqueeze(-3)).sum(-2)


class SelfAttention(nn.MultiheadAttention):
    """`nn.MultiheadAttention` over batch-first tokens attending to themselves (`self_attend(x)`), its output only.

    In training mode the forward is torch's own (`F.multi_head_attention_forward` for self-attention without masks or
    dropout: the packed in-projection, `scaled_dot_product_attention`, the out-projection) op for op, except how q, k
    and v are cut from the packed projection: as strided views split by `unbind`, where torch copies the projection
    into a contiguous [3, T, N, E] tensor and takes three index selections (whose backward allocates a zero tensor
    of the whole projection for each and sums the three). The floats are the same, forward and backward
    (tests/test_learners.py, against nn.MultiheadAttention to the bit); the copies and zero-fills were a large part
    of DataLight's step over 3 072 four-token sequences per batch (benchmarks/bench_learners.py). In evaluation mode,
    where torch may take its fused fast path, it is `nn.MultiheadAttention` itself. The parameters, their
    initialisation and the state-dict keys are nn.MultiheadAttention's, so policies saved before load unchanged."""

    def _fast(self, x: torch.Tensor) -> bool:
        return self.training and not self.dropout and self._qkv_same_embed_dim and self.bias_k is None \
            and not self.add_zero_attn and self.batch_first and x.dim() == 3

    def self_attend(self, x: torch.Tensor) -> torch.Tensor:  # [N, T, E] -> [N, T, E]
        if not self._fast(x):
            return self(x, x, x, need_weights=False)[0]
        n, t, e = x.shape
        h = self.num_heads
        proj = F.linear(x.transpose(1, 0), self.in_proj_weight, self.in_proj_bias)  # [T, N, 3E]
        q, k, v = (y.permute(1, 2, 0, 3) for y in proj.view(t, n, 3, h, e // h).unbind(2))
        out = short_attention(q, k, v) if torch.compiler.is_compiling() else \
            F.scaled_dot_product_attention(q, k, v, None, 0.0, False)
        out = F.linear(out.permute(2, 0, 1, 3).reshape(n * t, e), self.out_proj.weight, self.out_proj.bias)
        return out.view(t, n, e).transpose(1, 0)

    def self_attend_masked(self, x: torch.Tensor, keep: torch.Tensor) -> torch.Tensor:
        """x [N, T, E] attending to itself under each of P key masks `keep` [N, P, T] (True: the token may be
        attended to; at least one per mask) -> [N, P, T, E]: one projection of the tokens serves every mask."""
        n, t, e = x.shape
        p = keep.shape[1]
        if not self._fast(x):
            out = self(*(x.unsqueeze(1).expand(n, p, t, e).reshape(n * p, t, e),) * 3, need_weights=False,
                       key_padding_mask=~keep.reshape(n * p, t))[0]
            return out.view(n, p, t, e)
        h = self.num_heads
        proj = F.linear(x, self.in_proj_weight, self.in_proj_bias)  # [N, T, 3E]
        q, k, v = (y.transpose(1, 2).unsqueeze(1) for y in proj.view(n, t, 3, h, e // h).unbind(2))  # [N,1,h,T,e]
        mask = keep[:, :, None, None, :]  # [N, P, 1, 1, T]
        if torch.compiler.is_compiling():
            out = short_attention(q, k, v, mask)
        else:
            q, k, v = (y.expand(n, p, h, t, e // h) for y in (q, k, v))
            out = F.scaled_dot_product_attention(q, k, v, mask, 0.0, False)
        out = F.linear(out.permute(0, 1, 3, 2, 4).reshape(n, p, t, e), self.out_proj.weight, self.out_proj.bias)
        return out


class SelfAttentionPool(nn.Module):
    """Tokens + positional encoding -> multi-head self-attention (residual, LayerNorm) -> mean over the tokens."""

    def __init__(self, dim: int, heads: int, n_tokens: int):
        super().__init__()
        self.register_buffer("pos", sinusoidal_positions(n_tokens, dim))
        self.attn = SelfAttention(dim, num_heads=heads, batch_first=True)
        self.norm = nn.LayerNorm(dim)

    def forward(self, h: torch.Tensor) -> torch.Tensor:  # [..., T, d] -> [..., d]
        lead = h.shape[:-2]
        x = (h + self.pos).reshape(-1, *h.shape[-2:])
        return self.norm(x + self.attn.self_attend(x)).mean(1).reshape(*lead, h.shape[-1])

    def pool_masked(self, h: torch.Tensor, keep: torch.Tensor) -> torch.Tensor:  # [N, T, d], [N, P, T] -> [N, P, d]
        """One pooling of the tokens per mask `keep` (True: the token takes part; at least one per mask): only those
        tokens attend, are attended to and are averaged."""
        x = h + self.pos
        y = self.norm(x.unsqueeze(1) + self.attn.self_attend_masked(x, keep)) * keep.unsqueeze(-1)
        return y.sum(2) / keep.sum(2, keepdim=True)


class DataLightNet(nn.Module):
    """Segment tokens of each lane (count, saturation, unsaturation) -> self-attention with positional encoding over
    the 4 segments -> lane embedding; the lanes of each phase -> self-attention with positional encoding -> phase
    embedding (+ a learned flag for the current phase); self-attention across phases; dueling head. With `serve_idx`
    (program phases), a phase's lanes are the 12 lanes masked to those the sample's TLS serves in it (a phase the
    TLS lacks: all 12; its action is masked when acting)."""

    def __init__(self, obs_dim, n_actions, dim, mean, std, structure, heads: int = 4):
        super().__init__()
        if dim % heads:
            raise UsageError(f"--attention-dim {dim} must be a multiple of --attention-heads {heads}")
        self.norm = Normalise(mean, std)
        self.register_buffer("phase_idx", torch.tensor(structure["phase_idx"]))
        self.register_buffer("seg_idx", torch.tensor(structure["seg_idx"]))  # [12, 4, 3]
        self.register_buffer("phase_movements", torch.tensor(structure["phase_movements"]))  # [P, 2]
        serve = structure.get("serve_idx")
        self.register_buffer("serve_idx", None if serve is None else torch.tensor(serve))  # [P, 12] or None
        self.seg_embed = nn.Linear(3, dim)
        self.seg_attn = SelfAttentionPool(dim, heads, self.seg_idx.shape[1])
        self.lane_attn = SelfAttentionPool(dim, heads, self.phase_movements.shape[1])
        self.current = nn.Parameter(torch.zeros(dim))
        self.across = SelfAttention(dim, num_heads=heads, batch_first=True)
        self.ln = nn.LayerNorm(dim)
        self.advantage = nn.Sequential(nn.Linear(dim, dim), nn.ReLU(), nn.Linear(dim, 1))
        self.value = nn.Sequential(nn.Linear(dim, dim), nn.ReLU(), nn.Linear(dim, 1))

    def forward(self, obs):
        x = self.norm(obs)
        segs = x[:, self.seg_idx]  # [B, 12, 4, 3]
        lanes = self.seg_attn(torch.relu(self.seg_embed(segs)))  # [B, 12, d]
        if self.serve_idx is None:
            phases = self.lane_attn(lanes[:, self.phase_movements])  # [B, P, d]
        else:
            keep = obs[:, self.serve_idx] > 0.5  # [B, P, 12] raw 0/1
            keep = keep | ~keep.any(-1, keepdim=True)
            phases = self.lane_attn.pool_masked(lanes, keep)
        cur = obs[:, self.phase_idx].unsqueeze(-1)  # raw one-hot
        phases = phases + cur * self.current
        phases = self.ln(phases + self.across.self_attend(phases))
        adv = self.advantage(phases).squeeze(-1)  # [B, P]
        val = self.value(phases.mean(1))  # [B, 1]
        return val + adv - adv.mean(1, keepdim=True)


COMPILE_MIN_STEPS = 2000
"""`--compile auto` compiles DataLight's training forwards from this many steps on: the compiled step took 0.4-0.5
of the eager one (benchmarks/bench_learners.py, one thread), and a first compilation ~2 min on 2 cores with an empty
inductor cache (seconds once cached), so below ~1 500 steps it does not pay back."""


class DataLight(CQL):
    name = "datalight"

    def compile(self) -> None:
        """Run the training forwards through torch.compile (inductor; the attention as `short_attention`). The policy
        saved is the plain module. If compiling fails on the first update (no C++ compiler, say), that update and
        the rest run eagerly, with one warning."""
        self.q_step = torch.compile(self.q, dynamic=False)
        self.q_target_step = torch.compile(self.q_target, dynamic=False)
        self._first_compiled = True

    def update(self, b) -> dict:
        if not getattr(self, "_first_compiled", False):
            return super().update(b)
        self._first_compiled = False
        try:
            return super().update(b)
        except Exception as exc:  # noqa: BLE001 - inductor raises many kinds; the eager update re-raises real errors
            print(f"warning: torch.compile failed ({type(exc).__name__}: {str(exc).splitlines()[0][:200]}); "
                  "DataLight trains eagerly", file=sys.stderr, flush=True)
            self.q_step, self.q_target_step = self.q, self.q_target
            self.opt.zero_grad()
            return super().update(b)

    @staticmethod
    def acting_net(obs_dim, n_actions, cfg, obs_mean, obs_std, structure=None):
        if structure is None:
            raise UsageError("the datalight learner needs the dataset's observation feature names")
        return DataLightNet(obs_dim, n_actions, cfg.attention_dim, obs_mean, obs_std, structure,
                            cfg.attention_heads)
