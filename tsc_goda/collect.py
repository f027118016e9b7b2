"""`python -m tsc_goda.collect`: run a behaviour controller in SUMO and write an offline log.

Whole episodes run (episode k seeded `seed + k`) until at least `--samples` intersection-transitions exist. Each
finished episode is written at once into a staging folder beside `--out` (`episodes/`); the dataset and its metadata
are assembled there and the folder replaces `--out` in one rename, so a crash or Ctrl-C never leaves a half-written
dataset (the staging folder is removed).
"""

from __future__ import annotations

import argparse
import json
import math
import platform
import shutil
import time
from pathlib import Path

import numpy as np

import tsc_goda
from tsc_goda import cli, data
from tsc_goda._sumo import sumo_version
from tsc_goda.env.observations import reward_spec
from tsc_goda.errors import UsageError
from tsc_goda.rollout import run_episodes


def build_parser() -> argparse.ArgumentParser:
    p = cli.parser("python -m tsc_goda.collect", __doc__.splitlines()[0])
    p.add_argument("--controller", default="fixed_time", help="fixed_time, webster, max_pressure, "
                   "efficient_max_pressure, advanced_max_pressure, advanced_colight, random")
    p.add_argument("--epsilon", type=float, default=0.0, help="probability of a uniformly random phase per step")
    p.add_argument("--controller-params", default="{}", help="JSON object of controller parameters, e.g. "
                   "'{\"order\": [0, 1, 2, 3], \"steps\": [2, 2, 1, 1]}' for fixed_time")
    p.add_argument("--samples", type=int, default=24000, help="minimum intersection-transitions to collect")
    p.add_argument("--also-observations", default="", help="comma-separated other observations to record from the "
                   "same episodes (e.g. datalight): each is written as a complete log in OUT/views/<name>/, so one "
                   "collection serves learners that read different views")
    p.add_argument("--seed", type=int, default=0, help="episode k runs with SUMO seed `seed + k`")
    p.add_argument("--workers", type=int, default=1, help="parallel episode processes")
    p.add_argument("--no-travel-time", action="store_true",
                   help="SUMO writes no trip outputs (about 10 %% faster; the same transitions): the metadata's "
                        "behavior_travel_time then holds counts only - evaluate the controller for its travel time")
    p.add_argument("--out", default=None, help="output folder (dataset.npz + metadata.json); default "
                   "runs/collect/<scenario>__<controller>__eps<E>__seed<S> (a new one if that exists)")
    p.add_argument("--overwrite", action="store_true", help="replace an existing --out")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--dry-run", action="store_true", help="print the resolved configuration and exit")
    cli.add_scenario_args(p)
    return p


def parse_args(argv=None) -> argparse.Namespace:
    return build_parser().parse_args(argv)


def controller_spec(args) -> dict:
    """The controller as a plain dict, its name and parameters checked before any simulation starts."""
    from behavior_policies import check_controller, check_controller_scenario

    try:
        params = json.loads(args.controller_params)
    except json.JSONDecodeError as exc:
        raise UsageError(f"--controller-params is not valid JSON: {exc}") from exc
    own = getattr(args, "sumocfg", None) or args.net  # a user's network: its program's phase count comes later
    check_controller(args.controller, params, args.phases if args.phases is not None else None if own else 8)
    files = check_controller_scenario(args.controller, params, cli.scenario_label(args))
    if not 0.0 <= args.epsilon <= 1.0:
        raise UsageError(f"--epsilon must be in [0, 1]; got {args.epsilon}")
    spec = {"controller": args.controller, "epsilon": args.epsilon, "params": params}
    if files:  # the resolved weights file travels to the workers and is recorded in the metadata
        spec["params"] = dict(params, weights=files["weights"])
        spec["weights_sha256"] = files["weights_sha256"]
    return spec


