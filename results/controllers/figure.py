"""Travel time of each behaviour controller on each embedded scenario (controllers.png), from the committed
`raw/<scenario>__<controller>.json` that `evaluate_controllers.sh` wrote; nothing is simulated.

Usage: python results/controllers/figure.py [--out DIR]   (default DIR: results/controllers)

One panel per scenario, its own travel-time axis. Per controller: the average travel time (filled) and the
delay-inclusive travel time (open, which also counts the vehicles kept out of the network), each the mean over the
evaluation episodes with a ± 1 std (ddof 1) whisker, as `table.md`; the single episodes are the small grey dots.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = Path(__file__).resolve().parent
SCENARIOS = ["jinan_1", "jinan_2", "jinan_3", "hangzhou_1", "hangzhou_2"]
CONTROLLERS = ["fixed_time", "webster", "max_pressure", "efficient_max_pressure", "advanced_max_pressure",
               "advanced_colight"]
LABELS = {"fixed_time": "fixed time", "webster": "Webster", "max_pressure": "max pressure",
          "efficient_max_pressure": "efficient MP", "advanced_max_pressure": "Advanced-MP",
          "advanced_colight": "Advanced-CoLight"}
METRICS = (("average_travel_time", "average travel time", "o", True),
           ("delay_inclusive_travel_time", "delay-inclusive travel time", "s", False))


def episodes(path: Path) -> list[dict]:
    m = json.loads(path.read_text())
    return m.get("episodes") or [m]


def load(raw: Path) -> dict[tuple[str, str], list[dict]]:
    """(scenario, controller) -> its evaluation episodes, for every file that exists."""
    return {(s, c): episodes(raw / f"{s}__{c}.json") for s in SCENARIOS for c in CONTROLLERS
            if (raw / f"{s}__{c}.json").exists()}


def figure(cells: dict[tuple[str, str], list[dict]], path: Path) -> None:
    scenarios = [s for s in SCENARIOS if any((s, c) in cells for c in CONTROLLERS)]
    controllers = [c for c in CONTROLLERS if any((s, c) in cells for s in SCENARIOS)]
    n_eps = sorted({len(e) for e in cells.values()})
    seeds = sorted({e.get("seed") for eps in cells.values() for e in eps if e.get("seed") is not None})
    colours = plt.get_cmap("tab10").colors
    fig, axes = plt.subplots(1, len(scenarios), figsize=(3.3 * len(scenarios), 4.6), squeeze=False)
    for ax, s in zip(axes[0], scenarios, strict=True):
        values = []
        for i, c in enumerate(controllers):
            if (s, c) not in cells:
                continue
            for j, (key, _, marker, filled) in enumerate(METRICS):
                x = i + (j - 0.5) * 0.3
                v = np.array([e[key] for e in cells[(s, c)]])
                values += list(v)
                sd = v.std(ddof=1) if len(v) > 1 else 0.0
                ax.errorbar(x, v.mean(), yerr=sd, fmt=marker, color=colours[i], mfc=colours[i] if filled else "white",
                            ms=6, capsize=3, zorder=3)
                ax.plot([x] * len(v), v, ".", color="0.45", ms=3, zorder=4)
            backlog = np.mean([e["insertion_backlog"] for e in cells[(s, c)]])
            if backlog >= 10:
                ax.annotate(f"{backlog:.0f} not\ninserted", (i + 0.15, max(e["delay_inclusive_travel_time"]
                                                                         for e in cells[(s, c)])),
                            textcoords="offset points", xytext=(0, 6), ha="center", fontsize=6.5, color="0.25")
        lo, hi = min(values), max(values)
        ax.set_ylim(lo - 0.06 * (hi - lo), hi + 0.16 * (hi - lo))
        ax.set_xticks(range(len(controllers)), [LABELS[c] for c in controllers], rotation=40, ha="right", fontsize=8)
        ax.set_xlim(-0.6, len(controllers) - 0.4)
        ax.set_title(s)
        ax.grid(axis="y", alpha=0.3)
    axes[0][0].set_ylabel("travel time per vehicle (s)")
    handles = [plt.Line2D([], [], marker=m, color="0.2", mfc="0.2" if f else "white", ls="", label=lab)
               for _, lab, m, f in METRICS]
    handles.append(plt.Line2D([], [], marker=".", color="0.45", ls="", label="one evaluation episode"))
    fig.legend(handles=handles, loc="lower center", ncol=3, fontsize=8, frameon=False)
    eps = "/".join(map(str, n_eps))
    fig.suptitle(f"Behaviour controllers per scenario: mean over {eps} evaluation episodes (SUMO seeds "
                 f"{', '.join(map(str, seeds))}), whiskers ± 1 std over the episodes; each panel has its own y axis.\n"
                 "\"N not inserted\": vehicles still waiting to enter the network at the end (mean insertion backlog, "
                 "shown where ≥ 10); the delay-inclusive time counts their wait",
                 fontsize=10)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--raw", type=Path, default=HERE / "raw", help="folder of the JSON files (default: %(default)s)")
    p.add_argument("--out", type=Path, default=HERE, help="folder for controllers.png (default: %(default)s)")
    args = p.parse_args(argv)
    cells = load(args.raw)
    if not cells:
        raise SystemExit(f"{args.raw}: no <scenario>__<controller>.json")
    args.out.mkdir(parents=True, exist_ok=True)
    figure(cells, args.out / "controllers.png")
    print(f"wrote {args.out / 'controllers.png'} ({len(cells)} cells)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
