"""What the committed travel-time learning curves say, cell by cell: summary.md from the curves' values files.

    python results/learning_curves/summary.py            # reads results/learning_curves/travel_time_curves_*.json

For each cell (scenario, log, ε) and learner, each training set's travel time at the first trained snapshot, at its
best snapshot (lowest mean over the seeds) and at the last one (the evidence grid's budget). Then two families of
per-cell tests: each set's drift from the first trained snapshot to the last (a paired t test over the training
seeds: does the budget help or hurt?), and between sets at those two snapshots, SynthER − Original and every other
augmented set − SynthER (Welch's test over the training seeds). Each row has its 95 % interval and p-value, and a
mark where its test survives Benjamini–Hochberg at a 5 % false discovery rate over its family, as the grid's report
marks its per-cell tests (a Bonferroni interval over 100-odd rows with 3 seeds a side is hundreds of seconds wide and
says nothing). The intervals resample nothing else: one augmentation draw, one SUMO episode per snapshot.

Then the same two questions pooled over the cells, per learner, in % (each cell's relative value, averaged over the
cells): a set's drift, and the differences between sets at the first trained snapshot and at the budget. Their
intervals are hierarchical percentile bootstraps (the cells resampled, then each picked cell's training seeds:
paired for a drift, each set's apart for a difference), each family Bonferroni-corrected over its rows. They say how
far the average would move over other cells and seeds like these; the cells are one draw of each set. With a
handful of cells a percentile bootstrap is too narrow (it cannot reach past the cells it has), so each row names
its number of cells, and a (learner, set) on one cell only has no pooled row.

Last, one test named before its cells were run (`controller_split`): GODA − SynthER at the budget split by the log's
controller. On the sixteen cells committed when it was named (`EXPLORATORY`), CQL's budget mean on GODA was below its
mean on SynthER on all 8 logs of state-responsive controllers with a GODA set, and above it on all 6 fixed-time logs.
Those cells are described only; the cells added since are the test. BCQ τ 0.1's rows test the same prediction,
which its exploratory cells show on the fixed-time logs (6 of 6) but not on the responsive ones (2 of 8).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1]))
from tsc_goda.report import (  # noqa: E402
    AUG_LABELS,
    _mean_sd,
    _resample,
    aug_order,
    benjamini_hochberg,
    hierarchical_draws,
    learner_label,
    t_cdf,
    t_quantile,
    welch_diff,
    welch_p,
)


def read_cells(folder: Path) -> list[dict]:
    """The values files curves.py writes, in a stable order (scenario, log, ε, learner)."""
    cells = [json.loads(p.read_text()) for p in sorted(folder.glob("travel_time_curves_*.json"))]
    for c in cells:
        if "sets" not in c:
            raise SystemExit(f"{c}: not a curves.py values file with per-seed values; run curves.py again")
    return sorted(cells, key=lambda c: (c["scenario"], c["controller"], c["epsilon"], c["learner"]))


def at(s: dict, step: int) -> np.ndarray:
    """One set's per-seed travel times at one snapshot."""
    return np.array([row[s["steps"].index(step)] for row in s["per_seed"]], float)


def comparisons(cell: dict) -> list[tuple[str, str, int, str]]:
    """(a, b, step, "first" or "budget") for a − b: SynthER − Original and each other augmented set − SynthER, at
    the first trained and the last snapshot both sets have (once where they share one)."""
    sets = cell["sets"]
    pairs = [("synther", "none")] if "synther" in sets else []
    pairs += [(n, "synther") for n in sets if n not in ("none", "synther") and "synther" in sets]
    out = []
    for a, b in pairs:  # the trained snapshots both sets have
        both = sorted(st for st in set(sets[a]["steps"]) & set(sets[b]["steps"]) if st > 0)
        out += [(a, b, both[0], "first")] + ([(a, b, both[-1], "budget")] if len(both) > 1 else [])
    return out


MIN_CELLS = 2
"""a pooled row needs this many cells: one cell's bootstrap resamples its 3 seeds only, narrower than its own t
interval (its per-cell rows say what it shows)"""


def one_sample_t(values, level: float) -> tuple[float, float, float, float]:
    """(mean, t interval at `level`, two-sided p of the mean against 0) of `values` with n − 1 degrees of freedom:
    a set's per-seed drifts (a paired test) or the split's per-cell differences (the cells the units). NaN bounds
    and p under 2 values or where they do not vary: no spread measured, no interval, as `welch_diff`."""
    v = np.asarray(values, float)
    if len(v) < 2 or np.ptp(v) == 0:
        return float(v.mean()) if len(v) else float("nan"), float("nan"), float("nan"), float("nan")
    se = v.std(ddof=1) / np.sqrt(len(v))
    half = t_quantile(1 - (1 - level) / 2, len(v) - 1) * se
    p = 2 * (1 - t_cdf(abs(v.mean()) / se, len(v) - 1))
    return float(v.mean()), float(v.mean() - half), float(v.mean() + half), float(p)


