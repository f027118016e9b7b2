"""`python -m tsc_goda.augment`: train GODA (or SynthER) on an offline log and write synthetic transitions.

GODA (Huang, Wu & Boulet, TMLR 2025): an EDM diffusion model over x = [s, one-hot(a), r, s'] conditioned on goals
(RTG, timestep) through adaptive gated conditioning; new samples are drawn for selected, scaled high-RTG goals.
SynthER (Lu et al., NeurIPS 2023): the same EDM and data path, unconditional residual MLP.

Choices where the paper is silent (each an option): every dimension standardised (sigma_data = 1); the decoded
action is the argmax of its one-hot block; generated samples are projected onto the observation spec
(`--validity project`); `--top-n` defaults to 0.1 of the trajectories for TSC logs (~100 trajectories, where the
paper's n = 50 would keep half the data); synthetic rows carry intersection_ids = -1, episode_ids = -1, and for
SynthER (no goal) returns_to_go = 0 and timesteps = -1.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import time
from dataclasses import asdict, replace
from pathlib import Path

import numpy as np
import torch

import tsc_goda
from tsc_goda import cli, data
from tsc_goda.diffusion.denoiser import CONDITIONINGS, DenoiserConfig, check_emb_dim, count_parameters
from tsc_goda.diffusion.edm import EDMConfig
from tsc_goda.diffusion.goals import GOAL_RANKINGS, GOAL_SELECTIONS, goal_pool, rtg_baseline, sample_goals, scale_goals
from tsc_goda.diffusion.model import ModelConfig, TrainConfig, TransitionDiffusion
from tsc_goda.diffusion.transitions import (
    COUNT_TRANSFORMS,
    VALIDITY_MODES,
    TransitionCodec,
    count_columns,
    make_valid,
)
from tsc_goda.env.observations import dataset_reward_spec
from tsc_goda.errors import UsageError

PROFILES = {
    # seconds, for the tests
    "test": dict(width=64, n_blocks=2, emb_dim=32, steps=300, batch_size=128, heun_steps=16, ema_decay=0.99,
                 checkpoint_every=100, samples=512),
    # ~10 minutes on 2 CPU cores (measured: results/tsc_cpu/budgets/), still shows the goal effect
    "cpu": dict(width=256, n_blocks=4, emb_dim=128, steps=10_000, batch_size=256, heun_steps=32, ema_decay=0.999,
                checkpoint_every=1000, samples=20_000),
    # the paper's settings (GPU recommended)
    "paper": dict(width=512, n_blocks=4, emb_dim=128, steps=100_000, batch_size=256, heun_steps=128,
                  ema_decay=0.999, checkpoint_every=5000, samples=20_000),
}


# SynthER as published (Lu et al., NeurIPS 2023): width 2048, 6 blocks, ReLU, no LayerNorm, embedding 128, batch
# 1024, 100 K steps, 128 Heun steps. In the cpu profile every method trains for the same wall time as GODA's 10 K
# steps (measured with 2 threads, jinan_1 amp log, 73-dim transitions: GODA 20.8 ms/step, matched SynthER 12.6 ms,
# published SynthER 850 ms at batch 1024): matched SynthER 16 K steps, published SynthER 250 steps. The published
# network is badly undertrained at that budget on a CPU: compare against it at the paper profile (GPU).
SYNTHER_PUBLISHED_CPU_STEPS = 250
SYNTHER_MATCHED_CPU_STEPS = 16_000
SYNTHER_PUBLISHED = {
    "paper": dict(width=2048, n_blocks=6, emb_dim=128, steps=100_000, batch_size=1024, heun_steps=128),
    "cpu": dict(width=2048, n_blocks=6, emb_dim=128, steps=SYNTHER_PUBLISHED_CPU_STEPS, batch_size=1024,
                heun_steps=32),
    "test": dict(width=256, n_blocks=6, emb_dim=32, steps=300, batch_size=128, heun_steps=16),
}
SYNTHER_CONFIGS = ("published", "matched")


def build_parser() -> argparse.ArgumentParser:
    p = cli.parser("python -m tsc_goda.augment", __doc__.splitlines()[0])
    p.add_argument("--dataset", default=None, help="offline log (dataset.npz from tsc_goda.collect); default: the "
                   "most recent log under runs/collect/")
    p.add_argument("--method", default="goda", choices=METHODS, help="goda (goal-conditioned transitions), "
                   "synther (unconditional ones), counterfactual (a model of the log's dynamics p(s' | s, a, "
                   "context) asked what every phase would have done at logged states: tsc_goda.diffusion.dynamics)")
    p.add_argument("--support", default=None, choices=("log", "all"),
                   help="counterfactual: ask only for the (shown phase, next phase) switches the log holds (log, the "
                   "default: a model asked about switches it never saw extrapolates; more states are drawn until "
                   "they hold as many pairs as 'all' would ask, or the log runs out), or for every phase (all)")
    p.add_argument("--agreement", type=float, default=None, help="counterfactual: largest spread of the rewards of "
                   f"two independent draws of a (state, phase) kept, in reward units (default {AGREEMENT})")
    p.add_argument("--synther-config", default=None, choices=SYNTHER_CONFIGS,
                   help="SynthER's denoiser: as published (width 2048, 6 ReLU blocks without LayerNorm, batch 1024; "
                        "the default with --profile paper) or matched to GODA's width and depth (the default "
                        "otherwise: the published network costs 850 ms a step and far longer to sample on a CPU)")
    p.add_argument("--samples", type=int, default=None, help="synthetic transitions (default: the profile's)")
    p.add_argument("--goal-selection", default=None, help="return (return-prior), rtg (RTG-prior), random "
                   "(default return; GODA only)")
    p.add_argument("--top-n", type=parse_top_n, default=None, help="trajectories whose goals are used: a whole count "
                   "(e.g. 11), a fraction strictly between 0 and 1 (0.1) or a percentage (10%%); default 0.1")
    p.add_argument("--goal-ranking", default=None, choices=GOAL_RANKINGS,
                   help="how trajectories are ranked for goals: global (the paper's), within (each intersection's "
                        "own top-n), relative (return minus the intersection's mean; conditioned on the relative RTG "
                        "and its baseline, lambda scales the relative part); default global")
    p.add_argument("--goal-scale", type=float, default=None, help="lambda: positive RTG x lambda, negative / lambda "
                   "(default 1.2)")
    p.add_argument("--profile", default="cpu", choices=tuple(PROFILES))
    p.add_argument("--device", default="auto", choices=("auto", "cpu", "cuda"))
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", default=None, help="output folder; default runs/augment/<log>__<method>__seed<S> (a new "
                   "one if that exists)")
    p.add_argument("--overwrite", action="store_true")
    p.add_argument("--resume", action="store_true", help="continue training from OUT/checkpoint.pt")
    p.add_argument("--from-model", default=None, help="skip training: sample from this model.pt")
    p.add_argument("--validity", default="project", choices=VALIDITY_MODES,
                   help="project: counts rounded and clipped, one-hots made one-hot, and r := r_hat(s') where the "
                        "reward is a function of s'; filter: drop samples that would need it; none: keep as sampled")
    p.add_argument("--reward-tolerance", type=float, default=0.5, help="filter: largest |r - r_hat(s')| kept "
                   "(vehicles)")
    p.add_argument("--count-transform", default=None, choices=COUNT_TRANSFORMS,
                   help="transform of count-like features before standardising (inverted after sampling); default "
                        "log1p (measured: results/goda_samples/)")
    p.add_argument("--conditioning", default=None, choices=CONDITIONINGS, help="GODA's denoiser conditioning "
                   "(default agc); the four ablation flags below apply to agc only")
    p.add_argument("--no-gated-skip", action="store_true", help="ablation: remove the long skip connections")
    p.add_argument("--no-gated-residual", action="store_true", help="ablation: remove the residual connections")
    p.add_argument("--skip-without-gate", action="store_true", help="ablation: long skips with fixed omega = 1/2")
    p.add_argument("--residual-without-gate", action="store_true", help="ablation: plain residual x + F(x)")
    p.add_argument("--steps", type=int, default=None, help="override the profile's training steps")
    p.add_argument("--heun-steps", type=int, default=None, help="override the profile's sampler steps")
    p.add_argument("--width", type=int, default=None)
    p.add_argument("--blocks", type=int, default=None)
    p.add_argument("--emb-dim", type=int, default=None, help="noise and goal embedding size (even; default: the "
                   "profile's, 128): GODA's condition projections cost emb-dim x width per block and gate")
    p.add_argument("--batch-size", type=int, default=None)
    p.add_argument("--lr", type=float, default=None, help="Adam learning rate (default 3e-4)")
    p.add_argument("--adam", default="fused", choices=("fused", "loop"), help="Adam's kernel: one fused update of "
                   "every parameter (default), or the per-parameter loop of 0.2.0 (the same steps to float rounding, "
                   "~3x the optimiser's time on a CPU)")
    p.add_argument("--precision", default="fp32", choices=("fp32", "bf16"), help="diffusion training's arithmetic: "
                   "fp32, or bf16 autocast of the denoiser's matrix products (weights, optimiser, loss and sampling "
                   "stay float32; for a GPU with bf16 support)")
    p.add_argument("--sample-batch-size", type=int, default=4096)
    p.add_argument("--threads", type=int, default=None, help="torch CPU threads (default: torch's choice)")
    p.add_argument("--no-quality", action="store_true", help="skip quality.json / quality.png")
    p.add_argument("--quiet", action="store_true")
    p.add_argument("--dry-run", action="store_true", help="print the resolved configuration and exit")
    p.add_argument("--inject-nan-at-step", type=int, default=None, help=argparse.SUPPRESS)  # testing aid
    return p


def parse_args(argv=None) -> argparse.Namespace:
    return build_parser().parse_args(argv)


GOAL_DEFAULTS = {"goal_selection": "return", "top_n": 0.1, "goal_scale": 1.2, "goal_ranking": "global"}
METHODS = ("goda", "synther", "counterfactual")
AGREEMENT = 2.0
"""counterfactual: two draws of a (state, phase) whose rewards (r_hat(s'), vehicles of pressure) differ by more are
dropped; a choice, about a fifth of the spread of a log's rewards on jinan_1 (std 11 on the fixed-time log): the
fidelity check (results/counterfactual/) measures what the kept rows are worth"""
TRAIN_OPTIONS = {"steps": "--steps", "width": "--width", "blocks": "--blocks", "batch_size": "--batch-size",
                 "emb_dim": "--emb-dim", "lr": "--lr", "conditioning": "--conditioning",
                 "count_transform": "--count-transform"}
ABLATION_FLAGS = {"no_gated_skip": "--no-gated-skip", "no_gated_residual": "--no-gated-residual",
                  "skip_without_gate": "--skip-without-gate", "residual_without_gate": "--residual-without-gate"}


def parse_top_n(text: str) -> int | float:
    """`11` (a count), `0.1` (a fraction strictly in (0, 1)) or `10%`; `1.0` is refused as ambiguous."""
    text = str(text).strip()
    try:
        if text.endswith("%"):
            pct = float(text[:-1])
            if not 0 < pct < 100:
                raise ValueError
            return pct / 100
        if text.lstrip("+").isdigit():
            n = int(text)
            if n < 1:
                raise ValueError
            return n
        frac = float(text)
        if not 0 < frac < 1:
            raise ValueError
        return frac
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is neither a whole count (>= 1), a fraction strictly between 0 "
                                         "and 1, nor a percentage such as 10%") from None


def check_option_scope(args) -> None:
    """Refuse options that cannot apply to this run instead of ignoring them; then fill in the defaults."""
    goal_given = [f"--{k.replace('_', '-')}" for k in GOAL_DEFAULTS if getattr(args, k) is not None]
    args.goal_ranking_given = args.goal_ranking is not None
    ablations = [flag for k, flag in ABLATION_FLAGS.items() if getattr(args, k)]
    for flag, value in (("--agreement", args.agreement), ("--support", args.support)):
        if value is not None and args.method != "counterfactual":
            raise UsageError(f"{flag} applies to --method counterfactual")
    if args.method == "counterfactual":
        scoped = goal_given + ablations + [f for f, v in (("--conditioning", args.conditioning),
                                                          ("--count-transform", args.count_transform),
                                                          ("--from-model", args.from_model)) if v is not None]
        if args.validity != "project":
            scoped.append("--validity")
        if scoped:
            raise UsageError(f"{scoped[0]} does not apply to --method counterfactual (no goals; its samples are "
                             "always projected, r := r_hat(s'))")
        args.agreement = AGREEMENT if args.agreement is None else args.agreement
        args.support = args.support or "log"
        if args.agreement < 0:
            raise UsageError(f"--agreement must be >= 0; got {args.agreement}")
    if args.method == "synther":
        if goal_given:
            raise UsageError(f"{goal_given[0]} applies to --method goda; SynthER samples without goals")
        if args.conditioning is not None or ablations:
            raise UsageError(f"{args.conditioning and '--conditioning' or ablations[0]} applies to GODA's denoiser "
                             "(--method goda), not to SynthER's")
    elif ablations and (args.conditioning or "agc") != "agc":
        raise UsageError(f"{ablations[0]} applies to --conditioning agc only (got --conditioning {args.conditioning})")
    if args.from_model:
        given = [flag for k, flag in TRAIN_OPTIONS.items() if getattr(args, k) is not None] + ablations
        if args.resume:
            given.append("--resume")
        if given:
            raise UsageError(f"{given[0]} is a training option; --from-model only samples (with the loaded model's "
                             "settings)")
    if args.synther_config is not None and args.method != "synther":
        raise UsageError("--synther-config applies to --method synther")
    args.synther_config = args.synther_config or ("published" if args.profile == "paper" else "matched")
    if args.method == "synther" and args.synther_config == "published" and (args.width or args.blocks or args.emb_dim):
        raise UsageError("--width / --blocks / --emb-dim set the matched SynthER; --synther-config published fixes "
                         "its own")
    for k, v in GOAL_DEFAULTS.items():
        if getattr(args, k) is None:
            setattr(args, k, v)
    args.conditioning = args.conditioning or "agc"
    args.count_transform = args.count_transform or "log1p"
    args.lr = 3e-4 if args.lr is None else args.lr


OUT_FILES = ("dataset.npz", "model.pt", "metadata.json", "quality.json", "quality.png", "checkpoint.pt")
"""what a fresh augment run removes from its --out first"""
LOG_META_KEYS = ("scenario", "observation", "observation_features", "observation_spec", "action_phases", "reward",
                 "intersections", "delta_time", "yellow_time", "phases", "n_phases", "tls_phases", "num_seconds")
"""the log's metadata a synthetic dataset carries over"""


def override_profile(prof: dict, args) -> dict:
    """The profile's settings with the command line's --steps, --heun-steps, --width, --blocks, --batch-size and
    --emb-dim in place (in place, and returned)."""
    for key, val in (("steps", args.steps), ("heun_steps", args.heun_steps), ("width", args.width),
                     ("n_blocks", args.blocks), ("batch_size", args.batch_size), ("emb_dim", args.emb_dim)):
        if val is not None:
            prof[key] = val
    return prof


def start_out(args, settings: dict, files=OUT_FILES) -> Path | None:
    """--dry-run: print the settings, None; else the run folder (resumable), without the files of an earlier run."""
    if args.dry_run:
        print(json.dumps(settings, indent=2, default=str))
        return None
    out = cli.resumable_out_dir(args.out, args.resume, args.overwrite)
    print(f"augmenting into {out}", flush=True)
    if not args.resume:
        for f in files:
            (out / f).unlink(missing_ok=True)
    return out


def build_configs(args, data_dim: int, rtg: np.ndarray, max_t: int, baseline: np.ndarray | None = None):
    prof = dict(PROFILES[args.profile])
    published = args.method == "synther" and args.synther_config == "published"
    if published:
        prof.update(SYNTHER_PUBLISHED[args.profile])
    elif args.method == "synther" and args.profile == "cpu":
        prof["steps"] = SYNTHER_MATCHED_CPU_STEPS
    override_profile(prof, args)
    synther = args.method == "synther"
    dcfg = DenoiserConfig(data_dim=data_dim, width=prof["width"], n_blocks=prof["n_blocks"], emb_dim=prof["emb_dim"],
                          conditioning="none" if synther else args.conditioning,
                          gated_skip=not args.no_gated_skip, skip_gate=not args.skip_without_gate,
                          gated_residual=not args.no_gated_residual, residual_gate=not args.residual_without_gate,
                          max_timestep=max(10 * max_t, 1000), architecture="residual_mlp" if synther else "agc",
                          activation="relu" if published else "silu", layer_norm=not published,
                          block_linears=1 if published else 2, goal_inputs=2 if baseline is not None else 1)
    edm = replace(EDMConfig(), num_steps=prof["heun_steps"])
    mcfg = ModelConfig(args.method, dcfg, edm, float(rtg.mean()), float(max(rtg.std(), 1e-6)), int(max_t))
    if baseline is not None:
        mcfg.goal_ranking = "relative"
        mcfg.baseline_mean, mcfg.baseline_std = float(baseline.mean()), float(max(baseline.std(), 1e-6))
    elif args.method == "goda":
        mcfg.goal_ranking = args.goal_ranking
    tcfg = TrainConfig(steps=prof["steps"], batch_size=prof["batch_size"], lr=args.lr, ema_decay=prof["ema_decay"],
                       checkpoint_every=prof["checkpoint_every"], fused_adam=args.adam == "fused",
                       precision=args.precision, inject_nan_at_step=args.inject_nan_at_step)
    return mcfg, tcfg, prof


def check_options(args) -> None:
    """Refuse options that cannot apply or bad values before any file is read (the grid runs this for each of its
    augmentations before it starts any stage); then fill in the defaults."""
    check_option_scope(args)
    cli.require_positive(args, "samples", "steps", "heun_steps", "width", "blocks", "batch_size", "sample_batch_size",
                        "emb_dim")
    if args.emb_dim is not None:
        try:
            check_emb_dim(args.emb_dim)
        except ValueError as exc:
            raise UsageError(f"--emb-dim: {exc}") from None
    if args.method != "goda":
        return
    if args.goal_selection not in GOAL_SELECTIONS:
        from tsc_goda.errors import unknown

        raise unknown("goal selection", args.goal_selection, GOAL_SELECTIONS)
    scale_goals(np.zeros(1), args.goal_scale)


def check_goal_args(args, real: dict) -> None:
    """Validate goal settings against the log before anything is written."""
    if args.method == "goda":
        goal_pool(real, args.goal_selection, args.top_n, args.goal_ranking)  # checks --top-n against the trajectories


def synthetic_dataset(valid: dict, rtg: np.ndarray | None, timesteps: np.ndarray | None, keep: np.ndarray) -> dict:
    """Synthetic rows: no episode, intersection, timestep or return-to-go of their own (-1 / 0); a GODA row carries
    the goal it was conditioned on as `goal_returns_to_go` / `goal_timesteps`."""
    n = int(keep.sum())
    goal = {} if rtg is None else {"goal_returns_to_go": rtg[keep].astype(np.float32),
                                   "goal_timesteps": timesteps[keep].astype(np.int32)}
    return {
        "observations": valid["observations"].astype(np.float32),
        "actions": valid["actions"].astype(np.int64),
        "rewards": valid["rewards"].astype(np.float32),
        "next_observations": valid["next_observations"].astype(np.float32),
        "terminations": np.zeros(n, dtype=bool),
        "truncations": np.zeros(n, dtype=bool),
        "episode_ids": np.full(n, -1, dtype=np.int32),
        "timesteps": np.full(n, -1, dtype=np.int32),
        "intersection_ids": np.full(n, -1, dtype=np.int16),
        "returns_to_go": np.zeros(n, dtype=np.float32),
        "is_synthetic": np.ones(n, dtype=bool),
        **goal,
    }


def run(args: argparse.Namespace) -> Path | None:
    """Train the generator `args` describe (the parsed command line) and write its synthetic dataset; returns
    the output folder (`dataset.npz`, `model.pt`, `metadata.json`, `quality.json`), or None for `--dry-run`."""
    check_options(args)
    if args.threads:
        torch.set_num_threads(args.threads)
    if args.dataset is None:
        args.dataset = str(cli.latest_run_file("collect", "dataset.npz", "--dataset",
                                               "collect one with `python -m tsc_goda.collect`"))
        print(f"augmenting the most recent log: {args.dataset}", flush=True)
    if args.out is None:
        if args.resume:
            raise UsageError("--resume needs the --out of the run to continue")
        args.out = str(cli.default_run_dir("augment", Path(args.dataset).parent.name, args.method,
                                           f"seed{args.seed}"))
    real, meta = data.load(args.dataset)
    n_traj = int(data.trajectory_keys(real).max()) + 1
    if args.method == "goda" and args.goal_selection == "return" and n_traj < 2:
        raise UsageError("the dataset holds a single trajectory; return-prior goal selection needs several")
    check_goal_args(args, real)
    device = cli.resolve_device(args.device)
    if args.method == "counterfactual":
        from tsc_goda.diffusion.dynamics import run as run_counterfactual

        return run_counterfactual(args, real, meta, device)
    if args.precision == "bf16" and device == "cuda":
        if not torch.cuda.is_bf16_supported():
            raise UsageError(f"--precision bf16: {torch.cuda.get_device_name(0)} has no bfloat16 support "
                             "(use --precision fp32)")
    n_actions = len(meta.get("action_phases") or []) or int(real["actions"].max()) + 1
    spec = meta.get("observation_spec") or [dict(name=f"obs_{i}", kind="signed", low=-np.inf, high=np.inf)
                                            for i in range(real["observations"].shape[1])]
    codec = TransitionCodec.fit(real, n_actions, args.count_transform, count_columns(spec))
    rspec = dataset_reward_spec(meta)
    relative = args.method == "goda" and args.goal_ranking == "relative"
    train_data = real
    if relative:  # condition on (RTG - b(i, t), b(i, t))
        base = rtg_baseline(real)
        train_data = dict(real, returns_to_go=(real["returns_to_go"] - base).astype(np.float32), goal_baseline=base)
    mcfg, tcfg, prof = build_configs(args, codec.dim, train_data["returns_to_go"], int(real["timesteps"].max()),
                                     train_data.get("goal_baseline"))
    n_samples = args.samples or prof["samples"]
    goda = args.method == "goda"
    settings = {"method": args.method, "synther_config": None if goda else args.synther_config,
                "profile": args.profile, "profile_settings": prof, "samples": n_samples,
                "goal_selection": args.goal_selection if goda else None, "top_n": args.top_n if goda else None,
                "goal_scale": args.goal_scale if goda else None, "goal_ranking": args.goal_ranking if goda else None,
                "validity": args.validity, "reward_tolerance": args.reward_tolerance,
                "count_transform": args.count_transform, "reward_spec": rspec, "device": device, "seed": args.seed,
                "model": mcfg.to_dict(), "train": asdict(tcfg), "from_model": args.from_model}
    out = start_out(args, settings)
    if out is None:
        return None
    t0 = time.perf_counter()
    timings: dict = {}
    if args.from_model:
        model, _ = TransitionDiffusion.load(args.from_model, device)
        if (model.codec.obs_dim, model.codec.n_actions) != (codec.obs_dim, codec.n_actions):
            raise UsageError(f"--from-model: the model generates {model.codec.base_dim}-dim transitions, the "
                             f"dataset has {codec.base_dim}")
        if model.cfg.method != args.method:
            raise UsageError(f"--from-model: the model was trained with --method {model.cfg.method}")
        if goda and not args.goal_ranking_given:
            args.goal_ranking = settings["goal_ranking"] = model.cfg.goal_ranking
        if goda and (model.cfg.goal_ranking == "relative") != (args.goal_ranking == "relative"):
            raise UsageError(f"--from-model: the model was trained for --goal-ranking {model.cfg.goal_ranking}; "
                             f"--goal-ranking {args.goal_ranking} needs a model conditioned on other goals")
        # sample with the loaded model's settings (and --heun-steps if given), and record those
        settings.update(model=model.cfg.to_dict(), train=None, profile_settings=None,
                        count_transform=model.codec.transform,
                        synther_config=None if args.method == "goda" else settings["synther_config"])
        history = []
        model.save(out / "model.pt", {"source_sha256": _sha256(args.dataset), "from_model": args.from_model})
    else:
        model = TransitionDiffusion(mcfg, codec, device, seed=args.seed)
        result = model.train(train_data, tcfg, out, seed=args.seed, resume=args.resume, quiet=args.quiet)
        history = result["history"]
        timings["train_seconds"] = round(result["train_seconds"], 2)
        model.save(out / "model.pt", {"source_sha256": _sha256(args.dataset)})
    # goals
    if args.method == "goda":
        rtg, ts, goal_info = sample_goals(real, n_samples, args.goal_selection, args.top_n, args.goal_scale,
                                          args.seed, args.goal_ranking)
    else:
        rtg, ts, goal_info = np.zeros(n_samples, np.float32), np.full(n_samples, -1, np.int32), {"selection": None}
    ts_model = np.clip(ts, 0, None)
    ts0 = time.perf_counter()
    heun_steps = args.heun_steps or model.cfg.edm.num_steps
    settings["heun_steps_used"] = heun_steps
    baseline = goal_info.pop("baseline", None)
    x = model.sample(n_samples, rtg, ts_model, seed=args.seed, num_steps=heun_steps,
                     batch_size=args.sample_batch_size, quiet=args.quiet, baseline=baseline)
    timings["sample_seconds"] = round(time.perf_counter() - ts0, 2)
    timings["samples_per_second"] = round(n_samples / max(timings["sample_seconds"], 1e-9), 1)
    decoded = model.codec.decode(x)
    reward_max = 0.0 if meta.get("reward") in ("pressure", "queue") else None
    valid, vreport = make_valid(decoded, spec, args.validity, reward_max, rspec, args.reward_tolerance)
    keep = vreport.pop("keep_mask")
    syn = synthetic_dataset(valid, rtg if goda else None, ts if goda else None, keep)
    syn_meta = {"package_version": tsc_goda.__version__, "source_dataset": str(Path(args.dataset).resolve()),
                "source_sha256": _sha256(args.dataset), "settings": settings, "goals": goal_info,
                "validity": vreport, "timings": timings, "parameters": count_parameters(model.net),
                "training_history": history,
                **{k: meta[k] for k in LOG_META_KEYS if k in meta}}
    data.save(out, syn, syn_meta)
    if not args.no_quality:
        from tsc_goda.quality import plot_quality, quality_report

        raw = {args.method: {k: decoded[k][keep] for k in ("observations", "actions", "rewards",
                                                             "next_observations")}}
        report, points = quality_report(real, meta, {args.method: syn}, args.top_n, args.profile, args.seed,
                                        raw=raw)
        report["validity"] = vreport
        data.atomic_write_json(out / "quality.json", report)
        plot_quality(points, out / "quality.png", f"{args.method} on {Path(args.dataset).parent.name}")
    (out / "checkpoint.pt").unlink(missing_ok=True)  # training finished: model.pt holds the weights
    timings["total_seconds"] = round(time.perf_counter() - t0, 2)
    data.atomic_write_json(out / "metadata.json", dict(syn_meta, timings=timings, schema_version=data.SCHEMA_VERSION,
                                                        counts={"transitions": int(keep.sum())}))
    rhat = f"; r_hat(s') {vreport['mean_rhat']:.3f} (model r {vreport['mean_model_reward']:.3f})" \
        if "mean_rhat" in vreport else ""
    print(f"wrote {out / 'dataset.npz'}: {int(keep.sum())} synthetic transitions ({args.method}); mean reward "
          f"{syn['rewards'].mean():.3f} vs real {real['rewards'].mean():.3f}{rhat}; "
          f"{vreport['needed_projection']:.1%} needed projection, {vreport['count_changed_by_more_than_half']:.1%} "
          f"had a count moved by > 0.5; {timings}")
    return out


def main(argv=None) -> int:
    run(parse_args(argv))
    return 0


def _sha256(path) -> str:
    p = Path(path)
    p = p / "dataset.npz" if p.is_dir() else p
    return hashlib.sha256(p.read_bytes()).hexdigest()


cli.callable_stage(__name__)  # tsc_goda.augment(...) is tsc_goda.api.augment(...)


if __name__ == "__main__":
    raise SystemExit(cli.run_main(main, interrupted=cli.RESUME_CHECKPOINT))
