"""`python -m tsc_goda.report RESULTS --out REPORT`: travel-time tables and figures from an experiment folder.

RESULTS is a folder holding `results.csv` (from `tsc_goda.experiment`) or the CSV itself. Writes
REPORT/travel_time.md and .csv (GODA's table layout: rows scenario x behaviour dataset, columns learner x
{Original, SynthER, GODA}, mean +- std over seeds, best per learner in bold, averages per city, the behaviour
controllers' own travel times alongside) and PNG figures.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np
import pandas as pd

from tsc_goda import cli
from tsc_goda.errors import UsageError

AUG_LABELS = {"none": "Original", "synther": "SynthER", "goda": "GODA", "goda_paper": "GODA-paper",
              "synther_paper": "SynthER-paper", "counterfactual": "Counterfactual"}
"""`synther_paper`: SynthER's samples alone (the paper's protocol for its baselines), `goda_paper`: GODA as the paper
has it, on the log + its samples"""


def aug_order(name: str) -> int:
    """A training set's place in tables: AUG_LABELS' order, a name it does not hold last."""
    return list(AUG_LABELS).index(name) if name in AUG_LABELS else len(AUG_LABELS)


LEARNER_LABELS = {"bc": "BC", "bcq": "BCQ", "cql": "CQL", "datalight": "DataLight"}
"""how the report spells the learners: tsc_goda.algos.ALGOS's class names (a test keeps the two equal; spelled out
here so that the report does not import torch); a grid's [learner_variants] keep their suffix as written"""
METRIC_NOTE = ("The table shows **average travel time** (s, the XLight/GODA definition): per vehicle that entered "
               "the network, the time spent on the incoming roads of the signalised intersections it crossed "
               "(vehicles still in the network counted up to the end), averaged over vehicles; lower is better. "
               "Cells: mean +- std over seeds (the mean alone for a single seed).")
DELAY_NOTE = ("Where the **delay-inclusive travel time** (each vehicle's clock starts at its scheduled departure, so "
              "the wait to enter counts, and vehicles never inserted count end - scheduled) differs from it by more "
              "than {tol:.0%}, the cell shows it too, as `[DI x]`: there the average hides vehicles kept out of the "
              "network.")
DELAY_TOLERANCE = 0.01
HEADLINE_NOTE = ("Difference in average travel time, in % of the second training set's, of the policies trained on "
                 "the log + GODA's samples: the mean over (scenario, log) cells of each cell's difference of seed "
                 "means, with a nominal 95 % hierarchical percentile-bootstrap interval (cells resampled, then "
                 "a cell's augmentation draws where it has several, then the training seeds; none where one cell "
                 "of one seed leaves nothing to resample). Negative: GODA's policies are faster. `cells`: how many "
                 "cells each comparison covers.")
REFERENCES = {"max_pressure": "Max pressure", "advanced_max_pressure": "Advanced-MP",
              "advanced_colight": "Advanced-CoLight"}
"""controllers shown beside the behaviour log's own in every row, where behavior.csv has them"""


def learner_label(name: str) -> str:
    """'datalight' -> 'DataLight', a variant 'bcq_tau0.1' -> 'BCQ tau0.1'; a name the table does not know stays as
    written (it is also what `experiment --only learners=...` takes)."""
    if name in LEARNER_LABELS:
        return LEARNER_LABELS[name]
    base, sep, rest = name.partition("_")
    return f"{LEARNER_LABELS[base]} {rest}" if sep and base in LEARNER_LABELS else name


def read_results(path: str | Path) -> tuple[pd.DataFrame, pd.DataFrame | None, Path]:
    path = Path(path)
    csv_path = path / "results.csv" if path.is_dir() else path
    if not csv_path.is_file():
        raise UsageError(f"no results.csv at '{path}'")
    df = pd.read_csv(csv_path)
    need = {"scenario", "controller", "augmentation", "learner", "seed", "average_travel_time"}
    missing = need - set(df.columns)
    if missing:
        raise UsageError(f"'{csv_path}' lacks column(s) {', '.join(sorted(missing))}")
    beh_path = csv_path.with_name("behavior.csv")
    beh = pd.read_csv(beh_path) if beh_path.exists() else None
    paths = set(df["scenario"].astype(str)) | (set(beh["scenario"].astype(str)) if beh is not None else set())
    labels = scenario_labels(paths)
    for frame in (df, beh):  # a user's network, given by its .sumocfg's path, is shown by the file's name
        if frame is not None:
            frame["scenario"] = frame["scenario"].astype(str).map(labels)
    return df, beh, csv_path.parent


def scenario_name(scenario: str) -> str:
    """An embedded scenario's name as it is; a .sumocfg path as its file name without the suffix."""
    text = str(scenario)
    return Path(text).name.split(".")[0] if text.endswith(".sumocfg") else text


def scenario_labels(scenarios) -> dict[str, str]:
    """Each scenario's label in a report: `scenario_name`, or where two .sumocfg files (or a file and an embedded
    scenario) would share one, the file's folder and name (`mine/corridor`), then its whole path."""
    scenarios = sorted(set(map(str, scenarios)))
    labels = {s: scenario_name(s) for s in scenarios}
    for depth in (2, None):
        clash = {lab for lab in labels.values() if list(labels.values()).count(lab) > 1}
        if not clash:
            break
        for s in scenarios:
            if labels[s] in clash and s.endswith(".sumocfg"):
                parts = Path(s).parts
                labels[s] = s if depth is None else "/".join((*parts[-depth:-1], scenario_name(s)))
    return labels


def column_values(text: str, flag: str = "--where") -> dict[str, str]:
    """"k=v,k2=v2" -> {k: v, k2: v2}: the row filters the results scripts take (`--where`, `--also-where`); an item
    without "=" or with an empty column is the one-line error naming `flag`."""
    pairs = {}
    for item in filter(None, text.split(",")):
        column, eq, value = item.partition("=")
        if not eq or not column.strip():
            raise UsageError(f"{flag} {item!r}: expected COLUMN=VALUE[,COLUMN=VALUE...]")
        pairs[column.strip()] = value
    return pairs


def city(scenario: str) -> str:
    return scenario.split("_")[0].capitalize()


def city_logs(pairs) -> dict[str, list[str]]:
    """Per city, the behaviour logs that every one of its scenarios has, in the order they first appear: a city
    average takes these rows only, so that each scenario weighs the same (as in the paper's average rows, three
    logs per scenario). A log run on some of a city's scenarios only (max pressure on jinan_1 alone) stays in its
    scenario's rows, the per-log rows and the counts over cells, but out of the city average."""
    pairs = list(pairs)
    by: dict[str, dict[str, set]] = {}
    for scen, ctrl in pairs:
        by.setdefault(city(scen), {}).setdefault(scen, set()).add(ctrl)
    order = list(dict.fromkeys(ctrl for _, ctrl in pairs))
    return {c: [x for x in order if all(x in logs for logs in scens.values())] for c, scens in by.items()}


def left_out_of_city_averages(pairs) -> list[str]:
    """'scenario log' for each (scenario, log) pair that city_logs keeps out of its city's average."""
    pairs = list(dict.fromkeys(pairs))
    kept = city_logs(pairs)
    return [f"{s} {x}" for s, x in pairs if x not in kept[city(s)]]


def travel_time_table(df: pd.DataFrame, beh: pd.DataFrame | None = None,
                      metric: str = "average_travel_time") -> tuple[pd.DataFrame, str]:
    """(numeric table with mean/std columns, markdown) for `metric`; the markdown of the average travel time
    shows the delay-inclusive one beside it where they disagree (see DELAY_NOTE)."""
    table = _numeric_table(df, beh, metric)
    learners = list(dict.fromkeys(df["learner"]))
    augs = [a for a in AUG_LABELS if a in set(df["augmentation"])]
    second = None
    if metric == "average_travel_time" and "delay_inclusive_travel_time" in df.columns \
            and df["delay_inclusive_travel_time"].notna().any():
        has_beh = beh is not None and "delay_inclusive_travel_time" in beh.columns
        second = _numeric_table(df, beh if has_beh else None, "delay_inclusive_travel_time")
    return table, _markdown(table, learners, augs, beh is not None, second)


def _numeric_table(df: pd.DataFrame, beh: pd.DataFrame | None, metric: str) -> pd.DataFrame:
    learners = list(dict.fromkeys(df["learner"]))
    augs = [a for a in AUG_LABELS if a in set(df["augmentation"])]
    g = df.groupby(["scenario", "controller", "learner", "augmentation"])[metric]
    stats = g.agg(["mean", "std", "count"]).reset_index()
    # one seed: no spread to show (std stays NaN and the cell shows the mean alone)
    keys = list(dict.fromkeys(zip(df["scenario"], df["controller"], strict=True)))
    refs = [r for r in REFERENCES if r in set(beh["controller"])] if beh is not None and metric in beh else []
    records = []
    for scen, ctrl in keys:
        rec = {"scenario": scen, "controller": ctrl}
        if beh is not None:
            rec["behavior"] = _controller_value(beh, scen, ctrl, metric)
            for ref in refs:  # the reference controllers' columns, where the grid evaluated them
                rec[f"ref/{ref}"] = _controller_value(beh, scen, ref, metric)
        for ln in learners:
            for a in augs:
                s = stats[(stats.scenario == scen) & (stats.controller == ctrl) & (stats.learner == ln)
                          & (stats.augmentation == a)]
                rec[f"{ln}/{a}/mean"] = float(s["mean"].iloc[0]) if len(s) else np.nan
                rec[f"{ln}/{a}/std"] = float(s["std"].iloc[0]) if len(s) else np.nan
        records.append(rec)
    table = pd.DataFrame(records)
    # averages per city: the controllers' over every row of the city; a learner's over the rows where each of its
    # columns was run, so its Original, SynthER and GODA averages cover the same cells ("LEARNER/cells" says how many)
    avg_rows = []
    logs = city_logs(keys)
    for c, kept in logs.items():
        in_city = table["scenario"].map(city) == c
        sub = table[in_city & table["controller"].isin(kept)]
        rec = {"scenario": f"{c} average", "controller": "", "rows": len(sub)}
        for col in table.columns[2:]:
            rec[col] = float(sub[col].mean()) if col == "behavior" or col.startswith("ref/") else np.nan
        for ln in learners:
            cols = [f"{ln}/{a}/mean" for a in augs if sub[f"{ln}/{a}/mean"].notna().any()]
            full = sub[cols].notna().all(axis=1) if cols else pd.Series(False, index=sub.index)
            rec[f"{ln}/cells"] = int(full.sum())
            for col in cols:
                rec[col] = float(sub.loc[full, col].mean()) if full.any() else np.nan
        avg_rows.append(rec)
    return pd.concat([table, pd.DataFrame(avg_rows)], ignore_index=True)


