"""Behaviour cloning: maximise log pi(a_data | s) — a cheap floor for the offline learners.

L(theta) = - E_(s,a)~D [ log softmax(f_theta(s))_a ]
"""

from __future__ import annotations

import torch
import torch.nn.functional as F

from tsc_goda.algos.common import LearnerConfig, QNetwork


class BC:
    name = "bc"

    def __init__(self, obs_dim: int, n_actions: int, cfg: LearnerConfig, obs_mean, obs_std, structure=None):
        self.cfg = cfg
        self.net = QNetwork(obs_dim, n_actions, cfg.hidden, obs_mean, obs_std)
        self.opt = torch.optim.Adam(self.net.parameters(), lr=cfg.lr)

    @staticmethod
    def acting_net(obs_dim, n_actions, cfg, obs_mean, obs_std, structure=None):
        return QNetwork(obs_dim, n_actions, cfg.hidden, obs_mean, obs_std)

    def acting(self):
        return self.net

    def update(self, b) -> dict:
        loss = F.cross_entropy(self.net(b.obs), b.actions)
        self.opt.zero_grad()
        loss.backward()
        self.opt.step()
        return {"loss": loss.item()}

    def state(self) -> dict:
        return {"net": self.net.state_dict(), "opt": self.opt.state_dict()}

    def load(self, s: dict) -> None:
        self.net.load_state_dict(s["net"])
        self.opt.load_state_dict(s["opt"])
