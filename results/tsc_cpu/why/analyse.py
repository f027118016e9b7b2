"""What the synthetic transitions hold, next to the real log's: why does GODA trail SynthER on the fixed-time log?

For the real log and each synthetic set (amp observation: phase one-hot, efficient pressure and running vehicles per
movement): the reward (mean, quartiles), the demand in the state (running vehicles, summed pressure), the action
distribution (entropy; share of actions the fixed-time cycle allows from the state's phase -- keep it or move to
the next main phase; share of the max-pressure phase -- the phase whose movements' efficient pressures sum
highest, argmax's first on a tie; the same with ties counted as either phase, exact (`_tol0`) and within half a
vehicle (`_tol0.5`); and the share consistent with Advanced-MP's own keep-or-switch rule, `advanced_mp_rule_tol*`).
No SUMO, no training: it reads the datasets.

Usage: python results/tsc_cpu/why/analyse.py --real LOG/dataset.npz --synthetic SynthER=AUG/dataset.npz
       --synthetic GODA=AUG2/dataset.npz [--out results/tsc_cpu/why] [--name synthetic_data]
       python results/tsc_cpu/why/analyse.py --cells results/tsc_cpu/results.csv [--learner cql] [--out ...]
       [--keep results/tsc_cpu/why/cells.json]

--cells: every whole (scenario, log) of a grid's results.csv whose datasets are on this machine -- one row per log
with the real log's and each synthetic set's demand (summed pressure) and share of max-pressure actions, beside the
learner's GODA - SynthER travel time, and the rank correlation across logs between how much lighter GODA's states
are than SynthER's and how much GODA trails SynthER (cells.md / cells.json). --keep CELLS_JSON keeps the rows of an
earlier analysis for the logs whose datasets are not on this machine (they ran on another), so the analysis grows
as logs are added on other machines (a kept row must have the results' travel times); a log whose datasets are here is
read again.
"""

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parents[3]))
from tsc_goda import data  # noqa: E402
from tsc_goda.report import headline_runs  # noqa: E402


def movements_of(phase: str) -> list[str]:
    return phase.split("+")


def describe(d: dict, meta: dict) -> dict:
    names = meta["observation_features"]
    phases = meta["action_phases"]
    obs, act, rew = d["observations"], d["actions"], d["rewards"]
    ph_cols = [names.index(f"phase_{p}") for p in phases]
    cur = obs[:, ph_cols].argmax(1)
    pres = {n.split("_", 2)[-1]: obs[:, i] for i, n in enumerate(names) if n.startswith("efficient_pressure_")}
    run_cols = [i for i, n in enumerate(names) if n.startswith("running_")]
    run = {n.split("_", 1)[-1]: obs[:, i] for i, n in enumerate(names) if n.startswith("running_")}
    phase_pressure = np.stack([sum(pres[m] for m in movements_of(p)) for p in phases], 1)
    none = np.zeros(len(obs))  # a movement the observation has no running count for
    phase_demand = np.stack([sum(run.get(m, none) for m in movements_of(p)) for p in phases], 1)
    mp = phase_pressure.argmax(1)
    # the fixed-time plan cycles the four main phases, each held two decision steps: from a main phase it keeps the
    # phase or moves to the next one
    plan_ok = (cur < 4) & ((act == cur) | (act == (cur + 1) % 4))
    counts = np.bincount(act, minlength=len(phases)) / len(act)
    nz = counts[counts > 0]
    return {"transitions": int(len(act)), "reward_mean": float(rew.mean()),
            "reward_quartiles": [float(x) for x in np.quantile(rew, [0.25, 0.5, 0.75])],
            "running_vehicles_mean": float(obs[:, run_cols].sum(1).mean()),
            "pressure_sum_mean": float(sum(pres.values()).mean()),
            "action_entropy_bits": float(-(nz * np.log2(nz)).sum()),
            "main_phase_share": float(counts[:4].sum()),
            "follows_fixed_cycle": float(plan_ok.mean()),
            "max_pressure_action": float((act == mp).mean()),
            **{f"{k}_tol{t:g}": v for t in TOLERANCES for k, v in rule_shares(act, cur, phase_pressure,
                                                                             phase_demand, t).items()}}


