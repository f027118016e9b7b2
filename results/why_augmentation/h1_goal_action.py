"""H1: does the return-to-go goal carry information about the action? (issue 50, hypothesis 1)

GODA conditions its denoiser on a (scaled) return-to-go. If, given where and when a transition happened and the
state (intersection, timestep, observation), the logged action does not help predict the return-to-go, then asking
the generator for a high return cannot tell it which action is good: it can only reweight states.

For each log: an MLP (two hidden layers of 128, SiLU) regresses the standardised return-to-go on
[intersection one-hot, t / T, observation] (`without_a`) and on the same plus the action one-hot (`with_a`),
full-batch Adam, `--steps` steps, leave-one-episode-out cross-validation (the log's episodes are the groups: no
episode is in both the fit and the test). Reported: the held-out R^2 of each (pooled over folds), and the
difference with_a - without_a per fold with a 95 % t interval over the folds (paired by fold; it resamples the
episodes held out, not the fits' seeds). A positive difference whose interval excludes 0 says the action carries
information about the return beyond the state.

Usage: python results/why_augmentation/h1_goal_action.py --log NAME=LOG/dataset.npz [--log ...]
       [--steps 1500] [--out results/why_augmentation]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
from tsc_goda import data  # noqa: E402
from tsc_goda.report import t_quantile  # noqa: E402


def features(d: dict, n_phases: int, with_action: bool) -> np.ndarray:
    n_int = int(d["intersection_ids"].max()) + 1
    parts = [np.eye(n_int, dtype=np.float32)[d["intersection_ids"]],
             (d["timesteps"] / max(int(d["timesteps"].max()), 1)).astype(np.float32)[:, None],
             d["observations"].astype(np.float32)]
    if with_action:
        parts.append(np.eye(n_phases, dtype=np.float32)[d["actions"]])
    return np.concatenate(parts, 1)


def fit_predict(x_tr, y_tr, x_te, steps: int, seed: int) -> np.ndarray:
    import torch

    torch.manual_seed(seed)
    mu, sd = x_tr.mean(0), x_tr.std(0) + 1e-6
    xt, xe = torch.from_numpy((x_tr - mu) / sd), torch.from_numpy((x_te - mu) / sd)
    yt = torch.from_numpy(y_tr)[:, None]
    net = torch.nn.Sequential(torch.nn.Linear(x_tr.shape[1], 128), torch.nn.SiLU(), torch.nn.Linear(128, 128),
                              torch.nn.SiLU(), torch.nn.Linear(128, 1))
    opt = torch.optim.Adam(net.parameters(), lr=3e-3)
    for _ in range(steps):
        opt.zero_grad()
        loss = torch.nn.functional.mse_loss(net(xt), yt)
        loss.backward()
        opt.step()
    with torch.no_grad():
        return net(xe)[:, 0].numpy()


def r2(y, p) -> float:
    return float(1 - ((y - p) ** 2).sum() / ((y - y.mean()) ** 2).sum())


def analyse(path: str, steps: int) -> dict:
    d, meta = data.load(path)
    n_phases = len(meta["action_phases"])
    y = d["returns_to_go"].astype(np.float32)
    y = (y - y.mean()) / y.std()
    eps = np.unique(d["episode_ids"])
    out = {"dataset": str(path), "controller": meta.get("controller"), "transitions": int(len(y)),
           "episodes": int(len(eps)), "steps": steps}
    preds = {}
    folds = {}
    for variant, with_a in (("without_a", False), ("with_a", True)):
        x = features(d, n_phases, with_a)
        p = np.empty_like(y)
        per = []
        for k, e in enumerate(eps):
            te = d["episode_ids"] == e
            p[te] = fit_predict(x[~te], y[~te], x[te], steps, seed=k)
            per.append(r2(y[te], p[te]))
        preds[variant], folds[variant] = p, np.array(per)
        out[f"r2_{variant}"] = r2(y, p)
        out[f"r2_{variant}_per_fold"] = [round(v, 4) for v in per]
    diff = folds["with_a"] - folds["without_a"]
    half = t_quantile(0.975, len(diff) - 1) * diff.std(ddof=1) / np.sqrt(len(diff))
    out["r2_with_minus_without_mean_fold"] = float(diff.mean())
    out["r2_with_minus_without_ci95"] = [float(diff.mean() - half), float(diff.mean() + half)]
    # how many of the states the log holds saw more than one action (a deterministic log: few)
    out["action_entropy_bits"] = float(-(lambda c: (c[c > 0] * np.log2(c[c > 0])).sum())(
        np.bincount(d["actions"], minlength=n_phases) / len(y)))
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--log", action="append", required=True, metavar="NAME=PATH")
    ap.add_argument("--steps", type=int, default=1500)
    ap.add_argument("--out", default=str(Path(__file__).resolve().parent))
    args = ap.parse_args()
    import torch

    torch.set_num_threads(1)
    rows = {}
    for spec in args.log:
        name, _, path = spec.partition("=")
        rows[name] = analyse(path, args.steps)
        r = rows[name]
        print(f"{name}: R2 without a {r['r2_without_a']:.4f}, with a {r['r2_with_a']:.4f}, per-fold difference "
              f"{r['r2_with_minus_without_mean_fold']:+.4f} [{r['r2_with_minus_without_ci95'][0]:+.4f}, "
              f"{r['r2_with_minus_without_ci95'][1]:+.4f}]", flush=True)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "h1_goal_action.json").write_text(json.dumps({"command": sys.argv, "rows": rows}, indent=2) + "\n")
    lines = ["| log | transitions | episodes (folds) | action entropy (bits) | held-out R² without a | with a | "
             "with − without, per fold (95 % t interval over folds) |", "|---|---|---|---|---|---|---|"]
    for name, r in rows.items():
        lo, hi = r["r2_with_minus_without_ci95"]
        lines.append(f"| {name} | {r['transitions']} | {r['episodes']} | {r['action_entropy_bits']:.2f} | "
                     f"{r['r2_without_a']:.3f} | {r['r2_with_a']:.3f} | {r['r2_with_minus_without_mean_fold']:+.4f} "
                     f"[{lo:+.4f}, {hi:+.4f}] |")
    (out / "h1_goal_action.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
