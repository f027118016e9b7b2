"""Discrete BCQ — Fujimoto, Conti, Ghavamzadeh & Pineau, "Benchmarking Batch Deep Reinforcement Learning
Algorithms", 2019 (discrete version of Fujimoto, Meger & Precup, ICML 2019):

allowed(s) = { a : pi_b(a|s) / max_a' pi_b(a'|s) >= tau }                       (tau = 0.3)
y = r + gamma (1 - term) Q_target(s', argmax_{a' in allowed(s')} Q(s', a'))
L = Huber(Q(s,a) - y) + NLL(pi_b(a_data|s)) + lambda * mean(logits^2)
Acting: argmax over allowed(s) of Q(s, .). Disallowed actions are masked with -inf.
"""

from __future__ import annotations

import copy

import torch
import torch.nn.functional as F
from torch import nn

from tsc_goda.algos.common import LearnerConfig, Normalise, mlp, polyak


def bcq_mask(logits: torch.Tensor, threshold: float) -> torch.Tensor:
    """True where pi_b(a|s) / max pi_b >= threshold (computed in log space)."""
    logp = F.log_softmax(logits, dim=1)
    return (logp - logp.max(dim=1, keepdim=True).values) >= torch.log(torch.tensor(threshold))


def masked_q(q: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    return q.masked_fill(~mask, float("-inf"))


def bcq_target(rewards, next_q, next_logits, next_q_target, terminations, gamma: float, threshold: float):
    """y = r + gamma (1 - term) Q_target(s', argmax over allowed(s') of Q(s', .)): the mask decides a*."""
    a_star = masked_q(next_q, bcq_mask(next_logits, threshold)).argmax(1, keepdim=True)
    return rewards + gamma * (1 - terminations) * next_q_target.gather(1, a_star).squeeze(1)


class BCQNet(nn.Module):
    """Q head and imitation head on a shared input normaliser; forward() gives the masked Q used for acting."""

    def __init__(self, obs_dim, n_actions, hidden, mean, std, threshold):
        super().__init__()
        self.norm = Normalise(mean, std)
        self.q = mlp(obs_dim, n_actions, hidden)
        self.imitation = mlp(obs_dim, n_actions, hidden)
        self.threshold = threshold

    def heads(self, obs):
        x = self.norm(obs)
        return self.q(x), self.imitation(x)

    def forward(self, obs):
        q, logits = self.heads(obs)
        return masked_q(q, bcq_mask(logits, self.threshold))


class BCQ:
    name = "bcq"

    def __init__(self, obs_dim: int, n_actions: int, cfg: LearnerConfig, obs_mean, obs_std, structure=None):
        self.cfg = cfg
        self.net = self.acting_net(obs_dim, n_actions, cfg, obs_mean, obs_std)
        self.target = copy.deepcopy(self.net).requires_grad_(False)
        self.opt = torch.optim.Adam(self.net.parameters(), lr=cfg.lr)

    @staticmethod
    def acting_net(obs_dim, n_actions, cfg, obs_mean, obs_std, structure=None):
        return BCQNet(obs_dim, n_actions, cfg.hidden, obs_mean, obs_std, cfg.bcq_threshold)

    def acting(self):
        return self.net

    def update(self, b) -> dict:
        q, logits = self.net.heads(b.obs)
        with torch.no_grad():
            next_q, next_logits = self.net.heads(b.next_obs)
            target_q, _ = self.target.heads(b.next_obs)
            y = bcq_target(b.rewards, next_q, next_logits, target_q, b.terminations, self.cfg.gamma,
                           self.cfg.bcq_threshold)
        q_data = q.gather(1, b.actions.unsqueeze(1)).squeeze(1)
        td = F.smooth_l1_loss(q_data, y)
        nll = F.cross_entropy(logits, b.actions)
        loss = td + nll + self.cfg.bcq_logit_penalty * logits.pow(2).mean()
        self.opt.zero_grad()
        loss.backward()
        torch.nn.utils.clip_grad_norm_(self.net.parameters(), 10.0)
        self.opt.step()
        polyak(self.target, self.net, self.cfg.target_tau)
        return {"loss": loss.item(), "td_loss": td.item(), "imitation_nll": nll.item(), "q_mean": q_data.mean().item()}

    def state(self) -> dict:
        return {"net": self.net.state_dict(), "target": self.target.state_dict(), "opt": self.opt.state_dict()}

    def load(self, s: dict) -> None:
        self.net.load_state_dict(s["net"])
        self.target.load_state_dict(s["target"])
        self.opt.load_state_dict(s["opt"])
