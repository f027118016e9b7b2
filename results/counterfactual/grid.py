"""The counterfactual augmentation's grid (issue 50, item 4): log + counterfactual against the log alone and against
log + SynthER, per (scenario, log, epsilon) cell and pooled over cells.

    python results/counterfactual/grid.py --eps0 GRID0/results.csv [RERUN/results.csv] \
        --eps01 GRID01/results.csv --evidence results/tsc_cpu/results.csv --out results/counterfactual/grid

GRID0 is `experiments/counterfactual_grid_eps0.toml`'s folder (the log alone, SynthER and counterfactual on the
epsilon-0 logs), GRID01 `experiments/counterfactual_grid.toml`'s (SynthER and counterfactual on the evidence grid's
epsilon-0.1 logs); the epsilon-0.1 logs' Original rows and SynthER's first draw are the evidence grid's
(`--evidence`: the same collections, whose datasets' sha256 the grid reproduces, the same training budgets and
evaluation seeds), replaced by GRID01's where it holds the same runs. Several files per epsilon: a later file's run
replaces an earlier file's run of the same identity (set, learner, training seed, draw). Writes `grid_results.csv`
(the rows used, with `epsilon` and `source` columns, without the cache paths; `source`: "evidence" or "eps0 file K"
/ "eps0.1 file K", K the file's position in the command), `grid.md` (per-cell table, per-cell Welch tests with
Benjamini-Hochberg over them, the draws' noise, pooled hierarchical intervals) and `grid.json`. A set whose runs of
one cell come from more than one file (an interrupted rerun beside the first run) is named on stderr and in
`grid.json`'s `mixed_sources`.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from tsc_goda import report

LEARNERS = ("cql", "bcq_tau0.1")
SETS = ("none", "synther", "counterfactual")
PAIRS = (("counterfactual", "synther"), ("counterfactual", "none"), ("synther", "none"))
KEEP = ["epsilon", "scenario", "controller", "augmentation", "augment_seed", "learner", "seed", "average_travel_time",
        "delay_inclusive_travel_time", "throughput", "teleports", "transitions", "augment_seconds", "train_seconds",
        "source"]
TARGET_PCT = -1.5
"""issue 50's target: log + counterfactual at least 1.5 % faster than log + SynthER, on average over the logs"""


RUN = ["scenario", "controller", "augmentation", "augment_seed", "learner", "seed"]
"""a run's identity within one epsilon: a later file's run replaces an earlier file's run of the same identity"""


def _merge(frames: list[pd.DataFrame]) -> pd.DataFrame:
    """The files' rows with each run once, the last file's where several hold it (a rerun of some sets, e.g. the
    fixed-time logs' `--support log` sets, replaces the first run's; a second draw's file adds its runs)."""
    df = pd.concat(frames, ignore_index=True)
    return df[~df[RUN].fillna(-1).duplicated(keep="last")]


def load(eps0: list[Path] | None, eps01: list[Path] | None, evidence: Path | None) -> pd.DataFrame:
    """The rows: the epsilon-0 grid's files, the epsilon-0.1 counterfactual grid's files, and the evidence grid's
    Original and SynthER rows (augmentation draw 0) for those epsilon-0.1 logs; within one epsilon a later file's run
    replaces an earlier one's of the same identity (`RUN`), the evidence grid's coming first."""
    parts = []
    if eps0:
        parts.append(_merge([_tidy(pd.read_csv(f)).assign(source=f"eps0 file {k}") for k, f in enumerate(eps0, 1)])
                     .assign(epsilon=0.0))
    if eps01:
        frames = [_tidy(pd.read_csv(f)).assign(source=f"eps0.1 file {k}") for k, f in enumerate(eps01, 1)]
        if evidence is not None:
            cf = pd.concat(frames, ignore_index=True)
            ev = report.headline_runs(pd.read_csv(evidence))
            cells = set(zip(cf["scenario"], cf["controller"], strict=True))
            ev = ev[np.array([c in cells for c in zip(ev["scenario"], ev["controller"], strict=True)])
                    & ev["augmentation"].isin(["none", "synther"]) & ev["learner"].isin(cf["learner"].unique())
                    & ev["seed"].isin(cf["seed"].unique())]
            frames.insert(0, _tidy(ev.assign(augment_seed=np.where(ev["augmentation"] == "none", np.nan, 0),
                                             source="evidence")))
        parts.append(_merge(frames).assign(epsilon=0.1))
    df = pd.concat(parts, ignore_index=True)
    return df[[c for c in KEEP if c in df]].sort_values(["epsilon", "scenario", "controller", "learner",
                                                         "augmentation", "augment_seed", "seed"]).reset_index(
        drop=True)


def mixed_sources(df: pd.DataFrame) -> list[str]:
    """The (cell, learner, set, draw) whose runs come from more than one file: a rerun that did not finish beside
    the run it was to replace."""
    keys = ["epsilon", "scenario", "controller", "learner", "augmentation", "augment_seed"]
    n = df.assign(augment_seed=df["augment_seed"].fillna(-1)).groupby(keys)["source"].nunique()
    return [f"{sc} {ctl} eps {eps:g} {ln} {aug}" + (f" draw {d:g}" if d >= 0 else "") + " mixes files"
            for (eps, sc, ctl, ln, aug, d), k in n.items() if k > 1]


