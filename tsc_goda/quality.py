"""`python -m tsc_goda.quality`: data-quality measures of synthetic transitions (GODA Sec. 6, adapted to SUMO).

- Min L2 distance (diversity): mean distance from each synthetic (s, a) to its nearest real (s, a) in normalised
  space, next to the same figure for held-out real data. The held-out part is 10 % of the *trajectories* (episode,
  intersection), not of the rows: a row split leaves each held-out row's neighbours in time in the reference, which
  flatters min-L2 and dynamics error.
- Rewards: mean and distribution of synthetic vs real samples, and of the top-n real trajectories. Where the reward
  is a function of s' (the dataset's `reward_spec`), the synthetic reward is reported as r_hat(s') (`mean_rhat`),
  the model's own r column beside it (`mean_model_reward`): a generated r that its own s' contradicts says nothing
  about control.
- Before and after projection: every metric of a synthetic set is given for the samples as generated
  (`before_projection`) and as written, with the mean change the projection made per feature in standard units.
- Dynamics error (validity): SUMO cannot be reset to a generated state, so a small ensemble is trained on real
  (s, a) -> (s', r) and its error on the synthetic transitions is reported next to its error on held-out real data
  (DiffStitch's approach); plus exact consistency checks.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import torch
from torch import nn

from tsc_goda import cli, data
from tsc_goda.diffusion.goals import goal_pool
from tsc_goda.diffusion.transitions import TransitionCodec, check_consistency
from tsc_goda.env.observations import dataset_reward_spec, reward_from_next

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


def heldout_split(real: dict, seed: int, share: float = 0.1) -> tuple[dict, dict]:
    """(held-out, reference): `share` of the trajectories held out whole (at least one)."""
    traj = data.trajectory_keys(real)
    n_traj = int(traj.max()) + 1
    rng = np.random.default_rng(seed)
    if n_traj < 2:  # a single trajectory: fall back to its last rows
        cut = max(1, len(traj) // 10)
        mask = np.zeros(len(traj), bool)
        mask[-cut:] = True
    else:
        held_traj = rng.permutation(n_traj)[:max(1, round(share * n_traj))]
        mask = np.isin(traj, held_traj)
    return {k: v[mask] for k, v in real.items()}, {k: v[~mask] for k, v in real.items()}


def per_intersection(real: dict, syn: dict, codec: TransitionCodec, shown: np.ndarray, seed: int,
                     max_ref: int = 5000, max_query: int = 5000) -> dict:
    """Per real intersection: its share of the log and mean reward, and the share and mean reward of the synthetic
    samples assigned to it. Synthetic rows carry no intersection (SynthER has none to carry), so each is assigned to
    the intersection of its nearest real state (normalised s, a subsample of the log): the same rule for every
    method."""
    rng = np.random.default_rng([seed, 3])
    inter = real["intersection_ids"].astype(np.int64)
    ref = rng.permutation(len(inter))[:max_ref]
    o = codec.obs_dim
    enc = codec.encode({k: v[ref] for k, v in real.items()})[:, :o]
    q = rng.permutation(len(syn["actions"]))[:max_query]
    enc_syn = codec.encode({k: syn[k][q] for k in ("observations", "actions", "rewards", "next_observations")})[:, :o]
    nearest = torch.cat([torch.cdist(torch.from_numpy(enc_syn[s:s + 2048]), torch.from_numpy(enc)).argmin(1)
                         for s in range(0, len(q), 2048)]).numpy()
    assigned = inter[ref][nearest]
    out = {}
    for i in np.unique(inter):
        mine = assigned == i
        out[str(i)] = {"real_share": float(np.mean(inter == i)), "real_mean_reward": float(real["rewards"][inter == i]
                                                                                           .mean()),
                       "synthetic_share": float(mine.mean()),
                       "synthetic_mean_reward": float(shown[q][mine].mean()) if mine.any() else None}
    return out


def quality_report(real: dict, meta: dict, synthetic: dict[str, dict], top_n: float = 0.1, profile: str = "cpu",
                   seed: int = 0, max_points: int = 5000, raw: dict[str, dict] | None = None) -> tuple[dict, dict]:
    """(report, per-sample points for plotting) comparing each synthetic set with the real data; `raw` holds the
    sets as generated, before projection, for the before/after figures."""
    n_actions = len(meta.get("action_phases") or []) or int(real["actions"].max()) + 1
    spec = meta.get("observation_spec") or []
    names = [f["name"] for f in spec]
    rspec = dataset_reward_spec(meta)
    rng = np.random.default_rng(seed)
    held, ref = heldout_split(real, seed)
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
                 "consistency": check_consistency(real, spec, n_actions, reward_spec=rspec)},
        "reward_histogram_edges": edges.tolist(),
    }
    points = {"real (held-out)": (held_l2[:max_points], held_err[:max_points], real["rewards"])}
    def measures(d: dict, sel: np.ndarray) -> tuple[dict, np.ndarray, np.ndarray]:
        sub = {k: d[k][sel] for k in ("observations", "actions", "rewards", "next_observations")}
        sa, y = _split(codec, sub)
        l2, err = min_l2(sa, ref_sa), dyn.error(sa, y)
        out = {"mean_model_reward": float(d["rewards"].mean()), "min_l2": float(l2.mean()),
               "dynamics_error": float(err.mean()),
               "dynamics_error_vs_real": float(err.mean() / max(held_err.mean(), 1e-12))}
        if rspec is not None:
            r_hat = reward_from_next(d["next_observations"], rspec, names)
            out.update(mean_rhat=float(r_hat.mean()),
                       mean_abs_r_minus_rhat=float(np.abs(d["rewards"] - r_hat).mean()))
        return out, l2, err

    for name, syn in synthetic.items():
        sel = rng.permutation(len(syn["actions"]))[:max_points]
        m, l2, err = measures(syn, sel)
        shown = reward_from_next(syn["next_observations"], rspec, names) if rspec is not None else syn["rewards"]
        report[name] = {"samples": int(len(syn["actions"])), "mean_reward": float(shown.mean()),
                        "mean_reward_is": "r_hat(s')" if rspec is not None else "the model's r",
                        "std_reward": float(shown.std()),
                        "reward_histogram": np.histogram(shown, edges)[0].tolist(), **m,
                        "consistency": check_consistency(syn, spec, n_actions, reward_spec=rspec)}
        if raw and name in raw and len(raw[name]["actions"]) == len(syn["actions"]):
            before, _, _ = measures(raw[name], sel)
            report[name]["before_projection"] = before
            o = codec.obs_dim
            std_s, std_next = np.maximum(codec.std[:o], 1e-6), np.maximum(codec.std[-o:], 1e-6)
            per_feature = 0.5 * (np.abs(raw[name]["observations"] - syn["observations"]).mean(0) / std_s
                                 + np.abs(raw[name]["next_observations"] - syn["next_observations"]).mean(0) / std_next)
            fnames = names or [f"obs_{i}" for i in range(o)]
            order = np.argsort(-per_feature)
            report[name]["projection_change_std_units"] = {fnames[i]: round(float(per_feature[i]), 4)
                                                           for i in order}
        report[name]["per_intersection"] = per_intersection(real, syn, codec, shown, seed)
        points[name] = (l2, err, shown)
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


def build_parser() -> argparse.ArgumentParser:
    p = cli.parser("python -m tsc_goda.quality", __doc__.splitlines()[0])
    p.add_argument("--real", required=True, help="the real dataset (dataset.npz)")
    p.add_argument("--synthetic", nargs="+", required=True, help="NAME=PATH of synthetic datasets (dataset.npz)")
    p.add_argument("--top-n", type=float, default=0.1, help="top trajectories for the reward comparison")
    p.add_argument("--profile", default="cpu", choices=tuple(DYNAMICS_STEPS))
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", required=True, help="folder for quality.json and quality.png")
    return p


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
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
