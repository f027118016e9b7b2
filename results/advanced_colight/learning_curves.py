"""One figure with every scenario's Advanced-CoLight learning curve (validation travel time, greedy, seed 500, and
the epsilon-greedy training episodes), from results/advanced_colight/<scenario>/learning_curve.csv.
Also convergence.md: per scenario, the best validation after three quarters of the episodes against the best
before, and whether the curve is flat by `tsc_goda.online.flat_over_last_quarter` (the rule `--until-flat` stops on).
Usage: python results/advanced_colight/learning_curves.py  -> results/advanced_colight/learning_curves.png,
convergence.md"""

import csv
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from tsc_goda.online import flat_over_last_quarter, last_quarter, validations  # noqa: E402

HERE = Path(__file__).resolve().parent
SCENARIOS = ["jinan_1", "jinan_2", "jinan_3", "hangzhou_1", "hangzhou_2"]
found = [s for s in SCENARIOS if (HERE / s / "learning_curve.csv").is_file()]
table = ["Validation travel time (s, greedy, seed 500) from each `S/learning_curve.csv`: the best up to three "
         "quarters of the episodes trained, the best after, and whether the curve is flat by "
         "`tsc_goda.online.flat_over_last_quarter` (the best after no more than 1 % / 2 % below the best before).", "",
         "| scenario | episodes | best up to 3/4 | best after | change | flat at 1 % | flat at 2 % |",
         "|---|---|---|---|---|---|---|"]
fig, axes = plt.subplots(1, len(found), figsize=(3.3 * len(found), 3.2), squeeze=False)
for ax, s in zip(axes[0], found, strict=True):
    rows = list(csv.DictReader(open(HERE / s / "learning_curve.csv")))
    tr = [(int(r["episode"]), float(r["average_travel_time"])) for r in rows if r["average_travel_time"]]
    va = validations(rows)
    ax.plot(*zip(*tr, strict=True), ".-", lw=0.8, ms=2, label="training (epsilon-greedy)")
    ax.plot(*zip(*va, strict=True), "o-", ms=3, label="validation (greedy)")
    ax.set_ylim(top=min(max(v for _, v in va), 3 * min(v for _, v in va)) * 1.05)
    ax.set_title(s)
    before, after = (min(side, default=float("nan")) for side in last_quarter(va))
    table.append(f"| {s} | {va[-1][0]} | {before:.1f} | {after:.1f} | {100 * (after - before) / before:+.1f} % | "
                 + " | ".join("yes" if flat_over_last_quarter(va, tol) else "no" for tol in (0.01, 0.02)) + " |")
    ax.set_xlabel("episode")
axes[0][0].set_ylabel("average travel time (s)")
axes[0][0].legend(fontsize=7)
fig.tight_layout()
fig.savefig(HERE / "learning_curves.png", dpi=110)
(HERE / "convergence.md").write_text("\n".join(table) + "\n")
print(f"wrote {HERE / 'learning_curves.png'}, convergence.md ({', '.join(found)})")
