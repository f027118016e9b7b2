"""Held-out evaluation (SUMO seeds 200-202; the tables used 100-102) of an ablation's policies, 2 at a time, so that a
variant picked for being best on 100-102 is judged on episodes it was not picked on; heldout_table.py then writes the
table. jobs.json lists [name, training seed, policy]; the policies are paths into the grid's cache on the machine
that ran it. `--from-results` writes jobs.json from a grid's results.csv first: the original data is "none",
SynthER "synther", the default variant "goda", any other variant its name (after `--prefix`, in --variants' order),
a run without variants its augmentation's name (goda_paper); the CQL fixed-time jobs.json here is rebuilt from
results/tsc_cpu/results.csv and results/ablations/jinan_1_fixed_time_cql/results.csv with
`--where scenario=jinan_1,controller=fixed_time,learner=cql,log_fraction=1.0 --variants
lambda=1.1,lambda=1.0,share=0.25,cond=none --prefix "goda "`.

Usage: python results/ablations/heldout/evaluate_heldout.py --jobs DIR/jobs.json --evals EVALS [--scenario jinan_1]
       python results/ablations/heldout/evaluate_heldout.py --from-results GRID/results.csv
           [--from-results GRID2/results.csv]
           [--where learner=cql,controller=fixed_time] --default-variant lambda=1.2 [--variants NAME,NAME]
           [--prefix "goda "] [--jobs-from DIR/jobs.json] [--jobs-only] [--skip-absent] --jobs DIR/jobs.json
           --evals EVALS
then:  python results/ablations/heldout/heldout_table.py EVALS --out DIR [--earlier DIR/heldout.csv]
"""

import argparse
import csv
import json
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[2]))
sys.path.insert(0, str(HERE))
from heldout_table import stem  # noqa: E402

from tsc_goda.cli import run_main  # noqa: E402
from tsc_goda.evaluate import evaluate_many  # noqa: E402
from tsc_goda.report import column_values  # noqa: E402


def jobs_from_results(results: list[str], default_variant: str, variants: list[str] | None, prefix: str,
                      where: dict[str, str] | None = None, earlier: list | None = None) -> list:
    """[name, seed, policy] for each policy of the grids' results.csv files (rows matching `where`), the first
    file's policy where two files have the same name and seed: so the evidence grid's Original / SynthER / GODA /
    GODA-paper runs and an ablation grid's variants make one list. `earlier` (an earlier jobs.json's list) wins
    over the files, its names (other than the variants asked for) first in its own order."""
    jobs: dict[str, dict] = {"none": {}, "synther": {}, "goda": {}}
    for name, seed, pol in earlier or []:
        jobs.setdefault(name, {}).setdefault(int(seed), pol)
    for path in results:
        with open(path, newline="") as f:
            for r in csv.DictReader(f):
                if any(r.get(k) != v for k, v in (where or {}).items()):
                    continue
                variant = r.get("variant") or ""
                if r["augmentation"] in ("none", "synther"):
                    name = r["augmentation"]
                elif variant == default_variant:
                    name = "goda"
                elif not variant:
                    name = r["augmentation"]  # an augmentation without variants: goda, goda_paper
                elif variants is None or variant in variants:
                    name = prefix + variant
                else:
                    continue
                jobs.setdefault(name, {}).setdefault(int(r["seed"]), r["policy"])
    asked = [prefix + v for v in variants or []]
    names = sorted(jobs, key=lambda n: (n in asked, asked.index(n) if n in asked else 0))  # variants as asked
    return [[name, seed, pol] for name in names for seed, pol in sorted(jobs[name].items())]


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--jobs", default=str(HERE / "jobs.json"))
    p.add_argument("--evals", default="/tmp/heldout")
    p.add_argument("--scenario", default="jinan_1")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--seed", type=int, default=200)
    p.add_argument("--from-results", action="append", default=None,
                   help="a grid's results.csv: write --jobs from it first (repeat: the first file's policy wins)")
    p.add_argument("--where", default="", help="keep rows with these values, e.g. learner=cql,controller=fixed_time")
    p.add_argument("--default-variant", default="lambda=1.2")
    p.add_argument("--variants", default=None, help="comma-separated variant names to keep (default: all)")
    p.add_argument("--prefix", default="", help="put before a variant's name, e.g. 'goda '")
    p.add_argument("--jobs-from", action="append", default=[],
                   help="an earlier jobs.json whose jobs come first (repeat; with --from-results)")
    p.add_argument("--jobs-only", action="store_true", help="write --jobs from --from-results and stop")
    p.add_argument("--skip-absent", action="store_true",
                   help="evaluate only the jobs whose policy file is on this machine (another machine's policies: "
                        "heldout_table.py --earlier takes their rows from the heldout.csv that machine wrote)")
    args = p.parse_args()
    if args.from_results:
        where = column_values(args.where, "--where")
        earlier = [job for f in args.jobs_from for job in json.loads(Path(f).read_text())]
        jobs = jobs_from_results(args.from_results, args.default_variant,
                                 args.variants.split(",") if args.variants else None, args.prefix, where, earlier)
        Path(args.jobs).write_text(json.dumps(jobs, indent=1) + "\n")
        print(f"wrote {args.jobs}: {len(jobs)} policies")
        if args.jobs_only:
            return
    jobs = json.loads(Path(args.jobs).read_text())
    if args.skip_absent:
        absent = [job for job in jobs if not Path(job[2]).is_file()]
        jobs = [job for job in jobs if Path(job[2]).is_file()]
        print(f"{len(absent)} of {len(jobs) + len(absent)} policies are not on this machine, not evaluated: "
              + ", ".join(f"{name} seed {seed}" for name, seed, _ in absent))
    evals = Path(args.evals)
    evals.mkdir(parents=True, exist_ok=True)
    evaluate_many([{"policy": pol, "scenario": args.scenario, "json": evals / f"{stem(name, seed)}.json"}
                   for name, seed, pol in jobs], seed=args.seed, episodes=3, workers=args.workers)
    print(f"evaluated {len(jobs)} policies into {evals}")


if __name__ == "__main__":
    sys.exit(run_main(lambda _argv: main()))  # a UsageError is one line on stderr, exit code 2