def _coverage_note(t: pd.DataFrame, learners) -> str:
    """Which rows the city averages leave out (logs not every scenario of the city has), and which averages of a
    learner cover fewer than the average's rows."""
    parts = []
    for _, r in t[t["controller"] == ""].iterrows():
        short = [f"{learner_label(ln)} {int(r[f'{ln}/cells'])}" for ln in learners
                 if f"{ln}/cells" in t and int(r[f"{ln}/cells"]) < int(r["rows"])]
        if short:
            parts.append(f"{r['scenario']} ({int(r['rows'])} rows): " + ", ".join(short))
    rows = t[t["controller"] != ""]
    left = left_out_of_city_averages(zip(rows["scenario"], rows["controller"], strict=True))
    note = ""
    if left:
        note += ("City averages take the logs every scenario of the city has, so that each scenario weighs the "
                 "same; left out (their rows above, statistics.md's per-log rows): " + "; ".join(left) + ".\n")
    if parts:
        note += ("City averages of a learner cover only the rows where each of its columns was run (the "
                 "controllers' cover every row): " + "; ".join(parts) + ". Compare a learner's average with "
                 "another's or with the controllers' only where they cover the same rows.\n")
    return note


def _controller_value(beh: pd.DataFrame, scenario: str, controller: str, metric: str) -> float:
    b = beh[(beh["scenario"] == scenario) & (beh["controller"] == controller)]
    return float(b[metric].iloc[0]) if len(b) and metric in b else np.nan


def _with_delay(txt: str, value: float, other, col: str, i: int) -> str:
    """Append the delay-inclusive value where it differs from the headline value by more than the tolerance."""
    if other is None or col not in other.columns:
        return txt
    d = other[col].iloc[i]
    if pd.isna(d) or pd.isna(value) or abs(d - value) <= DELAY_TOLERANCE * abs(value):
        return txt
    return f"{txt} [DI {d:.2f}]"


def _markdown(t: pd.DataFrame, learners, augs, with_behavior: bool, second: pd.DataFrame | None = None) -> str:
    head = ["Traffic", "Dataset"] + (["Behaviour"] if with_behavior else [])
    refs = [c for c in t.columns if c.startswith("ref/")]
    head += [REFERENCES[c[4:]] for c in refs]
    head += [f"{learner_label(ln)}-{AUG_LABELS[a]}" for ln in learners for a in augs]
    note = [METRIC_NOTE] + ([DELAY_NOTE.format(tol=DELAY_TOLERANCE)] if second is not None else [])
    lines = [" ".join(note), "", "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for i, r in t.iterrows():
        cells = [str(r["scenario"]), str(r["controller"])]
        if with_behavior:
            b = r.get("behavior")
            cells.append("" if pd.isna(b) else _with_delay(f"{b:.2f}", b, second, "behavior", i))
        for c in refs:
            cells.append("" if pd.isna(r[c]) else f"{r[c]:.2f}")
        for ln in learners:
            means = [r[f"{ln}/{a}/mean"] for a in augs]
            best = np.nanmin(means) if not all(pd.isna(means)) else None
            for a, m in zip(augs, means, strict=True):
                if pd.isna(m):
                    cells.append("")
                    continue
                sd = r[f"{ln}/{a}/std"]
                txt = f"{m:.2f}" + ("" if pd.isna(sd) else f" ± {sd:.2f}")
                txt = f"**{txt}**" if best is not None and m == best else txt
                cells.append(_with_delay(txt, m, second, f"{ln}/{a}/mean", i))
        lines.append("| " + " | ".join(cells) + " |")
    cover = _coverage_note(t, learners)
    return "\n".join(lines) + "\n" + ("\n" + cover if cover else "")


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _save(fig, path: Path, paths: list[Path]) -> None:
    """Lay out, write (110 dpi) and close a report figure, and list it."""
    import matplotlib.pyplot as plt

    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    paths.append(path)


def spread(groups) -> list[float]:
    """Whisker per bar: the std over seeds (ddof 1, as in the table) where there are at least two, else NaN, which
    matplotlib draws as no whisker at all (a zero-length one would still show its caps)."""
    return [float(np.std(g, ddof=1)) if len(g) > 1 else float("nan") for g in groups]


BAR_REFERENCES = (("log", "the log's controller", "black", "--"), ("max_pressure", "max pressure", "tab:gray", ":"))
"""reference lines on the travel-time bars: the behaviour log's own controller and max pressure, where evaluated"""


def reference_lines(ax, beh: pd.DataFrame | None, scenario: str, controller: str) -> list[float]:
    """Draw BAR_REFERENCES on `ax` (the log's controller, then max pressure unless that is the log's controller)
    where `beh` has them on this scenario; returns the values drawn, for the axis fit."""
    drawn = []
    if beh is None or "average_travel_time" not in beh:
        return drawn
    for key, label, color, style in BAR_REFERENCES:
        if key != "log" and key == controller:
            continue  # a max-pressure log's controller is drawn once
        value = _controller_value(beh, scenario, controller if key == "log" else key, "average_travel_time")
        if not np.isnan(value):
            ax.axhline(value, color=color, linestyle=style, linewidth=1.2, label=f"{label} ({value:.0f} s)")
            drawn.append(value)
    return drawn


def plot_travel_times(df: pd.DataFrame, out: Path, beh: pd.DataFrame | None = None) -> list[Path]:
    """Per (scenario, log): bars of the mean average travel time over seeds per learner and training set, whiskers
    ± one std over the seeds, the y axis fitted to the bars and the reference lines (it does not start at 0: the
    differences are tens of seconds on 250-350), and dashed lines for the log's own controller and max pressure on
    the same evaluation seeds."""
    plt = _plt()
    paths = []
    for (scen, ctrl), sub in df.groupby(["scenario", "controller"], sort=False):
        learners = list(dict.fromkeys(sub["learner"]))
        augs = [a for a in AUG_LABELS if a in set(sub["augmentation"])]
        fig, ax = plt.subplots(figsize=(4.4 + 1.6 * len(learners), 4.3))
        width = 0.8 / max(len(augs), 1)
        lows, highs, seeds = [], [], set()
        for j, a in enumerate(augs):
            m = [sub[(sub.learner == ln) & (sub.augmentation == a)]["average_travel_time"].dropna() for ln in learners]
            means, sds = [x.mean() for x in m], spread(m)
            ax.bar(np.arange(len(learners)) + j * width, means, width, yerr=sds, capsize=3, label=AUG_LABELS[a])
            lows += [mu - (0 if np.isnan(sd) else sd) for mu, sd in zip(means, sds, strict=True) if not np.isnan(mu)]
            highs += [mu + (0 if np.isnan(sd) else sd) for mu, sd in zip(means, sds, strict=True) if not np.isnan(mu)]
            seeds |= {len(x) for x in m if len(x)}
        drawn = reference_lines(ax, beh, scen, ctrl)
        lows += drawn
        highs += drawn
        if lows:
            pad = 0.08 * max(max(highs) - min(lows), 1.0)
            ax.set_ylim(min(lows) - pad, max(highs) + pad)
        ax.set_xticks(np.arange(len(learners)) + width * (len(augs) - 1) / 2, [learner_label(ln) for ln in learners])
        ax.set_ylabel("average travel time (s), lower is better")
        n = "/".join(map(str, sorted(seeds))) or "0"
        ax.set_title(f"{scen}, {ctrl} log: bars mean over {n} training seeds, whiskers ± 1 std", fontsize=9)
        ax.legend(title="training data", fontsize=8, title_fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1))
        _save(fig, out / f"travel_time_{scen}_{ctrl}.png", paths)
    return paths


