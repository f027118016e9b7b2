"""`python -m tsc_goda.online`: train a learned behaviour controller online in SUMO (Advanced-CoLight, deep Q-learning).

Each iteration runs `--workers` training episodes (episode e seeded `seed + e`, epsilon-greedy with the current
network, in worker processes when --workers > 1), stores their network-level transitions (every intersection's
state, action, reward and next state at one decision step) in a replay buffer, and takes `--updates` gradient steps
on it. Every `--eval-every` episodes a greedy episode on validation seed `--eval-seed` (on each scenario given)
scores the network; the best one is written to DIR/advanced_colight.pt (tensors + plain config, loaded with
`weights_only=True`), the last one to DIR/last.pt. DIR/checkpoint.pt + replay.npz are written after every iteration,
so `--resume` continues an interrupted run exactly where it stopped. DIR/learning_curve.csv / .png hold the curve.

Hyperparameters are Advanced-XLight's for Advanced-CoLight where it states them (Zhang et al. 2022, their code's
defaults): Adam lr 1e-3, gamma 0.8, MSE loss, reward -0.25 x queue divided by NORMAL_FACTOR 20, epsilon 0.8 decayed
x0.95 per round to 0.2, replay of the last 12 000 samples, top-5 neighbours, 15-s actions with 5-s yellow.
Deviations (for a 2-core machine): Advanced-XLight refits on 3 000 replayed samples for up to 100 epochs of batch 20
(about 15 000 steps per round, early-stopped) and refreshes the target network every 5 rounds; here each episode
adds `--updates` (default 400) steps of batch 32 network samples and the target network is refreshed after each
episode's updates; the best network by validation travel time is kept (theirs: the last round's). The reward is the
queue at the end of each decision step (theirs: averaged over the step), the one every log here records.
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import platform
import time
from dataclasses import asdict
from pathlib import Path

import numpy as np

import tsc_goda
from tsc_goda import cli
from tsc_goda.errors import UsageError
from tsc_goda.rollout import worker_pool

ALGOS = ("advanced_colight",)
CURVE_COLUMNS = ("episode", "scenario", "seed", "epsilon", "average_travel_time", "delay_inclusive_travel_time",
                 "throughput", "mean_reward", "loss", "validation_travel_time", "sumo_seconds", "act_seconds",
                 "update_seconds", "wall_seconds")


def build_parser() -> argparse.ArgumentParser:
    p = cli.parser("python -m tsc_goda.online", __doc__.splitlines()[0])
    p.add_argument("--algo", default="advanced_colight", help="online learner: advanced_colight")
    p.add_argument("--episodes", type=int, default=40, help="training episodes")
    p.add_argument("--seed", type=int, default=0, help="training episode e runs with SUMO seed `seed + e`; also "
                   "seeds the network's initialisation")
    p.add_argument("--workers", type=int, default=1, help="training episodes run side by side per iteration, one "
                   "process each")
    p.add_argument("--updates", type=int, default=400, help="gradient steps per training episode")
    p.add_argument("--batch-size", type=int, default=32, help="network samples (all intersections at one step) "
                   "per gradient step")
    p.add_argument("--lr", type=float, default=1e-3)
    p.add_argument("--gamma", type=float, default=0.8)
    p.add_argument("--buffer", type=int, default=12000, help="replay buffer size in network samples")
    p.add_argument("--epsilon-start", type=float, default=0.8)
    p.add_argument("--epsilon-decay", type=float, default=0.95, help="epsilon multiplied by this per episode")
    p.add_argument("--epsilon-min", type=float, default=0.2)
    p.add_argument("--reward-scale", type=float, default=0.25 / 20,
                   help="reward multiplier (Advanced-XLight: queue weight -0.25 / NORMAL_FACTOR 20)")
    p.add_argument("--eval-every", type=int, default=5, help="greedy validation episode every N training episodes "
                   "(0: never; then the last network is kept)")
    p.add_argument("--eval-seed", type=int, default=500, help="validation SUMO seed (keep it apart from the seeds "
                   "you test on)")
    p.add_argument("--until-flat", type=float, default=None, metavar="TOL",
                   help="stop before --episodes once validation is flat over the last quarter of the episodes "
                   "trained: its best there is within TOL (a fraction, e.g. 0.01) of the best before, with two "
                   "validations or more on each side, the untrained network's not counted (summary.json says "
                   "whether the run ended flat either way)")
    p.add_argument("--min-episodes", type=int, default=20, help="--until-flat: train at least this many episodes "
                   "(the default: epsilon reaches its floor after about 27)")
    p.add_argument("--threads", type=int, default=1, help="torch threads in this process")
    p.add_argument("--out", default=None, help="output folder; default runs/online/<scenario>__<algo>__seed<S>")
    p.add_argument("--resume", action="store_true", help="continue the run in --out from its checkpoint")
    p.add_argument("--overwrite", action="store_true", help="replace an existing --out")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    cli.add_scenario_args(p)
    p.set_defaults(reward="queue")
    return p


def parse_args(argv=None) -> argparse.Namespace:
    return build_parser().parse_args(argv)


def _check(args) -> None:
    if args.algo not in ALGOS:
        raise UsageError(f"unknown online algorithm '{args.algo}'; valid: {', '.join(ALGOS)}")
    for name in ("episodes", "workers", "batch_size", "buffer", "threads"):
        if getattr(args, name) < 1:
            raise UsageError(f"--{name.replace('_', '-')} must be at least 1; got {getattr(args, name)}")
    if args.updates < 0 or args.eval_every < 0:
        raise UsageError("--updates and --eval-every must be non-negative")
    if not 0 <= args.epsilon_min <= args.epsilon_start <= 1 or not 0 < args.epsilon_decay <= 1:
        raise UsageError("need 0 <= --epsilon-min <= --epsilon-start <= 1 and 0 < --epsilon-decay <= 1")
    if not 0 <= args.gamma < 1:
        raise UsageError(f"--gamma must be in [0, 1); got {args.gamma}")
    if args.lr <= 0:
        raise UsageError(f"--lr must be positive; got {args.lr}")
    if args.until_flat is not None and (args.until_flat < 0 or not args.eval_every):
        raise UsageError("--until-flat needs a tolerance >= 0 and validation (--eval-every > 0)")
    if args.min_episodes < 0:
        raise UsageError(f"--min-episodes must be non-negative; got {args.min_episodes}")


def epsilon_at(episode: int, start: float, decay: float, minimum: float) -> float:
    return max(minimum, start * decay ** episode)


# --- one episode (in this process or a worker) --------------------------------------------------------------------
def run_episode(env_kwargs: dict, cfg: dict, state_dict: dict, epsilon: float, seed: int, threads: int = 1) -> dict:
    """One SUMO episode with the network acting epsilon-greedily; returns its network-level transitions, its
    metrics and where the time went (SUMO stepping and measuring vs choosing actions)."""
    import torch

    from behavior_policies.advanced_colight import AdvancedCoLight
    from behavior_policies.base import available_phases
    from tsc_goda.env import parallel_env

    torch.set_num_threads(threads)
    env = parallel_env(**env_kwargs)
    ctrl = AdvancedCoLight.from_payload({"config": cfg, "state_dict": state_dict})
    ctrl.bind(env)
    rng = np.random.default_rng([seed, 104729])
    t_env = t_act = 0.0
    t0 = time.perf_counter()
    _, infos = env.reset(seed=seed)
    t_env += time.perf_counter() - t0
    agents = ctrl.agents

    def state_of(step_infos):
        return np.stack([step_infos[a]["advanced_state"] for a in agents]).astype(np.float32)

    states, actions, rewards = [state_of(infos)], [], []  # states[t + 1] is step t's next state
    while env.agents:
        t0 = time.perf_counter()
        greedy = ctrl.act({a: None for a in agents}, infos)
        act = {}
        for a in agents:
            act[a] = (int(rng.choice(available_phases(infos, a, env.n_phases))) if rng.random() < epsilon
                      else greedy[a])
        t1 = time.perf_counter()
        _, rew, _, _, infos = env.step(act)
        t_env += time.perf_counter() - t1
        t_act += t1 - t0
        states.append(state_of(infos))
        actions.append([int(infos[a]["phase"]) for a in agents])  # executed (a partial TLS may hold)
        rewards.append([rew[a] for a in agents])
    metrics = env.last_episode_metrics
    env.close()
    states = np.stack(states)
    return {"states": states[:-1], "actions": np.array(actions, dtype=np.int64),
            "rewards": np.array(rewards, dtype=np.float32), "next_states": states[1:],
            "metrics": metrics, "sumo_seconds": t_env, "act_seconds": t_act, "seed": seed}


# --- replay buffer ------------------------------------------------------------------------------------------------
class Replay:
    """Ring buffer of network samples: state [N, d], action [N], reward [N], next state [N, d]."""

    def __init__(self, capacity: int, n_agents: int, dim: int):
        self.capacity = capacity
        self.s = np.zeros((capacity, n_agents, dim), np.float32)
        self.a = np.zeros((capacity, n_agents), np.int64)
        self.r = np.zeros((capacity, n_agents), np.float32)
        self.s2 = np.zeros((capacity, n_agents, dim), np.float32)
        self.size = self.pos = 0

    def add(self, s, a, r, s2) -> None:
        for i in range(len(a)):
            self.s[self.pos], self.a[self.pos], self.r[self.pos], self.s2[self.pos] = s[i], a[i], r[i], s2[i]
            self.pos = (self.pos + 1) % self.capacity
            self.size = min(self.size + 1, self.capacity)

    def sample(self, rng, batch: int):
        idx = rng.integers(0, self.size, size=batch)
        return self.s[idx], self.a[idx], self.r[idx], self.s2[idx]

    def save(self, path: Path) -> None:
        tmp = path.with_name(path.stem + ".tmp.npz")
        n = self.size
        np.savez(tmp, s=self.s[:n], a=self.a[:n], r=self.r[:n], s2=self.s2[:n], pos=np.int64(self.pos))
        tmp.replace(path)

    def load(self, path: Path) -> None:
        with np.load(path, allow_pickle=False) as z:
            n = len(z["a"])
            self.s[:n], self.a[:n], self.r[:n], self.s2[:n] = z["s"], z["a"], z["r"], z["s2"]
            self.size, self.pos = n, int(z["pos"])


# --- training -----------------------------------------------------------------------------------------------------
def td_target(rewards, next_q, action_mask, reward_scale: float, gamma: float):
    """Q-learning's target: scaled reward + gamma * the target network's largest Q at the next state over the phases
    each intersection has (`action_mask` [N, n_actions]; an unavailable phase never sets the max). The env's queue
    reward is already negative, so `reward_scale` > 0 keeps its sign."""
    return rewards * reward_scale + gamma * next_q.masked_fill(~action_mask, float("-inf")).max(-1).values


def episodes_of_iteration(done: int, total: int, workers: int, eval_every: int) -> list[int]:
    """The episodes the next iteration runs side by side: up to `workers`, never past the next multiple of
    `eval_every`, so that validation falls exactly every `eval_every` episodes whatever the worker count."""
    end = min(total, done + workers)
    if eval_every:
        end = min(end, (done // eval_every + 1) * eval_every)
    return list(range(done, end))


def validates_after(episode: int, total: int, eval_every: int) -> bool:
    """Is there a validation episode once `episode` training episodes are done: every `eval_every`, and at the end."""
    return bool(eval_every) and (episode % eval_every == 0 or episode == total)


def flat_over_last_quarter(points: list[tuple[int, float]], tol: float) -> bool:
    """Has validation stopped improving: the best of the validations after three quarters of the last one's
    episodes (`last_quarter`) is no more than `tol` (a fraction) below the best of those before, each side holding
    two validations or more."""
    before, last = last_quarter(points)
    return len(before) >= 2 and len(last) >= 2 and min(last) >= (1 - tol) * min(before)


def last_quarter(points: list[tuple[int, float]]) -> tuple[list[float], list[float]]:
    """The validation travel times up to three quarters of the last one's episodes and after, from `points` (episodes
    trained, validation travel time); the untrained network's (at 0) is left out."""
    points = [(e, v) for e, v in points if e > 0]
    cut = 0.75 * points[-1][0] if points else 0.0
    return [v for e, v in points if e <= cut], [v for e, v in points if e > cut]


