"""`python -m tsc_goda.quality`: data-quality measures of synthetic transitions (GODA Sec. 6, adapted to SUMO).

- Min L2 distance (diversity): mean distance from each synthetic (s, a) to its nearest real (s, a) in normalised
  space, next to the same figure for held-out real samples.
- Rewards: mean and distribution of synthetic vs real samples, and of the top-n real trajectories.
- Dynamics error (validity): SUMO cannot be reset to a generated state, so a small ensemble is trained on real
  (s, a) -> (s', r) and its error on the synthetic transitions is reported next to its error on held-out real data
  (DiffStitch's approach); plus exact consistency checks.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import torch
from torch import nn

from tsc_goda import cli, data
from tsc_goda.diffusion.goals import goal_pool
from tsc_goda.diffusion.transitions import TransitionCodec, check_consistency

DYNAMICS_STEPS = {"test": 200, "cpu": 2000, "paper": 5000}


def min_l2(query: np.ndarray, reference: np.ndarray, chunk: int = 2048) -> np.ndarray:
    ref = torch.from_numpy(reference)
    out = []
    for s in range(0, len(query), chunk):
        out.append(torch.cdist(torch.from_numpy(query[s:s + chunk]), ref).min(dim=1).values)
    return torch.cat(out).numpy()


class DynamicsEnsemble:
    """K MLPs (s, one-hot a) -> (s', r) in normalised space; prediction = ensemble mean."""

    def __init__(self, in_dim: int, out_dim: int, members: int = 3, width: int = 128, seed: int = 0):
        torch.manual_seed(seed)
        self.nets = [nn.Sequential(nn.Linear(in_dim, width), nn.SiLU(), nn.Linear(width, width), nn.SiLU(),
                                   nn.Linear(width, out_dim)) for _ in range(members)]

    def fit(self, x: np.ndarray, y: np.ndarray, steps: int, seed: int = 0, batch: int = 256) -> None:
        xt, yt = torch.from_numpy(x), torch.from_numpy(y)
        g = torch.Generator().manual_seed(seed)
        for net in self.nets:
            opt = torch.optim.Adam(net.parameters(), lr=1e-3)
            for _ in range(steps):
                idx = torch.randint(0, len(xt), (batch,), generator=g)
                loss = ((net(xt[idx]) - yt[idx]) ** 2).mean()
                opt.zero_grad()
                loss.backward()
                opt.step()

    @torch.no_grad()
    def error(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        pred = torch.stack([net(torch.from_numpy(x)) for net in self.nets]).mean(0)
        return ((pred - torch.from_numpy(y)) ** 2).mean(1).numpy()


def _split(codec: TransitionCodec, d: dict) -> tuple[np.ndarray, np.ndarray]:
    x = codec.encode(d)
    sa = codec.obs_dim + codec.n_actions
    return x[:, :sa], x[:, sa:]  # (s, a) and (r, s')


def quality_report(real: dict, meta: dict, synthetic: dict[str, dict], top_n: float = 0.1, profile: str = "cpu",
                   seed: int = 0, max_points: int = 5000) -> tuple[dict, dict]:
    """(report, per-sample points for plotting) comparing each synthetic set with the real data."""
    n_actions = len(meta.get("action_phases") or []) or int(real["actions"].max()) + 1
    spec = meta.get("observation_spec") or []
    rng = np.random.default_rng(seed)
    perm = rng.permutation(len(real["actions"]))
    n_hold = max(1, len(perm) // 10)
    held = {k: v[perm[:n_hold]] for k, v in real.items()}
    ref = {k: v[perm[n_hold:]] for k, v in real.items()}
    codec = TransitionCodec.fit(ref, n_actions)
    ref_sa, ref_y = _split(codec, ref)
    held_sa, held_y = _split(codec, held)
    dyn = DynamicsEnsemble(ref_sa.shape[1], ref_y.shape[1], seed=seed)
    dyn.fit(ref_sa, ref_y, DYNAMICS_STEPS.get(profile, 2000), seed=seed)
    held_l2 = min_l2(held_sa, ref_sa)
    held_err = dyn.error(held_sa, held_y)
    traj = data.trajectory_keys(real)
    info = goal_pool(real, "return", top_n)[2] if traj.max() > 0 else {}
    top_rewards = real["rewards"][np.isin(traj, info["selected_trajectories"])] if info else real["rewards"]
    lo = float(min([real["rewards"].min()] + [s["rewards"].min() for s in synthetic.values()]))
    hi = float(max([real["rewards"].max()] + [s["rewards"].max() for s in synthetic.values()]))
    edges = np.linspace(lo, hi if hi > lo else lo + 1, 31)
    report = {
        "real": {"samples": int(len(real["actions"])), "mean_reward": float(real["rewards"].mean()),
                 "std_reward": float(real["rewards"].std()),
                 "reward_histogram": np.histogram(real["rewards"], edges)[0].tolist(),
                 "top_trajectories_mean_reward": float(top_rewards.mean()), "top_n": info.get("top_n"),
                 "heldout_min_l2": float(held_l2.mean()), "heldout_dynamics_error": float(held_err.mean()),
                 "consistency": check_consistency(real, spec, n_actions)},
        "reward_histogram_edges": edges.tolist(),
    }
    points = {"real (held-out)": (held_l2[:max_points], held_err[:max_points], real["rewards"])}
    for name, syn in synthetic.items():
        sel = rng.permutation(len(syn["actions"]))[:max_points]
        sub = {k: v[sel] for k, v in syn.items()}
        sa, y = _split(codec, sub)
        l2, err = min_l2(sa, ref_sa), dyn.error(sa, y)
        report[name] = {"samples": int(len(syn["actions"])), "mean_reward": float(syn["rewards"].mean()),
                        "std_reward": float(syn["rewards"].std()),
                        "reward_histogram": np.histogram(syn["rewards"], edges)[0].tolist(),
                        "min_l2": float(l2.mean()), "dynamics_error": float(err.mean()),
                        "dynamics_error_vs_real": float(err.mean() / max(held_err.mean(), 1e-12)),
                        "consistency": check_consistency(syn, spec, n_actions)}
        points[name] = (l2, err, syn["rewards"])
    return report, points


def plot_quality(points: dict, path: Path, title: str = "") -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 4.5))
    all_r = np.concatenate([p[2] for p in points.values()])
    bins = np.linspace(all_r.min(), all_r.max() if all_r.max() > all_r.min() else all_r.min() + 1, 40)
    for name, (_, _, rew) in points.items():
        ax1.hist(rew, bins=bins, alpha=0.45, density=True, label=name.replace(" (held-out)", ""))
    ax1.set_xlabel("reward per transition (negated pressure, vehicles)")
    ax1.set_ylabel("density")
    ax1.set_title("Reward distribution")
    ax1.legend()
    for name, (l2, err, _) in points.items():
        ax2.scatter(l2, err, s=4, alpha=0.35, label=name)
    ax2.set_xlabel("min L2 distance to real (s, a), normalised")
    ax2.set_ylabel("dynamics error (MSE, normalised)")
    ax2.set_yscale("log")
    ax2.set_title("Diversity vs validity")
    ax2.legend(markerscale=4)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None) -> int:
    p = cli.parser("python -m tsc_goda.quality", __doc__.splitlines()[0])
    p.add_argument("--real", required=True, help="the real dataset (dataset.npz)")
    p.add_argument("--synthetic", nargs="+", required=True, help="NAME=PATH of synthetic datasets (dataset.npz)")
    p.add_argument("--top-n", type=float, default=0.1, help="top trajectories for the reward comparison")
    p.add_argument("--profile", default="cpu", choices=tuple(DYNAMICS_STEPS))
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", required=True, help="folder for quality.json and quality.png")
    args = p.parse_args(argv)
    real, meta = data.load(args.real)
    syn = {}
    for item in args.synthetic:
        name, _, path = item.rpartition("=")
        d, _ = data.load(path)
        syn[name or Path(path).parent.name] = d
    report, points = quality_report(real, meta, syn, args.top_n, args.profile, args.seed)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    data.atomic_write_json(out / "quality.json", report)
    plot_quality(points, out / "quality.png")
    print(json.dumps({k: {m: v[m] for m in ("mean_reward", "min_l2", "dynamics_error") if m in v}
                      for k, v in report.items() if isinstance(v, dict)}, indent=2))
    print(f"wrote {out / 'quality.json'} and {out / 'quality.png'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(cli.run_main(main))