def _reward_sets(sub: pd.DataFrame) -> dict | None:
    """{label: rewards} for one (scenario, log): the real log and each synthetic file, or None if a file named in
    the rows is gone (a committed CSV, or one merged onto it). Learners reading another observation view
    (DataLight) have their own augmentation with its own rewards: one histogram per file, labelled by the learners
    trained on it when an augmentation has several."""
    from tsc_goda import data

    files = [p for col in ("dataset", "augmented_dataset") if col in sub for p in sub[col].dropna()
             if isinstance(p, str) and p]
    if any(not Path(p).exists() for p in files):
        return None
    sets = {}
    real = sub["dataset"].dropna().iloc[0] if "dataset" in sub and sub["dataset"].notna().any() else None
    if real:
        sets["real"] = data.load(real, metadata=False)[0]["rewards"]
    if "augmented_dataset" not in sub:
        return sets
    named = sub[sub["augmented_dataset"].map(lambda p: isinstance(p, str) and bool(p))]
    for a in ("synther", "goda", "goda_paper"):
        by_file = named[named.augmentation == a].groupby("augmented_dataset", sort=False)["learner"] \
            .agg(lambda s: list(dict.fromkeys(s)))
        for path, learners in by_file.items():
            label = AUG_LABELS[a] if len(by_file) == 1 else f"{AUG_LABELS[a]} ({', '.join(learners)})"
            sets[label] = data.load(path, metadata=False)[0]["rewards"]
    return sets


def plot_reward_distributions(df: pd.DataFrame, out: Path) -> list[Path]:
    plt = _plt()
    paths = []
    for (scen, ctrl), sub in df.groupby(["scenario", "controller"], sort=False):
        sets = _reward_sets(sub)
        if not sets:
            continue
        fig, ax = plt.subplots(figsize=(6, 4))
        allr = np.concatenate(list(sets.values()))
        bins = np.linspace(allr.min(), allr.max() if allr.max() > allr.min() else allr.min() + 1, 40)
        for name, r in sets.items():
            ax.hist(r, bins=bins, alpha=0.45, density=True, label=f"{name} (mean {r.mean():.2f})")
        ax.set_xlabel("reward per transition (negated pressure, vehicles)")
        ax.set_ylabel("density")
        ax.set_title(f"Reward distribution: {scen}, {ctrl} log")
        ax.legend()
        _save(fig, out / f"rewards_{scen}_{ctrl}.png", paths)
    return paths


def _travel_time_curves(sub: pd.DataFrame) -> dict:
    """{(learner, augmentation): [curve rows per seed]} from the runs' travel_time_curve.csv (`tsc_goda.curve`)."""
    from tsc_goda.curve import read_curve

    found = {}
    for _, r in sub.iterrows():
        rows = read_curve(Path(str(r["policy"])).parent)
        if rows:
            found.setdefault((r["learner"], r["augmentation"]), []).append(rows)
    return found


def curve_matrix(runs: list[list[dict]]) -> tuple[list[int], np.ndarray]:
    """The steps every seed's curve holds, and the travel times there: an array (seeds, steps)."""
    steps = sorted(set.intersection(*[{int(r["step"]) for r in rows} for rows in runs]))
    at = [{int(r["step"]): float(r["average_travel_time"]) for r in rows} for rows in runs]
    return steps, np.array([[a[st] for st in steps] for a in at])


def plot_learning_curves(df: pd.DataFrame, out: Path, epsilon: float | None = None,
                         beh: pd.DataFrame | None = None) -> list[Path]:
    """Per (scenario, log): travel time vs gradient step where the runs have travel-time curves (mean over seeds,
    a band of +-1 std only where there are several seeds), else the training loss. `epsilon`, where given, is the
    logs' exploration rate, named in the title and the file name. `beh` (behavior.csv's columns): the log's own
    controller and max pressure drawn as lines, as on the travel-time bars."""
    if "policy" not in df:
        return []
    paths = []
    for (scen, ctrl), sub in df.groupby(["scenario", "controller"], sort=False):
        curves = _travel_time_curves(sub)
        if curves:
            paths.append(draw_learning_curves(scen, ctrl, {k: curve_matrix(runs) for k, runs in curves.items()},
                                              out, epsilon=epsilon, beh=beh))
    if paths:
        return paths
    return plot_loss_curves(df, out)


def draw_learning_curves(scen: str, ctrl: str, curves: dict[tuple[str, str], tuple[list[int], np.ndarray]],
                         out: Path, epsilon: float | None = None, beh: pd.DataFrame | None = None) -> Path:
    """One (scenario, log)'s travel-time learning curves, a panel per learner: `curves` {(learner, training set):
    (steps, travel times of shape (seeds, steps))}, as `curve_matrix` returns them or a curves values file holds
    them (`results/learning_curves/curves.py`). Writes OUT/travel_time_curves_<scen>_<ctrl>[_eps<ε>].png."""
    plt = _plt()
    learners = list(dict.fromkeys(ln for ln, _ in curves))
    fig, axes = plt.subplots(1, len(learners), figsize=(4.2 * len(learners), 3.6), squeeze=False)
    for ax, ln in zip(axes[0], learners, strict=True):
        trained, untrained = [], []  # the y axis is fitted to the trained snapshots; step 0 may lie above it
        for a in AUG_LABELS:
            if (ln, a) not in curves:
                continue
            steps, ys = curves[(ln, a)]
            ys, n = np.asarray(ys, dtype=float), len(ys)
            later = np.array(steps) > 0
            trained += list(ys[:, later].ravel())
            untrained += list(ys[:, ~later].ravel())
            color = f"C{list(AUG_LABELS).index(a)}"
            ax.plot(steps, ys.mean(0), "o-", ms=3, color=color, label=f"{AUG_LABELS[a]} ({n} seed"
                    f"{'s' if n > 1 else ''})")
            if n > 1:
                sd = ys.std(0, ddof=1)
                ax.fill_between(steps, ys.mean(0) - sd, ys.mean(0) + sd, color=color, alpha=0.2, lw=0)
        trained += reference_lines(ax, beh, scen, ctrl)
        title = learner_label(ln)
        if trained and untrained and max(untrained) > 1.5 * max(trained):
            span = max(trained) - min(trained)
            ax.set_ylim(min(trained) - 0.1 * span, max(trained) + 0.25 * span)
            title += f" (step 0, untrained: {np.mean(untrained):.0f} s, above the axis)"
        ax.set_title(title, fontsize=9)
        ax.set_xlabel("gradient step")
        ax.set_ylabel("average travel time (s)")
        ax.legend(title="training data", fontsize=7)
    eps = "" if epsilon is None else f" (ε {epsilon:g})"
    sep = "\n" if len(learners) == 1 else " "  # one panel is too narrow for the title on one line
    fig.suptitle(f"Travel-time learning curves:{sep}{scen}, {ctrl} log{eps}")
    path = out / f"travel_time_curves_{scen}_{ctrl}{'' if epsilon is None else f'_eps{epsilon:g}'}.png"
    _save(fig, path, [])
    return path


def plot_delay_maps(df: pd.DataFrame, out: Path, versus: str = "none", of: str = "goda") -> list[Path]:
    """Per (scenario, log, learner): `tsc_goda.pictures.plot_delay_map` of the policies trained on `of` data, the
    network coloured by their mean delay per vehicle per intersection (s/veh), its difference from the mean over
    `versus`'s policies, and that difference's std over `of`'s policies, TLS ids on the nodes. Drawn where both
    sets' evaluations hold per-intersection delay (evaluations record it; older ones, queue only, are skipped)."""
    import json

    from tsc_goda import netmap, pictures

    if "evaluation" not in df:
        return []
    paths = []
    for (scen, ctrl, ln), sub in df.groupby(["scenario", "controller", "learner"], sort=False):
        evals = {}
        for aug in (of, versus):
            evals[aug] = [m for p in sub[sub.augmentation == aug]["evaluation"] if Path(str(p)).is_file()
                          for m in [json.loads(Path(str(p)).read_text())] if pictures.has_delay(m)]
        if not evals[of] or not evals[versus]:
            continue
        path = out / f"delay_map_{scen}_{ctrl}_{ln}.png"
        # the map keeps the TLSs every evaluation of both sets has
        pictures.plot_delay_map(netmap.net_file_of(evals[of][0]), evals[of], pictures.mean_delay(evals[versus]),
                                f"{scen}, {ctrl} log, {learner_label(ln)} on {AUG_LABELS[of]}",
                                f"{AUG_LABELS[versus]} (its {len(evals[versus])} policies' mean)", path)
        paths.append(path)
    return paths


def plot_loss_curves(df: pd.DataFrame, out: Path) -> list[Path]:
    """Training loss against the gradient step, per (scenario, log), in `out/diagnostics/`: a check that training
    ran, not a measure of control (a learner's travel-time curve is; `python -m tsc_goda.curve`)."""
    plt = _plt()
    paths = []
    for (scen, ctrl), sub in df.groupby(["scenario", "controller"], sort=False):
        learners = list(dict.fromkeys(sub["learner"]))
        if not all(Path(str(x)).with_name("metrics.csv").exists() for x in sub["policy"]):
            # e.g. a committed results.csv without the grid's cache, or new runs merged onto one: no empty or
            # partial figure (one drawn where every run's curve was at hand is left as it is)
            continue
        fig, axes = plt.subplots(1, len(learners), figsize=(4.2 * len(learners), 3.6), squeeze=False)
        for ax, ln in zip(axes[0], learners, strict=True):
            for a in AUG_LABELS:
                rows = sub[(sub.learner == ln) & (sub.augmentation == a)]
                for k, (_, r) in enumerate(rows.iterrows()):
                    m = pd.read_csv(Path(str(r["policy"])).with_name("metrics.csv"))  # all there (above)
                    ax.plot(m["step"], m["loss"], color=f"C{list(AUG_LABELS).index(a)}", alpha=0.8,
                            label=AUG_LABELS[a] if k == 0 else None)
            ax.set_title(learner_label(ln))
            ax.set_xlabel("gradient step")
            ax.set_ylabel("training loss")
            ax.set_yscale("log")
            ax.legend(title="training data")
        fig.suptitle(f"Training loss (a diagnostic, not travel time): {scen}, {ctrl} log")
        (out / "diagnostics").mkdir(parents=True, exist_ok=True)
        _save(fig, out / "diagnostics" / f"loss_curves_{scen}_{ctrl}.png", paths)
    return paths


