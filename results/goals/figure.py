"""CQL travel time per training set of the goal-ranking study (goals.png), from the committed summary.json that
`goal_ranking_table.py` wrote; nothing is trained or simulated.

Usage: python results/goals/figure.py [--out DIR]   (default DIR: results/goals)

(a) Per training set (the log alone, or the log + one synthetic set) each training seed's policy as a point (its mean
travel time over SUMO evaluation seeds 100-102) and the mean over the seeds as a bar; (b) each augmentation's
difference against SynthER (matched) and against the log alone, mean with its 95 % bootstrap interval as whiskers
(summary.json's `vs_synther`, `vs_original`: mean, low, high; seeds resampled as independent).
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
NAMES = {"original": "log alone", "synther_matched": "+ SynthER\n(matched)", "goda_sqrt": "+ GODA global\n(paper)",
         "goda_within": "+ GODA within", "goda_relative": "+ GODA relative"}
MARKERS = ["o", "s", "^", "D", "v"]


def travel_times(summary: dict) -> dict[str, list[float]]:
    return {k: (v if k == "original" else v["travel_times"]) for k, v in summary.items() if k in NAMES}


def figure(summary: dict, path: Path) -> None:
    tts = travel_times(summary)
    names = [k for k in NAMES if k in tts]
    n_seeds = sorted({len(v) for v in tts.values()})
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 4.8), gridspec_kw={"width_ratios": [1.25, 1]})
    colours = plt.get_cmap("tab10").colors
    for i, k in enumerate(names):
        v = np.array(tts[k])
        ax1.hlines(v.mean(), i - 0.3, i + 0.3, color=colours[i], lw=2.5, zorder=2)
        ax1.annotate(f"{v.mean():.1f}", (i + 0.3, v.mean()), textcoords="offset points", xytext=(3, 0), va="center",
                     fontsize=8, color=colours[i])
        for seed, x in enumerate(v):
            ax1.plot(i + (seed - 1) * 0.1, x, MARKERS[seed % len(MARKERS)], color=colours[i], mfc="white", ms=7,
                     zorder=3)
    worst = max(((k, seed, x) for k in names for seed, x in enumerate(tts[k])), key=lambda t: t[2])
    ax1.annotate(f"seed {worst[1]}: {worst[2]:.1f} s", (names.index(worst[0]) + (worst[1] - 1) * 0.1, worst[2]),
                 textcoords="offset points", xytext=(8, -3), fontsize=8)
    all_v = np.concatenate([tts[k] for k in names])
    lo, hi = all_v.min(), all_v.max()
    ax1.set_ylim(lo - 0.08 * (hi - lo), hi + 0.08 * (hi - lo))
    ax1.set_xticks(range(len(names)), [NAMES[k] for k in names], fontsize=8)
    ax1.set_xlim(-0.5, len(names) - 0.3)
    ax1.set_ylabel("average travel time of the CQL policy (s)")
    ax1.set_title("(a) CQL on jinan_1's fixed-time log, with and without synthetic data", fontsize=10)
    ax1.grid(axis="y", alpha=0.3)
    seeds = max(n_seeds)
    handles = [plt.Line2D([], [], marker=MARKERS[s % len(MARKERS)], color="0.3", mfc="white", ls="",
                          label=f"training seed {s}") for s in range(seeds)]
    handles.append(plt.Line2D([], [], color="0.3", lw=2.5, label=f"mean over the {seeds} seeds"))
    ax1.legend(handles=handles, fontsize=8, loc="upper right")

    augs = [k for k in names if k != "original"]
    labelled: set[str] = set()
    for j, (key, label, colour) in enumerate((("vs_synther", "GODA − SynthER", "tab:blue"),
                                              ("vs_original", "augmented − log alone", "0.5"))):
        for i, k in enumerate(augs):
            d = summary[k].get(key)
            if not d:
                continue
            y = i + (j - 0.5) * 0.3
            ax2.errorbar(d[0], y, xerr=[[d[0] - d[1]], [d[2] - d[0]]], fmt="o", color=colour, capsize=3,
                         label=None if key in labelled else label)
            labelled.add(key)
            ax2.annotate(f"{d[0]:+.1f} [{d[1]:+.1f}, {d[2]:+.1f}]", (0.99, y), xycoords=("axes fraction", "data"),
                         ha="right", va="center", fontsize=7, color=colour)
    ax2.axvline(0, color="k", lw=0.8)
    ax2.set_yticks(range(len(augs)), [NAMES[k].replace("\n", " ") for k in augs], fontsize=8)
    ax2.invert_yaxis()
    ax2.set_xlim(right=ax2.get_xlim()[1] + 0.6 * (ax2.get_xlim()[1] - ax2.get_xlim()[0]))  # room for the labels
    ax2.set_xlabel("difference in mean travel time (s); negative = shorter")
    ax2.set_title("(b) differences, whiskers: 95 % bootstrap interval", fontsize=10)
    ax2.grid(axis="x", alpha=0.3)
    ax2.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=2, frameon=False)
    fig.suptitle(f"Goal rankings: {'/'.join(map(str, n_seeds))} training seeds per training set, each policy's "
                 "travel time the mean over SUMO evaluation seeds 100-102", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--summary", type=Path, default=HERE / "summary.json", help="default: %(default)s")
    p.add_argument("--out", type=Path, default=HERE, help="folder for goals.png (default: %(default)s)")
    args = p.parse_args(argv)
    summary = json.loads(args.summary.read_text())
    args.out.mkdir(parents=True, exist_ok=True)
    figure(summary, args.out / "goals.png")
    print(f"wrote {args.out / 'goals.png'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
