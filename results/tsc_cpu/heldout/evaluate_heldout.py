"""Held-out check of GODA against GODA-paper with CQL: the committed evidence grid's CQL policies of both training
sets, on every log whose policy files are on this machine, evaluated again on SUMO seeds 200-202 (the table used
100-102), so that the ordering the across-logs table found (GODA-paper ahead of GODA in 13 of 15 logs) is judged on
episodes it was not measured on. Writes heldout.csv (one row per policy) and heldout.md (per log and pooled: mean
GODA - GODA-paper with a 95 % bootstrap interval over seeds, beside the table's own difference on seeds 100-102).

With --keep, the rows already in heldout.csv for logs not evaluated now (their policy files are on another machine)
stay, and the earlier runs' provenance is kept under "earlier" in provenance.json.

Usage: python results/tsc_cpu/heldout/evaluate_heldout.py [--results results/tsc_cpu/results.csv] [--evals DIR]
       [--workers 2] [--keep]
"""

import argparse
import json
import os
import shlex
import sys
import time
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[3]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "results" / "tsc_cpu"))
from merge_grid import paper_order  # noqa: E402

from tsc_goda.evaluate import evaluate_many  # noqa: E402
from tsc_goda.experiment import provenance  # noqa: E402
from tsc_goda.report import _ci, across_cells, headline_runs, sign_test  # noqa: E402