def alignment(df: pd.DataFrame, beh: pd.DataFrame | None = None) -> tuple[pd.DataFrame, str]:
    """Per scenario: Spearman correlation, across every evaluated policy (and behaviour controller), between the mean
    episode return of the reward the learners maximise and the average travel time. Aligned means strongly negative
    (more return, less travel time); the markdown says where they disagree (rho > -0.5)."""
    frames = [df]
    if beh is not None and "episode_return" in beh:
        frames.append(beh)
    both = pd.concat([f[[c for c in ("scenario", "episode_return", "average_travel_time") if c in f]]
                      for f in frames])
    if "episode_return" not in both:
        return pd.DataFrame(), ""
    both = both.dropna()
    rows = []
    for scen, sub in both.groupby("scenario", sort=False):
        if len(sub) < 3:
            continue
        rho = sub["episode_return"].rank().corr(sub["average_travel_time"].rank())
        rows.append({"scenario": scen, "policies": len(sub), "spearman_rho": float(rho)})
    table = pd.DataFrame(rows)
    if table.empty:
        return table, ""
    lines = ["| scenario | evaluated policies | Spearman rho (return, travel time) | reading |", "|---|---|---|---|"]
    for r in rows:
        rho = r["spearman_rho"]
        reading = "aligned" if rho <= -0.8 else ("partly aligned" if rho <= -0.5 else
                                                 "**disagree**: more reward does not mean less travel time here")
        lines.append(f"| {r['scenario']} | {r['policies']} | {rho:+.2f} | {reading} |")
    return table, ("Alignment of the learners' reward with travel time (rho = -1: the policy with more return always "
                   "has the lower travel time).\n\n" + "\n".join(lines) + "\n")


NORMALIZED_NOTE = ("Normalized score (D4RL style) of each policy's **episode return** (the mean per-intersection "
                   "return of the reward the learners maximise) on the evaluation seeds: 100 (R - R_log) / (R_best - "
                   "R_log), where R_log is the log's own controller's return (0) and R_best the best return of the "
                   "controllers evaluated on that network (100). Cells: mean over training seeds (and draws) of each "
                   "cell's score; the summary is the mean ± std over cells. A cell whose own controller is the best "
                   "(no headroom) is left out.")


def normalized_scores(df: pd.DataFrame, beh: pd.DataFrame | None) -> tuple[pd.DataFrame, str]:
    """Per (scenario, log, learner, training set), the mean normalized score over seeds (NORMALIZED_NOTE), and the
    markdown: the mean ± std over cells per learner and training set, then the cells."""
    if beh is None or "episode_return" not in beh or "episode_return" not in df:
        return pd.DataFrame(), ""
    rows = []
    for (scen, ctrl, ln, aug), g in df.dropna(subset=["episode_return"]).groupby(
            ["scenario", "controller", "learner", "augmentation"], sort=False):
        b = beh[beh["scenario"] == scen].dropna(subset=["episode_return"])
        own = _controller_value(beh, scen, ctrl, "episode_return")
        if not len(b) or pd.isna(own):
            continue
        best_row = b.loc[b["episode_return"].idxmax()]
        span = float(best_row["episode_return"]) - float(own)
        if span <= 0:  # the log's own controller is the best one: no scale
            continue
        score = 100 * (g["episode_return"].to_numpy(float) - own) / span
        rows.append({"scenario": scen, "controller": ctrl, "learner": ln, "augmentation": aug,
                     "best_controller": best_row["controller"], "score": float(score.mean()),
                     "score_sd": float(score.std(ddof=1)) if len(score) > 1 else float("nan"), "runs": len(score)})
    t = pd.DataFrame(rows)
    if t.empty:
        return t, ""
    augs = [a for a in AUG_LABELS if a in set(t["augmentation"])]
    learners = list(dict.fromkeys(t["learner"]))
    lines = [NORMALIZED_NOTE, "", "| learner | cells | " + " | ".join(AUG_LABELS[a] for a in augs) + " |",
             "|---|---|" + "---|" * len(augs)]
    for ln in learners:
        sub = t[t["learner"] == ln]
        cells = []
        for a in augs:
            x = sub[sub["augmentation"] == a]["score"].to_numpy(float)
            cells.append(_mean_sd(x) if len(x) else "")
        lines.append(f"| {learner_label(ln)} | {sub[['scenario', 'controller']].drop_duplicates().shape[0]} | "
                     + " | ".join(cells) + " |")
    lines += ["", "Per cell (mean over seeds; `best`: the controller that scores 100 on that network):", "",
              "| scenario | log | best | learner | " + " | ".join(AUG_LABELS[a] for a in augs) + " |",
              "|---|---|---|---|" + "---|" * len(augs)]
    for (scen, ctrl, ln), sub in t.groupby(["scenario", "controller", "learner"], sort=False):
        by = dict(zip(sub["augmentation"], sub["score"], strict=True))
        lines.append(f"| {scen} | {ctrl} | {sub['best_controller'].iloc[0]} | {learner_label(ln)} | "
                     + " | ".join(f"{by[a]:.1f}" if a in by else "" for a in augs) + " |")
    return t, "\n".join(lines) + "\n"


def controllers_table(beh: pd.DataFrame) -> str:
    """Markdown: every behaviour / reference controller the grid evaluated, per scenario (both travel times)."""
    lines = ["| scenario | controller | average travel time (s) | delay-inclusive (s) | throughput |",
             "|---|---|---|---|---|"]
    for _, r in beh.iterrows():
        di = r.get("delay_inclusive_travel_time", np.nan)
        tp = r.get("throughput", np.nan)
        lines.append(f"| {r['scenario']} | {r['controller']} | {r['average_travel_time']:.2f} | "
                     f"{'' if pd.isna(di) else f'{di:.2f}'} | {'' if pd.isna(tp) else int(tp)} |")
    return "\n".join(lines) + "\n"


def cell_table(df: pd.DataFrame, beh: pd.DataFrame | None = None, metric: str = "average_travel_time") -> str:
    """Markdown, one row per (scenario, log, learner): the log's controller, the best reference controller, and
    each training set's mean +- std over seeds (best in bold) -- the wide table's cells in a form that reads on a
    page (and that a README can carry)."""
    augs = [a for a in AUG_LABELS if a in set(df["augmentation"])]
    head = ["scenario", "log (its controller)", "best controller", "learner"] + [AUG_LABELS[a] for a in augs]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for (scen, ctrl, ln), sub in df.groupby(["scenario", "controller", "learner"], sort=False):
        by = {a: sub[sub.augmentation == a][metric].dropna().to_numpy(float) for a in augs}
        means = {a: x.mean() for a, x in by.items() if len(x)}
        best = min(means.values()) if means else None
        log, ref = ctrl, ""
        if beh is not None and metric in beh:
            own = _controller_value(beh, scen, ctrl, metric)
            log = ctrl if pd.isna(own) else f"{ctrl} ({own:.1f})"
            b = beh[beh["scenario"] == scen].dropna(subset=[metric])
            if len(b):
                r = b.loc[b[metric].idxmin()]
                ref = f"{r['controller']} {r[metric]:.1f}"
        cells = [scen, log, ref, learner_label(ln)]
        for a in augs:
            txt = _mean_sd(by[a]) if len(by[a]) else ""
            cells.append(f"**{txt}**" if txt and means[a] == best else txt)
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def variant_table(df: pd.DataFrame, metric: str = "average_travel_time") -> str:
    """Markdown: every (scenario, log, learner) x training data, GODA variants (ablations) on their own rows, mean
    +- std over seeds, and the difference from the original data with a 95 % bootstrap interval."""
    lines = ["| scenario | log | learner | data | n | travel time (s) | vs Original [95 % CI] |",
             "|---|---|---|---|---|---|---|"]
    df = df.assign(_share=_log_fraction(df))
    for (scen, ctrl, share, ln), sub in df.groupby(["scenario", "controller", "_share", "learner"], sort=False):
        if share < 1:  # a cut log (log-size study): its share beside the log's name
            ctrl = f"{ctrl} ({share:.0%})"
        base = sub[sub.augmentation == "none"][metric].to_numpy(float)
        for (aug, var), g in sub.groupby(["augmentation", "variant"], sort=False):
            x = g[metric].to_numpy(float)
            cell = _mean_sd(x)
            diff = ""
            if aug != "none" and len(base) and len(x):
                d, lo, hi = mean_diff_ci(x, base)
                diff = f"{d:+.1f} [{lo:+.1f}, {hi:+.1f}]" if min(len(x), len(base)) > 1 else \
                    f"{d:+.1f} (one seed: no interval)"
            label = AUG_LABELS.get(aug, aug) + (f" ({var})" if var else "")
            lines.append(f"| {scen} | {ctrl} | {learner_label(ln)} | {label} | {len(x)} | {cell} | {diff} |")
    return "\n".join(lines) + "\n"


def _log_fraction(df: pd.DataFrame) -> pd.Series:
    """Each run's share of its log (1 where the column is missing or empty: results from before the study)."""
    return df["log_fraction"].fillna(1.0).astype(float) if "log_fraction" in df else pd.Series(1.0, index=df.index)


def _mean_sd(x: np.ndarray) -> str:
    """A table cell: mean ± std over seeds, the mean alone for one seed, empty for none."""
    return f"{x.mean():.1f} ± {x.std(ddof=1):.1f}" if len(x) > 1 else (f"{x.mean():.1f}" if len(x) else "")


