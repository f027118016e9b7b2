"""How a learner's travel time follows the synthetic share of its batches, from a committed ablation folder.

The rows used are the default GODA and the variants that change only how much synthetic data a batch holds (the
`samples=` and `share=` families): the share is the variant's synthetic_weight (`share=X`) or, for a uniform batch,
synthetic / (synthetic + real) rows (summary.json's uniform_share). Each training seed's travel time minus the same
seed's original-data run is one point; the slope of a line through the origin (what 10 % more synthetic data costs)
comes with a 95 % bootstrap interval over the points (seeded, so reruns give the same interval).

Usage: python results/ablations/share_dose.py results/ablations/jinan_1_fixed_time_datalight [--default lambda=1.2]
Writes share_dose.json beside the folder's summary.json.
"""

import argparse
import json
from pathlib import Path

import numpy as np
import pandas as pd


def dose_points(folder: Path, default: str) -> list[dict]:
    summary = json.loads((folder / "summary.json").read_text())
    df = pd.read_csv(folder / "results.csv")
    df["variant"] = df["variant"].fillna("").astype(str)
    points = []
    for (scen, ctrl, ln), sub in df.groupby(["scenario", "controller", "learner"], sort=False):
        orig = dict(sub[sub.augmentation == "none"][["seed", "average_travel_time"]].itertuples(index=False))
        for rec in summary:
            var = rec.get("variant") or ""
            if (rec["scenario"], rec["log"], rec["learner"]) != (scen, ctrl, ln) or not rec["data"].startswith("GODA"):
                continue
            if var.startswith("share="):
                share = float(var.split("=", 1)[1])
            elif (var == default or var.startswith("samples=")) and rec.get("uniform_share") is not None:
                share = float(rec["uniform_share"])
            else:
                continue
            g = sub[(sub.augmentation == "goda") & (sub.variant == var)]
            for seed, tt in g[["seed", "average_travel_time"]].itertuples(index=False):
                if seed in orig:
                    points.append({"scenario": scen, "log": ctrl, "learner": ln, "variant": var, "seed": int(seed),
                                   "share": share, "excess_s": float(tt - orig[seed])})
    return points


def slope_through_origin(x: np.ndarray, y: np.ndarray, draws: int = 4000, seed: int = 0) -> tuple[float, float, float]:
    """least-squares slope of y = b x, and its 95 % bootstrap interval over the (x, y) pairs"""
    b = float(x @ y / (x @ x))
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, len(x), size=(draws, len(x)))
    xs, ys = x[idx], y[idx]
    boot = (xs * ys).sum(1) / (xs * xs).sum(1)
    lo, hi = np.percentile(boot, [2.5, 97.5])
    return b, float(lo), float(hi)


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("folder")
    p.add_argument("--default", default="lambda=1.2")
    args = p.parse_args()
    folder = Path(args.folder)
    points = dose_points(folder, args.default)
    if len(points) < 3:
        raise SystemExit(f"share_dose: {folder} has {len(points)} (share, seed) points; need the default GODA and "
                         "samples= / share= variants with their original-data runs")
    x = np.array([q["share"] for q in points])
    y = np.array([q["excess_s"] for q in points])
    b, lo, hi = slope_through_origin(x, y)
    by_share = {}
    for q in points:
        by_share.setdefault(round(q["share"], 4), []).append(q["excess_s"])
    out = {"per_10pct_s": b / 10, "per_10pct_ci": [lo / 10, hi / 10], "points": points,
           "mean_excess_by_share": {str(k): float(np.mean(v)) for k, v in sorted(by_share.items())}}
    (folder / "share_dose.json").write_text(json.dumps(out, indent=1) + "\n")
    for k, v in out["mean_excess_by_share"].items():
        print(f"share {float(k):.0%}: {v:+.1f} s vs the original data")
    print(f"per 10 % synthetic: {b / 10:+.2f} s [{lo / 10:+.2f}, {hi / 10:+.2f}] ({len(points)} points)")


if __name__ == "__main__":
    main()
