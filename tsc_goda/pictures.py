"""`python -m tsc_goda.pictures GRID --scenario S --log C --learner L --out DIR`: pictures a traffic engineer reads.

For one cell of an experiment grid (a scenario, a behaviour log, a learner) it evaluates the log's own controller
and each training set's policies (every training seed) on the grid's evaluation seeds, with the per-intersection
delay and the network's state over simulated time that evaluations now record, and draws:

- `delay_map_<cell>.png`: the network (its roads in grey), each signalised intersection a dot at its position with
  its TLS id, coloured by the **mean delay per vehicle** on its incoming roads (s/veh: the time beyond free flow,
  `tsc_goda.env.metrics`): the best training set's policies (left), their difference from the log's controller or
  from `--versus` (middle) and the std of that difference over the policies (every training seed and draw; right);
- `network_over_time_<cell>.png`: vehicles halting in the network and vehicles arrived so far against the time of
  day, for the log's controller and every training set (mean over the training seeds' evaluations, band: the range
  over them).

Evaluations are kept in DIR/evaluations/ (one JSON per policy, named by its sha256) and reused.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import subprocess
import sys
from pathlib import Path

import numpy as np

from tsc_goda import cli
from tsc_goda.errors import UsageError

SET_LABELS = {"none": "Original", "synther": "SynthER", "goda": "GODA", "goda_paper": "GODA-paper",
              "synther_paper": "SynthER-paper", "counterfactual": "Counterfactual"}


def evaluation_path(job: dict, folder: Path, episodes: int, seed: int) -> Path:
    """Where `_evaluate` keeps a job's evaluation: keyed by the policy file's content (or the controller's name), the
    scenario, the episodes and the seed."""
    what = Path(job["policy"]).read_bytes() if "policy" in job else job["controller"].encode()
    key = hashlib.sha256(what + json.dumps([job["scenario"], episodes, seed]).encode()).hexdigest()[:16]
    return folder / f"{key}.json"


def _evaluate(job: dict, folder: Path, episodes: int, seed: int) -> dict:
    """One policy's or controller's evaluation with per-intersection delay and series, reused when there."""
    path = evaluation_path(job, folder, episodes, seed)
    if path.is_file():
        data = json.loads(path.read_text())
        if "series" in data and has_delay(data):
            return data
    cmd = [sys.executable, "-m", "tsc_goda.evaluate", "--episodes", str(episodes), "--seed", str(seed), "--quiet",
           "--json", str(path)]
    from tsc_goda.experiment import scenario_args

    cmd += (["--policy", job["policy"]] if "policy" in job else ["--controller", job["controller"]])
    cmd += scenario_args(job["scenario"])
    res = subprocess.run(cmd, capture_output=True, text=True)
    if res.returncode:
        raise UsageError(f"evaluating {job} failed: {(res.stderr.strip().splitlines() or ['?'])[-1]}")
    return json.loads(path.read_text())


def _per_tls(metrics: dict, field: str) -> dict[str, float]:
    return {t: float(v[field]) for t, v in metrics["per_intersection"].items() if field in v}


def has_delay(metrics: dict) -> bool:
    """Whether an evaluation holds each intersection's delay (those written before it was recorded hold queues)."""
    per = metrics.get("per_intersection") or {}
    return bool(per) and all("delay" in v for v in per.values())


def common_tls(runs: list[dict]) -> list[str]:
    """The TLSs every evaluation in `runs` has, in the first one's order."""
    return [t for t in runs[0]["per_intersection"] if all(t in m["per_intersection"] for m in runs[1:])]


def mean_delay(runs: list[dict]) -> dict:
    """The evaluations' mean delay per intersection, as an evaluation's `per_intersection`, over the TLSs every run
    has; a run's NaN (no vehicle drove to that TLS) is left out of its mean."""
    tls = common_tls(runs)
    return {"per_intersection": {t: {"delay": float(np.nanmean([m["per_intersection"][t]["delay"] for m in runs]))}
                                 for t in tls}}


def _clock(ax, span: float) -> None:
    """Ticks of an axis in simulated seconds as the time of day, HH:MM, on whole 10-minute marks (or hours)."""
    from matplotlib.ticker import FuncFormatter, MultipleLocator

    ax.xaxis.set_major_locator(MultipleLocator(600 if span <= 3 * 3600 else 3600))
    ax.xaxis.set_major_formatter(FuncFormatter(lambda x, _: f"{int(x // 3600) % 24:02d}:{int(x % 3600 // 60):02d}"))


def plot_delay_map(net_file, policy_runs: list[dict], reference: dict, title: str, versus_label: str,
                   out: Path) -> Path:
    """Three panels: the policies' mean delay per vehicle per intersection, its difference from `reference`'s,
    and the std of that difference over the policies (every training seed and augmentation draw)."""
    from tsc_goda.netmap import common_prefix, draw
    from tsc_goda.report import _plt

    plt = _plt()
    tls = common_tls([reference, *policy_runs])
    ref = _per_tls(reference, "delay")
    runs = np.array([[_per_tls(m, "delay")[t] for t in tls] for m in policy_runs])
    diff = runs - np.array([ref[t] for t in tls])
    sd = diff.std(0, ddof=1) if len(runs) > 1 else np.full(len(tls), np.nan)
    fig, axes = plt.subplots(1, 3, figsize=(17, 5.6))
    draw(axes[0], net_file, dict(zip(tls, runs.mean(0), strict=True)), "mean delay per vehicle (s/veh)",
         show_ids=True)
    draw(axes[1], net_file, dict(zip(tls, diff.mean(0), strict=True)),
         f"difference from {versus_label} (s/veh; blue: less delay)", diverging=True, show_ids=True)
    draw(axes[2], net_file, dict(zip(tls, sd, strict=True)),
         f"std of the difference over the {len(runs)} policies (s/veh)", cmap="Greys", show_ids=True)
    prefix = common_prefix(tls)
    # the cell's long title above the panels, so a wide network's first panel does not cut it
    fig.suptitle(f"{title}: {len(runs)} policies (every training seed and augmentation draw)"
                 + (f"; TLS ids {prefix}<label>" if prefix else ""), fontsize=10)
    axes[0].set_title("mean delay per vehicle, the policies' mean", fontsize=9)
    axes[1].set_title(f"minus {versus_label}", fontsize=9)
    axes[2].set_title("spread of the difference over the policies", fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def plot_over_time(curves: dict[str, list[dict]], title: str, out: Path) -> Path:
    """Halting vehicles and cumulative arrivals against the time of day: per label, the mean over its evaluations
    (each already a mean over episodes), band: their range."""
    from tsc_goda.report import _plt

    plt = _plt()
    fig, axes = plt.subplots(1, 2, figsize=(13, 4.4))
    span = 0.0
    for label, runs in curves.items():
        t = np.asarray(runs[0]["series"]["time"])
        span = max(span, float(t[-1] - t[0]) if len(t) else 0.0)
        for ax, key in zip(axes, ("queue", "arrived"), strict=True):
            y = np.array([r["series"][key] for r in runs])
            line, = ax.plot(t, y.mean(0), label=f"{label} (n={len(runs)})", linewidth=1.4)
            if len(runs) > 1:
                ax.fill_between(t, y.min(0), y.max(0), color=line.get_color(), alpha=0.18, linewidth=0)
    axes[0].set_ylabel("vehicles halting on incoming roads")
    axes[1].set_ylabel("vehicles arrived so far")
    for ax in axes:
        ax.set_xlabel("simulated time of day (HH:MM)")
        ax.grid(alpha=0.3)
        _clock(ax, span)
    axes[0].legend(fontsize=8)
    fig.suptitle(f"{title}: mean over the evaluations (each over the evaluation episodes), band: their range",
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def build_parser() -> argparse.ArgumentParser:
    p = cli.parser("python -m tsc_goda.pictures", __doc__.splitlines()[0])
    p.add_argument("grid", help="experiment folder (its results.csv and cache)")
    p.add_argument("--scenario", required=True)
    p.add_argument("--log", required=True, help="the behaviour log's controller (the grid's `controller` column)")
    p.add_argument("--learner", required=True)
    p.add_argument("--sets", default=None, help="comma-separated training sets (default: every one the cell has)")
    p.add_argument("--versus", default=None, help="the difference map's baseline: a training set (default: the "
                   "log's own controller)")
    p.add_argument("--episodes", type=int, default=3)
    p.add_argument("--seed", type=int, default=100, help="first evaluation SUMO seed (the grids' 100)")
    p.add_argument("--out", required=True)
    return p


def main(argv=None) -> int:
    import pandas as pd

    args = build_parser().parse_args(argv)
    grid = Path(args.grid)
    csv_path = grid / "results.csv" if grid.is_dir() else grid
    if not csv_path.is_file():
        raise UsageError(f"no results.csv in '{args.grid}'")
    df = pd.read_csv(csv_path)
    cell = df[(df["scenario"] == args.scenario) & (df["controller"] == args.log) & (df["learner"] == args.learner)]
    if cell.empty:
        raise UsageError(f"no rows for {args.scenario} / {args.log} / {args.learner} in {csv_path}")
    sets = args.sets.split(",") if args.sets else list(dict.fromkeys(cell["augmentation"]))
    out = Path(args.out)
    folder = out / "evaluations"
    folder.mkdir(parents=True, exist_ok=True)
    ref = _evaluate({"controller": args.log, "scenario": args.scenario}, folder, args.episodes, args.seed)
    runs = {}
    for s in sets:
        policies = [p for p in cell[cell["augmentation"] == s]["policy"] if isinstance(p, str) and Path(p).is_file()]
        if not policies:
            raise UsageError(f"no policy files for the training set '{s}' in {csv_path} (the grid's cache is gone?)")
        runs[s] = [_evaluate({"policy": p, "scenario": args.scenario}, folder, args.episodes, args.seed)
                   for p in policies]
    mean_att = {s: np.mean([r["average_travel_time"] for r in rs]) for s, rs in runs.items()}
    best = min(mean_att, key=mean_att.get)
    versus = ref if args.versus is None else None
    versus_label = f"the log's controller ({args.log})"
    tag = f"{args.scenario}_{args.log}_{args.learner}"
    from tsc_goda.scenarios import resolve

    net = (resolve(sumocfg=args.scenario) if args.scenario.endswith(".sumocfg") else resolve(args.scenario)).net_file
    if args.versus is not None:  # the mean over the baseline set's policies, per intersection
        base = runs[args.versus]
        versus = mean_delay(base)
        versus_label = SET_LABELS.get(args.versus, args.versus)
    paths = [plot_delay_map(net, runs[best], versus, f"{args.scenario}, {args.log} log, {args.learner} on "
                            f"{SET_LABELS.get(best, best)} (the fastest set)", versus_label,
                            out / f"delay_map_{tag}.png"),
             plot_over_time({f"{args.log} (the log's controller)": [ref],
                             **{SET_LABELS.get(s, s): rs for s, rs in runs.items()}},
                            f"{args.scenario}, {args.log} log, {args.learner}", out / f"network_over_time_{tag}.png")]
    summary = {"reference": {"controller": args.log, "average_travel_time": ref["average_travel_time"]},
               "sets": {s: {"policies": len(rs), "average_travel_time": float(mean_att[s]),
                            "delay_per_intersection": {t: (None if np.isnan(v["delay"]) else v["delay"])
                                                       for t, v in mean_delay(rs)["per_intersection"].items()}}
                        for s, rs in runs.items()},
               "best": best, "episodes": args.episodes, "seed": args.seed, "figures": [p.name for p in paths]}
    (out / f"pictures_{tag}.json").write_text(json.dumps(summary, indent=1) + "\n")
    for p in paths:
        print(f"wrote {p}")
    return 0


if __name__ == "__main__":
    raise SystemExit(cli.run_main(main))
