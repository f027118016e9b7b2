"""Seeds in one process (issue "Throughput", lever 3): K seeds of CQL trained as one batched model vs one seed.

The batched trainer stacks the K seeds' weights (torch.func.stack_module_state) and runs every step of all seeds
as one vmapped forward/backward: each seed keeps its own initialisation (torch.manual_seed(seed), as
`tsc_goda.train` does), its own batch order (its own generator), its own gradient clipping (per-seed norm) and
Adam (element-wise, so one Adam over the stacked tensors is K independent ones) and its own Polyak target. It
first checks that the result is the separate runs' (largest weight difference after --check-steps steps), then
times, side by side in this one process and on one thread (the grid's thread budget per task):

  one seed, K seeds one after another (K x), and K seeds batched.

Prints `seeds3_vs_seed1_train=` (batched K seeds' wall / one seed's wall; the issue's target is <= 1.5) and the
equality check. The check runs 50 steps by default: the seeds agree to ~3e-8 until a double-DQN argmax over two
Q values closer than float noise breaks the other way (first seen for seed 1 at step 68, then Adam amplifies it), as
any reordering of float sums would make happen sooner or later.
Usage: `python benchmarks/bench_seeds.py [--seeds 3] [--steps 500] [--threads 1]`.
"""

from __future__ import annotations

import argparse
import copy
import time

import torch
import torch.nn.functional as F
from torch.func import functional_call, grad, stack_module_state, vmap

from tsc_goda.algos.common import LearnerConfig, ReplayData, td_target
from tsc_goda.algos.cql import CQL


def fake_log(n: int = 25920, obs_dim: int = 32, n_actions: int = 8, seed: int = 0) -> dict:
    """A log of the jinan_1 amp view's shape (counts, 8 phases); the cost does not depend on the values."""
    g = torch.Generator().manual_seed(seed)
    obs = torch.poisson(torch.full((n, obs_dim), 3.0), generator=g)
    return {"observations": obs.numpy(), "actions": torch.randint(0, n_actions, (n,), generator=g).numpy(),
            "rewards": (-torch.rand(n, generator=g) * 10).numpy(),
            "next_observations": torch.poisson(torch.full((n, obs_dim), 3.0), generator=g).numpy(),
            "terminations": torch.zeros(n, dtype=torch.bool).numpy()}


def separate(replay: ReplayData, seed: int, steps: int, cfg: LearnerConfig, n_actions: int) -> CQL:
    torch.manual_seed(seed)
    learner = CQL(replay.obs.shape[1], n_actions, cfg, replay.obs_mean, replay.obs_std)
    gen = torch.Generator().manual_seed(seed)
    for _ in range(steps):
        learner.update(replay.sample(cfg.batch_size, gen))
    return learner


class BatchedCQL:
    """K CQL learners as one vmapped model; update() is CQL.update for every seed at once."""

    def __init__(self, replay: ReplayData, seeds: list[int], cfg: LearnerConfig, n_actions: int):
        self.cfg, self.replay = cfg, replay
        learners = []
        for s in seeds:
            torch.manual_seed(s)
            learners.append(CQL(replay.obs.shape[1], n_actions, cfg, replay.obs_mean, replay.obs_std))
        self.params, self.buffers = stack_module_state([lr.q for lr in learners])
        self.target, _ = stack_module_state([lr.q_target for lr in learners])
        self.target = {k: v.detach() for k, v in self.target.items()}
        self.base = copy.deepcopy(learners[0].q).to("meta")
        self.opt = torch.optim.Adam(list(self.params.values()), lr=cfg.lr)
        self.gens = [torch.Generator().manual_seed(s) for s in seeds]

        def loss(p, tp, b, obs, act, rew, nobs, term):
            q_all = functional_call(self.base, (p, b), (obs,))
            q_data = q_all.gather(1, act.unsqueeze(1)).squeeze(1)
            next_online = functional_call(self.base, (p, b), (nobs,)).detach()
            next_target = functional_call(self.base, (tp, b), (nobs,))
            y = td_target(rew, next_online, next_target, term, cfg.gamma).detach()
            cql = (torch.logsumexp(q_all, dim=1) - q_data).mean()
            return F.mse_loss(q_data, y) + cfg.alpha * cql

        self.grads = vmap(grad(loss))

    def update(self) -> None:
        bs = [self.replay.sample(self.cfg.batch_size, g) for g in self.gens]
        stack = [torch.stack([getattr(b, k) for b in bs]) for k in ("obs", "actions", "rewards", "next_obs",
                                                                     "terminations")]
        grads = self.grads(self.params, self.target, self.buffers, *stack)
        norms = torch.stack([g.flatten(1).pow(2).sum(1) for g in grads.values()]).sum(0).sqrt()
        coef = (10.0 / (norms + 1e-6)).clamp(max=1.0)  # clip_grad_norm_(.., 10) per seed
        for k, p in self.params.items():
            p.grad = grads[k] * coef.view(-1, *([1] * (p.dim() - 1)))
        self.opt.step()
        with torch.no_grad():
            for k, tp in self.target.items():
                tp.lerp_(self.params[k], self.cfg.target_tau)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seeds", type=int, default=3)
    p.add_argument("--steps", type=int, default=500, help="timed steps")
    p.add_argument("--check-steps", type=int, default=50, help="steps of the equality check")
    p.add_argument("--threads", type=int, default=1)
    args = p.parse_args()
    torch.set_num_threads(args.threads)
    cfg, n_actions = LearnerConfig(), 8
    replay = ReplayData([fake_log()])
    seeds = list(range(args.seeds))

    batched = BatchedCQL(replay, seeds, cfg, n_actions)
    for _ in range(args.check_steps):
        batched.update()
    diff = 0.0
    for i, s in enumerate(seeds):
        ref = separate(replay, s, args.check_steps, cfg, n_actions).q.state_dict()
        for k, v in batched.params.items():
            diff = max(diff, float((v[i].detach() - ref[k]).abs().max()))
    print(f"equality check: {args.seeds} batched seeds vs separate runs after {args.check_steps} steps, largest "
          f"weight difference {diff:.2e}")

    def timed(fn) -> float:
        t0 = time.perf_counter()
        fn()
        return time.perf_counter() - t0

    one = timed(lambda: separate(replay, 0, args.steps, cfg, n_actions))
    seq = timed(lambda: [separate(replay, s, args.steps, cfg, n_actions) for s in seeds])
    b = BatchedCQL(replay, seeds, cfg, n_actions)
    bat = timed(lambda: [b.update() for _ in range(args.steps)])
    print(f"CQL, batch {cfg.batch_size}, hidden {cfg.hidden}, {args.steps} steps, {args.threads} thread(s): one seed "
          f"{one:.2f} s, {args.seeds} seeds one after another {seq:.2f} s, {args.seeds} seeds batched {bat:.2f} s")
    print(f"seeds{args.seeds}_vs_seed1_train={bat / one:.3f}")
    print(f"seeds{args.seeds}_sequential_vs_seed1_train={seq / one:.3f}")
    print(f"weight_difference_vs_separate={diff:.2e}")


if __name__ == "__main__":
    main()
