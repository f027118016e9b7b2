"""Advanced-CoLight over training seeds: each run trained until flat (`online --until-flat 0.01`), its best
validation weights evaluated on the test seeds beside Advanced-MP, and the table of ACL against Advanced-MP.

    python results/advanced_colight/seeds.py RUNS [--ship]

RUNS holds `<scenario>_seed<K>/` folders from
`python -m tsc_goda.online --scenario S --episodes 80 --until-flat 0.01 --seed 1000K --workers 2 --out RUNS/S_seedK`.
For every finished run (summary.json written), its config, summary and learning curve are copied to
results/advanced_colight/seeds/S_seedK/ and its weights evaluated on SUMO seeds 100-102 (`evaluation.json`, once);
Advanced-MP is evaluated on the same seeds (`seeds/S_advanced_max_pressure.json`, once). Writes seeds.md and
seeds.png (validation curves of every seed). --ship copies each scenario's best-by-validation weights, once all three
seeds are done, to behavior_policies/weights/ (index.json).

The difference ACL - Advanced-MP is paired on the evaluation seeds: per training seed, the mean over the three
episodes of ACL's travel time minus Advanced-MP's on the same SUMO seed; its interval is Student's t over the
training seeds (2 degrees of freedom with three), Bonferroni-corrected over the scenarios in the table.
"""

from __future__ import annotations

import argparse
import csv
import json
import re
import subprocess
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
sys.path.insert(0, str(Path(__file__).resolve().parent))  # ship_weights beside it
from ship_weights import copy_run_file  # noqa: E402

from tsc_goda.online import validations  # noqa: E402
from tsc_goda.report import t_quantile  # noqa: E402
from tsc_goda.scenarios.generator import sha256  # noqa: E402

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
OUT = HERE / "seeds"
SCENARIOS = ["jinan_1", "jinan_2", "jinan_3", "hangzhou_1", "hangzhou_2"]
TEST_SEED, EPISODES, SEEDS_PER_SCENARIO = 100, 3, 3


def evaluate(scenario: str, controller: str, params: dict, out: Path) -> None:
    """`tsc_goda.evaluate` on the test seeds into `out`, once: kept while it evaluated the same weights."""
    digest = sha256(Path(params["weights"])) if "weights" in params else None
    if out.is_file() and json.loads(out.read_text())["controller"].get("weights_sha256") == digest:
        return
    cmd = [sys.executable, "-m", "tsc_goda.evaluate", "--scenario", scenario, "--controller", controller,
           "--episodes", str(EPISODES), "--seed", str(TEST_SEED), "--workers", "1", "--quiet", "--json", str(out)]
    if params:
        cmd += ["--controller-params", json.dumps(params)]
    subprocess.run(cmd, check=True, cwd=ROOT)
    m = json.loads(out.read_text())
    if "weights" in params:  # the file by name and content, not by this machine's path
        w = Path(params["weights"])
        m["controller"]["params"] = {"weights": w.name}
        m["controller"]["weights_sha256"] = digest
        out.write_text(json.dumps(m, indent=1) + "\n")


def collect_runs(runs: Path) -> dict[str, dict[int, Path]]:
    done: dict[str, dict[int, Path]] = {}
    for run in sorted(runs.iterdir()):
        m = re.fullmatch(r"(.+)_seed(\d+)", run.name)
        if not m or not (run / "summary.json").is_file():
            continue
        s, k = m.group(1), int(m.group(2))
        dest = OUT / run.name
        dest.mkdir(parents=True, exist_ok=True)
        for f in ("config.json", "summary.json", "learning_curve.csv"):
            copy_run_file(run, f, dest)
        evaluate(s, "advanced_colight", {"weights": str(run / "advanced_colight.pt")}, dest / "evaluation.json")
        evaluate(s, "advanced_max_pressure", {}, OUT / f"{s}_advanced_max_pressure.json")
        done.setdefault(s, {})[k] = run
    return done


def episode_seeds(path: Path) -> list[int]:
    return [e["seed"] for e in json.loads(path.read_text())["episodes"]]


def episode_times(path: Path) -> np.ndarray:
    return np.array([e["average_travel_time"] for e in json.loads(path.read_text())["episodes"]])