def _tidy(df: pd.DataFrame) -> pd.DataFrame:
    """The learners and sets of this study, the log alone without an augmentation draw."""
    df = df[df["learner"].isin(LEARNERS) & df["augmentation"].isin(SETS)].copy()
    df["augment_seed"] = df["augment_seed"].astype(float)
    df.loc[df["augmentation"] == "none", "augment_seed"] = np.nan
    return df


def cell_key(row) -> str:
    return f"{row['scenario']}/{row['controller']}/eps{row['epsilon']:g}"


def per_cell(df: pd.DataFrame, metric: str = "average_travel_time") -> pd.DataFrame:
    """One row per (cell, learner): each set's mean ± std over its runs (training seeds × augmentation draws), the
    std of its draws' means and the mean std over seeds within a draw, and counterfactual - SynthER and
    counterfactual - Original with Welch intervals and their p-values (a set with several draws: over the draws'
    means, which hold the seeds' noise and the draws'; otherwise over training seeds)."""
    rows = []
    for (eps, sc, ctl, ln), g in df.groupby(["epsilon", "scenario", "controller", "learner"], sort=True):
        runs = {a: report.cell_runs(g[g["augmentation"] == a], metric) for a in SETS}
        if any(len(r) == 0 for r in runs.values()):
            continue
        row = {"epsilon": eps, "scenario": sc, "controller": ctl, "learner": ln}
        for a, r in runs.items():
            draws = r.draws if isinstance(r, report.Draws) else [np.asarray(r, float)]
            v = np.concatenate(draws)
            row[a] = float(r.mean())
            row[f"{a}_sd"] = float(v.std(ddof=1)) if len(v) > 1 else float("nan")
            row[f"{a}_n"] = len(v)
            row[f"{a}_draws"] = len(draws) if a != "none" else 0
            # the draw's own noise beside the seeds': the std of the draws' means, the mean std over seeds in a draw
            row[f"{a}_draw_sd"] = float(np.std([d.mean() for d in draws], ddof=1)) if len(draws) > 1 else np.nan
            sds = [d.std(ddof=1) for d in draws if len(d) > 1]
            row[f"{a}_seed_sd"] = float(np.mean(sds)) if sds else np.nan
        for a, b in PAIRS[:2]:
            d, lo, hi = report.welch_diff([runs[a]], [runs[b]])
            row[f"{a}-{b}"], row[f"{a}-{b}_lo"], row[f"{a}-{b}_hi"] = d, lo, hi
            row[f"{a}-{b}_pct"] = 100 * d / runs[b].mean()
            row[f"{a}-{b}_p"] = report.welch_p([runs[a]], [runs[b]])
        rows.append(row)
    t = pd.DataFrame(rows)
    for a, b in PAIRS[:2]:  # Benjamini-Hochberg over each comparison's per-cell tests
        t[f"{a}-{b}_bh"] = report.benjamini_hochberg(t[f"{a}-{b}_p"].to_numpy())
    return t


def pooled(df: pd.DataFrame, n_boot: int = 10_000) -> pd.DataFrame:
    """The mean over cells of each cell's relative difference, with a hierarchical bootstrap interval (cells, then
    each picked cell's augmentation draws, then their training seeds), per learner and for both learners together
    (`both`: a cell is a (log, learner) pair), over every cell, per epsilon, and over the logs that hold every
    (shown phase, action) switch (all but the fixed-time epsilon-0 ones)."""
    out = []
    groups = [("all", df), *((f"eps {e:g}", df[df["epsilon"] == e]) for e in sorted(df["epsilon"].unique()))]
    full = df[~((df["controller"] == "fixed_time") & (df["epsilon"] == 0))]
    if 0 < len(full) < len(df):  # support.json: the fixed-time eps-0 logs hold 8 of 64 switches, the others all
        groups.append(("every switch in the log", full))
    for together in (False, True):
        for label, sub in groups:
            keys = ["scenario", "controller", "epsilon"] + (["learner"] if together else [])
            cells = sub.assign(scenario=sub[keys].astype(str).agg("/".join, axis=1), controller="cell",
                               **({"learner": "both"} if together else {}))
            h = report.headline(cells, n_boot=n_boot, comparisons=PAIRS)
            out.append(h[h["log"] == "all"].assign(logs=label))
    return pd.concat(out, ignore_index=True).drop(columns="log")


def _fmt(x: float, sd: float) -> str:
    return f"{x:.1f} ± {sd:.1f}" if np.isfinite(sd) else f"{x:.1f}"