class Trainer:
    def __init__(self, args, env_kwargs_list: list[dict], out: Path):
        import torch

        from behavior_policies.advanced_colight import ColightConfig, build_network, neighbour_graph
        from tsc_goda.env import parallel_env

        self.args, self.env_kwargs_list, self.out = args, env_kwargs_list, out
        probes = [parallel_env(**kw) for kw in env_kwargs_list]
        env = probes[0]
        for other in probes[1:]:
            if list(other.possible_agents) != list(env.possible_agents):
                raise UsageError(f"scenarios '{env.scenario.name}' and '{other.scenario.name}' have different "
                                 "intersections; one Advanced-CoLight model is trained per network")
        self.scenarios = [p.scenario.name for p in probes]
        self.agents = list(env.possible_agents)
        spec = env._amp.feature_spec(env.maps[0], env.delta_time)
        self.meta = {"scenario": self.scenarios[0] if len(self.scenarios) == 1 else ",".join(self.scenarios),
                     "scenarios": self.scenarios, "tls_ids": self.agents,
                     "feature_names": [f["name"] for f in spec], "phases": env.phase_names,
                     "delta_time": env.delta_time, "yellow_time": env.yellow_time}
        self.cfg = ColightConfig(obs_dim=len(spec), n_actions=env.n_phases, n_phase_features=len(env.phase_names))
        if getattr(args, "resume", False) and (out / "checkpoint.pt").is_file():
            self.cfg = self._checkpoint_config()  # a resumed run keeps the network it started with
        index, mask = neighbour_graph(env.scenario.net_file, self.agents, self.cfg.neighbours,
                                      self.cfg.neighbour_metric)
        self.index, self.mask = torch.as_tensor(index), torch.as_tensor(mask)
        self.action_mask = torch.as_tensor(np.stack([np.asarray(m.available, bool) for m in env.maps]))
        torch.manual_seed(args.seed)
        self.net = build_network(self.cfg)
        self.target = build_network(self.cfg)
        self.target.load_state_dict(self.net.state_dict())
        self.opt = torch.optim.Adam(self.net.parameters(), lr=args.lr)
        self.replay = Replay(args.buffer, len(self.agents), self.cfg.obs_dim)
        self.episode = 0
        self.rows: list[dict] = []
        self.best = float("inf")

    def state_dict(self) -> dict:
        return {k: v.detach().clone() for k, v in self.net.state_dict().items()}

    def update(self, episode: int) -> float:
        import torch

        a = self.args
        if self.replay.size < a.batch_size or a.updates == 0:
            return float("nan")
        rng = np.random.default_rng([a.seed, episode, 7])
        torch.manual_seed(a.seed * 100_003 + episode)
        losses = []
        for _ in range(a.updates):
            s, act, r, s2 = (torch.as_tensor(x) for x in self.replay.sample(rng, a.batch_size))
            with torch.no_grad():
                y = td_target(r, self.target(s2, self.index, self.mask), self.action_mask, a.reward_scale, a.gamma)
            q = self.net(s, self.index, self.mask).gather(-1, act[..., None]).squeeze(-1)
            loss = torch.nn.functional.mse_loss(q, y)
            self.opt.zero_grad()
            loss.backward()
            self.opt.step()
            losses.append(loss.item())
        self.target.load_state_dict(self.net.state_dict())
        return float(np.mean(losses))

    def _checkpoint_config(self):
        """The network settings of the run in `out` (a checkpoint written before they were saved in it: the
        settings weights had then, LEGACY_CONFIG)."""
        import torch

        from behavior_policies.advanced_colight import LEGACY_CONFIG, ColightConfig

        ck = torch.load(self.out / "checkpoint.pt", map_location="cpu", weights_only=True)
        saved = json.loads(ck["config"]) if "config" in ck else {}
        return ColightConfig(**{**asdict(self.cfg), **LEGACY_CONFIG, **saved})

    def save_checkpoint(self) -> None:
        """Replay first, then the checkpoint that points past it: a crash between the two resumes from the previous
        checkpoint with a replay that has one more iteration in it (never the reverse)."""
        from tsc_goda.data import atomic_torch_save

        payload = {"episode": self.episode, "net": self.state_dict(), "target": self.target.state_dict(),
                   "optimiser": self.opt.state_dict(), "best": self.best, "rows": json.dumps(self.rows),
                   "config": json.dumps(asdict(self.cfg))}
        self.replay.save(self.out / "replay.npz")
        atomic_torch_save(self.out / "checkpoint.pt", payload)

    def load_checkpoint(self) -> None:
        import torch

        ck = torch.load(self.out / "checkpoint.pt", map_location="cpu", weights_only=True)
        self.net.load_state_dict(ck["net"])
        self.target.load_state_dict(ck["target"])
        self.opt.load_state_dict(ck["optimiser"])
        self.episode, self.best, self.rows = int(ck["episode"]), float(ck["best"]), json.loads(ck["rows"])
        self.replay.load(self.out / "replay.npz")

    def weights_meta(self, validation: float | None) -> dict:
        a = self.args
        return dict(self.meta, training={
            "episodes": self.episode, "seed": a.seed, "validation_seed": a.eval_seed,
            "validation_travel_time": validation, "tsc_goda": tsc_goda.__version__,
            "hyperparameters": {k: getattr(a, k) for k in ("updates", "batch_size", "lr", "gamma", "buffer",
                                                           "epsilon_start", "epsilon_decay", "epsilon_min",
                                                           "reward_scale")}})