TOLERANCES = (0.0, 0.5)
"""tie tolerances (vehicles of summed pressure): 0 counts exact ties only (a real log's counts tie often, e.g. all
zero, where argmax picks the first phase); 0.5 also forgives a synthetic state's continuous values within half a
vehicle of the maximum"""


def rule_shares(act, cur, pressure, demand, tol: float) -> dict:
    """Shares of actions the pressure rules would take on the state, ties within `tol` counted as either choice:
    `max_pressure`: the action's phase pressure is the largest (to `tol`); `advanced_mp`: Advanced-MP's own rule
    (behavior_policies.AdvancedMaxPressure): keep the current phase while its running-vehicle demand is at least the
    largest phase pressure, else switch to a max-pressure phase. Its clearance step (vehicles trapped in a cluster's
    junction) is not in the amp observation, so an action it forced counts as a miss."""
    top = pressure.max(1)
    rows = np.arange(len(act))
    is_max = pressure[rows, act] >= top - tol - 1e-9
    keep = demand[rows, cur] >= top - tol - 1e-9  # keeping is allowed
    switch = demand[rows, cur] <= top + tol + 1e-9  # switching is allowed
    return {"max_pressure_action": float(is_max.mean()),
            "advanced_mp_rule": float((((act == cur) & keep) | (switch & is_max)).mean())}


def rank_correlation(x, y, shuffles: int = 10_000) -> tuple[float, float]:
    """Spearman's rho and its two-sided permutation p-value (seed 0), (k + 1) / (shuffles + 1) for k shuffles at least
    as extreme: never 0, whatever the number of shuffles."""
    rx, ry = (pd.Series(v, dtype=float).rank().to_numpy() for v in (x, y))  # average ranks for ties
    rho = float(np.corrcoef(rx, ry)[0, 1])
    rng = np.random.default_rng(0)
    null = np.array([np.corrcoef(rx, rng.permutation(ry))[0, 1] for _ in range(shuffles)])
    return rho, float(((np.abs(null) >= abs(rho) - 1e-12).sum() + 1) / (shuffles + 1))


