"""`python -m tsc_goda.pipeline [--out DIR] [--profile quick|paper]`: the whole product in one command.

On the default embedded scenario (jinan_1): collect a fixed-time log with epsilon-exploration, augment it with GODA
and SynthER, train BCQ, CQL and DataLight on original / SynthER / GODA data, evaluate every policy in SUMO and write
the report (DIR/report/travel_time.md + figures). Re-running with the same --out resumes from the cache.

Why epsilon = 0.1 by default: a pure fixed-time log holds exactly one action per phase and step, so no offline
learner (and no augmentation of it) can learn anything but fixed time; with 10 % random phases every one of the 8
phases appears in the log while the log stays a fixed-time log (about 90 % of its actions).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from tsc_goda import cli
from tsc_goda.experiment import run_grid, validate_grid
from tsc_goda.report import make_report

PROFILES = {
    "quick": {  # 655 s from a fresh clone on 2 cores (24 tasks; DataLight's 3 trainings 549 of 1 273 task-seconds)
        # DataLight keeps 5 000 steps: its mean curve over 3 seeds still falls there (results/throughput/quick_budgets)
        "learners": ["bcq", "cql", "datalight"], "seeds": [0],
        # two SUMOs: the collection gates every other task but the controller's evaluation (it holds both slots)
        "collect": {"samples": 24000, "workers": 2},
        "augment": {"profile": "cpu", "samples": 10000, "steps": 5000},
        # CQL 10 000 steps as in the evidence grid: at 5 000 its Q-values still oscillate (results/tsc_cpu/budgets:
        # seed 0 at 497.5 s after 5 000 steps, both seeds within ~1 % of their plateau from 10 000), and the quick
        # pipeline's one seed showed it (CQL on the original log 536 s, the fixed-time behaviour 378 s)
        "train": {"steps": 5000, "cql": {"steps": 10000}},
        "evaluate": {"episodes": 1},
    },
    "paper": {
        "learners": ["bcq", "cql", "datalight"], "seeds": [0, 1, 2],
        "collect": {"samples": 24000, "workers": 2},
        "augment": {"profile": "paper", "samples": 20000},
        "train": {"steps": 100000},
        "evaluate": {"episodes": 3},
    },
}


def pipeline_grid(profile: str, scenario: str, controller: str, epsilon: float) -> dict:
    p = PROFILES[profile]
    return validate_grid({
        "scenarios": [scenario], "controllers": [controller], "augmentations": ["none", "synther", "goda"],
        "learners": p["learners"], "seeds": p["seeds"],
        "collect": dict(p["collect"], epsilon=epsilon, seed=0),
        "augment": dict(p["augment"], goal_scale=1.2, top_n=0.1, goal_selection="return", seed=0),
        "train": dict(p["train"]), "evaluate": dict(p["evaluate"], seed=100),
        "observations": {"default": "amp", "datalight": "datalight"},
    }, "pipeline")


def stage_breakdown(stats: dict, workers: int) -> str:
    """The computed tasks' summed wall seconds per stage and kind of task, and the share of the cores they kept
    busy (run_grid's statistics)."""
    if not stats.get("computed"):
        return "stages: every task came from the cache"
    lines = [f"stages (summed task wall seconds; {workers} tasks at a time on {stats['cores']} cores, cpu_utilisation "
             f"{stats['cpu_utilisation']}):"]
    kinds = stats.get("kind_seconds", {})
    for stage, seconds in stats["stage_seconds"].items():
        parts = [f"{k.split(' ', 1)[1] if ' ' in k else k} {v['tasks']} x {v['wall_seconds'] / v['tasks']:.0f} s"
                 for k, v in kinds.items() if k.split(" ", 1)[0] == stage]
        lines.append(f"  {stage:<8} {seconds:7.0f} s  " + ", ".join(parts))
    return "\n".join(lines)


def build_parser() -> argparse.ArgumentParser:
    p = cli.parser("python -m tsc_goda.pipeline", __doc__.splitlines()[0])
    p.add_argument("--out", default="runs/pipeline", help="output folder (re-use it to resume)")
    p.add_argument("--profile", default="quick", choices=tuple(PROFILES))
    p.add_argument("--scenario", default="jinan_1")
    p.add_argument("--sumocfg", default=None, help="your own network's SUMO configuration instead of --scenario (its "
                   "TLSs controlled with their own programs' phases; fixed_time is the program itself)")
    p.add_argument("--controller", default="fixed_time")
    p.add_argument("--epsilon", type=float, default=0.1, help="random-phase probability in the behaviour log")
    p.add_argument("--executor", default="local", choices=("local", "ray"))
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--quiet", action="store_true")
    return p


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    scenario = str(Path(args.sumocfg).resolve()) if args.sumocfg else args.scenario
    grid = pipeline_grid(args.profile, scenario, args.controller, args.epsilon)
    out = Path(args.out)
    t0 = time.perf_counter()
    stats = run_grid(grid, out / "experiment", args.executor, args.workers, quiet=args.quiet,
                     command=["python", "-m", "tsc_goda.pipeline", *(sys.argv[1:] if argv is None else argv)])
    rep = make_report(out / "experiment", out / "report")
    print(rep["markdown"])
    print(f"pipeline ({args.profile}): {stats['tasks']} tasks ({stats['cached']} cached) in "
          f"{time.perf_counter() - t0:.0f} s")
    print(stage_breakdown(stats, args.workers))
    print(f"report: {rep['table']} (+ {len(rep['figures'])} figures in {out / 'report'})")
    return 0


if __name__ == "__main__":
    raise SystemExit(cli.run_main(main, interrupted=cli.RESUME_CACHE))
