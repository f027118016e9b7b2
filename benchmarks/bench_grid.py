"""One (scenario, log) cell of the evidence grid at its budgets, timed: `python benchmarks/bench_grid.py`.

Runs `experiments/paper_tsc_cpu.toml` sliced to one scenario and one behaviour log (default jinan_1, fixed_time:
the collection, the behaviour and reference evaluations, SynthER / GODA / GODA-paper per observation view, 3
learners x 3 seeds x 4 training sets, each policy on 3 episodes) into a fresh folder, and prints

    cell_wall_s=...  cpu_utilisation=...  machine_utilisation=...  tasks=...
    stage_s collect=... augment=... train=... evaluate=...   (summed wall seconds of each stage's tasks)

cpu_utilisation = busy core-seconds (the stage processes' CPU time, from wait4) / (wall x cores);
machine_utilisation = the share of the machine's core-time busy meanwhile, whoever used it (/proc/stat): well above
cpu_utilisation, another job shared the cores and cell_wall_s is not the cell's cost. Pass `--out DIR`
to keep the cell (a folder already holding part of it resumes, and then the figures are not the cell's cost);
`--seeds 0` to time one seed, `--learners cql` one learner's column (a learner slice still collects every view).
About 45 min on 2 cores for BCQ, BCQ tau 0.1 and CQL; DataLight's 12 trainings add about 70 min.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def main(argv=None) -> int:
    from tsc_goda.experiment import load_grid, run_grid, slice_grid

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--grid", default=str(ROOT / "experiments" / "paper_tsc_cpu.toml"))
    p.add_argument("--scenario", default="jinan_1")
    p.add_argument("--controller", default="fixed_time")
    p.add_argument("--seeds", default=None, help="comma list (default: the grid's)")
    p.add_argument("--learners", default=None, help="comma list (default: the grid's; e.g. cql for the CQL column)")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--out", default=None, help="cell folder (default: a fresh temporary one)")
    args = p.parse_args(argv)
    only = f"scenarios={args.scenario};controllers={args.controller}"
    if args.seeds:
        only += f";seeds={args.seeds}"
    if args.learners:
        only += f";learners={args.learners}"
    grid = slice_grid(load_grid(args.grid), only)
    out = Path(args.out) if args.out else Path(tempfile.mkdtemp(prefix="bench_grid_"))
    stats = run_grid(grid, out, "local", workers=args.workers, quiet=False, only=only,
                     command=["python", "benchmarks/bench_grid.py", *sys.argv[1:]])
    print(f"cell_wall_s={stats['wall_seconds']:.0f} cpu_utilisation={stats['cpu_utilisation']} "
          f"machine_utilisation={stats['machine_utilisation']} "
          f"tasks={stats['computed']} (cached {stats['cached']}) workers={args.workers} cores={stats['cores']}")
    print("stage_s " + " ".join(f"{k}={v:.0f}" for k, v in stats["stage_seconds"].items()))
    print(f"results: {out / 'results.csv'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
