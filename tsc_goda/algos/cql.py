"""Discrete CQL — Kumar, Zhou, Tucker & Levine, "Conservative Q-Learning for Offline Reinforcement Learning",
NeurIPS 2020 (CQL(H), Eq. 4, with a double-DQN backup):

L(theta) = E_D[ (Q(s,a) - y)^2 ] + alpha * E_s~D[ logsumexp_a' Q(s,a') - Q(s, a_data) ]
y = r + gamma (1 - term) Q_target(s', argmax_a' Q(s', a'))

The conservative term is averaged per sample (not summed over the batch).
"""

from __future__ import annotations

import copy

import torch
import torch.nn.functional as F

from tsc_goda.algos.common import LearnerConfig, QNetwork, conservative_penalty, polyak, td_target


class CQL:
    name = "cql"

    def __init__(self, obs_dim: int, n_actions: int, cfg: LearnerConfig, obs_mean, obs_std, structure=None):
        self.cfg = cfg
        self.q = self.acting_net(obs_dim, n_actions, cfg, obs_mean, obs_std, structure)
        self.q_target = copy.deepcopy(self.q).requires_grad_(False)
        self.opt = torch.optim.Adam(self.q.parameters(), lr=cfg.lr)
        self.q_step, self.q_target_step = self.q, self.q_target  # what update() calls (DataLight: maybe compiled)

    @staticmethod
    def acting_net(obs_dim, n_actions, cfg, obs_mean, obs_std, structure=None):
        return QNetwork(obs_dim, n_actions, cfg.hidden, obs_mean, obs_std)

    def acting(self):
        return self.q

    def update(self, b) -> dict:
        q_all = self.q_step(b.obs)
        q_data = q_all.gather(1, b.actions.unsqueeze(1)).squeeze(1)
        with torch.no_grad():
            y = td_target(b.rewards, self.q_step(b.next_obs), self.q_target_step(b.next_obs), b.terminations,
                          self.cfg.gamma)
        td = F.mse_loss(q_data, y)
        cql = conservative_penalty(q_all, b.actions)
        loss = td + self.cfg.alpha * cql
        self.opt.zero_grad()
        loss.backward()
        torch.nn.utils.clip_grad_norm_(self.q.parameters(), 10.0)
        self.opt.step()
        polyak(self.q_target, self.q, self.cfg.target_tau)
        return {"loss": loss.item(), "td_loss": td.item(), "cql_penalty": cql.item(), "q_mean": q_data.mean().item()}

    def state(self) -> dict:
        return {"q": self.q.state_dict(), "q_target": self.q_target.state_dict(), "opt": self.opt.state_dict()}

    def load(self, s: dict) -> None:
        self.q.load_state_dict(s["q"])
        self.q_target.load_state_dict(s["q_target"])
        self.opt.load_state_dict(s["opt"])
