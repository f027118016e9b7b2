"""Ablation figure and table from an ablation grid's results.csv (experiment with [[variants]]): per variant the
learners' travel time (mean ± std over seeds, whisker only with >= 2 seeds) and, beside it, the synthetic data's
r_hat (mean reward from s') and min-L2 to the real data (quality.json of each GODA run).

Usage: python results/ablations/summarize.py GRID_DIR OUT_DIR [--name goal_scale]
"""

import argparse
import json
import shutil
import sys
from pathlib import Path

import numpy as np
import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
from tsc_goda.report import mean_diff_ci, spread  # noqa: E402

p = argparse.ArgumentParser()
p.add_argument("grid")
p.add_argument("out")
p.add_argument("--name", default="ablation")
args = p.parse_args()
grid, out = Path(args.grid), Path(args.out)
out.mkdir(parents=True, exist_ok=True)
df = pd.read_csv(grid / "results.csv")
df["variant"] = df["variant"].fillna("").astype(str)
shutil.copyfile(grid / "results.csv", out / "results.csv")
if (grid / "behavior.csv").exists():
    shutil.copyfile(grid / "behavior.csv", out / "behavior.csv")
summary = []
for (scen, ctrl, ln), sub in df.groupby(["scenario", "controller", "learner"], sort=False):
    base = sub[sub.augmentation == "none"]["average_travel_time"].to_numpy(float)
    for (aug, var), g in sub.groupby(["augmentation", "variant"], sort=False):
        x = g["average_travel_time"].to_numpy(float)
        rec = {"scenario": scen, "log": ctrl, "learner": ln, "data": "Original" if aug == "none" else f"GODA {var}",
               "seeds": len(x), "travel_time_mean": float(x.mean()),
               "travel_time_std": float(x.std(ddof=1)) if len(x) > 1 else None,
               "delay_inclusive_mean": float(g["delay_inclusive_travel_time"].mean())}
        if aug != "none":
            d, lo, hi = mean_diff_ci(x, base)
            rec.update(vs_original=d, vs_original_ci=[lo, hi])
            q = Path(str(g["augmented_dataset"].iloc[0])).with_name("quality.json")
            if q.is_file():
                qq = json.loads(q.read_text())["goda"]
                rec.update(r_hat=qq["mean_rhat"], min_l2=qq["min_l2"], dynamics_error=qq["dynamics_error"])
        summary.append(rec)
(out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
lines = ["| log | learner | data | seeds | travel time (s) | vs Original [95 % CI] | r_hat | min-L2 |",
         "|---|---|---|---|---|---|---|---|"]
for r in summary:
    tt = f"{r['travel_time_mean']:.1f}" + (f" ± {r['travel_time_std']:.1f}" if r["travel_time_std"] else "")
    vs = f"{r['vs_original']:+.1f} [{r['vs_original_ci'][0]:+.1f}, {r['vs_original_ci'][1]:+.1f}]" \
        if "vs_original" in r else ""
    lines.append(f"| {r['log']} | {r['learner'].upper()} | {r['data']} | {r['seeds']} | {tt} | {vs} | "
                 f"{r.get('r_hat', float('nan')):.2f} | {r.get('min_l2', float('nan')):.2f} |")
(out / "table.md").write_text("\n".join(lines) + "\n")
print("\n".join(lines))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

goda = [r for r in summary if r["data"] != "Original"]
orig = [r for r in summary if r["data"] == "Original"]
fig, axes = plt.subplots(1, 2, figsize=(9, 3.6))
labels = [r["data"].replace("GODA ", "") for r in goda]
xs = np.arange(len(goda))
groups = [df[(df.augmentation == "goda") & (df.variant == lab)]["average_travel_time"].to_numpy(float)
          for lab in labels]
axes[0].bar(xs, [r["travel_time_mean"] for r in goda], yerr=spread(groups), capsize=3, color="C2", label="GODA")
if orig:
    o = orig[0]
    axes[0].axhline(o["travel_time_mean"], color="C0", ls="--", label=f"Original ({o['travel_time_mean']:.0f}"
                    + (f" ± {o['travel_time_std']:.0f})" if o["travel_time_std"] else ")"))
axes[0].set_xticks(xs, labels, rotation=20, fontsize=8)
axes[0].set_ylabel("average travel time (s)")
axes[0].set_ylim(bottom=min(r["travel_time_mean"] for r in goda) * 0.9)
axes[0].legend(fontsize=7)
axes[0].set_title(f"{goda[0]['learner'].upper()} on {goda[0]['scenario']}, {goda[0]['log']} log")
ax2 = axes[1]
ax2.plot(xs, [r.get("r_hat", np.nan) for r in goda], "o-", color="C3", label="r_hat (synthetic)")
ax2.set_ylabel("mean r_hat of the synthetic data", color="C3")
ax3 = ax2.twinx()
ax3.plot(xs, [r.get("min_l2", np.nan) for r in goda], "s--", color="C4", label="min-L2 to real")
ax3.set_ylabel("min-L2 to the real data", color="C4")
ax2.set_xticks(xs, labels, rotation=20, fontsize=8)
ax2.set_title("synthetic data")
fig.tight_layout()
fig.savefig(out / f"{args.name}.png", dpi=110)
print(f"wrote {out / (args.name + '.png')}")