def _across(goda: list, paper: list, what: str) -> str:
    """'what: GODA-paper ahead in k of n logs (sign test p), mean of the logs' differences [logs resampled]'."""
    diffs = [g.mean() - q.mean() for g, q in zip(goda, paper, strict=True)]
    ahead, behind = sum(d > 0 for d in diffs), sum(d < 0 for d in diffs)
    mean, lo, hi = across_cells(diffs)
    return (f"{what}: GODA-paper ahead in {ahead} of {len(diffs)} logs (sign test p {sign_test(ahead, behind):.3f}), "
            f"GODA − GODA-paper {mean:+.1f} [{lo:+.1f}, {hi:+.1f}] with the logs resampled")


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--results", default=str(ROOT / "results" / "tsc_cpu" / "results.csv"))
    p.add_argument("--evals", default="/tmp/heldout_goda_paper")
    p.add_argument("--out", default=str(Path(__file__).resolve().parent))
    p.add_argument("--learner", default="cql")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--seed", type=int, default=200)
    p.add_argument("--keep", action="store_true", help="keep heldout.csv's rows of logs not evaluated now")
    args = p.parse_args()
    df = headline_runs(pd.read_csv(args.results))
    df = df[(df.learner == args.learner) & df.augmentation.isin(["goda", "goda_paper"])]
    df = df[df.policy.map(lambda x: isinstance(x, str) and os.path.exists(x))]
    evals = Path(args.evals)
    evals.mkdir(parents=True, exist_ok=True)

    t0 = time.time()
    rows = list(df.itertuples())
    files = [evals / f"{r.scenario}_{r.controller}_{r.augmentation}_seed{r.seed}.json" for r in rows]
    evaluate_many([{"policy": r.policy, "scenario": r.scenario, "json": f} for r, f in zip(rows, files, strict=True)],
                  seed=args.seed, episodes=3, workers=args.workers)
    recs = []
    for r, f in zip(rows, files, strict=True):
        m = json.loads(f.read_text())
        recs.append({"scenario": r.scenario, "controller": r.controller, "augmentation": r.augmentation,
                     "seed": r.seed, "policy": r.policy, "eval_seeds": ";".join(str(e["seed"]) for e in m["episodes"]),
                     "average_travel_time": m["average_travel_time"], "table_average_travel_time":
                     r.average_travel_time})
    res = pd.DataFrame(recs)
    out = Path(args.out)
    prev = json.loads((out / "provenance.json").read_text()) if (out / "provenance.json").exists() else None
    retrained = prev.pop("retrained", None) if prev else None  # retrained.py's entries of this folder: always kept
    earlier = []
    if args.keep and (out / "heldout.csv").exists():
        old = pd.read_csv(out / "heldout.csv")
        now = set(zip(res.scenario, res.controller, strict=True)) if len(res) else set()
        old = old[[(s, c) not in now for s, c in zip(old.scenario, old.controller, strict=True)]]
        res = pd.concat([old, res], ignore_index=True)
        if prev:
            earlier = [*prev.pop("earlier", []), *([prev] if "command" in prev else [])]  # this script's own runs
    if res.empty:
        raise SystemExit(f"no {args.learner} GODA / GODA-paper policy file of {args.results} is on this machine")
    # rows in the paper's order (the grid's scenarios, then its logs), whichever machine evaluated them
    res = res.sort_values(["augmentation", "seed"], kind="stable").reset_index(drop=True)
    res = res.iloc[paper_order(res)].reset_index(drop=True)
    res.to_csv(out / "heldout.csv", index=False)
    command = shlex.join(["python", *sys.argv]) + (" (and before: " + "; ".join(
        shlex.join(["python", *e["command"]]) for e in earlier) + ")" if earlier else "")
    md = [f"# GODA against GODA-paper on held-out SUMO seeds ({args.learner.upper()})", "",
          f"`{command}`: each policy on seeds {args.seed}-{args.seed + 2} (the table: "
          "100-102). GODA − GODA-paper, mean over training seeds with a 95 % bootstrap interval (* / *† as in "
          "statistics.md).", "",
          "| scenario | log | held-out GODA | held-out GODA-paper | held-out GODA − GODA-paper "
          "| table's GODA − GODA-paper |",
          "|---|---|---|---|---|---|"]
    retrained = [retrained] if isinstance(retrained, dict) else (retrained or [])
    unlike = {log: e["file"] for e in retrained if not e.get("equal", True) for log in e.get("logs", [])}
    pooled = {"goda": [], "goda_paper": [], "t_goda": [], "t_goda_paper": []}
    for (scen, ctrl), g in res.groupby(["scenario", "controller"], sort=False):
        a = {k: x["average_travel_time"].to_numpy(float) for k, x in g.groupby("augmentation")}
        t = {k: x["table_average_travel_time"].to_numpy(float) for k, x in g.groupby("augmentation")}
        if set(a) != {"goda", "goda_paper"}:
            continue
        for k in ("goda", "goda_paper"):
            pooled[k].append(a[k])
            pooled["t_" + k].append(t[k])
        mark = " ‡" if f"{scen} {ctrl}" in unlike else ""
        md.append(f"| {scen} | {ctrl}{mark} | {a['goda'].mean():.1f} ± {a['goda'].std(ddof=1):.1f} | "
                  f"{a['goda_paper'].mean():.1f} ± {a['goda_paper'].std(ddof=1):.1f} | "
                  f"{_ci([a['goda']], [a['goda_paper']])} | {_ci([t['goda']], [t['goda_paper']])} |")
    if len(pooled["goda"]) > 1:
        md.append(f"| all {len(pooled['goda'])} logs | | | | {_ci(pooled['goda'], pooled['goda_paper'])} | "
                  f"{_ci(pooled['t_goda'], pooled['t_goda_paper'])} |")
        md += ["", "Across logs (each log one cell, as in statistics.md's across-logs table): " + "; ".join(
            _across(pooled[p + "goda"], pooled[p + "goda_paper"], what) for p, what in (("", "held out"),
                                                                                        ("t_", "table's seeds")))
            + "."]
    if unlike:
        md += ["", "‡ policies trained again on a later machine (their files were gone) whose travel times differ from "
               "the committed table's (" + ", ".join(sorted(set(unlike.values()))) + "): float results of the "
               "diffusion and learner stages differ between CPUs, so these are the same configuration and seeds "
               "trained again, and their \"table\" column is their own seeds 100-102, not results.csv's."]
    (out / "heldout.md").write_text("\n".join(md) + "\n")
    prov = dict(provenance(sys.argv), wall_seconds=round(time.time() - t0, 1), evaluation_seeds=[args.seed + i
                                                                                               for i in range(3)],
                logs_evaluated=sorted({f"{r.scenario} {r.controller}" for r in rows}))
    if earlier:
        prov["earlier"] = earlier
    if retrained:
        prov["retrained"] = retrained  # retrained.py's checks of policies trained again, kept at the top
    (out / "provenance.json").write_text(json.dumps(prov, indent=1) + "\n")
    print("\n".join(md))


if __name__ == "__main__":
    main()