def full_logs(df: pd.DataFrame) -> pd.DataFrame:
    """Runs on whole logs (log_fraction 1, or no such column): what every table but the log-size study shows."""
    return df[_log_fraction(df) >= 1.0]


def headline_runs(df: pd.DataFrame) -> pd.DataFrame:
    """Runs on whole logs without an ablation variant (an empty or missing variant): the evidence table's runs, for
    scripts that read a results.csv holding the log-size study's and the ablations' rows too."""
    df = full_logs(df)
    return df[df["variant"].isna() | (df["variant"].astype(str) == "")] if "variant" in df else df


def log_size(df: pd.DataFrame, metric: str = "average_travel_time") -> tuple[str, pd.DataFrame]:
    """The log-size study: per (scenario, log, learner) and share of the log, each training data's mean +- std over
    seeds, and GODA - Original and GODA - SynthER with 95 % bootstrap intervals. ('', empty) without subsets."""
    if not (_log_fraction(df) < 1).any():
        return "", pd.DataFrame()
    df = df.assign(log_fraction=_log_fraction(df))
    augs = [a for a in AUG_LABELS if a in set(df["augmentation"])]
    lines = ["| scenario | log | learner | share of the log | transitions | "
             + " | ".join(AUG_LABELS[a] for a in augs) + " | GODA − Original | GODA − SynthER |",
             "|---|---|---|---|---|" + "---|" * (len(augs) + 2)]
    recs = []
    for (scen, ctrl, ln), sub in df.groupby(["scenario", "controller", "learner"], sort=False):
        if not (sub["log_fraction"] < 1).any():  # a learner the study did not cover (whole logs only)
            continue
        for f, g in sorted(sub.groupby("log_fraction"), key=lambda x: x[0]):
            x = {a: g[g.augmentation == a][metric].to_numpy(float) for a in augs}
            cells = [_mean_sd(v) for v in x.values()]
            diffs = [_ci([x["goda"]], [x[b]])
                     if len(x.get("goda", [])) and len(x.get(b, [])) else "" for b in ("none", "synther")]
            n = _transitions(g)
            lines.append(f"| {scen} | {ctrl} | {learner_label(ln)} | {f:.0%} | {n} | "
                         + " | ".join(cells + diffs) + " |")
            for a, v in x.items():
                if len(v):
                    recs.append({"scenario": scen, "controller": ctrl, "learner": ln, "log_fraction": f,
                                 "augmentation": a, "transitions": n, "seeds": len(v), "mean": v.mean(),
                                 "std": v.std(ddof=1) if len(v) > 1 else np.nan})
    note = ("Logs cut to a share of their whole (episode, intersection) trajectories (`python -m tsc_goda.data "
            "subset`, nested: each smaller log is part of every larger one); SynthER and GODA draw the same number "
            "of synthetic samples from every log size. Differences: mean over seeds and 95 % bootstrap interval "
            "(`*`: excludes 0; `†`: Welch's t interval excludes 0 too).\n\n")
    return note + "\n".join(lines) + "\n", pd.DataFrame(recs)


def _transitions(g: pd.DataFrame) -> str:
    """Transitions of the (real) log a group of runs trained on: results.csv's column, else read from the log's
    metadata where it is at hand."""
    import json

    if "transitions" in g and g["transitions"].notna().any():
        return str(int(g["transitions"].dropna().iloc[0]))
    for p in g.get("dataset", pd.Series(dtype=str)).dropna().astype(str):
        meta = Path(p).with_name("metadata.json")
        if meta.is_file():
            return str(json.loads(meta.read_text()).get("counts", {}).get("transitions", ""))
    return ""


def plot_log_size(table: pd.DataFrame, out: Path) -> list[Path]:
    """Travel time against the share of the log: per (scenario, log) one panel per learner on a shared y axis, a line
    per training data (whiskers: std over seeds, only where there are >= 2)."""
    plt = _plt()
    paths = []
    for (scen, ctrl), sub in table.groupby(["scenario", "controller"], sort=False):
        learners = list(dict.fromkeys(sub["learner"]))
        # one y scale for every learner's panel, so that a flat line reads as flat beside a steep one
        fig, axes = plt.subplots(1, len(learners), figsize=(4.2 * len(learners), 3.6), squeeze=False, sharey=True)
        for ax, ln in zip(axes[0], learners, strict=True):
            for a in AUG_LABELS:
                g = sub[(sub.learner == ln) & (sub.augmentation == a)].sort_values("log_fraction")
                if len(g):
                    ax.errorbar(100 * g["log_fraction"], g["mean"], yerr=g["std"], marker="o", capsize=3,
                                label=AUG_LABELS[a])
            ax.set_xscale("log")
            ticks = sorted(set(100 * sub["log_fraction"]))
            ax.set_xticks(ticks, [f"{t:g} %" for t in ticks])
            ax.minorticks_off()
            ax.set_xlabel("share of the log")
            ax.set_ylabel("average travel time (s)")
            ax.set_title(f"{learner_label(ln)}: {scen}, {ctrl} log", fontsize=9)
            ax.legend(title="training data", fontsize=7)
        _save(fig, out / f"log_size_{scen}_{ctrl}.png", paths)
    return paths


class Draws:
    """One cell's runs of one training set over several augmentation draws: per draw (a generated set of synthetic
    rows), the values of the training seeds trained on it. The cell's mean is the mean of the draws' means; a
    resample draws the draws with replacement, then each drawn draw's seeds with replacement."""

    def __init__(self, draws: list[np.ndarray]):
        self.draws = [np.asarray(d, float) for d in draws]

    def __len__(self) -> int:  # runs
        return sum(len(d) for d in self.draws)

    def mean(self) -> float:
        return float(np.mean([d.mean() for d in self.draws]))

    def resample(self, rng, n_boot: int) -> np.ndarray:
        k = len(self.draws)
        pick = rng.integers(0, k, (n_boot, k))
        total = np.zeros(n_boot)
        for j in range(k):  # each slot's draw gets its own seed resample, also where a draw is picked twice
            means = np.stack([d[rng.integers(0, len(d), (n_boot, len(d)))].mean(1) for d in self.draws], axis=1)
            total += np.take_along_axis(means, pick[:, j:j + 1], axis=1)[:, 0]
        return total / k


def cell_runs(g: pd.DataFrame, metric: str) -> np.ndarray | Draws:
    """A cell's values of `metric` for one training set: an array over training seeds, or, where the rows come
    from several augmentation draws (`augment_seed`), a `Draws` of them."""
    g = g.dropna(subset=[metric])
    if "augment_seed" not in g or g["augment_seed"].nunique() < 2:
        return g[metric].to_numpy(float)
    return Draws([d[metric].to_numpy(float) for _, d in g.groupby("augment_seed", sort=True)])


def _resample(c, rng, n_boot: int) -> np.ndarray:
    """Bootstrap draws of one cell's mean: its seeds resampled, or its draws then their seeds (`Draws`)."""
    if isinstance(c, Draws):
        return c.resample(rng, n_boot)
    return c[rng.integers(0, len(c), (n_boot, len(c)))].mean(1)


def _cell_draws(cells: list, rng, n_boot: int) -> np.ndarray:
    """Bootstrap draws of the mean over cells of each cell's mean (seeds, or draws then seeds, resampled within each
    cell)."""
    return np.mean([_resample(c, rng, n_boot) for c in cells], axis=0)


def _diff(a_cells, b_cells, n_boot: int = 10_000, level: float = 0.95,
          seed: int = 0) -> tuple[float, float, float, float]:
    """(mean over cells of a - b, its percentile bootstrap interval, the same in % of b's mean)."""
    rng = np.random.default_rng(seed)
    da, db = _cell_draws(a_cells, rng, n_boot), _cell_draws(b_cells, rng, n_boot)
    lo, hi = np.quantile(da - db, [(1 - level) / 2, 1 - (1 - level) / 2])
    ma, mb = np.mean([c.mean() for c in a_cells]), np.mean([c.mean() for c in b_cells])
    return float(ma - mb), float(lo), float(hi), float(100 * (ma - mb) / mb)


def t_quantile(p: float, df: float) -> float:
    """The p-quantile (p > 0.5) of Student's t with df (> 0, fractional allowed) degrees of freedom: the density
    integrated by the trapezoid rule on a fine grid, the quantile by bisection (no scipy in the requirements)."""
    logc = math.lgamma((df + 1) / 2) - math.lgamma(df / 2) - 0.5 * math.log(df * math.pi)

    def cdf(x: float) -> float:
        t = np.linspace(0.0, x, 20_001)
        f = np.exp(logc - (df + 1) / 2 * np.log1p(t * t / df))
        return 0.5 + float(((f[1:] + f[:-1]) / 2).sum() * (t[1] - t[0]))

    lo, hi = 0.0, 1.0
    while cdf(hi) < p:
        lo, hi = hi, hi * 2
    for _ in range(50):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if cdf(mid) < p else (lo, mid)
    return (lo + hi) / 2


def welch_diff(a_cells, b_cells, level: float = 0.95) -> tuple[float, float, float]:
    """(mean over cells of a - b, Welch's t interval): each cell's seed means are independent with the sample
    variance over its seeds, the degrees of freedom Welch-Satterthwaite's. NaN bounds where a cell has fewer than two
    seeds or no seed differs. Beside the percentile bootstrap, which with 3 seeds a side covers a true difference
    ~80 % of the time, not 95 % (results/statistics/coverage.py), this interval is the conservative check."""
    d, var, df = _welch_parts(a_cells, b_cells)
    if np.isnan(var):
        return d, float("nan"), float("nan")
    half = t_quantile(1 - (1 - level) / 2, df) * math.sqrt(var)
    return d, d - half, d + half