def collect(env_kwargs: dict, controller: dict, samples: int, seed: int, workers: int = 1,
            quiet: bool = False, episode_dir: Path | None = None, views: tuple[str, ...] = (),
            travel_time: bool = True) -> tuple[dict, dict]:
    """Collect episodes; returns (arrays, metadata). With `episode_dir`, each episode's transitions are written
    there (`episode_KKKK.npz`) as soon as it finishes. With `views`, metadata["views"][VIEW] = (arrays, metadata) of
    the same transitions seen through each other observation."""
    from tsc_goda.env import parallel_env

    probe = parallel_env(**env_kwargs)  # validates the scenario before any worker starts
    n_agents, steps = len(probe.possible_agents), probe.num_seconds // probe.delta_time
    n_episodes = max(1, math.ceil(samples / (n_agents * steps)))
    seeds = [seed + k for k in range(n_episodes)]
    bar = cli.progress(n_episodes * probe.num_seconds, f"collect {controller['controller']}", quiet, unit="sim-s")
    done_samples = [0]

    def on_step(step, t):
        bar.update(probe.delta_time)
        bar.set_postfix(samples=done_samples[0] + step * n_agents)

    def on_done(i, res):
        if episode_dir is not None:
            episode_dir.mkdir(parents=True, exist_ok=True)
            np.savez(episode_dir / f"episode_{i:04d}.npz", **res["transitions"])
        done_samples[0] += res["steps"] * n_agents
        if workers > 1:
            bar.update(probe.num_seconds)
        if travel_time:
            bar.set_postfix(samples=done_samples[0], travel_time=f"{res['metrics']['average_travel_time']:.1f}")
        else:
            bar.set_postfix(samples=done_samples[0], arrived=res["metrics"]["arrived"])

    t0 = time.perf_counter()
    results = run_episodes(env_kwargs, controller, seeds, workers=workers, record=True, on_done=on_done,
                           on_step=on_step if workers <= 1 else None, views=tuple(views), travel_time=travel_time)
    bar.close()
    wall = time.perf_counter() - t0
    parts = []
    for k, res in enumerate(results):
        tr = res["transitions"]
        tr["episode_ids"] = np.full(len(tr["actions"]), k, dtype=np.int32)
        parts.append(tr)
    arrays = {key: np.concatenate([p[key] for p in parts]) for key in parts[0]}
    arrays["returns_to_go"] = data.returns_to_go(arrays["rewards"], arrays["episode_ids"],
                                                 arrays["intersection_ids"], arrays["timesteps"])
    view_arrays = {v: dict(arrays, observations=arrays[f"observations@{v}"],
                           next_observations=arrays[f"next_observations@{v}"]) for v in views}
    arrays = {k: arrays[k] for k in data.SCHEMA}
    spec = probe.observation_spec()
    # each episode's counts, not its time series (an evaluation's picture; 3 numbers a decision step, for every episode)
    episodes = [dict({m: v for m, v in r["metrics"].items() if m != "series"}, episode=k)
                for k, r in enumerate(results)]
    meta = {
        "package_version": tsc_goda.__version__,
        "scenario": probe.scenario.describe(),
        "sumo_version": sumo_version(probe.backend_name),  # the simulator that ran it
        "backend": probe.backend_name,
        "controller": controller,
        "seed": seed,
        "episode_seeds": seeds,
        "sumo_seeds": seeds,
        "delta_time": probe.delta_time,
        "yellow_time": probe.yellow_time,
        "num_seconds": probe.num_seconds,
        "phases": probe.phase_source,
        "n_phases": probe.n_phases,
        "depart_offset": probe.depart_offset,
        "env_kwargs": env_kwargs,
        "intersections": list(probe.possible_agents),
        "observation": probe.observation_name,
        "observation_features": [f["name"] for f in spec],
        "observation_spec": spec,
        "action_phases": probe.phase_names,
        "tls_phases": probe.tls_phases(),
        "reward": probe.reward_name,
        "reward_doc": (probe.reward_fn.__doc__ or "").strip(),
        "reward_spec": reward_spec(probe.observation_name, probe.reward_name, [f["name"] for f in spec]),
        "counts": {"episodes": n_episodes, "intersections": n_agents, "steps_per_episode": steps,
                   "transitions": int(len(arrays["actions"]))},
        "behavior_travel_time": {
            # None: collected without SUMO's trip outputs (--no-travel-time); the episodes hold counts only
            "average_travel_time": float(np.mean([e["average_travel_time"] for e in episodes])) if travel_time
            else None,
            "episodes": episodes},
        "wall_seconds": round(wall, 2),
        "host": {"python": platform.python_version(), "machine": platform.machine()},
    }
    if views:
        from tsc_goda.env import parallel_env

        meta["views"] = {}
        for v in views:
            vprobe = parallel_env(**dict(env_kwargs, observation=v))
            vspec = vprobe.observation_spec()
            vmeta = dict(meta, observation=v, observation_features=[f["name"] for f in vspec],
                         observation_spec=vspec, env_kwargs=dict(env_kwargs, observation=v),
                         reward_spec=reward_spec(v, probe.reward_name, [f["name"] for f in vspec]),
                         recorded_with=probe.observation_name)
            vmeta.pop("views", None)
            meta["views"][v] = ({k: view_arrays[v][k] for k in data.SCHEMA}, vmeta)
    return arrays, meta


