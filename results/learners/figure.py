"""Travel time before and after each learner change (learners.png), from the committed summary.json that
`learner_changes_table.py` wrote; nothing is trained or simulated.

Usage: python results/learners/figure.py [--out DIR]   (default DIR: results/learners)

One panel per learner, its own travel-time axis: each training seed's policy as a point (its mean travel time over
SUMO evaluation seeds 100-102) and the mean over the seeds as a bar, before and after the change; the panel's title
gives after - before with its 95 % bootstrap interval (summary.json's `diff_ci`: mean, low, high).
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
MARKERS = ["o", "s", "^", "D", "v"]
COLOURS = {"before": "0.45", "after": "tab:blue"}
STEPS = 5000  # the study's training budget (README Setup); summary.json does not record it


def parts(what: str) -> tuple[str, str, str]:
    """'Learner: before -> after' -> (learner, before, after)."""
    learner, change = what.split(": ", 1)
    before, after = change.split(" -> ", 1)
    return learner, before.replace("gamma", "γ"), after.replace("gamma", "γ").replace(" x ", " × ")


def lines(setting: str) -> str:
    """One setting a line: 'a, b, c' -> 'a,\\nb,\\nc'."""
    return ",\n".join(setting.split(", "))


def figure(summary: dict, path: Path) -> None:
    fig, axes = plt.subplots(1, len(summary), figsize=(5.2 * len(summary), 4.8), squeeze=False)
    n_seeds = sorted({len(v[side]) for v in summary.values() for side in ("before", "after")})
    for ax, rec in zip(axes[0], summary.values(), strict=True):
        learner, before, after = parts(rec["what"])
        values = []
        for i, side in enumerate(("before", "after")):
            v = np.array(rec[side])
            values += list(v)
            c = COLOURS[side]
            ax.hlines(v.mean(), i - 0.25, i + 0.25, color=c, lw=2.5, zorder=2)
            ax.annotate(f"{v.mean():.1f}", (i + 0.25, v.mean()), textcoords="offset points", xytext=(3, 0),
                        va="center", fontsize=8, color=c)
            for seed, x in enumerate(v):
                ax.plot(i + (seed - 1) * 0.1, x, MARKERS[seed % len(MARKERS)], color=c, mfc="white", ms=7, zorder=3)
        lo, hi = min(values), max(values)
        ax.set_ylim(lo - 0.1 * (hi - lo), hi + 0.1 * (hi - lo))
        ax.set_xlim(-0.5, 1.6)
        ax.set_xticks([0, 1], [f"before:\n{lines(before)}", f"after:\n{lines(after)}"], fontsize=8)
        d = rec["diff_ci"]
        ax.set_title(f"{learner}: after − before {d[0]:+.1f} s\n95 % bootstrap interval [{d[1]:+.1f}, {d[2]:+.1f}]",
                     fontsize=10)
        ax.grid(axis="y", alpha=0.3)
    axes[0][0].set_ylabel("average travel time of the policy (s)")
    seeds = max(n_seeds)
    handles = [plt.Line2D([], [], marker=MARKERS[s % len(MARKERS)], color="0.3", mfc="white", ls="",
                          label=f"training seed {s}") for s in range(seeds)]
    handles.append(plt.Line2D([], [], color="0.3", lw=2.5, label=f"mean over the {seeds} seeds"))
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=8, frameon=False)
    fig.suptitle(f"Learner changes on jinan_1's fixed-time log, {STEPS:,} training steps: "
                 f"{'/'.join(map(str, n_seeds))} training seeds per side,\neach point a policy's mean travel time "
                 "over SUMO evaluation seeds 100-102; each panel has its own y axis", fontsize=10)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--summary", type=Path, default=HERE / "summary.json", help="default: %(default)s")
    p.add_argument("--out", type=Path, default=HERE, help="folder for learners.png (default: %(default)s)")
    args = p.parse_args(argv)
    summary = json.loads(args.summary.read_text())
    args.out.mkdir(parents=True, exist_ok=True)
    figure(summary, args.out / "learners.png")
    print(f"wrote {args.out / 'learners.png'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