def _welch_parts(a_cells, b_cells) -> tuple[float, float, float]:
    """(mean over cells of a - b, the variance of that estimate, its Welch-Satterthwaite degrees of freedom); NaN
    variance where it cannot be measured. A `Draws` cell's units are its draws' means (their sample variance holds
    the seeds' noise and the draws'), with one degree of freedom fewer than it has draws."""
    k = len(a_cells)
    d = float(np.mean([a.mean() for a in a_cells]) - np.mean([b.mean() for b in b_cells]))
    units = [np.array([x.mean() for x in c.draws]) if isinstance(c, Draws) else c for c in (*a_cells, *b_cells)]
    parts = [(u.var(ddof=1) / len(u) / k ** 2 if len(u) > 1 else 0.0, len(u) - 1) for u in units]
    if any(n < 1 for _, n in parts) or all(np.ptp(u) == 0 for u in units):  # no spread measured, no interval
        return d, float("nan"), float("nan")
    var = sum(v for v, _ in parts)
    return d, var, var ** 2 / sum(v ** 2 / n for v, n in parts if v > 0)


def t_cdf(x: float, df: float) -> float:
    """Student's t distribution function at x with df degrees of freedom (the trapezoid rule, as `t_quantile`)."""
    logc = math.lgamma((df + 1) / 2) - math.lgamma(df / 2) - 0.5 * math.log(df * math.pi)
    t = np.linspace(0.0, abs(x), 20_001)
    f = np.exp(logc - (df + 1) / 2 * np.log1p(t * t / df))
    half = min(0.5, float(((f[1:] + f[:-1]) / 2).sum() * (t[1] - t[0])))
    return 0.5 + half if x >= 0 else 0.5 - half


def welch_p(a_cells, b_cells) -> float:
    """Two-sided p-value of Welch's t test of the difference `welch_diff` gives an interval for (NaN where it gives
    none)."""
    d, var, df = _welch_parts(a_cells, b_cells)
    if np.isnan(var):
        return float("nan")
    return 2 * (1 - t_cdf(abs(d) / math.sqrt(var), df))


def benjamini_hochberg(p, level: float = 0.05) -> np.ndarray:
    """Which of the p-values the Benjamini-Hochberg step-up procedure rejects at false discovery rate `level` (NaN
    p-values are not tests: never rejected, not counted)."""
    p = np.asarray(p, float)
    ok = ~np.isnan(p)
    out = np.zeros(len(p), bool)
    m = int(ok.sum())
    if not m:
        return out
    order = np.argsort(p[ok])
    below = p[ok][order] <= level * np.arange(1, m + 1) / m
    if below.any():
        idx = np.flatnonzero(ok)[order[: int(np.flatnonzero(below).max()) + 1]]
        out[idx] = True
    return out


def holm(p, level: float = 0.05) -> np.ndarray:
    """Which of the p-values Holm's step-down procedure rejects at family-wise error rate `level` (NaN: not tests)."""
    p = np.asarray(p, float)
    ok = ~np.isnan(p)
    out = np.zeros(len(p), bool)
    m = int(ok.sum())
    for rank, i in enumerate(np.flatnonzero(ok)[np.argsort(p[ok])]):
        if p[i] > level / (m - rank):
            break
        out[i] = True
    return out


def significance_mark(boot: tuple[float, float], welch: tuple[float, float]) -> str:
    """" *" where the bootstrap interval excludes 0, " *†" where Welch's does too (a NaN Welch bound: no †), else ""."""
    if not (boot[0] > 0 or boot[1] < 0):
        return ""
    return " *†" if welch[0] > 0 or welch[1] < 0 else " *"


def _ci(a_cells, b_cells, bh: bool | None = None) -> str:
    """The mean over cells of a - b as "d [lo, hi] (pct %)": * where the bootstrap interval excludes 0, † where
    Welch's t interval of the same cells does too; for one of many per-cell tests (`bh` given), ‡ in place of † where
    its Welch p-value survives Benjamini-Hochberg over them all (`bh` true). A cell with one seed has no spread to
    resample: its difference is shown without an interval or a mark (a one-seed bootstrap interval has zero width and
    would always "exclude" 0)."""
    d = _diff(a_cells, b_cells)
    if any(len(c) < 2 for c in (*a_cells, *b_cells)):
        return f"{d[0]:+.1f} ({d[3]:+.1f} %) (one seed: no interval)"
    if bh is None:
        mark = significance_mark(d[1:3], welch_diff(a_cells, b_cells)[1:])
    else:  # a per-cell test among many: ‡ where its Welch p-value survives Benjamini-Hochberg over all of them
        mark = (" *" if d[1] > 0 or d[2] < 0 else " ") + ("‡" if bh else "")
    return f"{d[0]:+.1f} [{d[1]:+.1f}, {d[2]:+.1f}] ({d[3]:+.1f} %){mark.rstrip()}"


def _pooled_rows(groups: dict, pairs, what: str, count: str, learners: list[str]) -> list[str]:
    """Markdown rows of differences pooled over cells: `groups` maps (group, learner, a, b) to the cells' seeds.
    Groups in the order they first appear, the learners of each in `learners`' order (the same in every group,
    whichever cell a learner first ran in there)."""
    rows = [f"| {what} | learner | {count} | " + " | ".join(f"{AUG_LABELS[a]} − {AUG_LABELS[b]}" for a, b in pairs)
            + " |", "|" + "---|" * (3 + len(pairs))]
    order = {g: i for i, g in enumerate(dict.fromkeys(k[0] for k in groups))}
    rank = {ln: i for i, ln in enumerate(learners)}
    keys = sorted(dict.fromkeys((k[0], k[1]) for k in groups), key=lambda k: (order[k[0]], rank.get(k[1], len(rank))))
    for g, ln in keys:
        row = [g, learner_label(ln), str(len(groups[(g, ln, *pairs[0])]["a"]))]
        for a, b in pairs:
            v = groups.get((g, ln, a, b))
            row.append(_ci(v["a"], v["b"]) if v and v["a"] else "")
        rows.append("| " + " | ".join(row) + " |")
    return rows


def sign_test(wins: int, losses: int) -> float:
    """Two-sided exact sign test: the chance of a split at least this uneven between wins and losses if either side
    were as likely to win each cell (ties left out before calling)."""
    n, k = wins + losses, min(wins, losses)
    if n == 0:
        return float("nan")
    return min(1.0, 2 * sum(math.comb(n, i) for i in range(k + 1)) / 2 ** n)


def across_cells(diffs, n_boot: int = 10_000, level: float = 0.95, seed: int = 0) -> tuple[float, float, float]:
    """(mean of the cells' differences, percentile bootstrap interval resampling the cells themselves): how far the
    average would move over other (scenario, log) cells like these, the spread between cells, not between seeds."""
    d = np.asarray(diffs, float)
    draws = _cell_draws([d], np.random.default_rng(seed), n_boot)  # the cells are the one sample resampled
    lo, hi = np.quantile(draws, [(1 - level) / 2, 1 - (1 - level) / 2])
    return float(d.mean()), float(lo), float(hi)


def _across_rows(across: dict, pairs, learners: list[str]) -> list[str]:
    """Markdown rows per learner over every (scenario, log) cell it ran in: for each pair, in how many cells the
    first had the lower seed mean (sign-test p), and the mean difference with a cell-resampling interval."""
    rows = ["| learner | cells | " + " | ".join(f"{AUG_LABELS[a]} better than {AUG_LABELS[b]} (sign test) | "
                                            f"{AUG_LABELS[a]} − {AUG_LABELS[b]}, cells resampled" for a, b in pairs)
            + " |", "|" + "---|" * (2 + 2 * len(pairs))]
    for ln in [x for x in learners if any(k[0] == x for k in across)]:
        row = [learner_label(ln), str(max(len(across.get((ln, a, b), [])) for a, b in pairs))]
        for a, b in pairs:
            d = np.asarray(across.get((ln, a, b), []), float)
            if not len(d):
                row += ["", ""]
                continue
            wins, losses = int((d < 0).sum()), int((d > 0).sum())
            m, lo, hi = across_cells(d)
            mark = significance_mark((lo, hi), (float("nan"), float("nan")))  # no Welch interval over cells
            pv = sign_test(wins, losses)
            row += [f"{wins} of {len(d)} (p {'< 0.001' if pv < 0.001 else f'{pv:.3f}'})",
                    f"{m:+.1f} [{lo:+.1f}, {hi:+.1f}]{mark}" if len(d) > 1 else f"{m:+.1f} (one cell)"]
        rows.append("| " + " | ".join(row) + " |")
    return rows


