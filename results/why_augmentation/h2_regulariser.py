"""H2: do SynthER's samples help as information or as a regulariser? (issue 50, hypothesis 2)

Two synthetic sets that keep what a regulariser would give and remove what information would:
- `permuted`: SynthER's samples with their actions permuted across rows (seed 0): the same states, rewards and next
  states, the same action frequencies, but no link between a row's action and its outcome;
- `jittered`: as many rows as SynthER's, drawn from the real log with replacement (seed 0), each continuous column
  (observations, reward, next observations) plus Gaussian noise of `--jitter` times the column's standard deviation
  over the log; the actions kept. Real dynamics, no generated ones.
and, for H1 (is GODA's goal only a reweighting of states?), with `--goda`:
- `resampled`: SynthER's samples drawn with replacement (seed 0) so that their reward histogram is GODA's (the
  quality check's 30 bins over the real log's reward range, each row weighted by GODA's share of its bin over
  SynthER's; as many rows as SynthER's). If it matches GODA, the goal acted by moving the reward distribution.
Each is trained on beside the log (the grid's mixed protocol: the union, uniform sampling), with the grid's
learners and budgets, and every policy evaluated on SUMO seeds 100-102. If permuted SynthER helps as much as
SynthER, its rows' actions carry no information the learner uses; if jittered copies help as much, the generator's
novelty does not matter either.

Usage: python results/why_augmentation/h2_regulariser.py --name NAME --log LOG/dataset.npz --synther AUG/dataset.npz
       [--goda AUG2/dataset.npz] --scenario jinan_1 [--learners cql,bcq_tau0.1] [--seeds 0,1,2] [--workers 2] --work DIR
       [--out results/why_augmentation]
Runs are cached under DIR (a finished evaluation is not run again); the rows go to OUT/h2_NAME.csv.
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
from tsc_goda import data  # noqa: E402

LEARNERS = {"cql": ["--algo", "cql", "--steps", "10000"],
            "bcq_tau0.1": ["--algo", "bcq", "--steps", "5000", "--bcq-threshold", "0.1"]}
"""the evidence grid's learners and budgets (experiments/paper_tsc_cpu.toml)"""


def permuted(syn: dict, seed: int = 0) -> dict:
    out = dict(syn)
    out["actions"] = syn["actions"][np.random.default_rng(seed).permutation(len(syn["actions"]))]
    return out


def jittered(real: dict, n: int, scale: float, seed: int = 0) -> dict:
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, len(real["actions"]), n)
    out = {k: v[idx].copy() for k, v in real.items()}
    for k in ("observations", "next_observations", "rewards"):
        sd = real[k].std(0)
        out[k] = (out[k] + rng.normal(0.0, 1.0, out[k].shape) * scale * sd).astype(np.float32)
    out["is_synthetic"] = np.ones(n, bool)
    return out


def resampled(syn: dict, goda: dict, real: dict, bins: int = 30, seed: int = 0) -> dict:
    edges = np.linspace(float(real["rewards"].min()), float(real["rewards"].max()), bins + 1)

    def share(r):
        return np.bincount(np.clip(np.searchsorted(edges, r, side="right") - 1, 0, bins - 1), minlength=bins) / len(r)

    b_syn = np.clip(np.searchsorted(edges, syn["rewards"], side="right") - 1, 0, bins - 1)
    w = (share(goda["rewards"]) / np.maximum(share(syn["rewards"]), 1e-12))[b_syn]
    if not w.sum():
        raise SystemExit("SynthER has no sample in any bin GODA's rewards fall in")
    idx = np.random.default_rng(seed).choice(len(w), len(w), p=w / w.sum())
    return {k: v[idx] for k, v in syn.items()}


def run(cmd: list[str], done: Path) -> None:
    if done.is_file():
        return
    res = subprocess.run([sys.executable, "-m", *cmd], capture_output=True, text=True, cwd=Path(__file__).parents[2],
                         env=dict(os.environ, OMP_NUM_THREADS="1", MKL_NUM_THREADS="1"))
    if res.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed:\n{res.stderr[-2000:]}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--name", required=True)
    ap.add_argument("--log", required=True)
    ap.add_argument("--synther", required=True)
    ap.add_argument("--goda", default=None, help="GODA's samples of the same log: adds the `resampled` set")
    ap.add_argument("--scenario", default="jinan_1")
    ap.add_argument("--learners", default="cql,bcq_tau0.1")
    ap.add_argument("--seeds", default="0,1,2")
    ap.add_argument("--jitter", type=float, default=0.1)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--work", required=True)
    ap.add_argument("--out", default=str(Path(__file__).resolve().parent))
    args = ap.parse_args()
    work = Path(args.work)
    real, meta = data.load(args.log)
    syn, syn_meta = data.load(args.synther)
    sets = {}
    makers = {"permuted": lambda: permuted(syn), "jittered": lambda: jittered(real, len(syn["actions"]), args.jitter)}
    if args.goda:
        makers["resampled"] = lambda: resampled(syn, data.load(args.goda)[0], real)
    for kind, arrays in makers.items():
        path = work / "sets" / kind / "dataset.npz"
        if not path.is_file():
            data.save(path.parent, arrays(), dict(syn_meta, h2={"kind": kind, "log": args.log, "synther": args.synther,
                                                                  "goda": args.goda, "jitter": args.jitter}))
        sets[kind] = path
    jobs = []
    for kind, path in sets.items():
        for ln in args.learners.split(","):
            for seed in map(int, args.seeds.split(",")):
                run_dir = work / "runs" / f"{kind}__{ln}__seed{seed}"
                jobs.append((kind, ln, seed, run_dir, path))

    def one(job):
        kind, ln, seed, run_dir, path = job
        run(["tsc_goda.train", *LEARNERS[ln], "--seed", str(seed), "--dataset", args.log, "--dataset", str(path),
             "--threads", "1", "--quiet", "--overwrite", "--out", str(run_dir)], run_dir / "policy.pt")
        m = run_dir / "m.json"
        run(["tsc_goda.evaluate", "--policy", str(run_dir / "policy.pt"), "--scenario", args.scenario, "--episodes",
             "3", "--seed", "100", "--quiet", "--json", str(m)], m)
        return {"log": args.name, "set": kind, "learner": ln, "seed": seed,
                "average_travel_time": json.loads(m.read_text())["average_travel_time"]}

    with ThreadPoolExecutor(args.workers) as pool:
        rows = list(pool.map(one, jobs))
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    with open(out / f"h2_{args.name}.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    for r in rows:
        print(r)


if __name__ == "__main__":
    main()
