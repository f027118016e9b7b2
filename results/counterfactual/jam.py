"""Why a learner's policy jams: replay trained policies for one evaluation episode and read their phase choices, per
intersection, beside the queue they leave.

    python results/counterfactual/jam.py --where scenario=jinan_1 --where controller=fixed_time --where learner=cql \
        --set Original=RESULTS.csv:none --set SynthER=RESULTS.csv:synther \
        --set "CF filled"=RESULTS2.csv:counterfactual ... --out results/counterfactual/jam

Each --set names a grid's results.csv and the augmentation whose rows (filtered by every --where) it takes; every
row's policy (one per training seed and augmentation draw) plays the first SUMO seed it was evaluated on, and the
replay is checked against that evaluation's first episode (same travel time to 1e-6 s). Per intersection and
policy: mean queue (halting vehicles), share of decisions that switch the shown phase, longest hold of one phase
(s), shares of the max-pressure phase and of Advanced-MP's keep-or-switch rule (`results/tsc_cpu/why/analyse.py`,
ties within half a vehicle), and the phases chosen. Writes jam.json (every run) and jam.md (means over runs).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "results" / "tsc_cpu" / "why"))
sys.path.insert(0, str(Path(__file__).resolve().parent))
from analyse import describe  # noqa: E402
from fidelity import spearman  # noqa: E402

from tsc_goda import data  # noqa: E402
from tsc_goda.rollout import run_episode  # noqa: E402

TOL = 0.5


def longest_hold(actions: np.ndarray, delta: float) -> float:
    """The longest run of one phase, in seconds (decisions × delta_time)."""
    best = run = 1
    for a, b in zip(actions[:-1], actions[1:], strict=True):
        run = run + 1 if a == b else 1
        best = max(best, run)
    return float(best * delta)


def per_intersection(tr: dict, metrics: dict, meta: dict, agents: list[str], delta: float) -> dict:
    names = meta["observation_features"]
    phases = meta["action_phases"]
    cur_cols = [names.index(f"phase_{p}") for p in phases]
    out = {}
    for i, a in enumerate(agents):
        rows = tr["intersection_ids"] == i
        part = {k: tr[k][rows] for k in ("observations", "actions", "rewards")}
        d = describe(part, meta)
        cur = part["observations"][:, cur_cols].argmax(1)
        act = part["actions"]
        out[a] = {"mean_queue": round(metrics["per_intersection"][a]["mean_queue"], 3),
                  "delay": round(metrics["per_intersection"][a].get("delay", float("nan")), 3),
                  "switch_share": round(float((act != cur).mean()), 4),
                  "longest_hold_s": longest_hold(act, delta),
                  "max_pressure_share": round(d[f"max_pressure_action_tol{TOL:g}"], 4),
                  "advanced_mp_rule_share": round(d[f"advanced_mp_rule_tol{TOL:g}"], 4),
                  "phase_shares": {p: round(float((act == k).mean()), 4) for k, p in enumerate(phases)}}
    return out


def replay(row: pd.Series, meta: dict) -> dict:
    ev = json.loads(Path(row["evaluation"]).read_text())
    env, seed = ev["env"], int(ev["seed"])
    res = run_episode(env, {"policy": row["policy"]}, seed, record=True)
    m = res["metrics"]
    want = ev["episodes"][0]["average_travel_time"]
    if abs(m["average_travel_time"] - want) > 1e-6:
        raise SystemExit(f"replay of {row['policy']} on seed {seed} gave {m['average_travel_time']:.6f} s, "
                         f"its evaluation {want:.6f} s: not the evaluated episode")
    agents = list(m["per_intersection"])
    draw = None if pd.isna(row["augment_seed"]) else int(row["augment_seed"])
    return {"seed": int(row["seed"]), "augment_seed": draw,
            "sumo_seed": seed, "average_travel_time": round(m["average_travel_time"], 3),
            "teleports": int(m["teleports"]),
            "intersections": per_intersection(res["transitions"], m, meta, agents, float(env["delta_time"]))}


def _mean(rs: list, a: str, k: str) -> float:
    return float(np.mean([r["intersections"][a][k] for r in rs]))


def table(runs: dict) -> str:
    """jam.md: per set the network's figures, then per intersection its queue and its switch share."""
    agents = list(next(iter(runs.values()))[0]["intersections"])
    lines = ["Means over runs (training seeds × augmentation draws), one evaluation episode each (SUMO seed of the "
             "evaluation's first episode). Shares are of all decisions at all intersections; ties within "
             f"{TOL} vehicle count as the max-pressure phase.", "",
             "| set | runs | travel time (s) | teleports | switch share | max-pressure share | Advanced-MP rule share "
             "| longest hold (s; mean over runs, largest intersection) | the most queued intersection: mean queue |",
             "|---|---|---|---|---|---|---|---|---|"]
    for name, rs in runs.items():
        tt = [r["average_travel_time"] for r in rs]
        sd = np.std(tt, ddof=1) if len(tt) > 1 else 0.0
        net = {k: np.mean([_mean(rs, a, k) for a in agents])
               for k in ("switch_share", "max_pressure_share", "advanced_mp_rule_share")}
        hold = max(_mean(rs, a, "longest_hold_s") for a in agents)
        worst = max(agents, key=lambda a: _mean(rs, a, "mean_queue"))
        tp = np.mean([r["teleports"] for r in rs])
        lines.append(f"| {name} | {len(rs)} | {np.mean(tt):.1f} ± {sd:.1f} | {tp:.0f} | {net['switch_share']:.2f} | "
                     f"{net['max_pressure_share']:.2f} | {net['advanced_mp_rule_share']:.2f} | {hold:.0f} | "
                     f"{worst}: {_mean(rs, worst, 'mean_queue'):.1f} |")
    tt, net = [], {k: [] for k in ("switch_share", "max_pressure_share", "longest_hold_s")}
    for rs in runs.values():
        for r in rs:
            tt.append(r["average_travel_time"])
            for k, v in net.items():
                per = [i[k] for i in r["intersections"].values()]
                v.append(max(per) if k == "longest_hold_s" else np.mean(per))
    rho = {k: spearman(tt, v) for k, v in net.items()}
    lines += ["", f"Across all {len(tt)} policies, Spearman's correlation of travel time with the network's switch "
              f"share {rho['switch_share']:+.2f}, its max-pressure share {rho['max_pressure_share']:+.2f}, and the "
              f"longest hold at any intersection {rho['longest_hold_s']:+.2f}."]
    for key, title, fmt in (("mean_queue", "Mean queue (halting vehicles) per intersection", "{:.1f}"),
                            ("switch_share", "Share of decisions that switch the shown phase", "{:.2f}"),
                            ("longest_hold_s", "Longest hold of one phase (s)", "{:.0f}")):
        lines += ["", f"{title}:", "", "| intersection | " + " | ".join(runs) + " |", "|---|" + "---|" * len(runs)]
        for a in agents:
            lines.append(f"| {a} | " + " | ".join(fmt.format(_mean(rs, a, key)) for rs in runs.values()) + " |")
    last = list(runs.values())[-1]
    worst = max(agents, key=lambda a: _mean(last, a, "mean_queue"))
    phases = [p for p in last[0]["intersections"][worst]["phase_shares"]
              if max(np.mean([r["intersections"][worst]["phase_shares"][p] for r in rs]) for rs in runs.values())
              >= 0.005]
    lines += ["", f"Phases chosen at {worst} (the last set's most queued intersection), share of its decisions:", "",
              "| set | " + " | ".join(phases) + " |", "|---|" + "---|" * len(phases)]
    for name, rs in runs.items():
        lines.append(f"| {name} | " + " | ".join(
            f"{np.mean([r['intersections'][worst]['phase_shares'][p] for r in rs]):.2f}" for p in phases) + " |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--set", action="append", default=[], metavar="NAME=RESULTS_CSV:AUGMENTATION")
    p.add_argument("--where", action="append", default=[], metavar="COLUMN=VALUE")
    p.add_argument("--out", type=Path, required=True)
    p.add_argument("--redraw", action="store_true", help="rewrite jam.md from --out's jam.json (no SUMO)")
    a = p.parse_args(argv)
    if a.redraw:
        (a.out / "jam.md").write_text(table(json.loads((a.out / "jam.json").read_text())["runs"]))
        print((a.out / "jam.md").read_text())
        return
    runs, sources = {}, {}
    for spec in a.set:
        name, rest = spec.split("=", 1)
        csv, aug = rest.rsplit(":", 1)
        df = pd.read_csv(csv)
        df = df[df.augmentation == aug]
        for w in a.where:
            k, v = w.split("=", 1)
            df = df[df[k].astype(str) == v]
        if df.empty:
            raise SystemExit(f"--set {name}: no rows of {csv} with augmentation {aug} and {a.where}")
        _, meta = data.load(df["dataset"].iloc[0])
        runs[name] = []
        for _, row in df.iterrows():
            runs[name].append(replay(row, meta))
            r = runs[name][-1]
            print(f"{name} seed {r['seed']} draw {r['augment_seed']}: {r['average_travel_time']} s", flush=True)
        sources[name] = {"results": Path(csv).name, "augmentation": aug,
                         "policy_sha256": [json.loads(Path(e).read_text()).get("policy_sha256")
                                           for e in df["evaluation"]]}
    a.out.mkdir(parents=True, exist_ok=True)
    (a.out / "jam.json").write_text(json.dumps({"where": a.where, "sources": sources, "runs": runs}, indent=1) + "\n")
    (a.out / "jam.md").write_text(table(runs))
    print((a.out / "jam.md").read_text())


if __name__ == "__main__":
    main()
