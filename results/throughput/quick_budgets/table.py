"""DataLight's travel time against its training steps, 3 training seeds: `python
results/throughput/quick_budgets/table.py RUNS [--out DIR]`.

RUNS is what `run.sh` wrote (datalight_seed<S>/travel_time_curve.csv). Writes DIR/curves.csv (every seed's curve)
and DIR/budgets.md (default DIR: beside this file): per snapshot step the mean ± std over the training seeds, and
the difference to the quick pipeline's budget (the last step) paired by training seed, with a 95 % t interval
Bonferroni-corrected over the earlier snapshots (the interval resamples training seeds, 2 degrees of freedom; each
seed's value is its mean over the 2 evaluation episodes).
"""

from __future__ import annotations

import argparse
import csv
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[2]))

from tsc_goda.report import t_quantile  # noqa: E402


def read(runs: Path) -> list[dict]:
    rows = []
    for f in sorted(runs.glob("*_seed*/travel_time_curve.csv")):
        algo, seed = f.parent.name.rsplit("_seed", 1)
        with open(f, newline="") as fh:
            rows += [{"learner": algo, "training_seed": int(seed), "evaluation_seed": r.pop("seed"), **r}
                     for r in csv.DictReader(fh)]
    return rows


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("runs", type=Path)
    p.add_argument("--out", type=Path, default=HERE)
    a = p.parse_args(argv)
    rows = read(a.runs)
    if not rows:
        raise SystemExit(f"{a.runs}: no <learner>_seed<S>/travel_time_curve.csv")
    a.out.mkdir(parents=True, exist_ok=True)
    with open(a.out / "curves.csv", "w", newline="") as f:
        w = csv.DictWriter(f, list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    lines = []
    for learner in sorted({r["learner"] for r in rows}):
        mine = [r for r in rows if r["learner"] == learner]
        seeds = sorted({r["training_seed"] for r in mine})
        steps = sorted({int(r["step"]) for r in mine})
        tt = {(r["training_seed"], int(r["step"])): float(r["average_travel_time"]) for r in mine}
        steps = [s for s in steps if all((sd, s) in tt for sd in seeds)]
        last = steps[-1]
        earlier = [s for s in steps if 0 < s < last]
        level = 1 - 0.05 / max(len(earlier), 1)
        lines += [f"## {learner}: travel time (s) against training steps, training seeds "
                  f"{', '.join(map(str, seeds))}", "",
                  f"Each seed on 2 SUMO episodes (seeds 200-201). − {last}: paired by training seed, 95 % t interval "
                  f"Bonferroni over {len(earlier)} steps.", "",
                  "| step | " + " | ".join(f"seed {s}" for s in seeds) + f" | mean ± std | − {last} [interval] |",
                  "|---|" + "---|" * (len(seeds) + 2)]
        for s in steps:
            x = np.array([tt[(sd, s)] for sd in seeds])
            cell = "—"
            if 0 < s < last and len(seeds) > 1:
                d = x - np.array([tt[(sd, last)] for sd in seeds])
                half = t_quantile(0.5 + level / 2, len(d) - 1) * d.std(ddof=1) / np.sqrt(len(d))
                cell = f"{d.mean():+.1f} [{d.mean() - half:+.1f}, {d.mean() + half:+.1f}]"
            lines.append(f"| {s} | " + " | ".join(f"{v:.1f}" for v in x)
                         + f" | {x.mean():.1f} ± {x.std(ddof=1) if len(x) > 1 else float('nan'):.1f} | {cell} |")
        lines.append("")
    (a.out / "budgets.md").write_text("\n".join(lines))
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
