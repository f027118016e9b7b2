"""Budget checks of the evidence grid -> results/tsc_cpu/budgets/{curves.csv, bcq_tau.csv, diffusion.csv, table.md,
learning_curves.png}. Usage: python results/tsc_cpu/budgets/budget_tables.py BUDGET_RUNS GRID_DIR

BUDGET_RUNS: the OUT_DIR of run.sh / diffusion.sh; GRID_DIR: the evidence grid (for the 10 000-step GODA run).
"""

import json
import sys
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[3]
sys.path.insert(0, str(ROOT))
from tsc_goda.report import _plt  # noqa: E402

runs, grid = Path(sys.argv[1]), Path(sys.argv[2])
here = Path(__file__).resolve().parent
curves = []
for f in sorted(runs.glob("curve_*/travel_time_curve.csv")):
    name = f.parent.name[len("curve_"):]
    learner, _, seed = name.partition("_seed")
    c = pd.read_csv(f).rename(columns={"seed": "evaluation_seed"})
    c.insert(0, "seed", int(seed or 0))
    c.insert(0, "learner", learner)
    curves.append(c)
curves = pd.concat(curves, ignore_index=True)
curves.to_csv(here / "curves.csv", index=False)

lines = ["## Travel time vs training steps (original data, jinan_1 fixed-time + epsilon log, 2 episodes on seeds "
         "200-201)", "", "| learner | training seed | " + " | ".join(f"{s}" for s in sorted(set(curves.step))) + " |",
         "|---|---|" + "---|" * len(set(curves.step))]
for (ln, sd), g in curves.groupby(["learner", "seed"]):
    vals = dict(zip(g.step, g.average_travel_time, strict=True))
    lines.append(f"| {ln.upper()} | {sd} | " + " | ".join(f"{vals[s]:.1f}" if s in vals else ""
                                                          for s in sorted(set(curves.step))) + " |")
plt = _plt()
fig, ax = plt.subplots(figsize=(7, 4))
for (ln, sd), g in curves[curves.step > 0].groupby(["learner", "seed"]):
    ax.plot(g.step, g.average_travel_time, "o-", ms=3, label=f"{ln.upper()} seed {sd}")
ax.set_xlabel("gradient step")
ax.set_ylabel("average travel time (s)")
ax.set_title("Budget check: learners on the original jinan_1 fixed-time log")
ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(here / "learning_curves.png", dpi=120)

tau = []
for f in sorted(runs.glob("bcq_tau*_seed*/eval.json")):
    t, _, sd = f.parent.name[len("bcq_tau"):].partition("_seed")
    m = json.loads(f.read_text())
    tau.append({"tau": float(t), "seed": int(sd), "average_travel_time": m["average_travel_time"],
                "delay_inclusive_travel_time": m["delay_inclusive_travel_time"]})
if tau:
    tau = pd.DataFrame(tau).sort_values(["tau", "seed"])
    tau.to_csv(here / "bcq_tau.csv", index=False)
    lines += ["", "## BCQ threshold tau (5 000 steps, original data, 2 training seeds, 2 episodes on seeds 200-201)",
              "", "| tau | travel time per seed | mean |", "|---|---|---|"]
    for t, g in tau.groupby("tau", sort=False):
        lines.append(f"| {t} | {' / '.join(f'{x:.1f}' for x in g.average_travel_time)} | "
                     f"{g.average_travel_time.mean():.1f} |")

diff = []
grid_goda = next((p for p in (grid / "cache" / "augment").glob("*/task.json")
                  if json.loads(p.read_text())["key"].get("method") == "goda"
                  and "validity" not in json.loads(p.read_text())["key"]
                  and "views" not in str(json.loads(p.read_text())["args"])), None)
sources = [(int(p.name[len("goda_steps"):]), p / "quality.json") for p in runs.glob("goda_steps*")]
if grid_goda:
    sources.append((10000, grid_goda.parent / "aug" / "quality.json"))
for steps, q in sorted(sources):
    if q.is_file():
        g = json.loads(q.read_text())["goda"]
        diff.append({"steps": steps, "r_hat": g["mean_rhat"], "min_l2": g["min_l2"],
                     "dynamics_error": g["dynamics_error"]})
if diff:
    diff = pd.DataFrame(diff)
    diff.to_csv(here / "diffusion.csv", index=False)
    lines += ["", "## GODA quality vs training steps (cpu profile, 20 K samples, the grid's goal settings)", "",
              "| steps | r_hat (mean reward from s') | min-L2 to real | dynamics error |", "|---|---|---|---|"]
    for r in diff.itertuples():
        lines.append(f"| {r.steps} | {r.r_hat:.2f} | {r.min_l2:.3f} | {r.dynamics_error:.3f} |")
(here / "table.md").write_text("\n".join(lines) + "\n")
print("\n".join(lines))