def markdown(cells: pd.DataFrame, pool: pd.DataFrame) -> str:
    nd = {a: sorted(set(cells[f"{a}_draws"].astype(int))) for a in SETS[1:]}
    lines = ["Per cell: mean ± std over every run (training seeds × augmentation draws; draws per cell: "
             + ", ".join(f"{report.AUG_LABELS.get(a, a)} {'/'.join(map(str, n))}" for a, n in nd.items())
             + "), s; differences with Welch's 95 % interval (over the draws' means where a set has several "
             "draws, otherwise over training seeds: with two draws a side it has 1-2 degrees of freedom, so these "
             "intervals are wide and few cells pass; the pooled intervals below are the statement); `‡`: survives "
             "Benjamini-Hochberg at 5 % over the "
             f"{len(cells)} cells of that comparison; `*`: p < 0.05 unadjusted.", "",
             "| log | learner | Original | SynthER | Counterfactual | CF − SynthER | CF − Original |",
             "|---|---|---|---|---|---|---|"]
    for _, r in cells.iterrows():
        diffs = []
        for a, b in PAIRS[:2]:
            k = f"{a}-{b}"
            mark = "‡" if r[f"{k}_bh"] else "*" if r[f"{k}_p"] < 0.05 else ""
            diffs.append(f"{r[k]:+.1f} [{r[k + '_lo']:+.1f}, {r[k + '_hi']:+.1f}] ({r[k + '_pct']:+.1f} %){mark}")
        lines.append(f"| {r['scenario']} {report.LOG_LABELS.get(r['controller'], r['controller'])} ε {r['epsilon']:g} "
                     f"| {report.learner_label(r['learner'])} | {_fmt(r['none'], r['none_sd'])} | "
                     f"{_fmt(r['synther'], r['synther_sd'])} | {_fmt(r['counterfactual'], r['counterfactual_sd'])} | "
                     f"{diffs[0]} | {diffs[1]} |")
    noise = [(a, cells[f"{a}_draw_sd"].dropna(), cells[f"{a}_seed_sd"].dropna()) for a in SETS[1:]]
    if any(len(d) for _, d, _ in noise):
        lines += ["", "The augmentation draw's noise beside the training seeds' (mean over the cells with two draws or "
                  "more, s): the std of a cell's draw means, and the mean std over the training seeds within a draw.",
                  "", "| set | cells | std of draw means | std over seeds in a draw |", "|---|---|---|---|"]
        lines += [f"| {report.AUG_LABELS.get(a, a)} | {len(d)} | {d.mean():.1f} | "
                  f"{sd[cells[f'{a}_draw_sd'].notna()].mean():.1f} |" for a, d, sd in noise if len(d)]
    lines += ["", "Pooled: the mean over cells of each cell's difference in % of the second set's travel time, with a "
              "95 % hierarchical percentile-bootstrap interval (cells resampled, then each picked cell's augmentation "
              "draws, then their training seeds); `both`: the cells are (log, learner) pairs. Negative: the first "
              "set's policies are faster.", "",
              "| learner | logs | comparison | cells | difference | 95 % interval |", "|---|---|---|---|---|---|"]
    for _, r in pool.iterrows():
        ln = "both" if r["learner"] == "both" else report.learner_label(r["learner"])
        lines.append(f"| {ln} | {r['logs']} | {r['comparison']} | {r['cells']} | {r['difference_pct']:+.2f} % | "
                     f"[{r['low_pct']:+.2f}, {r['high_pct']:+.2f}] |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--eps0", type=Path, nargs="+", help="results.csv of experiments/counterfactual_grid_eps0.toml "
                   "(several: a later file's run replaces an earlier file's run of the same set, learner, seed and "
                   "draw)")
    p.add_argument("--eps01", type=Path, nargs="+", help="results.csv of experiments/counterfactual_grid.toml "
                   "(several: as --eps0)")
    p.add_argument("--evidence", type=Path, help="the evidence grid's results.csv (epsilon-0.1 Original, SynthER)")
    p.add_argument("--rows", type=Path, help="a grid_results.csv written before, in place of the three above")
    p.add_argument("--out", type=Path, required=True)
    p.add_argument("--n-boot", type=int, default=10_000)
    a = p.parse_args(argv)
    df = pd.read_csv(a.rows) if a.rows else load(a.eps0, a.eps01, a.evidence)
    mixed = mixed_sources(df) if "source" in df else []
    for m in mixed:
        print(f"warning: {m}", file=sys.stderr)
    a.out.mkdir(parents=True, exist_ok=True)
    if not a.rows:
        df.to_csv(a.out / "grid_results.csv", index=False)
    cells = per_cell(df)
    pool = pooled(df, a.n_boot)
    (a.out / "grid.md").write_text(markdown(cells, pool))
    cf_syn = pool[(pool["learner"] == "both") & (pool["logs"] == "all")
                  & (pool["comparison"] == "Counterfactual − SynthER")]
    summary = {"cells": cells.to_dict("records"), "pooled": pool.to_dict("records"),
               "target_pct": TARGET_PCT, "mixed_sources": mixed,
               "target_met": bool(len(cf_syn) and cf_syn["difference_pct"].iloc[0] <= TARGET_PCT
                                  and cf_syn["high_pct"].iloc[0] < 0)}
    (a.out / "grid.json").write_text(json.dumps(summary, indent=1, default=float) + "\n")
    print((a.out / "grid.md").read_text())


if __name__ == "__main__":
    main()
