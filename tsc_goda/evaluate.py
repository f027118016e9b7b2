"""`python -m tsc_goda.evaluate`: score a behaviour controller or a learned policy on full SUMO episodes.

Metrics (see `tsc_goda.env.metrics`): average_travel_time (time on the incoming roads of the signalised
intersections crossed, the TSC literature's metric), delay_inclusive_travel_time (the same from each vehicle's
scheduled departure, never-inserted vehicles included), full_trip_travel_time, inserted, scheduled, arrived,
insertion_backlog, teleports, collisions, mean_waiting_time, throughput. Episode k is seeded `seed + k`.

A learned policy runs with the observation, phase set, decision step and yellow time it was trained on; asking for
others is refused, as are options that only apply to behaviour controllers.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from tsc_goda import cli
from tsc_goda.data import atomic_write_json
from tsc_goda.env.metrics import METRIC_NAMES, ROLLOUT_METRICS, mean_metrics
from tsc_goda.errors import UsageError
from tsc_goda.rollout import run_episodes
from tsc_goda.scenarios.generator import sha256


def build_parser() -> argparse.ArgumentParser:
    p = cli.parser("python -m tsc_goda.evaluate", __doc__.splitlines()[0])
    src = p.add_mutually_exclusive_group()
    src.add_argument("--controller", default=None, help="behaviour controller name")
    src.add_argument("--policy", default=None, help="a learned policy file (policy.pt from tsc_goda.train); with "
                     "neither --policy nor --controller: the most recent policy under runs/train/, else max_pressure")
    p.add_argument("--controller-params", default=None, help="JSON object of controller parameters")
    p.add_argument("--epsilon", type=float, default=None, help="random-phase probability mixed into the controller "
                   "(default 0)")
    p.add_argument("--episodes", type=int, default=1, help="episodes to average over")
    p.add_argument("--seed", type=int, default=0, help="episode k runs with SUMO seed `seed + k`")
    p.add_argument("--workers", type=int, default=1, help="parallel episode processes")
    p.add_argument("--json", default=None, help="write the metrics (mean over episodes + `episodes`) here; default "
                   "runs/evaluate/<scenario>__<controller or policy run>__seed<S>/metrics.json")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    cli.add_scenario_args(p)
    # a policy's own settings unless given (and then they must match); a controller's defaults otherwise
    p.set_defaults(**{k: None for k in POLICY_SETTINGS})
    return p


def parse_args(argv=None) -> argparse.Namespace:
    return build_parser().parse_args(argv)


POLICY_SETTINGS = {"observation": ("--observation", "amp"), "delta_time": ("--delta-time", 15),
                   "yellow_time": ("--yellow-time", 5), "phases": ("--phases", None)}


def apply_policy_settings(args, payload: dict, path: str) -> None:
    """Fill the env settings from the policy; refuse given ones that differ, and controller-only options."""
    for opt, given in (("--controller-params", args.controller_params), ("--epsilon", args.epsilon)):
        if given is not None:
            raise UsageError(f"{opt} applies to behaviour controllers, not to a learned policy ('{path}')")
    for key, (opt, _) in POLICY_SETTINGS.items():
        trained = payload.get(key)
        given = getattr(args, key)
        if given is not None and trained is not None and given != trained:
            raise UsageError(f"policy '{path}' was trained with {opt} {trained}; evaluating it with {opt} {given} "
                             f"would feed it states it never saw: drop {opt} or train a policy for it")
        setattr(args, key, given if given is not None else trained)
    for key, (_, default) in POLICY_SETTINGS.items():
        if getattr(args, key) is None:
            setattr(args, key, default)


def evaluate(env_kwargs: dict, controller: dict, episodes: int, seed: int, workers: int = 1,
             quiet: bool = False) -> dict:
    if episodes < 1:
        raise UsageError(f"--episodes must be positive; got {episodes}")
    label = controller.get("controller") or Path(controller["policy"]).name
    bar = cli.progress(episodes, f"evaluate {label}", quiet, unit="episode")

    def on_done(i, res):
        bar.update(1)
        bar.set_postfix(travel_time=f"{res['metrics']['average_travel_time']:.1f}")

    results = run_episodes(env_kwargs, controller, [seed + k for k in range(episodes)], workers=workers,
                           record=False, on_done=on_done)
    bar.close()
    return mean_metrics([r["metrics"] for r in results])


def evaluate_many(jobs: list[dict], seed: int, episodes: int = 3, workers: int = 2, quiet: bool = False) -> list[dict]:
    """Evaluate many policies or controllers on SUMO seeds `seed` .. `seed + episodes - 1`, each in its own
    `python -m tsc_goda.evaluate` process (libsumo runs one simulation per process; `experiment.run_task`, as the
    grid runs its stages, its log and timing under `logs/` beside the JSON), `workers` at a time with one thread
    each. A job is a dict with "json" (where its metrics go), "scenario", and "policy" (a policy.pt) or
    "controller" (a behaviour controller's name). A job whose JSON already holds its policy on these seeds is not
    run again, so an interrupted batch continues where it stopped; a JSON of another policy is refused before
    anything runs. Returns each job's metrics, in the order given."""
    import json

    from tsc_goda.experiment import run_task, scenario_args, stage_threads

    if workers < 1:
        raise UsageError(f"workers must be positive; got {workers}")
    want = [seed + k for k in range(episodes)]

    def done(j) -> bool:
        if not j.get("json") or not j.get("scenario") or bool(j.get("policy")) == bool(j.get("controller")):
            raise UsageError(f"an evaluation job needs json, scenario and one of policy / controller; got {j}")
        f = Path(j["json"])
        if not f.exists():
            return False
        m = json.loads(f.read_text())
        mine = {"policy": str(Path(j["policy"]).resolve())} if j.get("policy") else {"controller": j["controller"]}
        if any(m.get("controller", {}).get(k) != v for k, v in mine.items()):
            raise UsageError(f"{f} holds the evaluation of {m.get('controller')}, not of {mine}; give each job its "
                             "own file (or another folder)")
        # the same path may hold another policy by now (a cache entry retrained, a run folder overwritten): only
        # the same bytes on the same scenario count as evaluated (a file without the hash is evaluated again)
        same = not j.get("policy") or m.get("policy_sha256") == sha256(j["policy"])
        env = m.get("env", {})
        here = env.get("scenario") or env.get("sumocfg")
        scenario_same = here == j["scenario"] or (str(j["scenario"]).endswith(".sumocfg") and here is not None
                                                  and Path(here) == Path(j["scenario"]).resolve())
        return same and scenario_same and \
            [e["seed"] for e in m["episodes"]] == want

    todo = [j for j in jobs if not done(j)]
    bar = cli.progress(len(todo), "evaluate policies", quiet, unit="policy")

    def run(j) -> None:
        f = Path(j["json"])
        src = ["--policy", str(j["policy"])] if j.get("policy") else ["--controller", j["controller"]]
        args = ["tsc_goda.evaluate", *src, *scenario_args(j["scenario"]), "--episodes", str(episodes), "--seed",
                str(seed), "--quiet", "--json", str(f)]
        run_task(args, str(f.parent / "logs" / f.stem), 1, {"job": {k: str(v) for k, v in j.items()}, "seed": seed})
        bar.update(1)

    with stage_threads(workers) as ex:  # interrupted: no job is started after the interrupt
        list(ex.map(run, todo))
    bar.close()
    return [json.loads(Path(j["json"]).read_text()) for j in jobs]


def format_metrics(metrics: dict) -> str:
    names = [k for k in (*METRIC_NAMES, *ROLLOUT_METRICS) if k in metrics]
    width = max(map(len, names))
    return "\n".join(f"{k:>{width}}: {metrics[k]:.2f}" for k in names)


def check_options(args) -> None:
    """Refuse bad counts before any file is read (the grid runs this for each of its evaluations before it starts
    any stage; the policy's own settings are checked against the policy file when it is evaluated)."""
    cli.require_positive(args, "episodes", "workers")


def run(args: argparse.Namespace) -> dict:
    """Evaluate the policy or controller `args` describe (the parsed command line); writes `args.json` and
    returns its metrics (means over the episodes, with `episodes` holding each one's)."""
    from tsc_goda.collect import controller_spec

    check_options(args)
    if not args.policy and not args.controller:
        latest = cli.latest_run_file("train", "policy.pt", "--policy", None)
        if latest is not None:
            args.policy = str(latest)
            print(f"evaluating the most recent policy: {args.policy}", flush=True)
        else:
            args.controller = "max_pressure"
            print(f"no --policy or --controller (and no policy under {cli.runs_root() / 'train'}/): evaluating "
                  "max_pressure", flush=True)
    if args.policy:
        from tsc_goda.algos.policy import read_policy

        apply_policy_settings(args, read_policy(args.policy), args.policy)
        controller = {"policy": str(Path(args.policy).resolve())}
    else:
        for key, (_, default) in POLICY_SETTINGS.items():
            setattr(args, key, default if getattr(args, key) is None else getattr(args, key))
        args.controller = args.controller or "max_pressure"
        args.controller_params = args.controller_params or "{}"
        args.epsilon = args.epsilon or 0.0
        controller = controller_spec(args)
    env_kwargs = cli.env_kwargs(args)
    if args.json is None:
        label = args.controller or Path(args.policy).resolve().parent.name
        args.json = str(cli.default_run_dir("evaluate", cli.scenario_label(args), label, f"seed{args.seed}")
                        / "metrics.json")
    cli.check_out_dir(args.json, overwrite=True)
    metrics = evaluate(env_kwargs, controller, args.episodes, args.seed, args.workers, args.quiet)
    metrics.update(controller=controller, env=env_kwargs, seed=args.seed)
    if args.policy:
        metrics["policy_sha256"] = sha256(args.policy)
    print(format_metrics(metrics))
    atomic_write_json(Path(args.json), metrics)
    print(f"wrote {args.json}")
    return metrics


def main(argv=None) -> int:
    run(parse_args(argv))
    return 0


cli.callable_stage(__name__)  # tsc_goda.evaluate(...) is tsc_goda.api.evaluate(...)


if __name__ == "__main__":
    raise SystemExit(cli.run_main(main, interrupted=cli.NOTHING_WRITTEN))
