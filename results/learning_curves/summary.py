"""What the committed travel-time learning curves say, cell by cell: summary.md from the curves' values files.

    python results/learning_curves/summary.py            # reads results/learning_curves/travel_time_curves_*.json

For each cell (scenario, log, ε) and learner, each training set's travel time at the first trained snapshot, at its
best snapshot (lowest mean over the seeds) and at the last one (the evidence grid's budget). Then two families of
differences, each Bonferroni-corrected over its own rows: each set's drift from the first trained snapshot to the
last (a paired t interval over the training seeds: does the budget help or hurt?), and between sets at those two
snapshots, SynthER − Original and every other augmented set − SynthER (Welch's interval over the training seeds).
The intervals resample nothing else: one augmentation draw, one SUMO episode per snapshot.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1]))
from tsc_goda.report import AUG_LABELS, _mean_sd, learner_label, t_quantile, welch_diff  # noqa: E402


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


def comparisons(cell: dict) -> list[tuple[str, str, int]]:
    """(a, b, step) for a − b: SynthER − Original and each other augmented set − SynthER, at the first trained and
    the last snapshot."""
    sets = cell["sets"]
    pairs = [("synther", "none")] if "synther" in sets else []
    pairs += [(n, "synther") for n in sets if n not in ("none", "synther") and "synther" in sets]
    out = []
    for a, b in pairs:  # the trained snapshots both sets have
        both = sorted(st for st in set(sets[a]["steps"]) & set(sets[b]["steps"]) if st > 0)
        out += [(a, b, both[0]), (a, b, both[-1])]
    return out


def paired_drift(first: np.ndarray, last: np.ndarray, level: float) -> tuple[float, float, float]:
    """last − first over the same seeds' runs: the mean and a t interval on the per-seed differences (NaN bounds where
    they do not vary: no spread measured, no interval, as `welch_diff`)."""
    d = last - first
    if len(d) < 2 or np.ptp(d) == 0:
        return float(d.mean()), float("nan"), float("nan")
    half = t_quantile(1 - (1 - level) / 2, len(d) - 1) * d.std(ddof=1) / np.sqrt(len(d))
    return float(d.mean()), float(d.mean() - half), float(d.mean() + half)


def cell_name(c: dict) -> str:
    return f"{c['scenario']} {c['controller']} ε {c['epsilon']:g}"


def summary(cells: list[dict], level: float = 0.95) -> tuple[str, list[dict]]:
    """The markdown and the differences' rows (cell, learner, a, b, step, difference, interval)."""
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
    drifts = [(c, name, s) for c in cells for name, s in c["sets"].items()]
    drift_level = 1 - (1 - level) / max(len(drifts), 1)
    lines += ["", f"Drift: the last snapshot − the first trained one, per set (s; positive: training on made it "
              f"slower), a paired t {100 * level:g} % interval over the training seeds, Bonferroni over the "
              f"{len(drifts)} sets (each at {100 * drift_level:.2f} %); † where it excludes 0:", "",
              "| cell | learner | training data | steps | drift [interval] |", "|---|---|---|---|---|"]
    for c, name, s in drifts:
        trained = [st for st in s["steps"] if st > 0]
        d, lo, hi = paired_drift(at(s, trained[0]), at(s, trained[-1]), drift_level)
        mark = " †" if lo > 0 or hi < 0 else ""
        lines.append(f"| {cell_name(c)} | {learner_label(c['learner'])} | {AUG_LABELS.get(name, name)} | "
                     f"{trained[0]} → {trained[-1]} | {d:+.1f} [{lo:+.1f}, {hi:+.1f}]{mark} |")
    pairs = [(c, a, b, st) for c in cells for a, b, st in comparisons(c)]
    corrected = 1 - (1 - level) / max(len(pairs), 1)
    rows = []
    for c, a, b, st in pairs:
        d, lo, hi = welch_diff([at(c["sets"][a], st)], [at(c["sets"][b], st)], level=corrected)
        rows.append({"cell": cell_name(c), "learner": c["learner"], "a": a, "b": b, "step": st,
                     "difference": round(d, 1), "low": round(lo, 1), "high": round(hi, 1)})
    lines += ["", f"Between sets (s; negative: the first set's policies are faster), Welch {100 * level:g} % intervals "
              f"over the training seeds, Bonferroni over the {len(rows)} differences (each at "
              f"{100 * corrected:.2f} %); † where the interval excludes 0:", "",
              "| cell | learner | difference | step | a − b [interval] |", "|---|---|---|---|---|"]
    for r in rows:
        mark = " †" if r["low"] > 0 or r["high"] < 0 else ""
        lines.append(f"| {r['cell']} | {learner_label(r['learner'])} | {AUG_LABELS[r['a']]} − {AUG_LABELS[r['b']]} | "
                     f"{r['step']} | {r['difference']:+.1f} [{r['low']:+.1f}, {r['high']:+.1f}]{mark} |")
    return "\n".join(lines) + "\n", rows


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--folder", type=Path, default=HERE)
    p.add_argument("--out", type=Path, default=None, help="default: FOLDER/summary.md (and summary.json)")
    a = p.parse_args(argv)
    text, rows = summary(read_cells(a.folder))
    out = a.out or a.folder / "summary.md"
    out.write_text(text)
    out.with_suffix(".json").write_text(json.dumps(rows, indent=1) + "\n")
    print("wrote", out, "and", out.with_suffix(".json"))


if __name__ == "__main__":
    main()