def pooled_drift(cells: list[dict], level: float = 0.95, n_boot: int = 10_000, seed: int = 0) -> list[dict]:
    """Per (learner, set): the mean over the cells of 100 (last − first trained snapshot) / first, each cell's value
    the mean of its seeds' paired changes, with a hierarchical bootstrap interval (the cells resampled, then each
    picked cell's seeds), Bonferroni over the rows."""
    groups: dict[tuple[str, str], list[np.ndarray]] = {}
    for c in cells:
        for name, s in c["sets"].items():
            trained = [st for st in s["steps"] if st > 0]
            first, last = at(s, trained[0]), at(s, trained[-1])
            groups.setdefault((c["learner"], name), []).append(100 * (last - first) / first.mean())
    groups = {k: v for k, v in groups.items() if len(v) >= MIN_CELLS}
    corrected = 1 - (1 - level) / max(len(groups), 1)
    rng = np.random.default_rng(seed)
    rows = []
    for (ln, name), per_cell in sorted(groups.items(), key=lambda g: (g[0][0], aug_order(g[0][1]))):
        pick = rng.integers(0, len(per_cell), (n_boot, len(per_cell)))
        draws = np.empty(pick.shape)
        for i, d in enumerate(per_cell):
            where = pick == i
            draws[where] = _resample(d, rng, int(where.sum()))
        lo, hi = np.quantile(draws.mean(1), [(1 - corrected) / 2, 1 - (1 - corrected) / 2])
        rows.append({"learner": ln, "set": name, "cells": len(per_cell),
                     "drift_pct": round(float(np.mean([d.mean() for d in per_cell])), 2),
                     "low_pct": round(float(lo), 2), "high_pct": round(float(hi), 2)})
    return rows


def pooled_between(cells: list[dict], level: float = 0.95, n_boot: int = 10_000, seed: int = 0) -> list[dict]:
    """Per (learner, a − b, first trained snapshot or budget): the mean over the cells that have both sets of
    100 (mean a − mean b) / mean b, with `report.hierarchical_draws`' interval (the cells, then each set's seeds),
    Bonferroni over the rows."""
    groups: dict[tuple[str, str, str, str], list] = {}
    for c in cells:
        for a, b, st, when in comparisons(c):
            groups.setdefault((c["learner"], a, b, when), []).append((at(c["sets"][a], st), at(c["sets"][b], st)))
    groups = {k: v for k, v in groups.items() if len(v) >= MIN_CELLS}
    corrected = 1 - (1 - level) / max(len(groups), 1)
    rng = np.random.default_rng(seed)
    rows = []
    for (ln, a, b, when), pairs in sorted(groups.items(),
                                          key=lambda g: (g[0][0], aug_order(g[0][1]), g[0][3] != "first")):
        lo, hi = np.quantile(hierarchical_draws(pairs, rng, n_boot), [(1 - corrected) / 2, 1 - (1 - corrected) / 2])
        rel = np.mean([100 * (x.mean() - y.mean()) / y.mean() for x, y in pairs])
        rows.append({"learner": ln, "a": a, "b": b, "snapshot": when, "cells": len(pairs),
                     "difference_pct": round(float(rel), 2), "low_pct": round(float(lo), 2),
                     "high_pct": round(float(hi), 2)})
    return rows


RESPONSIVE = ("max_pressure", "advanced_max_pressure", "efficient_max_pressure", "advanced_colight")
"""log controllers whose phase depends on the traffic at run time"""

FIXED = ("fixed_time", "webster")
"""log controllers whose phase plan does not (Webster's plan is set from the demand beforehand); logs of any other
controller (random) are in neither group"""

EXPLORATORY = frozenset({
    ("hangzhou_1", "advanced_max_pressure", 0.1), ("hangzhou_1", "fixed_time", 0.1),
    ("hangzhou_1", "max_pressure", 0.1),
    ("hangzhou_2", "advanced_max_pressure", 0.1), ("hangzhou_2", "fixed_time", 0.1),
    ("jinan_1", "advanced_max_pressure", 0.0), ("jinan_1", "advanced_max_pressure", 0.1),
    ("jinan_1", "fixed_time", 0.0), ("jinan_1", "fixed_time", 0.1), ("jinan_1", "max_pressure", 0.1),
    ("jinan_2", "advanced_max_pressure", 0.1), ("jinan_2", "fixed_time", 0.1),
    ("jinan_3", "advanced_max_pressure", 0.1), ("jinan_3", "fixed_time", 0.1)})
