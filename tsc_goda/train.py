"""`python -m tsc_goda.train`: train an offline learner (bc, bcq, cql, datalight) on one or more datasets.

The union of the given datasets is used (real + synthetic mixed, GODA's setting); `--synthetic-weight W` makes a
fraction W of every batch synthetic, `--synthetic-only` drops the real rows. Writes RUN/policy.pt (weights + config +
observation spec; loads with weights_only=True), RUN/metrics.csv (losses every --log-every steps), RUN/config.json.
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import os
import shutil
import time
from dataclasses import asdict
from pathlib import Path

import numpy as np
import torch

import tsc_goda
from tsc_goda import cli, data
from tsc_goda.algos import ALGOS
from tsc_goda.algos.common import LearnerConfig, ReplayData, to_device
from tsc_goda.algos.datalight import COMPILE_MIN_STEPS, datalight_structure
from tsc_goda.algos.policy import policy_payload
from tsc_goda.errors import UsageError, unknown


def build_parser() -> argparse.ArgumentParser:
    p = cli.parser("python -m tsc_goda.train", __doc__.splitlines()[0])
    p.add_argument("--algo", required=True, help="bc, bcq, cql, datalight")
    p.add_argument("--dataset", action="append", default=None, help="dataset.npz (repeat for a union); default: "
                   "the most recent log under runs/collect/")
    p.add_argument("--steps", type=int, default=20_000)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", default=None, help="run folder; default runs/train/<dataset>__<algo>__seed<S> (a new "
                   "one if that exists)")
    p.add_argument("--overwrite", action="store_true")
    p.add_argument("--resume", action="store_true", help="continue from RUN/checkpoint.pt")
    p.add_argument("--synthetic-weight", type=float, default=None, help="fraction of each batch drawn from "
                   "synthetic rows (default: uniform over the union)")
    p.add_argument("--synthetic-only", action="store_true", help="train on the synthetic rows alone")
    p.add_argument("--gamma", type=float, default=None, help="discount (default: the learner's, see ALGO_DEFAULTS)")
    p.add_argument("--lr", type=float, default=3e-4)
    p.add_argument("--batch-size", type=int, default=256)
    p.add_argument("--hidden", type=int, default=256)
    p.add_argument("--alpha", type=float, default=None, help="CQL / DataLight conservative weight (default: the "
                   "learner's)")
    p.add_argument("--reward-scale", default=None, help="multiply rewards by this in training, or 'auto' = 1 / std "
                   "of the training rewards (default: the learner's)")
    p.add_argument("--bcq-threshold", type=float, default=0.3)
    p.add_argument("--attention-dim", type=int, default=32, help="DataLight: embedding width of the attention")
    p.add_argument("--attention-heads", type=int, default=4, help="DataLight: heads per self-attention")
    p.add_argument("--log-every", type=int, default=250)
    p.add_argument("--checkpoint-every", type=int, default=5000)
    p.add_argument("--snapshot-every", type=int, default=0, help="also write the policy every N steps to "
                   "RUN/snapshots/policy_stepNNNNNNN.pt, for travel-time learning curves (`python -m tsc_goda.curve "
                   "RUN`); 0: none")
    p.add_argument("--compile", default="auto", choices=("auto", "on", "off"), help="DataLight: run its training "
                   f"forwards through torch.compile (auto: from {COMPILE_MIN_STEPS} steps, where a C++ compiler is "
                   "found; a failed compilation falls back to eager with a warning)")
    p.add_argument("--device", default="auto", choices=("auto", "cpu", "cuda"), help="auto: CUDA where a GPU is "
                   "visible, else the CPU (the policy file is written for the CPU either way)")
    p.add_argument("--threads", type=int, default=None)
    p.add_argument("--quiet", action="store_true")
    p.add_argument("--inject-nan-at-step", type=int, default=None, help=argparse.SUPPRESS)
    return p


def parse_args(argv=None) -> argparse.Namespace:
    return build_parser().parse_args(argv)


# Per-learner defaults for what the learner's paper sets; everything else is shared (LearnerConfig). Why each:
# - datalight: gamma 0.8 and reward scale 0.25 (the pressure weight -0.25), the XLight family's configuration that
#   DataLight's published code builds on (recalled from the published configuration; the GPL code was not
#   consulted).
# - cql / bcq / bc: gamma 0.95, raw rewards, alpha 1 (CQL's alpha vs the reward scale, measured: results/learners/).
ALGO_DEFAULTS = {
    "datalight": {"gamma": 0.8, "reward_scale": 0.25, "alpha": 1.0},
    "cql": {"gamma": 0.95, "reward_scale": 1.0, "alpha": 1.0},
    "bcq": {"gamma": 0.95, "reward_scale": 1.0, "alpha": 1.0},
    "bc": {"gamma": 0.95, "reward_scale": 1.0, "alpha": 1.0},
}


def resolve_learner_defaults(args, rewards: np.ndarray) -> None:
    d = ALGO_DEFAULTS.get(args.algo, ALGO_DEFAULTS["cql"])
    args.gamma = d["gamma"] if args.gamma is None else args.gamma
    args.alpha = d["alpha"] if args.alpha is None else args.alpha
    scale = d["reward_scale"] if args.reward_scale is None else args.reward_scale  # (checked by check_options)
    args.reward_scale = 1.0 / max(float(np.std(rewards)), 1e-6) if scale == "auto" else float(scale)


def load_union(paths: list[str], synthetic_only: bool) -> tuple[list[dict], dict]:
    parts, metas = [], []
    for pth in paths:
        d, m = data.load(pth)
        parts.append(d)
        metas.append(m)
    feats = [m.get("observation_features") for m in metas]
    ref = next((f for f in feats if f), None)
    for pth, f in zip(paths, feats, strict=True):
        if f and ref and f != ref:
            raise UsageError(f"dataset '{pth}' has other observation features than '{paths[0]}'; "
                             "all datasets must come from the same observation")
    if synthetic_only:
        parts = [d for d in parts if "is_synthetic" in d and d["is_synthetic"].all()]
        if not parts:
            raise UsageError("--synthetic-only: none of the datasets is synthetic")
    base = next((m for m in metas if "observation_features" in m), metas[0])
    return parts, base


def compiles(args) -> bool:
    """Whether this training compiles its forwards (`--compile`; DataLight only)."""
    if args.algo != "datalight" or args.compile == "off":
        return False
    return args.compile == "on" or (args.steps >= COMPILE_MIN_STEPS and any(
        shutil.which(c) for c in (os.environ.get("CXX", "c++"), "g++", "clang++")))


def check_options(args) -> None:
    """Refuse bad option values before any file is read (the grid runs this for each of its trainings before it
    starts any stage)."""
    if args.algo not in ALGOS:
        raise unknown("algo", args.algo, ALGOS)
    cli.require_positive(args, "steps", "lr", "batch_size", "hidden", "log_every", "checkpoint_every")
    if args.snapshot_every < 0:
        raise UsageError(f"--snapshot-every must be >= 0; got {args.snapshot_every}")
    if args.synthetic_weight is not None and not 0 <= args.synthetic_weight <= 1:
        raise UsageError(f"--synthetic-weight must be in [0, 1]; got {args.synthetic_weight}")
    if args.bcq_threshold is not None and not 0 < args.bcq_threshold <= 1:
        raise UsageError(f"--bcq-threshold must be in (0, 1]; got {args.bcq_threshold}")
    if args.alpha is not None and args.alpha < 0:
        raise UsageError(f"--alpha must be >= 0; got {args.alpha}")
    if args.gamma is not None and not 0 <= args.gamma < 1:
        raise UsageError(f"--gamma must be in [0, 1); got {args.gamma}")
    if args.reward_scale not in (None, "auto"):
        try:
            ok = float(args.reward_scale) > 0
        except ValueError:
            raise UsageError(f"--reward-scale must be a positive number or 'auto'; got {args.reward_scale}") from None
        if not ok:
            raise UsageError(f"--reward-scale must be positive; got {args.reward_scale}")
    cli.resolve_device(args.device)  # --device cuda without a GPU: refused here, before any file is written
    if args.attention_dim < 1 or args.attention_heads < 1 or args.attention_dim % args.attention_heads:
        raise UsageError(f"--attention-dim ({args.attention_dim}) must be a positive multiple of --attention-heads "
                         f"({args.attention_heads})")


def train(args) -> dict:
    check_options(args)
    if args.threads:
        torch.set_num_threads(args.threads)
    if not args.dataset:
        args.dataset = [str(cli.latest_run_file("collect", "dataset.npz", "--dataset",
                                                "collect one with `python -m tsc_goda.collect`"))]
        print(f"training on the most recent log: {args.dataset[0]}", flush=True)
    if args.out is None:
        if args.resume:
            raise UsageError("--resume needs the --out of the run to continue")
        args.out = str(cli.default_run_dir("train", Path(args.dataset[-1]).parent.name, args.algo,
                                           f"seed{args.seed}"))
    parts, meta = load_union(args.dataset, args.synthetic_only)
    resolve_learner_defaults(args, np.concatenate([p["rewards"] for p in parts]))
    n_actions = len(meta.get("action_phases") or []) or int(max(p["actions"].max() for p in parts)) + 1
    obs_dim = parts[0]["observations"].shape[1]
    structure = datalight_structure(meta.get("observation_features") or [], meta.get("action_phases") or [],
                                    meta.get("tls_phases")) \
        if args.algo == "datalight" else None
    out = cli.resumable_out_dir(args.out, args.resume, args.overwrite)
    if not args.quiet:
        print(f"training into {out}", flush=True)
    torch.manual_seed(args.seed)
    device = cli.resolve_device(args.device)
    replay = ReplayData(parts, args.synthetic_weight, device, args.reward_scale)
    cfg = LearnerConfig(gamma=args.gamma, lr=args.lr, batch_size=args.batch_size, hidden=args.hidden,
                        alpha=args.alpha, bcq_threshold=args.bcq_threshold, attention_dim=args.attention_dim,
                        attention_heads=args.attention_heads, reward_scale=args.reward_scale)
    learner = ALGOS[args.algo](obs_dim, n_actions, cfg, replay.obs_mean, replay.obs_std, structure)
    to_device(learner, device)
    if compiles(args):
        learner.compile()
    gen = torch.Generator().manual_seed(args.seed)
    step, rows = 0, []
    if args.resume:
        ck = torch.load(out / "checkpoint.pt", weights_only=True, map_location=device)
        learner.load(ck["learner"])
        gen.set_state(ck["generator"].cpu())  # the sampling generator is a CPU one, whatever the device
        step = int(ck["step"])
        rows = json.loads(ck["metrics"])
    config = {"algo": args.algo, "datasets": [str(Path(d).resolve()) for d in args.dataset], "steps": args.steps,
              "seed": args.seed, "learner": asdict(cfg), "synthetic_weight": args.synthetic_weight,
              "synthetic_only": args.synthetic_only, "device": device, "transitions": replay.n, "synthetic_transitions":
              replay.n_synthetic, "package_version": tsc_goda.__version__}
    data.atomic_write_json(out / "config.json", config)
    bar = cli.progress(args.steps, f"train {args.algo}", args.quiet, unit="step")
    bar.update(step)
    acc: dict[str, list[float]] = {}
    t0 = time.perf_counter()
    if args.snapshot_every and step == 0:  # the untrained policy: where the curve starts
        (out / "snapshots").mkdir(exist_ok=True)
        data.atomic_torch_save(out / "snapshots" / "policy_step0000000.pt",
                               policy_payload(args.algo, cfg, obs_dim, n_actions, structure, learner.acting(),
                                              _spec_meta(meta)))
    while step < args.steps:
        losses = learner.update(replay.sample(cfg.batch_size, gen))
        if args.inject_nan_at_step is not None and step == args.inject_nan_at_step:  # testing aid
            losses["loss"] = float("nan")
        if not np.isfinite(losses["loss"]):
            bar.close()
            raise UsageError(f"training diverged (loss {losses['loss']}) at step {step}; the last checkpoint is "
                             f"kept in {out / 'checkpoint.pt'}; lower --lr and run again (or --resume)")
        for k, v in losses.items():
            acc.setdefault(k, []).append(v)
        step += 1
        bar.update(1)
        if step % args.log_every == 0 or step == args.steps:
            row = {"step": step, **{k: float(np.mean(v)) for k, v in acc.items()}}
            rows.append(row)
            acc = {}
            bar.set_postfix(loss=f"{row['loss']:.4f}")
        if args.snapshot_every and (step % args.snapshot_every == 0 or step == args.steps):
            (out / "snapshots").mkdir(exist_ok=True)
            data.atomic_torch_save(out / "snapshots" / f"policy_step{step:07d}.pt",
                                   policy_payload(args.algo, cfg, obs_dim, n_actions, structure, learner.acting(),
                                                  _spec_meta(meta)))
        if step % args.checkpoint_every == 0 or step == args.steps:
            ckpt = {"learner": learner.state(), "generator": gen.get_state(), "step": step,
                    "metrics": json.dumps(rows)}
            data.atomic_torch_save(out / "checkpoint.pt", ckpt)
    bar.close()
    payload = policy_payload(args.algo, cfg, obs_dim, n_actions, structure, learner.acting(), _spec_meta(meta))
    data.atomic_torch_save(out / "policy.pt", payload)
    _write_metrics(out / "metrics.csv", rows)
    (out / "checkpoint.pt").unlink(missing_ok=True)
    config["train_seconds"] = round(time.perf_counter() - t0, 2)
    data.atomic_write_json(out / "config.json", config)
    return config, learner


def _spec_meta(meta: dict) -> dict:
    """What a policy file records about the data it was trained on (checked when it is evaluated)."""
    spec_meta = {k: meta.get(k) for k in ("observation", "observation_features", "action_phases", "reward",
                                          "delta_time", "yellow_time", "phases")}
    spec_meta["observation_spec"] = meta.get("observation_spec")
    return spec_meta


def _write_metrics(path: Path, rows: list[dict]) -> None:
    keys = sorted({k for r in rows for k in r}, key=lambda k: (k != "step", k))
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=keys)
    w.writeheader()
    w.writerows(rows)
    data.atomic_write_bytes(path, lambda f: f.write(buf.getvalue().encode()))


def run(args: argparse.Namespace) -> Path:
    """Train the learner `args` describe (the parsed command line); returns its `policy.pt`."""
    cfg, _ = train(args)
    print(f"wrote {Path(args.out) / 'policy.pt'}: {args.algo}, {cfg['steps']} steps on {cfg['transitions']} "
          f"transitions ({cfg['synthetic_transitions']} synthetic) in {cfg['train_seconds']} s")
    return Path(args.out) / "policy.pt"


def main(argv=None) -> int:
    run(parse_args(argv))
    return 0


cli.callable_stage(__name__)  # tsc_goda.train(...) is tsc_goda.api.train(...)


if __name__ == "__main__":
    raise SystemExit(cli.run_main(main, interrupted=cli.RESUME_CHECKPOINT))