def table(done: dict[str, dict[int, Path]]) -> str:
    scenarios = [s for s in SCENARIOS if s in done]
    level = 1 - 0.05 / max(len(scenarios), 1)
    lines = ["Average travel time (s) on SUMO seeds 100-102. Per training seed: its best validation network (greedy, "
             "seed 500), the episodes it trained and whether it stopped flat at 1 %. ACL: mean ± std over the training "
             "seeds of each seed's mean over the 3 episodes; Advanced-MP: mean ± std over the 3 episodes. "
             "ACL - AMP: per training seed, ACL's mean minus Advanced-MP's over the same 3 SUMO seeds; a t interval "
             f"over the training seeds at {100 * level:g} % (Bonferroni over {len(scenarios)} scenarios). It covers "
             "the training seed only: the SUMO seeds are fixed, and Advanced-MP, deterministic, has one value per "
             "seed.", "",
             "| scenario | training seeds | episodes (flat at 1 %) | best validation | ACL | ACL, best by validation "
             "| Advanced-MP | ACL - AMP [interval] | teleports ACL / AMP |",
             "|---|---|---|---|---|---|---|---|---|"]
    for s in scenarios:
        amp_file = OUT / f"{s}_advanced_max_pressure.json"
        amp = episode_times(amp_file)
        seeds = sorted(done[s])
        per_seed, diffs, vals, eps, tele = [], [], [], [], []
        for k in seeds:
            d = OUT / f"{s}_seed{k}"
            summ = json.loads((d / "summary.json").read_text())
            t = episode_times(d / "evaluation.json")
            if episode_seeds(d / "evaluation.json") != episode_seeds(amp_file):
                raise SystemExit(f"{d.name}: evaluated on other SUMO seeds than {amp_file.name}")
            per_seed.append(t.mean())
            diffs.append((t - amp).mean())
            vals.append(summ["best_validation_travel_time"])
            eps.append(f"{summ['episodes']} ({'yes' if summ.get('flat_over_last_quarter', {}).get('0.01') else 'no'})")
            tele.append(json.loads((d / "evaluation.json").read_text())["teleports"])
        best = int(np.argmin(vals))
        n = len(diffs)
        mean = float(np.mean(diffs))
        if n > 1:
            half = t_quantile(1 - (1 - level) / 2, n - 1) * np.std(diffs, ddof=1) / np.sqrt(n)
            ci = f"{mean:+.1f} [{mean - half:+.1f}, {mean + half:+.1f}]"
        else:
            ci = f"{mean:+.1f} (one seed)"
        sd = np.std(per_seed, ddof=1) if n > 1 else 0.0
        amp_tele = json.loads(amp_file.read_text())["teleports"]
        shown = [json.loads((OUT / f"{s}_seed{k}" / "config.json").read_text())["args"]["seed"] for k in seeds]
        lines.append(f"| {s} | {', '.join(map(str, shown))} | {', '.join(eps)} | "
                     f"{', '.join(f'{v:.1f}' for v in vals)} | {np.mean(per_seed):.1f} ± {sd:.1f} | "
                     f"{per_seed[best]:.1f} (seed {shown[best]}) | {amp.mean():.1f} ± {np.std(amp, ddof=1):.1f} | "
                     f"{ci} | {np.mean(tele):.0f} / {amp_tele:.0f} |")
    return "\n".join(lines) + "\n"


def figure(done: dict[str, dict[int, Path]]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    scenarios = [s for s in SCENARIOS if s in done]
    fig, axes = plt.subplots(1, len(scenarios), figsize=(3.3 * len(scenarios), 3.2), squeeze=False)
    for ax, s in zip(axes[0], scenarios, strict=True):
        best = []
        for d in (OUT / f"{s}_seed{k}" for k in sorted(done[s])):
            with open(d / "learning_curve.csv") as f:
                va = [(e, v) for e, v in validations(list(csv.DictReader(f))) if e > 0]  # the untrained one jams
            seed = json.loads((d / "config.json").read_text())["args"]["seed"]
            ax.plot(*zip(*va, strict=True), "o-", ms=3, lw=1, label=f"training seed {seed}")
            best.append(min(v for _, v in va))
        amp = episode_times(OUT / f"{s}_advanced_max_pressure.json").mean()
        ax.axhline(amp, color="k", ls="--", lw=0.8, label="Advanced-MP (test seeds)")
        # the levelled-off part readable: the first, jammed validations run off the top
        ax.set_ylim(min(min(best), amp) * 0.97, max(max(best), amp) * 1.3)
        ax.set_title(s)
        ax.set_xlabel("training episode")
    axes[0][0].set_ylabel("validation travel time (s, seed 500)")
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(HERE / "seeds.png", dpi=110)


def ship(done: dict[str, dict[int, Path]]) -> None:
    """Each scenario with all its training seeds done: its best-by-validation run shipped (`ship_weights.ship`)."""
    from ship_weights import ship as ship_run

    for s, runs in done.items():
        if len(runs) < SEEDS_PER_SCENARIO:
            print(f"{s}: {len(runs)} of {SEEDS_PER_SCENARIO} seeds done, not shipped")
            continue
        k, run = min(runs.items(), key=lambda kv: json.loads((kv[1] / "summary.json").read_text())
                     ["best_validation_travel_time"])
        seeds = ", ".join(str(json.loads((r / "config.json").read_text())["args"]["seed"])
                          for _, r in sorted(runs.items()))
        entry = ship_run(s, run, chosen_from=f"the best validation of training seeds {seeds}")
        print(f"{s}: shipped seed {k} ({entry['validation_travel_time']})")


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("runs", type=Path)
    p.add_argument("--ship", action="store_true")
    a = p.parse_args(argv)
    OUT.mkdir(exist_ok=True)
    done = collect_runs(a.runs.resolve())
    (HERE / "seeds.md").write_text(table(done))
    figure(done)
    if a.ship:
        ship(done)
    print((HERE / "seeds.md").read_text())


if __name__ == "__main__":
    main()