"""the 14 cells (scenario, controller, ε) with a GODA and a SynthER set at 47c5188, where the split's pattern was seen
(both learners ran on each); a GODA set added later to one of that commit's other cells is a test cell"""

SPLIT_LEARNERS = ("cql", "bcq_tau0.1")
"""the learners the split tests: 2 learners × 2 controller groups, Bonferroni over these 4 test rows"""

MIN_CONFIRM = 3
"""a test row needs this many cells for a verdict (a t interval over the cells needs 2; with 3 its half width is
t(0.99375, 2) = 8.9 times the cells' standard error)"""

PREDICTED = {"responsive": -1, "fixed": +1}
"""the sign of GODA − SynthER at the budget the split predicts, per group"""


def split_group(controller: str) -> str | None:
    return "responsive" if controller in RESPONSIVE else "fixed" if controller in FIXED else None


def controller_split(cells: list[dict], level: float = 0.95) -> list[dict]:
    """GODA − SynthER at the budget per learner in `SPLIT_LEARNERS`, controller group and kind of cell (the
    exploratory ones or the ones added since, the test): the cells, how many have the predicted sign, the mean over
    the cells of 100 (GODA − SynthER) / SynthER with `one_sample_t`'s interval at Bonferroni's level over the 4
    test rows (the exploratory rows at the same level, for a like width), and for the test rows a verdict:
    "supported" where the interval excludes 0 on the predicted side, "contradicted" where on the other, "not
    settled" where it holds 0, "too few cells" under `MIN_CONFIRM`. A cell whose GODA and SynthER sets share no
    budget snapshot is left out."""
    groups: dict[tuple[str, str, str], list[float]] = {}
    for c in cells:
        group = split_group(c["controller"])
        if c["learner"] not in SPLIT_LEARNERS or group is None or not {"goda", "synther"} <= set(c["sets"]):
            continue
        budget = next((st for a, b, st, when in comparisons(c) if (a, b, when) == ("goda", "synther", "budget")), None)
        if budget is None:
            continue
        x, y = at(c["sets"]["goda"], budget), at(c["sets"]["synther"], budget)
        kind = "exploratory" if (c["scenario"], c["controller"], c["epsilon"]) in EXPLORATORY else "test"
        groups.setdefault((c["learner"], group, kind), []).append(100 * (x.mean() - y.mean()) / y.mean())
    corrected = 1 - (1 - level) / (len(SPLIT_LEARNERS) * len(PREDICTED))
    rows = []
    for ln in SPLIT_LEARNERS:
        for group, sign in PREDICTED.items():
            for kind in ("exploratory", "test"):
                rel = groups.get((ln, group, kind), [])
                row = {"learner": ln, "group": group, "cells_of": kind, "cells": len(rel),
                       "predicted_sign": sign, "with_predicted_sign": int(sum(np.sign(r) == sign for r in rel))}
                _, lo, hi, _ = one_sample_t(rel, corrected)
                if rel:
                    row |= {"difference_pct": round(float(np.mean(rel)), 2),
                            "low_pct": None if np.isnan(lo) else round(lo, 2),
                            "high_pct": None if np.isnan(hi) else round(hi, 2)}
                if kind == "test":
                    row["verdict"] = ("too few cells" if len(rel) < MIN_CONFIRM else
                                      "supported" if sign * lo > 0 and sign * hi > 0 else
                                      "contradicted" if sign * lo < 0 and sign * hi < 0 else "not settled")
                rows.append(row)
    return rows