def cells(results: Path, learner: str, out: Path, keep: Path | None = None) -> None:
    df = headline_runs(pd.read_csv(results))
    df = df[df["learner"] == learner]
    kept = {}
    if keep is not None:
        earlier = json.loads(keep.read_text())
        if earlier.get("learner") != learner:
            raise SystemExit(f"{keep} analysed {earlier.get('learner')}, not {learner}")
        kept = {(r["scenario"], r["log"]): r for r in earlier["rows"]}
    rows, n_kept = [], 0
    for (scen, ctrl), g in df.groupby(["scenario", "controller"], sort=False):
        tt = g.groupby("augmentation")["average_travel_time"].mean()
        if not {"none", "synther", "goda"} <= set(tt.index):
            continue
        if not Path(g["dataset"].iloc[0]).is_file():
            if (scen, ctrl) in kept:  # analysed on the machine that ran it
                old = kept[(scen, ctrl)]
                if any(abs(old["travel_time"][a] - float(tt[a])) > 0.01 for a in ("none", "synther", "goda")):
                    raise SystemExit(f"{scen} {ctrl}: the kept row's travel times are not {results}'s")
                rows.append(old)
                n_kept += 1
            continue
        real, meta = data.load(g["dataset"].iloc[0])
        rec = {"scenario": scen, "log": ctrl, "real": describe(real, meta),
               "travel_time": {a: float(v) for a, v in tt.items()}}
        for aug in ("synther", "goda"):
            path = g[g["augmentation"] == aug]["augmented_dataset"].iloc[0]
            rec[aug] = describe(data.load(path)[0], meta)
        rec["goda_minus_synther_s"] = rec["travel_time"]["goda"] - rec["travel_time"]["synther"]
        rec["goda_pressure_vs_synther"] = rec["goda"]["pressure_sum_mean"] / rec["synther"]["pressure_sum_mean"]
        rows.append(rec)
    if not rows:
        raise SystemExit(f"no whole log in {results} with its datasets on this machine")
    lines = [f"| scenario | log | pressure: real / SynthER / GODA | GODA / SynthER pressure | max-pressure actions: "
             f"real / SynthER / GODA | {learner.upper()} GODA − SynthER (s) |", "|---|---|---|---|---|---|"]
    for r in rows:
        pr = " / ".join(f"{r[k]['pressure_sum_mean']:.1f}" for k in ("real", "synther", "goda"))
        mp = " / ".join(f"{r[k]['max_pressure_action']:.3f}" for k in ("real", "synther", "goda"))
        lines.append(f"| {r['scenario']} | {r['log']} | {pr} | {r['goda_pressure_vs_synther']:.2f} | {mp} | "
                     f"{r['goda_minus_synther_s']:+.1f} |")
    gap = [r["goda_minus_synther_s"] for r in rows]
    summary = {"logs": len(rows), "kept_from_earlier_analysis": n_kept}
    lines.append("")
    if n_kept:
        lines += [f"{n_kept} of the {len(rows)} rows are kept from {keep} (their datasets were on the machine that "
                  "ran them); the others were read here.", ""]
    for key, x, what in (
            ("pressure_ratio", [r["goda_pressure_vs_synther"] for r in rows],
             "GODA's pressure relative to SynthER's (negative: the more GODA lightens the states, the more it trails)"),
            ("real_max_pressure_share", [r["real"]["max_pressure_action"] for r in rows],
             "the real log's share of max-pressure actions (negative: the more the log's controller follows the "
             "pressure, the more GODA gains on SynthER)")):
        rho, pval = rank_correlation(x, gap)
        summary[f"spearman_{key}_vs_gap"], summary[f"permutation_p_{key}"] = rho, pval
        lines.append(f"- Spearman rank correlation across the {len(rows)} logs of GODA − SynthER with {what}: "
                     f"{rho:+.2f} (permutation p {'< 0.001' if pval < 0.001 else f'= {pval:.3f}'})")
    out.mkdir(parents=True, exist_ok=True)
    (out / "cells.json").write_text(json.dumps({"results": str(results), "learner": learner, **summary,
                                                "rows": rows}, indent=2) + "\n")
    (out / "cells.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--cells", default=None, help="a grid's results.csv: analyse every whole log in it")
    p.add_argument("--learner", default="cql")
    p.add_argument("--keep", default=None, help="an earlier cells.json: keep its rows for logs whose datasets are "
                   "not on this machine")
    p.add_argument("--real", default=None)
    p.add_argument("--synthetic", action="append", default=[], metavar="NAME=PATH")
    p.add_argument("--out", default=str(Path(__file__).resolve().parent))
    p.add_argument("--name", default="synthetic_data", help="file stem of the table (.md) and numbers (.json)")
    args = p.parse_args()
    if args.cells:
        cells(Path(args.cells), args.learner, Path(args.out), Path(args.keep) if args.keep else None)
        return
    if not args.real:
        p.error("--real (or --cells) is required")
    real, meta = data.load(args.real)
    rows = {"real log": describe(real, meta)}
    for spec in args.synthetic:
        name, _, path = spec.partition("=")
        syn, _ = data.load(path)
        rows[name] = describe(syn, meta)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / f"{args.name}.json").write_text(json.dumps({"real": str(args.real), "synthetic": args.synthetic,
                                                         "rows": rows}, indent=2) + "\n")
    cols = [("transitions", "{:d}"), ("reward_mean", "{:.2f}"), ("running_vehicles_mean", "{:.1f}"),
            ("pressure_sum_mean", "{:.1f}"), ("action_entropy_bits", "{:.2f}"), ("main_phase_share", "{:.3f}"),
            ("follows_fixed_cycle", "{:.3f}"), ("max_pressure_action", "{:.3f}"),
            *((f"{k}_tol{t:g}", "{:.3f}") for t in TOLERANCES for k in ("max_pressure_action", "advanced_mp_rule"))]
    lines = ["| data | " + " | ".join(c for c, _ in cols) + " |", "|---|" + "---|" * len(cols)]
    for name, r in rows.items():
        lines.append(f"| {name} | " + " | ".join(f.format(r[c]) for c, f in cols) + " |")
    (out / f"{args.name}.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
