"""Commit-ready copy of a more-seeds grid (experiments/seeds_fixed_time.toml) with its report and a reproduction check.

Usage: python results/seeds/seeds_report.py GRID OUT [--committed results/tsc_cpu/results.csv] [--parts GRID_JSON ...]
       [--note TEXT]

Copies GRID's results.csv and behavior.csv into OUT, writes OUT/report/ (python -m tsc_goda.report: with 8 seeds a
side its intervals are the ones to read) and OUT/provenance.json (GRID's grid.json: commit, versions, machine,
command, wall time; --parts: the grid.json each slice left when it finished, where GRID ran in slices and a last
run of the whole grid, all cache hits, wrote its results.csv), and OUT/reproduced.md: for the seeds the evidence
grid also ran, this machine's travel time beside the committed one (the same cache keys, so the same inputs; a
difference is the machine's arithmetic).
"""

import argparse
import json
import shutil
import sys
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
from tsc_goda.report import AUG_LABELS, headline_runs, make_report  # noqa: E402


def reproduced(here: pd.DataFrame, committed: pd.DataFrame) -> str:
    key = ["scenario", "controller", "learner", "augmentation", "seed"]
    committed = headline_runs(committed)
    both = here.merge(committed[key + ["average_travel_time"]], on=key, suffixes=("_here", "_committed"))
    if both.empty:
        return "No seed of this grid is in the committed results.\n"
    both["diff"] = both["average_travel_time_here"] - both["average_travel_time_committed"]
    rows = ["| scenario | log | learner | data | seed | here (s) | committed (s) | difference |",
            "|---|---|---|---|---|---|---|---|"]
    for _, r in both.iterrows():
        rows.append(f"| {r.scenario} | {r.controller} | {r.learner.upper()} | "
                    f"{AUG_LABELS.get(r.augmentation, r.augmentation)} | {r.seed} | "
                    f"{r.average_travel_time_here:.2f} | {r.average_travel_time_committed:.2f} | {r['diff']:+.2f} |")
    same = int((both["diff"].abs() < 0.005).sum())
    return (f"{same} of {len(both)} runs give the committed travel time to 0.01 s; largest difference "
            f"{both['diff'].abs().max():.2f} s.\n\n" + "\n".join(rows) + "\n")


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("grid")
    p.add_argument("out")
    p.add_argument("--committed", default=str(ROOT / "results" / "tsc_cpu" / "results.csv"))
    p.add_argument("--parts", nargs="*", default=[], help="grid.json of each slice run into GRID")
    p.add_argument("--note", default=None)
    args = p.parse_args()
    grid, out = Path(args.grid), Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    for name in ("results.csv", "behavior.csv"):
        shutil.copyfile(grid / name, out / name)
    run = json.loads((grid / "grid.json").read_text())
    prov = {**run.pop("provenance", {}), "grid": run.pop("grid", None), "run": run,
            "summarised_with": ["python", "results/seeds/seeds_report.py", *sys.argv[1:]]}
    if args.parts:
        prov["parts"] = [{k: v for k, v in json.loads(Path(f).read_text()).items() if k not in ("grid", "provenance")}
                         for f in args.parts]
    if args.note:
        prov["note"] = args.note
    (out / "provenance.json").write_text(json.dumps(prov, indent=2) + "\n")
    make_report(out, out / "report")
    md = reproduced(pd.read_csv(out / "results.csv"), pd.read_csv(args.committed))
    (out / "reproduced.md").write_text("# The evidence grid's seeds rerun here\n\n" + md)
    print(md)
    print(f"wrote {out}/results.csv, behavior.csv, provenance.json, reproduced.md and report/")


if __name__ == "__main__":
    main()