def _split_lines(rows: list[dict], level: float) -> list[str]:
    k = len(SPLIT_LEARNERS) * len(PREDICTED)
    lines = ["", f"Named in advance (at 6c5060e, its test made a t interval over the cells at d16cfe3, both before any "
             f"test cell's GODA − SynthER was known): GODA − SynthER at the budget, in % of "
             f"SynthER, split by the log's controller. Predicted: below 0 (GODA's policies faster) on the logs of "
             f"state-responsive controllers ({', '.join(RESPONSIVE)}), above 0 on fixed-plan logs "
             f"({', '.join(FIXED)}). The exploratory cells are the {len(EXPLORATORY)} with GODA where the pattern "
             f"was seen, described only; the test cells are those added since. Each interval is a t interval over "
             f"the cells' values (n − 1 degrees of freedom) at {100 * (1 - (1 - level) / k):.2f} %, Bonferroni over "
             f"the {k} test rows, the exploratory rows at the same level. A test row's verdict, from {MIN_CONFIRM} "
             f"cells on: supported (the interval excludes 0 on the predicted side), contradicted (on the other), "
             f"not settled (it holds 0):", "",
             "| learner | log controller | cells | with the predicted sign | GODA − SynthER, % [interval] | verdict |",
             "|---|---|---|---|---|---|"]
    for r in rows:
        if r["cells"] == 0:
            value = "no cell yet"
        elif r["low_pct"] is None:
            value = f"{r['difference_pct']:+.1f} (no interval)"
        else:
            value = f"{r['difference_pct']:+.1f} [{r['low_pct']:+.1f}, {r['high_pct']:+.1f}]"
        group = "state-responsive" if r["group"] == "responsive" else "fixed plan"
        lines.append(f"| {learner_label(r['learner'])} | {group} | {r['cells']} {r['cells_of']} | "
                     f"{r['with_predicted_sign']} of {r['cells']} | {value} | {r.get('verdict', 'described only')} |")
    return lines


def _section(intro: str, header: list[str], rows: list[tuple[list, float, float, float]]) -> list[str]:
    """A table's lines: the intro, the header, and per row its cells then `value [low, high]`, † where the interval
    excludes 0."""
    lines = ["", f"{intro}; † where the interval excludes 0:", "", "| " + " | ".join(header) + " |",
             "|" + "---|" * len(header)]
    for cells, d, lo, hi in rows:
        mark = " †" if lo > 0 or hi < 0 else ""
        lines.append("| " + " | ".join(map(str, cells)) + f" | {d:+.1f} [{lo:+.1f}, {hi:+.1f}]{mark} |")
    return lines


def _cell_section(intro: str, header: list[str], rows: list[tuple[list, float, float, float, float]],
                  level: float) -> tuple[list[str], np.ndarray]:
    """A per-cell family's lines: per row its cells, `value [low, high]` and p; * where the (uncorrected) interval
    excludes 0, ‡ where the test survives Benjamini–Hochberg at 1 − `level` false discovery rate over the family's
    tests (rows without a p-value are not tests). Also which rows survive. The rows' values unrounded: the marks are
    read from them, the table rounds."""
    p = np.array([r[4] for r in rows], float)
    keep = benjamini_hochberg(p, 1 - level)
    n = int((~np.isnan(p)).sum())
    lines = ["", f"{intro}; * where the interval (uncorrected) excludes 0, ‡ where the test survives "
             f"Benjamini–Hochberg at a {100 * (1 - level):g} % false discovery rate over the family's {n} tests "
             f"({int((p < 1 - level).sum())} have p < {1 - level:g}, {int(keep.sum())} survive):", "",
             "| " + " | ".join(header) + " | p |", "|" + "---|" * (len(header) + 1)]
    for (cells, d, lo, hi, pv), bh in zip(rows, keep, strict=True):
        mark = (" *" if lo > 0 or hi < 0 else "") + (" ‡" if bh else "")
        lines.append("| " + " | ".join(map(str, cells)) + f" | {d:+.1f} [{lo:+.1f}, {hi:+.1f}]{mark} | "
                     + ("" if np.isnan(pv) else "< 0.001" if pv < 0.001 else f"{pv:.3f}") + " |")
    return lines, keep


def cell_name(c: dict) -> str:
    return f"{c['scenario']} {c['controller']} ε {c['epsilon']:g}"


