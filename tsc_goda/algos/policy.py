"""Policy files: `policy.pt` holds only tensors and plain config (loaded with `torch.load(..., weights_only=True)`),
enough to rebuild the acting network without the training code's state."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from tsc_goda.algos.common import LearnerConfig
from tsc_goda.errors import UsageError

POLICY_FORMAT = 2  # 2: DataLight with self-attention (0.2); format 1 files are from 0.1


def policy_payload(algo: str, cfg: LearnerConfig, obs_dim: int, n_actions: int, structure, net, spec_meta: dict):
    from dataclasses import asdict

    return {"format": POLICY_FORMAT, "algo": algo, "config": asdict(cfg), "obs_dim": obs_dim, "n_actions": n_actions,
            "structure": structure, "state_dict": {k: v.cpu() for k, v in net.state_dict().items()}, **spec_meta}


class LearnedPolicy:
    """Greedy controller over a learned Q network (same protocol as the behaviour controllers)."""

    def __init__(self, payload: dict, path: str = ""):
        from tsc_goda.algos import ALGOS

        self.payload, self.path = payload, path
        self.name = f"policy:{payload['algo']}"
        cls = ALGOS[payload["algo"]]
        cfg = LearnerConfig(**payload["config"])
        d = payload["obs_dim"]
        self.net = cls.acting_net(d, payload["n_actions"], cfg, torch.zeros(d), torch.ones(d), payload["structure"])
        self.net.load_state_dict(payload["state_dict"])
        self.net.eval()

    def reset(self, agents, n_phases, seed=None):
        pass

    @torch.no_grad()
    def greedy(self, obs: np.ndarray) -> np.ndarray:
        return self.net(torch.as_tensor(obs, dtype=torch.float32)).argmax(1).numpy()

    @torch.no_grad()
    def act(self, observations: dict, infos: dict) -> dict:
        agents = list(observations)
        q = self.net(torch.as_tensor(np.stack([observations[a] for a in agents]), dtype=torch.float32))
        masks = [(infos.get(a) or {}).get("action_mask") for a in agents]
        if any(m is not None for m in masks):  # phases that do not exist at a partial TLS are never chosen
            allowed = torch.as_tensor(np.stack([np.ones(q.shape[1], bool) if m is None else np.asarray(m, bool)
                                                for m in masks]))
            q = q.masked_fill(~allowed, float("-inf"))
        return {a: int(x) for a, x in zip(agents, q.argmax(1).tolist(), strict=True)}

    def params(self):
        return {"policy": self.path, "algo": self.payload["algo"]}


def read_policy(path: str | Path) -> dict:
    from tsc_goda.data import safe_torch_load

    path = Path(path)
    payload = safe_torch_load(path, "policy file")
    if not isinstance(payload, dict) or "format" not in payload or "algo" not in payload:
        raise UsageError(f"'{path}' is not a tsc_goda policy file")
    if payload["format"] != POLICY_FORMAT:
        raise UsageError(f"policy file '{path}' has format {payload['format']} (tsc_goda 0.1); this version reads "
                         f"format {POLICY_FORMAT}: train it again with `python -m tsc_goda.train`")
    return payload


def load_policy(path: str | Path, env=None) -> LearnedPolicy:
    """Load a policy; with `env`, refuse it when its observation spec does not match the env's."""
    payload = read_policy(path)
    if env is not None:
        feats = [f["name"] for f in env.observation_spec()]
        if feats != payload["observation_features"] or env.phase_names != payload["action_phases"]:
            raise UsageError(
                f"policy '{path}' was trained on observation '{payload['observation']}' with "
                f"{len(payload['observation_features'])} features and phases {payload['action_phases']}; "
                f"the environment gives observation '{env.observation_name}' with {len(feats)} features and phases "
                f"{env.phase_names}: evaluate with the observation and phase set the policy was trained on"
                + ("; the datalight observation of program phases now also says what each phase serves "
                   "(serves_* features): train the policy again on a log collected since"
                   if any(f.startswith("serves_") for f in feats) and
                   not any(f.startswith("serves_") for f in payload["observation_features"]) else ""))
    return LearnedPolicy(payload, str(path))