def statistics(df: pd.DataFrame, beh: pd.DataFrame | None = None, metric: str = "average_travel_time") -> str:
    """Markdown: per (scenario, log, learner) and per (city, learner) GODA - Original and GODA - SynthER (and
    GODA-paper - Original) with 95 % bootstrap intervals over training seeds; the number of cells where GODA is
    best; per scenario the best GODA-trained policy against the best behaviour / reference controller."""
    augs = set(df["augmentation"])
    if "goda" not in augs:
        return ""
    pairs = [(a, b) for a, b in (("goda", "none"), ("goda", "synther"), ("goda_paper", "none"),
                                 ("goda", "goda_paper"), ("goda_paper", "synther_paper"), ("synther_paper", "none"))
             if a in augs and b in augs]  # the last two: the paper's protocol (GODA mixed, SynthER alone)
    head = ["scenario", "log", "learner", "best"] + [f"{AUG_LABELS[a]} − {AUG_LABELS[b]}" for a, b in pairs]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    rows: list[list[str]] = []
    cells: dict[tuple, dict[str, list]] = {}
    logs: dict[tuple, dict[str, list]] = {}  # the same, per behaviour log over every scenario
    across: dict[tuple, list[float]] = {}  # per (learner, a, b): each cell's difference of seed means
    n_best = n_cells = 0
    learners = list(dict.fromkeys(df["learner"]))
    kept = city_logs(dict.fromkeys(zip(df["scenario"], df["controller"], strict=True)))  # as travel_time.md's
    tests = []  # per-cell tests: (row, column, a's runs, b's runs), marked once every p-value is known
    for (scen, ctrl, ln), sub in df.groupby(["scenario", "controller", "learner"], sort=False):
        by = {a: cell_runs(g, metric) for a, g in sub.groupby("augmentation")}
        by = {a: x for a, x in by.items() if len(x)}
        if "goda" not in by:
            continue
        best = min(by, key=lambda a: by[a].mean())
        n_cells += 1
        n_best += best == "goda"
        row = [scen, ctrl, learner_label(ln), AUG_LABELS.get(best, best)]
        rows.append(row)
        for a, b in pairs:
            row.append("")
            if a in by and b in by:
                tests.append((row, len(row) - 1, by[a], by[b]))
            groups = [logs.setdefault((ctrl, ln, a, b), {"a": [], "b": []})]
            if ctrl in kept[city(scen)]:
                groups.append(cells.setdefault((city(scen), ln, a, b), {"a": [], "b": []}))
            if a in by and b in by:
                for group in groups:
                    group["a"].append(by[a])
                    group["b"].append(by[b])
                across.setdefault((ln, a, b), []).append(float(by[a].mean() - by[b].mean()))
    p = np.array([welch_p([x], [y]) for *_, x, y in tests])
    bh, fwer = benjamini_hochberg(p), holm(p)
    for (row, col, x, y), keep in zip(tests, bh, strict=True):
        row[col] = _ci([x], [y], bh=bool(keep))
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    n_draws = int(df["augment_seed"].nunique()) if "augment_seed" in df else 0
    resampled = ("the training seeds within each cell, and where a training set has several augmentation draws "
                 "(here up to " + str(n_draws) + "), its draws and then each drawn draw's seeds"
                 if n_draws > 1 else "the training seeds within each cell (one augmentation draw per cell: the "
                 "interval leaves the generator's draw out)")
    out = [f"Differences in {metric.replace('_', ' ')} (s; negative = the first is better), the cell's mean with a "
           f"95 % percentile bootstrap interval resampling {resampled}, and the difference in % of the second; "
           "* = the interval excludes 0. ‡ = Welch's t test of the cell (units: the seeds, or a training set's "
           "draw means where it has several draws; Welch-Satterthwaite degrees of freedom) survives "
           f"Benjamini-Hochberg at a 5 % false discovery rate over the table's {int((~np.isnan(p)).sum())} "
           f"per-cell tests: {int((p < 0.05).sum())} have p < 0.05 unadjusted, {int(bh.sum())} survive "
           f"Benjamini-Hochberg, {int(fwer.sum())} survive Holm at 5 % family-wise. With 3 seeds a side the "
           "percentile bootstrap covers a true difference about 80 % of the time, not 95 % "
           "(results/statistics/coverage.py): a * without ‡ is a weak claim. In the pooled rows below, † = "
           "Welch's t interval of the pooled difference excludes 0 too.", "", *lines, "",
           f"GODA is best in **{n_best} of {n_cells}** (scenario, log, learner) cells.", ""]
    left = left_out_of_city_averages(zip(df["scenario"], df["controller"], strict=True))
    out += ["City averages (the mean over the city's (scenario, log) cells, as the paper's average rows; the "
            "interval resamples seeds within every cell" + ("; over the logs every scenario of the city has, so "
                                                            "that each scenario weighs the same, leaving out "
                                                            + ", ".join(left) if left else "") + "):", "",
            *_pooled_rows(cells, pairs, "city", "cells", learners), ""]
    if len({k[0] for k in logs}) > 1 or df["scenario"].nunique() > 1:
        out += ["Per behaviour log (the mean over the scenarios with that log; whether GODA helps depends on what "
                "the log's controller did well):", "",
                *_pooled_rows(logs, pairs, "behaviour log", "scenarios", learners), ""]
    if max((len(v) for v in across.values()), default=0) > 1:
        out += ["Across every (scenario, log) cell of a learner: a cell counts as a win where the first has the lower "
                "mean over seeds; the sign test asks whether the wins and losses could be a fair coin's. Unlike the "
                "intervals above, which resample seeds within fixed cells (are these cells' differences real?), this "
                "interval resamples the cells (would the average hold over other scenarios and logs like these?); * "
                "= it excludes 0. The cells are not independent draws of a population (the grid's scenarios and logs "
                "were chosen, not sampled): read it as how much the average rests on a few cells.", "",
                *_across_rows(across, pairs, learners), ""]
    if beh is not None and len(beh):
        rows = ["| scenario | best behaviour / reference controller | its travel time | best GODA-trained policy "
                "(mean over its evaluation episodes) | difference |", "|---|---|---|---|---|"]
        pol = df[df.augmentation == "goda"]
        for scen, b in beh.groupby("scenario", sort=False):
            p_ = pol[pol.scenario == scen].dropna(subset=[metric])
            if p_.empty or b[metric].isna().all():
                continue
            bb, pp = b.loc[b[metric].idxmin()], p_.loc[p_[metric].idxmin()]
            rows.append(f"| {scen} | {bb['controller']} | {bb[metric]:.1f} | {learner_label(pp['learner'])} on the "
                        f"{pp['controller']} log, seed {pp['seed']}: {pp[metric]:.1f} | "
                        f"{pp[metric] - bb[metric]:+.1f} ({100 * (pp[metric] - bb[metric]) / bb[metric]:+.1f} %) |")
        out += ["Best GODA-trained policy against the best controller evaluated on the same seeds (a single "
                "best seed is an optimistic pick: read it as what GODA can reach, not as its mean):", "", *rows,
                ""]
    return "\n".join(out)


HEADLINE_PAIRS = (("goda", "none"), ("goda", "synther"))
LOG_LABELS = {"fixed_time": "fixed time", "max_pressure": "max pressure", "advanced_max_pressure": "Advanced-MP",
              "advanced_colight": "Advanced-CoLight"}


def headline(df: pd.DataFrame, metric: str = "average_travel_time", n_boot: int = 10_000, level: float = 0.95,
             seed: int = 0, comparisons=HEADLINE_PAIRS) -> pd.DataFrame:
    """GODA - Original and GODA - SynthER (or the (a, b) `comparisons` given) in % of the second's travel time, per
    learner and kind of log and over every log ("all"): the mean over (scenario, log) cells of each cell's relative
    difference of seed means, with a hierarchical percentile bootstrap interval (the cells resampled, then the
    augmentation draws of a training set that has several, then the training seeds), so the interval says how far the
    average would move over other cells, draws and seeds like these. Whole logs without an ablation variant only; a
    cell counts where both training sets ran."""
    runs = headline_runs(df)
    rng = np.random.default_rng(seed)
    rows = []
    keys = ["learner", "controller", "scenario", "augmentation"]
    cells = {k: cell_runs(g, metric) for k, g in runs.groupby(keys)}
    learners = list(dict.fromkeys(runs["learner"]))
    logs = [c for c in (*LOG_LABELS, *dict.fromkeys(runs["controller"])) if c in set(runs["controller"])]
    for ln in learners:
        for a, b in comparisons:
            for log in (*dict.fromkeys(logs), "all"):
                pairs = [(cells[(ln, c, sc, a)], cells[(ln, c, sc, b)]) for (l2, c, sc, aug) in cells
                         if l2 == ln and aug == a and (log == "all" or c == log) and (ln, c, sc, b) in cells]
                if not pairs:
                    continue
                rel = np.array([100 * (x.mean() - y.mean()) / y.mean() for x, y in pairs])
                lo = hi = float("nan")  # one cell of one seed a side: nothing to resample, no interval
                if len(pairs) > 1 or any(len(x) > 1 or len(y) > 1 for x, y in pairs):
                    draws = hierarchical_draws(pairs, rng, n_boot)
                    lo, hi = np.quantile(draws, [(1 - level) / 2, 1 - (1 - level) / 2])
                rows.append({"learner": ln, "log": log, "comparison": f"{AUG_LABELS[a]} − {AUG_LABELS[b]}",
                             "cells": len(pairs), "difference_pct": round(float(rel.mean()), 2),
                             "low_pct": round(float(lo), 2), "high_pct": round(float(hi), 2)})
    return pd.DataFrame(rows)


def hierarchical_draws(pairs: list[tuple[np.ndarray, np.ndarray]], rng, n_boot: int) -> np.ndarray:
    """Bootstrap draws of the mean over cells of 100 (mean a - mean b) / mean b, `pairs` holding each cell's runs
    (a, b): each draw picks as many cells as there are with replacement, and each picked cell its seeds of a and of
    b with replacement (a `Draws` side: its augmentation draws, then their seeds), independently of every other
    pick."""
    pick = rng.integers(0, len(pairs), (n_boot, len(pairs)))
    rel = np.empty(pick.shape)
    for c, (a, b) in enumerate(pairs):
        where = pick == c
        m = int(where.sum())
        ma, mb = _resample(a, rng, m), _resample(b, rng, m)
        rel[where] = 100 * (ma - mb) / mb
    return rel.mean(1)