def _curve_png(rows: list[dict], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 3.5))
    train = [(int(r["episode"]), float(r["average_travel_time"])) for r in rows if r["average_travel_time"] != ""]
    if train:  # (the episode-0 row holds only the untrained network's validation score)
        ax.plot(*zip(*train, strict=True), ".-", lw=1, label="training episode (epsilon-greedy)")
    val = validations(rows)
    if val:
        ax.plot(*zip(*val, strict=True), "o-", label="validation (greedy)")
        ax.set_ylim(top=min(max(v for _, v in val), 3 * min(v for _, v in val)) * 1.05)
    ax.set_xlabel("episode")
    ax.set_ylabel("average travel time (s)")
    ax.set_title(f"Advanced-CoLight online training: {rows[0]['scenario'] if rows else ''}")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def validations(rows: list[dict]) -> list[tuple[int, float]]:
    """(episode, validation travel time) of a learning curve's rows (as written, or read back from its CSV)."""
    return [(int(r["episode"]), float(r["validation_travel_time"])) for r in rows if r["validation_travel_time"] != ""]


def _write_curve(rows: list[dict], out: Path) -> None:
    tmp = out / "learning_curve.csv.tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=CURVE_COLUMNS)
        w.writeheader()
        w.writerows(rows)
    tmp.replace(out / "learning_curve.csv")
    _curve_png(rows, out / "learning_curve.png")


