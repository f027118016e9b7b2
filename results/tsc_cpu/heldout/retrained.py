"""Check that policies trained again on this machine are the committed evidence grid's own, before
evaluate_heldout.py evaluates them on held-out seeds.

The held-out check needs each log's policy files; a machine that did not run a part has none, so the part's CQL GODA
and GODA-paper policies are trained again with the grid's `--only` into a fresh folder (same cache keys, so the same
collection seeds, diffusion seeds and training seeds). This script compares that folder's results.csv with the
committed results.csv, run by run, on every recorded metric of the evaluation (travel times, throughput, return,
queue, teleports ...) and the behaviour controllers' rows likewise; it writes retrained_<name>.csv (the new rows,
whose policy paths run.py then reads, beside the committed travel time) and adds the run to provenance.json's
"retrained" list. It exits non-zero, writing nothing, when any value differs by more than --rtol: a held-out check
of policies that are not the table's is not a check of the table's policies. With --accept-differences it writes
them anyway and records the differences (how many runs, the largest travel-time change): the retrained policies are
then the same configuration trained again on another machine (float results of the diffusion and learner stages
depend on the CPU's kernels), and evaluate_heldout.py's held-out table marks their logs.

Usage: python results/tsc_cpu/heldout/retrained.py GRID [--committed results/tsc_cpu] [--out DIR] [--rtol 1e-9]
       [--accept-differences] [--note TEXT]
"""

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[2]
sys.path.insert(0, str(HERE.parent))
from merge_grid import join_committed, paper_order  # noqa: E402

RUN_KEY = ["scenario", "controller", "log_fraction", "augmentation", "variant", "learner", "seed"]
METRICS = ["average_travel_time", "delay_inclusive_travel_time", "full_trip_travel_time", "scheduled", "inserted",
           "insertion_backlog", "throughput", "teleports", "collisions", "episode_return", "mean_queue", "transitions"]


def compare(new: pd.DataFrame, old: pd.DataFrame, key: list[str], rtol: float) -> tuple[int, list[str]]:
    """Rows of `new` matched to `old` on `key`; returns (rows compared, a line per difference or missing row)."""
    metrics = [m for m in METRICS if m in new.columns and m in old.columns]
    both, missing = join_committed(new, old, key)
    problems = [f"not in the committed results: {', '.join(f'{k}={v}' for k, v in r.items())}" for r in missing]
    for m in metrics:
        a, b = both[m].to_numpy(float), both[m + "_committed"].to_numpy(float)
        # a metric the committed run did not record yet (older parts have no transitions column) is not compared
        bad = ~np.isclose(a, b, rtol=rtol, atol=0.0, equal_nan=True) & ~np.isnan(b)
        for i in np.flatnonzero(bad):
            row = both.iloc[i]
            where = ", ".join(f"{k}={row[k]}" for k in key)
            problems.append(f"{m} {float(a[i])!r} != committed {float(b[i])!r} ({where})")
    return len(both), problems


def in_paper_order(entries: list[dict]) -> list[dict]:
    """provenance.json's "retrained" entries ordered by their first log in the paper's order (not the order the
    checks ran in)."""
    firsts = pd.DataFrame([e["logs"][0].split(" ", 1) for e in entries], columns=["scenario", "controller"])
    return [entries[i] for i in paper_order(firsts)] if entries else entries


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("grid", type=Path, help="the folder the retraining slice wrote (results.csv, behavior.csv, "
                   "grid.json)")
    p.add_argument("--committed", type=Path, default=ROOT / "results" / "tsc_cpu")
    p.add_argument("--out", type=Path, default=HERE)
    p.add_argument("--rtol", type=float, default=1e-9)
    p.add_argument("--accept-differences", action="store_true",
                   help="write the retrained runs even where they differ from the committed ones, and say so")
    p.add_argument("--note", help="added to the provenance entry (e.g. that the slice was resumed, so its "
                   "wall_seconds are the resumed run's)")
    args = p.parse_args()
    new = pd.read_csv(args.grid / "results.csv")
    if new.empty:
        raise SystemExit(f"{args.grid / 'results.csv'} has no runs")
    committed = pd.read_csv(args.committed / "results.csv")
    n_runs, problems = compare(new, committed, RUN_KEY, args.rtol)
    n_ctrl = 0
    if (args.grid / "behavior.csv").exists():
        n_ctrl, more = compare(pd.read_csv(args.grid / "behavior.csv"), pd.read_csv(args.committed / "behavior.csv"),
                               ["scenario", "controller"], args.rtol)
        problems += more
    if problems:
        print("\n".join(problems))
        if not args.accept_differences:
            raise SystemExit(f"{len(problems)} difference(s) from the committed results: nothing written "
                             "(--accept-differences writes them and says so)")
    new = new.merge(committed[RUN_KEY + ["average_travel_time"]].rename(
        columns={"average_travel_time": "committed_average_travel_time"}), on=RUN_KEY, how="left")
    delta = (new.average_travel_time - new.committed_average_travel_time).abs()
    differing = int((~np.isclose(new.average_travel_time, new.committed_average_travel_time, rtol=args.rtol,
                                 atol=0.0)).sum())
    grid = json.loads((args.grid / "grid.json").read_text())
    pairs = new[["scenario", "controller"]].drop_duplicates()
    logs = [tuple(x) for x in pairs.iloc[paper_order(pairs)].itertuples(index=False)]  # the paper's order of logs
    name = "_".join([logs[0][0], *[c for _, c in logs]]) if len({s for s, _ in logs}) == 1 else \
        "_".join(f"{s}_{c}" for s, c in logs)
    file = f"retrained_{name}.csv"
    new.to_csv(args.out / file, index=False)
    prov_path = args.out / "provenance.json"
    prov = json.loads(prov_path.read_text()) if prov_path.exists() else {}
    entries = prov.get("retrained", [])
    entries = [entries] if isinstance(entries, dict) else entries
    entries = [e for e in entries if e.get("file") != file]
    where = ", ".join(f"{s} {c}" for s, c in logs)
    what = (f"{where}: {n_runs} policies and {n_ctrl} controller rows trained and evaluated again; every metric "
            f"equal to results/tsc_cpu/results.csv (rtol {args.rtol:g})") if not problems else (
        f"{where}: {n_runs} policies and {n_ctrl} controller rows trained and evaluated again; {len(problems)} "
        f"values differ from results/tsc_cpu/results.csv (rtol {args.rtol:g}), the travel time of {differing} "
        f"policies by up to {delta.max():.2f} s: these policies are the configuration trained again, not the "
        "table's")
    entries.append({
        "file": file,
        "what": what,
        "equal": not problems,
        "logs": [f"{s} {c}" for s, c in logs],
        "differences": len(problems),
        "max_abs_travel_time_difference": round(float(delta.max()), 6),
        **({"note": args.note} if args.note else {}),
        **{k: grid.get(k) for k in ("only", "tasks", "computed", "wall_seconds", "cpu_utilisation", "provenance")}})
    prov["retrained"] = in_paper_order(entries)
    prov_path.write_text(json.dumps(prov, indent=1) + "\n")
    print(f"{what}; wrote {args.out / file}")


if __name__ == "__main__":
    sys.exit(main())
