"""Shared pieces of the offline learners: the stacked multi-intersection batch, networks, targets, configs.

All learners share one network across intersections (every intersection's transitions stacked, as in the TSC
literature) and bootstrap through truncations: a time limit is not a terminal state, so targets use
(1 - terminations), never (1 - truncations).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch
from torch import nn


@dataclass
class LearnerConfig:
    gamma: float = 0.95
    """discount factor"""
    lr: float = 3e-4
    batch_size: int = 256
    hidden: int = 256
    """MLP width (Q network, imitation head)"""
    target_tau: float = 0.005
    """Polyak rate of the target network"""
    alpha: float = 1.0
    """CQL / DataLight conservative weight"""
    bcq_threshold: float = 0.3
    """BCQ: actions with pi_b(a|s) / max_a pi_b >= threshold are allowed"""
    bcq_logit_penalty: float = 0.01
    """BCQ: weight of the imitation logits' L2 penalty"""
    attention_dim: int = 32
    """DataLight: embedding size of segments, lanes and phases"""
    attention_heads: int = 4
    """DataLight: heads of each self-attention"""
    reward_scale: float = 1.0
    """rewards are multiplied by this in every update (the policy is unchanged by it; the Q scale, and so the weight
    of the conservative term against the TD term, is)"""


def to_device(learner, device) -> None:
    """Move a learner's networks to `device` in place (its optimiser keeps the same parameters)."""
    for net in vars(learner).values():
        if isinstance(net, nn.Module):
            net.to(device)


class Batch:
    """Tensors of one minibatch."""

    def __init__(self, obs, actions, rewards, next_obs, terminations):
        self.obs, self.actions, self.rewards = obs, actions, rewards
        self.next_obs, self.terminations = next_obs, terminations


class ReplayData:
    """Union of datasets with optional sampling weight for synthetic rows."""

    def __init__(self, parts: list[dict], synthetic_weight: float | None = None, device: str = "cpu",
                 reward_scale: float = 1.0):
        cat = {k: np.concatenate([p[k] for p in parts]) for k in ("observations", "actions", "rewards",
                                                                    "next_observations", "terminations")}
        synth = np.concatenate([p.get("is_synthetic", np.zeros(len(p["actions"]), bool)) for p in parts])
        self.n = len(cat["actions"])
        self.device = torch.device(device)
        self.obs = torch.from_numpy(cat["observations"]).to(self.device)
        self.actions = torch.from_numpy(cat["actions"]).to(self.device)
        self.rewards = torch.from_numpy(cat["rewards"] * np.float32(reward_scale)).to(self.device)
        self.next_obs = torch.from_numpy(cat["next_observations"]).to(self.device)
        self.terminations = torch.from_numpy(cat["terminations"].astype(np.float32)).to(self.device)
        self.n_synthetic = int(synth.sum())
        self.probs = None
        if synthetic_weight is not None and 0 < self.n_synthetic < self.n:
            n_real = self.n - self.n_synthetic
            w = np.where(synth, synthetic_weight / self.n_synthetic, (1 - synthetic_weight) / n_real)
            self.probs = torch.from_numpy(w / w.sum())
        self.obs_mean = self.obs.mean(0)
        # floor of 1 (one vehicle, the natural unit of every count feature): a feature that is constant, or nearly,
        # in training must not be multiplied by 1e3 when it moves at evaluation
        self.obs_std = self.obs.std(0).clamp(min=1.0)

    def sample(self, batch_size: int, generator: torch.Generator) -> Batch:
        if self.probs is None:
            idx = torch.randint(0, self.n, (batch_size,), generator=generator)
        else:
            idx = torch.multinomial(self.probs, batch_size, replacement=True, generator=generator)
        idx = idx.to(self.device)
        return Batch(self.obs[idx], self.actions[idx], self.rewards[idx], self.next_obs[idx], self.terminations[idx])


class Normalise(nn.Module):
    """Fixed input standardisation, stored with the policy."""

    def __init__(self, mean: torch.Tensor, std: torch.Tensor):
        super().__init__()
        self.register_buffer("mean", mean.clone())
        self.register_buffer("std", std.clone())

    def forward(self, x):
        return (x - self.mean) / self.std


def mlp(inp: int, out: int, hidden: int, layers: int = 2) -> nn.Sequential:
    mods, d = [], inp
    for _ in range(layers):
        mods += [nn.Linear(d, hidden), nn.ReLU()]
        d = hidden
    mods.append(nn.Linear(d, out))
    return nn.Sequential(*mods)


class QNetwork(nn.Module):
    def __init__(self, obs_dim: int, n_actions: int, hidden: int, mean: torch.Tensor, std: torch.Tensor):
        super().__init__()
        self.norm = Normalise(mean, std)
        self.body = mlp(obs_dim, n_actions, hidden)

    def forward(self, obs):
        return self.body(self.norm(obs))


def td_target(rewards, next_q_online, next_q_target, terminations, gamma):
    """Double-DQN target y = r + gamma (1 - term) Q_target(s', argmax_a Q_online(s', a))."""
    a_star = next_q_online.argmax(dim=1, keepdim=True)
    return rewards + gamma * (1.0 - terminations) * next_q_target.gather(1, a_star).squeeze(1)


def polyak(target: nn.Module, online: nn.Module, tau: float) -> None:
    with torch.no_grad():
        for pt, p in zip(target.parameters(), online.parameters(), strict=True):
            pt.lerp_(p, tau)


def conservative_penalty(q_all: torch.Tensor, actions: torch.Tensor) -> torch.Tensor:
    """CQL(H) for discrete actions: mean over samples of logsumexp_a Q(s, a) - Q(s, a_data)."""
    q_data = q_all.gather(1, actions.unsqueeze(1)).squeeze(1)
    return (torch.logsumexp(q_all, dim=1) - q_data).mean()