def train(args, env_kwargs_list: list[dict], out: Path) -> dict:
    from behavior_policies.advanced_colight import save_weights

    trainer = Trainer(args, env_kwargs_list, out)
    if args.resume:
        trainer.load_checkpoint()
    (out / "config.json").write_text(json.dumps({"args": vars(args), "env": env_kwargs_list,
                                                 "network": asdict(trainer.cfg), **trainer.meta}, indent=2))
    bar = cli.progress(args.episodes, f"online {args.algo}", args.quiet, unit="episode")
    bar.update(trainer.episode)
    cfg = asdict(trainer.cfg)
    n_scen = len(env_kwargs_list)
    wall0 = time.perf_counter()

    def validate(pool) -> float:
        sd = trainer.state_dict()
        jobs = [(kw, cfg, sd, 0.0, args.eval_seed, 1) for kw in env_kwargs_list]
        res = list(pool.map(run_episode, *zip(*jobs, strict=True))) if pool else [run_episode(*j) for j in jobs]
        return float(np.mean([r["metrics"]["average_travel_time"] for r in res]))

    def loop(pool) -> str | None:  # pool: the episodes' worker processes, or None to run them here; returns why it
        # stopped before --episodes (None: it did not)
        if trainer.episode == 0 and args.eval_every:  # the untrained network's greedy score: the curve's start
            v0 = validate(pool)
            trainer.rows.append({c: "" for c in CURVE_COLUMNS} | {"episode": 0, "scenario": trainer.meta["scenario"],
                                                                  "validation_travel_time": round(v0, 3)})
        while trainer.episode < args.episodes:
            t_iter = time.perf_counter()
            eps_ids = episodes_of_iteration(trainer.episode, args.episodes, args.workers, args.eval_every)
            sd = trainer.state_dict()
            jobs = [(env_kwargs_list[e % n_scen], cfg, sd,
                     epsilon_at(e, args.epsilon_start, args.epsilon_decay, args.epsilon_min), args.seed + e, 1)
                    for e in eps_ids]
            results = (list(pool.map(run_episode, *zip(*jobs, strict=True))) if pool and len(jobs) > 1
                       else [run_episode(*j) for j in jobs])
            t_upd = time.perf_counter()
            losses = []
            for e, res in zip(eps_ids, results, strict=True):
                trainer.replay.add(res["states"], res["actions"], res["rewards"], res["next_states"])
                trainer.episode = e + 1
                losses.append(trainer.update(e))
            t_upd = time.perf_counter() - t_upd
            val = ""
            if validates_after(trainer.episode, args.episodes, args.eval_every):
                val = round(validate(pool), 3)
                if val < trainer.best:
                    trainer.best = val
                    save_weights(out / "advanced_colight.pt", trainer.net, trainer.cfg, trainer.weights_meta(val))
            wall = time.perf_counter() - t_iter
            for e, res, loss in zip(eps_ids, results, losses, strict=True):
                m = res["metrics"]
                trainer.rows.append({
                    "episode": e + 1, "scenario": env_kwargs_list[e % n_scen].get("scenario") or "",
                    "seed": res["seed"], "epsilon": round(jobs[eps_ids.index(e)][3], 4),
                    "average_travel_time": round(m["average_travel_time"], 3),
                    "delay_inclusive_travel_time": round(m["delay_inclusive_travel_time"], 3),
                    "throughput": m["throughput"], "mean_reward": round(float(res["rewards"].mean()), 4),
                    "loss": round(loss, 6), "validation_travel_time": val if e == eps_ids[-1] else "",
                    "sumo_seconds": round(res["sumo_seconds"], 2), "act_seconds": round(res["act_seconds"], 2),
                    "update_seconds": round(t_upd / len(eps_ids), 2), "wall_seconds": round(wall / len(eps_ids), 2)})
            save_weights(out / "last.pt", trainer.net, trainer.cfg, trainer.weights_meta(None))
            if not args.eval_every:
                save_weights(out / "advanced_colight.pt", trainer.net, trainer.cfg, trainer.weights_meta(None))
            trainer.save_checkpoint()
            _write_curve(trainer.rows, out)
            bar.update(len(eps_ids))
            bar.set_postfix(att=f"{results[-1]['metrics']['average_travel_time']:.1f}",
                            eps=f"{jobs[-1][3]:.2f}", val=val if val != "" else f"{trainer.best:.1f}")
            if not args.quiet and bar.disable:  # no terminal for the bar: one line per iteration instead
                print(f"episode {trainer.episode}/{args.episodes}: travel time "
                      f"{results[-1]['metrics']['average_travel_time']:.1f} s (epsilon {jobs[-1][3]:.2f})"
                      + (f", validation {val:.1f} s" if val != "" else ""), flush=True)
            if (val != "" and args.until_flat is not None and args.min_episodes <= trainer.episode < args.episodes
                    and flat_over_last_quarter(validations(trainer.rows), args.until_flat)):
                return f"validation flat over the last quarter (tolerance {args.until_flat:g})"
        return None

    try:
        if args.workers > 1:  # Ctrl-C, SIGTERM, a failed episode: the running episodes are stopped, not awaited
            with worker_pool(args.workers) as pool:
                stopped_early = loop(pool)
        else:
            stopped_early = loop(None)
    finally:
        bar.close()
    train_rows = [r for r in trainer.rows if r["seed"] != ""]
    summary = {"episodes": trainer.episode, "best_validation_travel_time": trainer.best,
               "stopped_early": stopped_early,
               # the criterion at the end, whatever stopped the run: did validation level off?
               "flat_over_last_quarter": {f"{tol:g}": flat_over_last_quarter(validations(trainer.rows), tol)
                                          for tol in sorted({0.01, 0.02, *([args.until_flat] if args.until_flat
                                                                            is not None else [])})},
               "wall_seconds_this_run": round(time.perf_counter() - wall0, 1),
               "sumo_seconds": round(sum(r["sumo_seconds"] for r in train_rows), 1),
               "act_seconds": round(sum(r["act_seconds"] for r in train_rows), 1),
               "update_seconds": round(sum(r["update_seconds"] for r in train_rows), 1),
               "host": {"python": platform.python_version(), "machine": platform.machine(),
                        "cpus": os.cpu_count()}}
    (out / "summary.json").write_text(json.dumps(summary, indent=2))
    return summary


