"""GODA's denoiser with a 32-wide noise and goal embedding against the default 128 (issue "Throughput", lever 5):
`python results/throughput/emb_dim/emb_dim_table.py AUG DOWN [--out DIR]`.

AUG holds one folder per augmentation, `e128_s<S>` and `e32_s<S>` (`python -m tsc_goda.augment --dataset LOG --method
goda --profile cpu --samples 20000 --seed S --goal-scale 1.2 --top-n 0.1 --goal-selection return --threads 1 --out
AUG/e32_sS --emb-dim 32`, and the same without `--emb-dim` for e128); DOWN one folder per CQL policy,
`<variant>_a<S>_c<C>/m.json` (`tsc_goda.train --algo cql --steps 10000 --seed C` on the log plus augmentation S, or on
the log alone as `none_anone_c<C>`, then `tsc_goda.evaluate --scenario jinan_1 --episodes 3 --seed 100`).

Writes DIR/emb_dim.md and DIR/emb_dim.csv (default DIR: beside this file): per variant the samples' quality
(quality.json: mean r-hat of the samples, their min-L2 to the real transitions, their dynamics error against the
real held-out one, before and after the validity projection, the share the projection changed), the trainer's
seconds, and CQL's travel time; mean +- std over the augmentation seeds, and 32 - 128 with Welch's 95 % interval
over the augmentation seeds (a CQL figure is first averaged over an augmentation's CQL seeds, so the interval
counts the diffusion run's spread, not only the learner's).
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

from tsc_goda.report import welch_diff  # noqa: E402

VARIANTS = {"e128": "embedding 128 (default)", "e32": "embedding 32"}
QUALITY = (  # (column, path in quality.json / metadata.json, what it is)
    ("mean_rhat", ("goda", "mean_rhat"), "mean r-hat(s') of the samples (higher: closer to the goal)"),
    ("min_l2", ("goda", "min_l2"), "mean L2 of a sample's (s, a) to the nearest real one (standardised; real "
     "held-out ones: below)"),
    ("dynamics_error_vs_real", ("goda", "dynamics_error_vs_real"),
     "dynamics error / the real held-out one (after projection)"),
    ("raw_dynamics_error_vs_real", ("goda", "before_projection", "dynamics_error_vs_real"),
     "the same before the validity projection"),
    ("raw_min_l2", ("goda", "before_projection", "min_l2"), "min-L2 before the projection"),
    ("needed_projection", ("validity", "needed_projection"), "share of samples the projection changed"),
    ("train_seconds", ("timings", "train_seconds"), "diffusion training wall seconds (two runs shared 2 cores)"),
)


def dig(d: dict, path: tuple) -> float:
    for k in path:
        d = d[k]
    return float(d)


def runs(aug: Path, down: Path) -> list[dict]:
    rows = []
    for v in VARIANTS:
        for folder in sorted(aug.glob(f"{v}_s*")):
            if not (folder / "quality.json").exists():
                continue
            seed = int(folder.name.rsplit("_s", 1)[1])
            src = {**json.loads((folder / "quality.json").read_text()),
                   "timings": json.loads((folder / "metadata.json").read_text())["timings"]}
            cql = [json.loads(m.read_text())["average_travel_time"]
                   for m in sorted(down.glob(f"{v}_a{seed}_c*/m.json"))]
            rows.append({"variant": v, "seed": seed, **{c: dig(src, p) for c, p, _ in QUALITY},
                         "real_heldout_min_l2": dig(src, ("real", "heldout_min_l2")),
                         "cql_seeds": len(cql), "cql_travel_time": float(np.mean(cql)) if cql else float("nan")})
    return rows


def spread(x: np.ndarray) -> str:
    return f"{x.mean():.4g} ± {x.std(ddof=1):.2g}" if len(x) > 1 else f"{x.mean():.4g}"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("aug", type=Path)
    p.add_argument("down", type=Path)
    p.add_argument("--out", type=Path, default=HERE)
    a = p.parse_args(argv)
    rows = runs(a.aug, a.down)
    if not rows:
        raise SystemExit(f"{a.aug}: no finished augmentation (e128_s*/quality.json, e32_s*/quality.json)")
    a.out.mkdir(parents=True, exist_ok=True)
    cols = list(rows[0])
    with open(a.out / "emb_dim.csv", "w", newline="") as f:
        w = csv.DictWriter(f, cols)
        w.writeheader()
        w.writerows(rows)
    by = {v: [r for r in rows if r["variant"] == v] for v in VARIANTS}
    measures = [(c, what) for c, _, what in QUALITY] + [("cql_travel_time", "CQL travel time (s), 3-seed mean per "
                                                         "augmentation")]
    lines = [f"# GODA's denoiser: embedding 32 vs 128 ({len(by['e128'])} and {len(by['e32'])} augmentation seeds)", "",
             "| measure | " + " | ".join(VARIANTS.values()) + " | 32 − 128 [Welch 95 %] |", "|---|---|---|---|"]
    for c, what in measures:
        vals = {v: np.array([r[c] for r in by[v] if np.isfinite(r[c])]) for v in VARIANTS}
        if any(len(x) == 0 for x in vals.values()):
            continue
        d, lo, hi = welch_diff([vals["e32"]], [vals["e128"]])
        lines.append(f"| {what} | {spread(vals['e128'])} | {spread(vals['e32'])} | {d:+.3g} [{lo:+.3g}, {hi:+.3g}] |")
    held = np.array([r["real_heldout_min_l2"] for r in rows])
    lines += ["", f"Real transitions the quality check holds out of its reference set lie {spread(held)} from their "
              "nearest reference (s, a) (the same min-L2): a sample set at that distance is as close to the log as "
              "unseen real data is; the dynamics error is a ratio to the held-out real transitions' (1 = as "
              "predictable as real data)."]
    alone = sorted(a.down.glob("none_anone_c*/m.json"))
    if alone:
        tt = np.array([json.loads(m.read_text())["average_travel_time"] for m in alone])
        lines += ["", f"CQL on the log alone: {spread(tt)} s over {len(tt)} seeds."]
    (a.out / "emb_dim.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
