"""`python -m tsc_goda.curve RUN`: a learner's learning curve in travel time, not training loss.

Evaluates every policy snapshot of a training run (`train --snapshot-every N` writes RUN/snapshots/) in SUMO on
`--episodes` episodes with seeds `--seed`, `--seed`+1, ... (keep them apart from the log's collection seeds) and
writes RUN/travel_time_curve.csv (step, mean and std over the episodes of both travel times, episode return) and
RUN/travel_time_curve.png. The report draws these curves where a run has them. Rerunning skips snapshots already
evaluated with the same episodes and seeds.
"""

from __future__ import annotations

import csv
import re
from pathlib import Path

import numpy as np

from tsc_goda import cli, data
from tsc_goda.errors import UsageError

COLUMNS = ("step", "episodes", "seed", "average_travel_time", "average_travel_time_std",
           "delay_inclusive_travel_time", "delay_inclusive_travel_time_std", "episode_return", "throughput")


def snapshots(run: Path) -> list[tuple[int, Path]]:
    found = []
    for p in sorted((run / "snapshots").glob("policy_step*.pt")):
        m = re.fullmatch(r"policy_step(\d+)\.pt", p.name)
        if m:
            found.append((int(m.group(1)), p))
    return found


def read_curve(run: Path) -> list[dict]:
    path = Path(run) / "travel_time_curve.csv"
    if not path.is_file():
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


def evaluate_curve(run: str | Path, episodes: int = 1, seed: int = 100, workers: int = 1,
                   quiet: bool = False) -> list[dict]:
    from tsc_goda.algos.policy import read_policy
    from tsc_goda.evaluate import POLICY_SETTINGS, evaluate

    run = Path(run)
    snaps = snapshots(run)
    if not snaps:
        raise UsageError(f"no policy snapshots in {run / 'snapshots'}: train with --snapshot-every N")
    done = {int(r["step"]): r for r in read_curve(run)
            if int(r["episodes"]) == episodes and int(r["seed"]) == seed}
    log_meta = _log_metadata(run)
    rows = []
    for step, path in snaps:
        if step in done:
            rows.append(done[step])
            continue
        payload = read_policy(path)
        env_kwargs = dict(log_meta.get("env_kwargs") or {"scenario": "jinan_1"})
        for key in POLICY_SETTINGS:  # the policy runs with the settings it was trained on
            if payload.get(key) is not None:
                env_kwargs[key] = payload[key]
        m = evaluate(env_kwargs, {"policy": str(path.resolve())}, episodes, seed, workers, quiet=True)
        att = [e["average_travel_time"] for e in m["episodes"]]
        di = [e["delay_inclusive_travel_time"] for e in m["episodes"]]
        rows.append({"step": step, "episodes": episodes, "seed": seed,
                     "average_travel_time": round(float(np.mean(att)), 3),
                     "average_travel_time_std": round(float(np.std(att, ddof=1)), 3) if len(att) > 1 else "",
                     "delay_inclusive_travel_time": round(float(np.mean(di)), 3),
                     "delay_inclusive_travel_time_std": round(float(np.std(di, ddof=1)), 3) if len(di) > 1 else "",
                     "episode_return": round(m.get("episode_return", float("nan")), 3),
                     "throughput": m["throughput"]})
        if not quiet:
            print(f"step {step}: average travel time {rows[-1]['average_travel_time']:.1f} s", flush=True)
        _write(run, rows, plot=False)  # the CSV after every snapshot: a rerun skips what is done
    _write(run, rows)
    return rows


def _log_metadata(run: Path) -> dict:
    """The metadata of the (first) log the run trained on: its env settings say where to evaluate."""
    import json

    cfg = run / "config.json"
    datasets = json.loads(cfg.read_text()).get("datasets", []) if cfg.is_file() else []
    meta_path = Path(datasets[0]).with_name("metadata.json") if datasets else None
    if meta_path is None or not meta_path.is_file():
        raise UsageError(f"cannot find the log that '{run}' trained on (config.json datasets): the curve is "
                         "evaluated on the log's scenario")
    meta = json.loads(meta_path.read_text())
    if meta.get("source", {}).get("format") == "minari" and not meta.get("env_kwargs"):
        raise UsageError(f"'{run}' trained on an imported Minari dataset without a SUMO scenario: nothing to "
                         "evaluate it on")
    return meta


def _write(run: Path, rows: list[dict], plot: bool = True) -> None:
    import io

    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=COLUMNS)
    w.writeheader()
    w.writerows(sorted(rows, key=lambda r: int(r["step"])))
    data.atomic_write_bytes(run / "travel_time_curve.csv", lambda f: f.write(buf.getvalue().encode()))
    if plot:
        plot_curves({run.name: sorted(rows, key=lambda r: int(r["step"]))}, run / "travel_time_curve.png")


def plot_curves(curves: dict[str, list[dict]], out: Path, title: str | None = None, ax=None) -> Path | None:
    """Travel time vs gradient step, one line per entry; a shaded band only where episodes give a spread."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    own = ax is None
    if own:
        fig, ax = plt.subplots(figsize=(5.5, 3.6))
    for k, (label, rows) in enumerate(curves.items()):
        x = np.array([int(r["step"]) for r in rows])
        y = np.array([float(r["average_travel_time"]) for r in rows])
        ax.plot(x, y, "o-", color=f"C{k}", label=label, ms=3)
        sd = np.array([float(r["average_travel_time_std"]) if r.get("average_travel_time_std") not in ("", None)
                       else np.nan for r in rows])
        if np.isfinite(sd).any():
            ax.fill_between(x, y - np.nan_to_num(sd), y + np.nan_to_num(sd), color=f"C{k}", alpha=0.2, lw=0)
    ax.set_xlabel("gradient step")
    ax.set_ylabel("average travel time (s)")
    ax.legend(fontsize=7)
    if title:
        ax.set_title(title)
    if own:
        fig.tight_layout()
        fig.savefig(out, dpi=110)
        plt.close(fig)
        return out
    return None


def main(argv=None) -> int:
    p = cli.parser("python -m tsc_goda.curve", __doc__.splitlines()[0])
    p.add_argument("run", help="a training run folder (with snapshots/ from train --snapshot-every N)")
    p.add_argument("--episodes", type=int, default=1, help="evaluation episodes per snapshot")
    p.add_argument("--seed", type=int, default=100, help="first evaluation seed")
    p.add_argument("--workers", type=int, default=1)
    p.add_argument("--quiet", action="store_true")
    args = p.parse_args(argv)
    if args.episodes < 1:
        raise UsageError(f"--episodes must be positive; got {args.episodes}")
    run = Path(args.run)
    if not run.is_dir():
        raise UsageError(f"training run '{run}' does not exist")
    rows = evaluate_curve(run, args.episodes, args.seed, args.workers, args.quiet)
    best = min(rows, key=lambda r: float(r["average_travel_time"]))
    print(f"wrote {run / 'travel_time_curve.csv'} ({len(rows)} snapshots; best {float(best['average_travel_time']):.1f}"
          f" s at step {best['step']})")
    return 0


if __name__ == "__main__":
    raise SystemExit(cli.run_main(main))