def summary(cells: list[dict], level: float = 0.95) -> tuple[str, dict]:
    """The markdown and its numbers: the per-cell differences' rows (cell, learner, a, b, step, difference, its 95 %
    interval, p and whether it survives Benjamini–Hochberg), the pooled drifts and differences, and the controller
    split's rows."""
    lines = ["# Travel-time learning curves: what they say", "",
             "Average travel time (s), mean ± std over the training seeds; each snapshot on one SUMO episode "
             "(the values files name the seed). Written by `summary.py` from the `travel_time_curves_*.json` here.", "",
             "| cell | learner | training data | first snapshot | best snapshot (step) | last snapshot |",
             "|---|---|---|---|---|---|"]
    for c in cells:
        for name, s in c["sets"].items():
            trained = [st for st in s["steps"] if st > 0]
            means = [at(s, st).mean() for st in trained]
            best = trained[int(np.argmin(means))]
            lines.append(f"| {cell_name(c)} | {learner_label(c['learner'])} | {AUG_LABELS.get(name, name)} | "
                         f"{_mean_sd(at(s, trained[0]))} ({trained[0]}) | {_mean_sd(at(s, best))} ({best}) | "
                         f"{_mean_sd(at(s, trained[-1]))} ({trained[-1]}) |")
    table = []
    for c, name, s in [(cell, name, s) for cell in cells for name, s in cell["sets"].items()]:
        trained = [st for st in s["steps"] if st > 0]
        table.append(([cell_name(c), learner_label(c["learner"]), AUG_LABELS.get(name, name),
                       f"{trained[0]} → {trained[-1]}"], *one_sample_t(at(s, trained[-1]) - at(s, trained[0]), level)))
    lines += _cell_section(f"Drift: the last snapshot − the first trained one, per set (s; positive: training on made "
                           f"it slower), a paired t {100 * level:g} % interval and test over the training seeds",
                           ["cell", "learner", "training data", "steps", "drift [interval]"], table, level)[0]
    rows, exact = [], []
    for c, a, b, st in [(cell, a, b, st) for cell in cells for a, b, st, _ in comparisons(cell)]:
        x, y = [at(c["sets"][a], st)], [at(c["sets"][b], st)]
        d, lo, hi = welch_diff(x, y, level=level)
        pv = welch_p(x, y)
        exact.append((d, lo, hi, pv))
        rows.append({"cell": cell_name(c), "learner": c["learner"], "a": a, "b": b, "step": st,
                     "difference": round(d, 1), "low": round(lo, 1), "high": round(hi, 1),
                     "p": None if np.isnan(pv) else round(pv, 4)})
    between_lines, keep = _cell_section(
        f"Between sets (s; negative: the first set's policies are faster), Welch {100 * level:g} % intervals and "
        f"tests over the training seeds", ["cell", "learner", "difference", "step", "a − b [interval]"],
        [([r["cell"], learner_label(r["learner"]), f"{AUG_LABELS[r['a']]} − {AUG_LABELS[r['b']]}", r["step"]],
          *e) for r, e in zip(rows, exact, strict=True)], level)
    lines += between_lines
    for r, bh in zip(rows, keep, strict=True):
        r["survives_bh"] = bool(bh)
    drift = pooled_drift(cells, level)
    lines += _section(f"Pooled over the cells, per learner: the drift in % of the first trained snapshot, the mean "
                      f"over the cells with a hierarchical bootstrap {100 * level:g} % interval (the cells resampled, "
                      f"then each cell's training seeds, paired), Bonferroni over the {len(drift)} rows (a learner's "
                      f"set on fewer than {MIN_CELLS} cells has none)",
                      ["learner", "training data", "cells", "drift, % [interval]"],
                      [([learner_label(r["learner"]), AUG_LABELS.get(r["set"], r["set"]), r["cells"]],
                        r["drift_pct"], r["low_pct"], r["high_pct"]) for r in drift])
    between = pooled_between(cells, level)
    lines += _section(f"Pooled between sets, per learner: a − b in % of b at the first trained snapshot and at the "
                      f"budget (the last one), the mean over the cells that have both, a hierarchical bootstrap "
                      f"{100 * level:g} % interval (the cells resampled, then each set's seeds), Bonferroni over the "
                      f"{len(between)} rows (none on fewer than {MIN_CELLS} cells)",
                      ["learner", "difference", "snapshot", "cells", "a − b, % [interval]"],
                      [([learner_label(r["learner"]), f"{AUG_LABELS[r['a']]} − {AUG_LABELS[r['b']]}",
                         r["snapshot"], r["cells"]], r["difference_pct"], r["low_pct"], r["high_pct"])
                       for r in between])
    split = controller_split(cells, level)
    lines += _split_lines(split, level)
    return "\n".join(lines) + "\n", {"differences": rows, "pooled_drift": drift, "pooled_between": between,
                                      "controller_split": split}


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--folder", type=Path, default=HERE)
    p.add_argument("--out", type=Path, default=None, help="default: FOLDER/summary.md (and summary.json)")
    a = p.parse_args(argv)
    text, numbers = summary(read_cells(a.folder))
    out = a.out or a.folder / "summary.md"
    out.write_text(text)
    out.with_suffix(".json").write_text(json.dumps(numbers, indent=1) + "\n")
    print("wrote", out, "and", out.with_suffix(".json"))


if __name__ == "__main__":
    main()
