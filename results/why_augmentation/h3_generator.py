"""H3: is the generator under-trained at the cpu profile? (issue 50, hypothesis 3)

GODA as the paper has it (its goals, samples as the denoiser gives them: `--count-transform none --validity none`,
the grid's `goda_paper`) trained for 5 000 and 20 000 steps (the cpu profile: 10 000) and at width 512 (the cpu
profile: 256) for 10 000 steps, one model seed each, beside the grid's own 10 000-step models (`--reference`). On
the raw samples: action consistency (the next state's phase, the argmax of its phase block, is the action:
the environment sets it so in every real row), the shares of actions that the log's controller's rule allows from
the sampled state (results/tsc_cpu/why/analyse.py: the fixed-time cycle's keep-or-next, Advanced-MP's rule within
half a vehicle), |r - r_hat(s')| (the sampled reward against the reward the sampled
next state implies: 0 on every real row), and from quality.json the dynamics error relative to the real held-out
one and the mean standardised L2 to the nearest real (s, a). If the numbers keep improving from 10 000 to 20 000
steps or with width, the cpu profile's generator is under-trained.

Usage: python results/why_augmentation/h3_generator.py --log LOG/dataset.npz --work DIR
       [--reference NAME=AUG_DIR ...] [--out results/why_augmentation]
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
from tsc_goda import data  # noqa: E402
from tsc_goda.diffusion.transitions import phase_columns  # noqa: E402
from tsc_goda.env.observations import dataset_reward_spec, reward_from_next  # noqa: E402

PAPER = ["--method", "goda", "--profile", "cpu", "--samples", "20000", "--goal-scale", "1.2", "--top-n", "0.1",
         "--goal-selection", "return", "--goal-ranking", "global", "--count-transform", "none", "--validity", "none"]
"""the grid's goda_paper augment (experiments/paper_protocol_eps0.toml)"""
VARIANTS = {"steps_5000": ["--steps", "5000"], "steps_20000": ["--steps", "20000"],
            "width_512": ["--width", "512"]}


def _why():
    import importlib.util

    spec = importlib.util.spec_from_file_location("why_analyse", ROOT / "results" / "tsc_cpu" / "why" / "analyse.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def measures(aug_dir: Path) -> dict:
    d, meta = data.load(aug_dir / "dataset.npz")
    names = meta["observation_features"]
    ph = phase_columns(meta["observation_spec"])
    r_hat = reward_from_next(d["next_observations"], dataset_reward_spec(meta), names)
    q = json.loads((aug_dir / "quality.json").read_text())["goda"]
    why = _why().describe(d, meta)
    return {"action_consistency": float((d["next_observations"][:, ph].argmax(1) == d["actions"]).mean()),
            "follows_fixed_cycle": why["follows_fixed_cycle"], "advanced_mp_rule": why["advanced_mp_rule_tol0.5"],
            "mean_abs_r_minus_rhat": float(np.abs(d["rewards"] - r_hat).mean()),
            "dynamics_error_vs_real": float(q["dynamics_error_vs_real"]), "min_l2": float(q["min_l2"]),
            "mean_rhat": float(r_hat.mean()),
            "train_seconds": float(json.loads((aug_dir / "metadata.json").read_text())["timings"]["train_seconds"])}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--log", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--reference", action="append", default=[], metavar="NAME=AUG_DIR")
    ap.add_argument("--out", default=str(Path(__file__).resolve().parent))
    args = ap.parse_args()
    rows = []
    for spec in args.reference:
        name, _, path = spec.partition("=")
        rows.append({"model": name, **measures(Path(path))})
    for name, extra in VARIANTS.items():
        out = Path(args.work) / name
        if not (out / "quality.json").is_file():
            res = subprocess.run([sys.executable, "-m", "tsc_goda.augment", "--dataset", args.log, *PAPER, *extra,
                                  "--seed", "0", "--threads", "1", "--quiet", "--overwrite", "--out", str(out)],
                                 capture_output=True, text=True, cwd=ROOT, env=dict(os.environ, OMP_NUM_THREADS="1"))
            if res.returncode != 0:
                raise SystemExit(f"augment {name} failed:\n{res.stderr[-2000:]}")
        rows.append({"model": name, **measures(out)})
        print(rows[-1], flush=True)
    dest = Path(args.out)
    dest.mkdir(parents=True, exist_ok=True)
    with open(dest / "h3_generator.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


if __name__ == "__main__":
    main()