def check_options(args) -> tuple[dict, dict, tuple[str, ...]]:
    """Refuse bad option values before any simulation starts (the grid runs this for each of its collections before
    it starts any stage); returns the env's keyword arguments, the controller and the other views to record."""
    from tsc_goda.env.observations import OBSERVATIONS
    from tsc_goda.errors import unknown

    env_kwargs = cli.env_kwargs(args)
    controller = controller_spec(args)
    views = tuple(dict.fromkeys(v.strip() for v in args.also_observations.split(",") if v.strip()))
    for v in views:
        if v not in OBSERVATIONS:
            raise unknown("observation", v, OBSERVATIONS)
    cli.require_positive(args, "samples", "workers")
    return env_kwargs, controller, tuple(v for v in views if v != args.observation)


def run(args: argparse.Namespace) -> Path | None:
    """Collect the log `args` describe (the parsed command line); returns its folder (`dataset.npz`,
    `metadata.json`), or None for `--dry-run`."""
    env_kwargs, controller, views = check_options(args)
    if args.out is None:
        parts = [cli.scenario_label(args), args.controller, f"eps{args.epsilon:g}", f"seed{args.seed}"]
        if args.observation != "amp":
            parts.append(args.observation)
        args.out = str(cli.default_run_dir("collect", *parts))
    if args.dry_run:
        print(json.dumps({"env": env_kwargs, "controller": controller, "samples": args.samples,
                          "seed": args.seed, "workers": args.workers, "out": args.out}, indent=2))
        return None
    out = cli.check_out_dir(args.out, args.overwrite)
    print(f"collecting into {out}", flush=True)
    with cli.staged_output(out, args.overwrite) as stage:
        arrays, meta = collect(env_kwargs, controller, args.samples, args.seed, args.workers, args.quiet,
                               episode_dir=stage / "episodes", views=views, travel_time=not args.no_travel_time)
        view_logs = meta.pop("views", {})
        if view_logs:
            meta["view_logs"] = {v: f"views/{v}/dataset.npz" for v in view_logs}
        data.save(stage, arrays, meta)
        for v, (varrays, vmeta) in view_logs.items():
            data.save(stage / "views" / v, varrays, dict(vmeta, primary_log="../../dataset.npz"))
        shutil.rmtree(stage / "episodes", ignore_errors=True)
    bt = meta["behavior_travel_time"]
    measured = bt["average_travel_time"] is not None
    travel = (f"behaviour average travel time {bt['average_travel_time']:.1f} s" if measured
              else f"{sum(e['arrived'] for e in bt['episodes'])} vehicles arrived (no travel time: --no-travel-time)")
    print(f"wrote {out / 'dataset.npz'}: {meta['counts']['transitions']} transitions from "
          f"{meta['counts']['episodes']} episode(s) x {meta['counts']['intersections']} intersection(s); {travel}")
    return out


def main(argv=None) -> int:
    run(parse_args(argv))
    return 0


cli.callable_stage(__name__)  # tsc_goda.collect(...) is tsc_goda.api.collect(...)


if __name__ == "__main__":
    raise SystemExit(cli.run_main(main, interrupted=cli.NOTHING_WRITTEN))
