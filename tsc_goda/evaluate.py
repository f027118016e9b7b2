"""`python -m tsc_goda.evaluate`: score a behaviour controller or a learned policy on full SUMO episodes.

Metrics (see `tsc_goda.env.metrics`): average_travel_time (time on the incoming roads of the signalised
intersections crossed, the TSC literature's metric), full_trip_travel_time, inserted, scheduled, arrived,
insertion_backlog, teleports, mean_waiting_time, throughput. Episode k is seeded `seed + k`.
"""

from __future__ import annotations

from pathlib import Path

from tsc_goda import cli
from tsc_goda.data import atomic_write_json
from tsc_goda.env.metrics import METRIC_NAMES, mean_metrics
from tsc_goda.errors import UsageError
from tsc_goda.rollout import run_episodes


def parse_args(argv=None):
    p = cli.parser("python -m tsc_goda.evaluate", __doc__.splitlines()[0])
    src = p.add_mutually_exclusive_group()
    src.add_argument("--controller", default=None, help="behaviour controller name (default max_pressure)")
    src.add_argument("--policy", default=None, help="a learned policy file (policy.pt from tsc_goda.train)")
    p.add_argument("--controller-params", default="{}", help="JSON object of controller parameters")
    p.add_argument("--epsilon", type=float, default=0.0, help="random-phase probability mixed into the controller")
    p.add_argument("--episodes", type=int, default=1, help="episodes to average over")
    p.add_argument("--seed", type=int, default=0, help="episode k runs with SUMO seed `seed + k`")
    p.add_argument("--workers", type=int, default=1, help="parallel episode processes")
    p.add_argument("--json", default=None, help="write the metrics (mean over episodes + `episodes`) here")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    cli.add_scenario_args(p)
    p.set_defaults(observation=None)  # a policy's own observation unless given
    return p.parse_args(argv)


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


def format_metrics(metrics: dict) -> str:
    return "\n".join(f"{k:>22}: {metrics[k]:.2f}" for k in METRIC_NAMES)


def main(argv=None) -> int:
    from tsc_goda.collect import controller_spec

    args = parse_args(argv)
    if args.policy:
        from tsc_goda.algos.policy import read_policy

        args.observation = args.observation or read_policy(args.policy).get("observation") or "amp"
        controller = {"policy": str(Path(args.policy).resolve())}
    else:
        args.observation = args.observation or "amp"
        args.controller = args.controller or "max_pressure"
        controller = controller_spec(args)
    env_kwargs = cli.env_kwargs(args)
    if args.json:
        cli.check_out_dir(args.json, overwrite=True)
    metrics = evaluate(env_kwargs, controller, args.episodes, args.seed, args.workers, args.quiet)
    metrics.update(controller=controller, env=env_kwargs, seed=args.seed)
    print(format_metrics(metrics))
    if args.json:
        atomic_write_json(Path(args.json), metrics)
        print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    raise SystemExit(cli.run_main(main))
