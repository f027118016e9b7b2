"""Held-out evaluation (SUMO seeds 200-202; the tables used 100-102) of an ablation's policies, 2 at a time, so that a
variant picked for being best on 100-102 is judged on episodes it was not picked on; summarize.py then writes the
table. jobs.json lists [name, training seed, policy]; the policies are paths into the grid's cache on the machine
that ran it. `--from-results` writes jobs.json from a grid's results.csv first: the original data is "none",
SynthER "synther", the default variant "goda", any other variant its name (after `--prefix`).

Usage: python results/ablations/heldout/run.py --jobs DIR/jobs.json --evals EVALS [--scenario jinan_1]
       python results/ablations/heldout/run.py --from-results GRID/results.csv --default-variant lambda=1.2 \\
           [--variants NAME,NAME] [--prefix "goda "] [--jobs-only] --jobs DIR/jobs.json --evals EVALS
then:  python results/ablations/heldout/summarize.py EVALS --out DIR
"""

import argparse
import csv
import json
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[2]))
sys.path.insert(0, str(HERE))
from summarize import stem  # noqa: E402

from tsc_goda.evaluate import evaluate_many  # noqa: E402


def jobs_from_results(results: str, default_variant: str, variants: list[str] | None, prefix: str) -> list:
    jobs: dict[str, list] = {"none": [], "synther": [], "goda": []}
    with open(results, newline="") as f:
        for r in csv.DictReader(f):
            variant = r.get("variant") or ""
            if r["augmentation"] in ("none", "synther"):
                name = r["augmentation"]
            elif variant == default_variant:
                name = "goda"
            elif variants is None or variant in variants:
                name = prefix + variant
            else:
                continue
            jobs.setdefault(name, []).append([name, int(r["seed"]), r["policy"]])
    return [j for v in jobs.values() for j in sorted(v, key=lambda j: j[1])]


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--jobs", default=str(HERE / "jobs.json"))
    p.add_argument("--evals", default="/tmp/heldout")
    p.add_argument("--scenario", default="jinan_1")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--seed", type=int, default=200)
    p.add_argument("--from-results", default=None, help="a grid's results.csv: write --jobs from it first")
    p.add_argument("--default-variant", default="lambda=1.2")
    p.add_argument("--variants", default=None, help="comma-separated variant names to keep (default: all)")
    p.add_argument("--prefix", default="", help="put before a variant's name, e.g. 'goda '")
    p.add_argument("--jobs-only", action="store_true", help="write --jobs from --from-results and stop")
    args = p.parse_args()
    if args.from_results:
        jobs = jobs_from_results(args.from_results, args.default_variant,
                                 args.variants.split(",") if args.variants else None, args.prefix)
        Path(args.jobs).write_text(json.dumps(jobs, indent=1) + "\n")
        print(f"wrote {args.jobs}: {len(jobs)} policies")
        if args.jobs_only:
            return
    jobs = json.loads(Path(args.jobs).read_text())
    evals = Path(args.evals)
    evals.mkdir(parents=True, exist_ok=True)
    evaluate_many([{"policy": pol, "scenario": args.scenario, "json": evals / f"{stem(name, seed)}.json"}
                   for name, seed, pol in jobs], seed=args.seed, episodes=3, workers=args.workers)
    print(f"evaluated {len(jobs)} policies into {evals}")


if __name__ == "__main__":
    main()