def main(argv=None) -> int:
    import torch

    args = parse_args(argv)
    _check(args)
    torch.set_num_threads(args.threads)
    names = args.scenario.split(",") if args.scenario and "," in args.scenario else None
    env_kwargs_list = []
    for name in names or [args.scenario]:
        args.scenario = name
        env_kwargs_list.append(cli.env_kwargs(args))
    args.scenario = ",".join(names) if names else args.scenario
    label = "+".join(names) if names else cli.scenario_label(args)
    out = Path(args.out) if args.out else cli.default_run_dir("online", label, args.algo, f"seed{args.seed}")
    out = cli.resumable_out_dir(out, args.resume, args.overwrite)
    print(f"training {args.algo} on {label} for {args.episodes} episodes -> {out}", flush=True)
    summary = train(args, env_kwargs_list, out)
    print(f"best validation travel time {summary['best_validation_travel_time']:.1f} s; "
          f"{summary['wall_seconds_this_run']:.0f} s wall (SUMO {summary['sumo_seconds']:.0f} s, acting "
          f"{summary['act_seconds']:.0f} s, updates {summary['update_seconds']:.0f} s); weights: "
          f"{out / 'advanced_colight.pt'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(cli.run_main(main, interrupted=cli.RESUME_CHECKPOINT))