def headline_markdown(table: pd.DataFrame) -> str:
    """The README's headline table: one row per learner over every log, one column per comparison, each
    "d % [lo, hi]" (negative: GODA's policies have the shorter travel times)."""
    if table.empty:
        return "No cell has GODA beside the original data or SynthER.\n"
    comps = list(dict.fromkeys(table["comparison"]))
    allrows = table[table["log"] == "all"]
    lines = ["| learner | cells | " + " | ".join(f"{c} (%)" for c in comps) + " |", "|---|---|" + "---|" * len(comps)]
    for ln in dict.fromkeys(allrows["learner"]):
        r = allrows[allrows["learner"] == ln].set_index("comparison")
        cells = "/".join(dict.fromkeys(str(int(r.loc[c, "cells"])) for c in comps if c in r.index))
        vals = [_pct_ci(r.loc[c]) if c in r.index else "" for c in comps]
        lines.append(f"| {learner_label(ln)} | {cells} | " + " | ".join(vals) + " |")
    return "\n".join(lines) + "\n"


def _pct_ci(row) -> str:
    """"d [lo, hi]" in %, or "d (no interval)" where there was nothing to resample."""
    if np.isnan(row["low_pct"]):
        return f"{row['difference_pct']:+.1f} (no interval)"
    return f"{row['difference_pct']:+.1f} [{row['low_pct']:+.1f}, {row['high_pct']:+.1f}]"


def plot_headline(table: pd.DataFrame, out: Path) -> list[Path]:
    """One panel per comparison: the % difference per learner (rows) and kind of log (markers), 95 % intervals."""
    plt = _plt()
    comps = list(dict.fromkeys(table["comparison"]))
    learners = list(dict.fromkeys(table["learner"]))
    logs = list(dict.fromkeys(table["log"]))
    fig, axes = plt.subplots(1, len(comps), figsize=(5.2 * len(comps), 1.0 * len(learners) + 1.6), sharey=True,
                             squeeze=False)
    markers = "osD^vP*X"
    for ax, comp in zip(axes[0], comps, strict=True):
        sub = table[table["comparison"] == comp]
        for j, log in enumerate(logs):
            t = sub[sub["log"] == log].set_index("learner").reindex(learners)
            y = np.arange(len(learners)) + (j - (len(logs) - 1) / 2) * 0.8 / len(logs)
            label = "all logs" if log == "all" else LOG_LABELS.get(log, log)
            ax.errorbar(t["difference_pct"], y, xerr=[t["difference_pct"] - t["low_pct"],
                                                      t["high_pct"] - t["difference_pct"]],
                        fmt=markers[j % len(markers)], color="black" if log == "all" else f"C{j}",
                        capsize=2, ms=5 if log == "all" else 4, label=label)
        ax.axvline(0, color="grey", lw=0.8)
        ax.set_yticks(np.arange(len(learners)), [learner_label(ln) for ln in learners])
        ax.set_xlabel(f"{comp}: travel time difference (%)\n< 0: GODA's policies are faster")
        ax.grid(axis="x", alpha=0.3)
    axes[0][0].invert_yaxis()  # the first learner on top (the axes share y: invert once)
    axes[0][-1].legend(title="behaviour log", fontsize=7, title_fontsize=8, loc="best")
    fig.suptitle("GODA against the log alone and against SynthER (mean over cells, 95 % interval: cells, then seeds)",
                 fontsize=9)
    paths: list[Path] = []
    _save(fig, out / "headline.png", paths)
    return paths


def delay_table(df: pd.DataFrame, beh: pd.DataFrame | None = None) -> str:
    """Markdown: SUMO's time loss and waiting time per vehicle (s), mean ± std over seeds, per (scenario, log,
    learner, training set), the behaviour controller's beside; empty where the runs predate these metrics."""
    cols = [c for c in ("time_loss", "mean_waiting_time") if c in df and df[c].notna().any()]
    if len(cols) < 2:
        return ""
    lines = ["| scenario | log | learner | training set | time loss (s) | waiting (s) |", "|---|---|---|---|---|---|"]
    for (scen, ctrl), sub in df.groupby(["scenario", "controller"], sort=False):
        if beh is not None and all(c in beh for c in cols):
            b = beh[(beh.scenario == scen) & (beh.controller == ctrl)]
            if len(b):
                lines.append(f"| {scen} | {ctrl} | behaviour | — | " + " | ".join(
                    f"{b[c].iloc[0]:.1f}" for c in cols) + " |")
        for (ln, aug), g in sub.groupby(["learner", "augmentation"], sort=False):
            lines.append(f"| {scen} | {ctrl} | {learner_label(ln)} | {AUG_LABELS.get(aug, aug)} | "
                         + " | ".join(_mean_sd(g[c].dropna().to_numpy(float)) for c in cols) + " |")
    return "\n".join(lines) + "\n"


def make_report(results: str | Path, out: str | Path) -> dict:
    df, beh, _ = read_results(results)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    everything = df
    if "variant" in df:  # an empty column reads as float NaN
        df["variant"] = df["variant"].astype(object).where(df["variant"].notna(), "").astype(str)
    has_variants = "variant" in df and df["variant"].ne("").any()
    if has_variants:
        (out / "variants.md").write_text("# Variants (ablations)\n\n" + variant_table(df))
        df = df[df["variant"] == ""]  # the headline table: runs without a variant (variants.md has them all)
    align, align_md = alignment(everything, beh)  # every evaluated policy, variants and cut logs included
    if align_md:
        (out / "alignment.md").write_text("# Reward vs travel time\n\n" + align_md)
        align.to_csv(out / "alignment.csv", index=False)
    size_md, size_table = log_size(df)
    size_figs = []
    if size_md:
        (out / "log_size.md").write_text("# Travel time against the size of the log\n\n" + size_md)
        size_table.to_csv(out / "log_size.csv", index=False)
        size_figs = plot_log_size(size_table, out)
    df = full_logs(df)  # every other table and figure: whole logs
    if df.empty:  # a grid of cut logs only (a log-size or ablation grid on a subset): its own tables above
        md = ("No runs on whole logs here: every run trained on a share of its log"
              + (" (log_size.md" + (", variants.md" if has_variants else "") + ")" if size_md else "") + ".\n")
        (out / "travel_time.md").write_text("# Travel time\n\n" + md)
        return {"table": out / "travel_time.md", "csv": None, "figures": size_figs, "markdown": md}
    table, md = travel_time_table(df, beh)
    (out / "travel_time.md").write_text("# Travel time\n\n" + md)
    table.to_csv(out / "travel_time.csv", index=False)
    (out / "cells.md").write_text("# Travel time per (scenario, log, learner)\n\n" + METRIC_NOTE + "\n\n"
                                  + cell_table(df, beh))
    head_figs = []
    head = headline(df) if "goda" in set(df["augmentation"]) else pd.DataFrame()  # empty: no pair to compare
    if not head.empty:
        head.to_csv(out / "headline.csv", index=False)
        (out / "headline.md").write_text("# Headline: GODA against the log alone and SynthER\n\n"
                                         + HEADLINE_NOTE + "\n\n" + headline_markdown(head))
        head_figs = plot_headline(head, out)
    delay_md = delay_table(df, beh)
    if delay_md:
        (out / "delay.md").write_text("# Delay: time loss and waiting time\n\n" + delay_md)
    stats_md = statistics(df, beh)
    if stats_md:
        (out / "statistics.md").write_text("# GODA against the original data and SynthER\n\n" + stats_md)
        md += "\n" + stats_md
    if beh is not None and len(beh):
        (out / "controllers.md").write_text("# Controllers on the evaluation seeds\n\n" + controllers_table(beh))
    norm, norm_md = normalized_scores(df, beh)
    if norm_md:
        norm.to_csv(out / "normalized_scores.csv", index=False)
        (out / "normalized_scores.md").write_text("# Normalized scores\n\n" + norm_md)
        md += "\n" + norm_md
    if align_md:
        md += "\n" + align_md
    figs = (head_figs + plot_travel_times(df, out, beh) + plot_reward_distributions(df, out)
            + plot_learning_curves(df, out, beh=beh) + plot_delay_maps(df, out) + size_figs)
    return {"table": out / "travel_time.md", "csv": out / "travel_time.csv", "figures": figs, "markdown": md}


def mean_diff_ci(a, b, n_boot: int = 10_000, level: float = 0.95, seed: int = 0) -> tuple[float, float, float]:
    """mean(a) - mean(b) and a percentile bootstrap confidence interval (each group resampled with replacement, as
    independent seeds). With 3 seeds per group the interval is wide: it says how little 3 seeds pin down."""
    return _diff([np.asarray(a, float)], [np.asarray(b, float)], n_boot, level, seed)[:3]


def build_parser() -> argparse.ArgumentParser:
    p = cli.parser("python -m tsc_goda.report", __doc__.splitlines()[0])
    p.add_argument("results", help="experiment folder (with results.csv) or a results.csv")
    p.add_argument("--out", required=True, help="report folder")
    return p


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    rep = make_report(args.results, args.out)
    print(rep["markdown"])
    tables = ", ".join(str(t) for t in (rep["table"], rep["csv"]) if t is not None)
    print(f"wrote {tables} and {len(rep['figures'])} figure(s) in {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(cli.run_main(main))

