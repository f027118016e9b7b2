"""Heun steps, Adam's kernel and the batch size against the samples' quality and CQL's travel time:
`python results/throughput/heun/table.py RAW [--out DIR]`.

RAW is what `run.py` wrote (aug/<variant>_s<S>/{quality.json, metadata.json}, down/<variant>_s<S>/m.json; variants h16,
h32, h64, fused_h32 and b512_h32). Writes DIR/heun.md and DIR/heun.csv (default DIR: beside this file): per variant and
measure the mean ± std over the model seeds 0-2, and the difference to h32 (32 Heun steps, Adam's loop: the models
h16 and h64 sample from) with a 95 % t interval, Bonferroni-corrected over the four comparisons. h16 and h64
sample from the same three models as h32, so their difference is paired by model seed (the interval resamples the model
and its sample draw together, 2 degrees of freedom); fused_h32 and b512_h32 train their own models (Adam's fused kernel
rounds differently; b512 trains otherwise), so their interval is Welch's over the two sets of seeds. CQL: one training
seed per model seed (seed S on the log + that model's samples), evaluated on SUMO seeds 100-102.
"""

from __future__ import annotations

import argparse
import csv
import json
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[2]))

from tsc_goda.report import t_quantile, welch_diff  # noqa: E402

VARIANTS = {"h32": "32 Heun steps (the cpu profile's)", "h16": "16 Heun steps", "h64": "64 Heun steps",
            "fused_h32": "32 steps, fused Adam", "b512_h32": "fused Adam, batch 512 x 5 000 steps"}
PAIRED = {"h16", "h64"}
COMPARISONS = 4
MEASURES = (  # (column, path in quality.json / metadata.json, what it is)
    ("mean_rhat", ("goda", "mean_rhat"), "mean r-hat(s') of the samples (higher: closer to the goal)"),
    ("min_l2", ("goda", "min_l2"), "mean L2 of a sample's (s, a) to the nearest real one (standardised)"),
    ("dynamics_error_vs_real", ("goda", "dynamics_error_vs_real"),
     "dynamics error / the real held-out one (after projection)"),
    ("raw_dynamics_error_vs_real", ("goda", "before_projection", "dynamics_error_vs_real"),
     "the same before the validity projection"),
    ("needed_projection", ("validity", "needed_projection"), "share of samples the projection changed"),
    ("train_seconds", ("timings", "train_seconds"), "diffusion training s (two jobs on 2 cores)"),
    ("sample_seconds", ("timings", "sample_seconds"), "sampling s (20 000 samples; two jobs on 2 cores)"),
)


def dig(d: dict, path: tuple) -> float:
    for k in path:
        if k not in d:  # a sampling from another run's model has no training of its own
            return float("nan")
        d = d[k]
    return float(d)


def runs(raw: Path) -> list[dict]:
    rows = []
    for v in VARIANTS:
        for folder in sorted((raw / "aug").glob(f"{v}_s*")):
            if not (folder / "quality.json").exists():
                continue
            seed = int(folder.name.rsplit("_s", 1)[1])
            meta = json.loads((folder / "metadata.json").read_text())
            src = {**json.loads((folder / "quality.json").read_text()), "timings": meta["timings"]}
            row = {"variant": v, "seed": seed, "heun_steps": meta["settings"]["heun_steps_used"],
                   "fused_adam": (meta["settings"].get("train") or {}).get("fused_adam", False),  # from_model: h32's
                   **{c: dig(src, p) for c, p, _ in MEASURES}}
            m = raw / "down" / f"{v}_s{seed}" / "m.json"
            row["cql_travel_time"] = json.loads(m.read_text())["average_travel_time"] if m.exists() else float("nan")
            rows.append(row)
    return rows


def spread(x: np.ndarray) -> str:
    return f"{x.mean():.4g} ± {x.std(ddof=1):.2g}" if len(x) > 1 else f"{x.mean():.4g}"


def paired_diff(a: np.ndarray, b: np.ndarray, level: float) -> tuple[float, float, float]:
    d = a - b
    if len(d) < 2 or np.ptp(d) == 0:
        return float(d.mean()), float("nan"), float("nan")
    half = t_quantile(0.5 + level / 2, len(d) - 1) * d.std(ddof=1) / np.sqrt(len(d))
    return float(d.mean()), float(d.mean() - half), float(d.mean() + half)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("raw", type=Path)
    p.add_argument("--out", type=Path, default=HERE)
    a = p.parse_args(argv)
    rows = runs(a.raw)
    if not rows:
        raise SystemExit(f"{a.raw}: no finished augmentation (aug/<variant>_s<S>/quality.json)")
    a.out.mkdir(parents=True, exist_ok=True)
    with open(a.out / "heun.csv", "w", newline="") as f:
        w = csv.DictWriter(f, list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    by = {v: sorted((r for r in rows if r["variant"] == v), key=lambda r: r["seed"]) for v in VARIANTS}
    shown = [v for v in VARIANTS if by[v]]
    level = 1 - 0.05 / COMPARISONS
    measures = [(c, what) for c, _, what in MEASURES] + [("cql_travel_time", "CQL travel time (s), log + samples")]
    lines = [f"# Heun steps and Adam's kernel: GODA at the cpu profile, model seeds "
             f"{', '.join(str(r['seed']) for r in by['h32'])}", "",
             "Mean ± std over model seeds; − h32: the difference to 32 steps with a 95 % interval, Bonferroni over "
             f"{COMPARISONS} comparisons (paired by model seed for 16 and 64 steps, Welch for the fused-Adam models).",
             "", "| measure | " + " | ".join(VARIANTS[v] for v in shown) + " | "
             + " | ".join(f"{v} − h32" for v in shown if v != "h32") + " |",
             "|---|" + "---|" * (2 * len(shown) - 1)]
    for c, what in measures:
        vals = {v: np.array([r[c] for r in by[v]], dtype=float) for v in shown}
        if all(np.isnan(x).all() for x in vals.values()):
            continue
        cells = [spread(x[np.isfinite(x)]) if np.isfinite(x).any() else "—" for x in vals.values()]
        diffs = []
        for v in shown:
            if v == "h32":
                continue
            x, y = vals[v], vals["h32"]
            if not (np.isfinite(x).all() and np.isfinite(y).all() and len(x) and len(y)):
                diffs.append("—")
                continue
            if v in PAIRED and len(x) == len(y):
                d, lo, hi = paired_diff(x, y, level)
            else:
                d, lo, hi = welch_diff([x], [y], level)
            diffs.append(f"{d:+.3g} [{lo:+.3g}, {hi:+.3g}]")
        lines.append(f"| {what} | " + " | ".join(cells) + " | " + " | ".join(diffs) + " |")
    (a.out / "heun.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
