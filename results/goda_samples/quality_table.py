"""The count-transform table of results/goda_samples (table.md) and its figure (quality.png), from the eight committed
`<folder>/quality.json` (and `metadata.json` for the row notes); nothing is recomputed.

Usage: python results/goda_samples/quality_table.py [--out DIR]   (default DIR: results/goda_samples)

Every cell is one `quality.json` field, with K = `goda` or `synther`: r_hat(s') = K.mean_reward (real:
real.mean_reward, top n = real.top_trajectories_mean_reward); model r = validity.mean_model_reward; mean abs(r - r_hat)
(share > 1) = validity.mean_abs_r_minus_rhat_before_projection (validity.share_off_by_more_than_one_before_projection);
needed projection = validity.needed_projection; count moved = validity.count_changed_by_more_than_half; min L2 and
dynamics error = K.before_projection.X -> K.X (real: real.heldout_min_l2, real.heldout_dynamics_error). A row's note
(count transform, SynthER's training steps, sample count) comes from its metadata.json settings.

quality.png, one row per set: (a) r_hat and the model's own r against the log's mean and its top trajectories; (b) the
share of samples the validity projection changed, and of those with a count moved by more than 0.5 vehicle; (c) min-L2
and (d) dynamics error, each before -> after the projection, against the real held-out data's. One sample set per row
(augmentation seed 0), so there are no whiskers.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = Path(__file__).resolve().parent
FOLDERS = ["goda_none", "goda_sqrt", "goda_log1p", "goda_hurdle", "goda_within", "goda_relative", "synther_matched",
           "synther_published"]
DEFAULT_TRANSFORM = "log1p"  # tsc_goda.augment's default --count-transform
GODA_SAMPLES = 20000  # the sample count every GODA set has; a set with another count says so in its note
HEADER = ["| folder | r_hat(s') | model r | mean abs(r - r_hat) (share > 1) | needed projection | count moved | "
          "min L2 | dynamics error |", "|---|---|---|---|---|---|---|---|"]


def load(folder: Path) -> tuple[dict, dict]:
    """(quality.json, metadata.json['settings']) of one sample set."""
    return (json.loads((folder / "quality.json").read_text()),
            json.loads((folder / "metadata.json").read_text())["settings"])


def kind(q: dict) -> str:
    return "synther" if "synther" in q else "goda"


def note(name: str, s: dict) -> str:
    """What the folder name does not say: the count transform (or that it is the default), SynthER's training steps,
    a sample count other than GODA's."""
    parts = []
    transform = s["count_transform"]
    if transform not in name:
        parts.append(transform)
    elif transform == DEFAULT_TRANSFORM:
        parts.append("default")
    if s["method"] == "synther":
        steps = s["profile_settings"]["steps"]
        parts.append(f"{steps // 1000} K steps" if steps % 1000 == 0 else f"{steps} steps")
    if s["samples"] != GODA_SAMPLES:
        n = s["samples"]
        parts.append(f"{n // 1000} K samples" if n % 1000 == 0 else f"{n} samples")
    return f" ({', '.join(parts)})" if parts else ""


def dyn(x: float) -> str:
    return f"{x:#.3g}"


def real_row(q: dict) -> str:
    r = q["real"]
    return (f"| real (log) | {r['mean_reward']:.2f} (top {r['top_n']} trajectories "
            f"{r['top_trajectories_mean_reward']:.2f}) | = | 0 | | | {r['heldout_min_l2']:.2f} (held-out) | "
            f"{dyn(r['heldout_dynamics_error'])} (held-out) |")


def row(name: str, q: dict, s: dict) -> str:
    k, v = q[kind(q)], q["validity"]
    bp = k["before_projection"]
    return (f"| `{name}`{note(name, s)} | {k['mean_reward']:.2f} | {v['mean_model_reward']:.2f} | "
            f"{v['mean_abs_r_minus_rhat_before_projection']:.2f} "
            f"({100 * v['share_off_by_more_than_one_before_projection']:.0f} %) | "
            f"{100 * v['needed_projection']:.1f} % | {100 * v['count_changed_by_more_than_half']:.1f} % | "
            f"{bp['min_l2']:.2f} -> {k['min_l2']:.2f} | {dyn(bp['dynamics_error'])} -> {dyn(k['dynamics_error'])} |")


def table(sets: dict[str, tuple[dict, dict]]) -> str:
    first = next(iter(sets.values()))[0]
    reals = {json.dumps(q["real"], sort_keys=True) for q, _ in sets.values()}
    if len(reals) != 1:
        raise SystemExit("the quality.json files disagree on the real log's figures: not one table")
    lines = [*HEADER, real_row(first)] + [row(n, q, s) for n, (q, s) in sets.items()]
    return "\n".join(lines) + "\n"


def dumbbell(ax, y: list[int], before: list[float], after: list[float], colours: list[str], real: float,
             fmt: str) -> None:
    """Per row an arrow from the value before the validity projection (open circle) to the written one (dot), and
    the real held-out data's value as a vertical line."""
    for v, b, a, c in zip(y, before, after, colours, strict=True):
        ax.annotate("", xy=(a, v), xytext=(b, v), arrowprops={"arrowstyle": "->", "color": c, "lw": 1.2})
        ax.plot(b, v, "o", mfc="none", mec=c, ms=6)
        ax.plot(a, v, "o", color=c, ms=6)
        ax.annotate(f"{fmt.format(b)} -> {fmt.format(a)}", (max(a, b), v), textcoords="offset points", xytext=(7, 0),
                    va="center", fontsize=7)
    ax.axvline(real, color="k", ls="--", lw=1)
    ax.plot([], [], "o", mfc="none", mec="0.3", label="as generated (before projection)")
    ax.plot([], [], "o", color="0.3", label="as written (after projection)")
    ax.plot([], [], "k--", lw=1, label=f"real held-out transitions ({fmt.format(real)})")
    lo, hi = min(*before, *after, real), max(*before, *after, real)
    ax.set_xlim(lo - 0.05 * (hi - lo), hi + 0.4 * (hi - lo))  # room for the labels on the right
    ax.set_ylim(-0.6, len(y) - 0.4)
    ax.grid(axis="x", alpha=0.3)


def below(ax) -> None:
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.2), frameon=False)


def figure(sets: dict[str, tuple[dict, dict]], path: Path) -> None:
    labels = [f"{n}\n{note(n, s).strip()}" if note(n, s) else n for n, (_, s) in sets.items()]
    real = next(iter(sets.values()))[0]["real"]
    y = list(range(len(sets)))[::-1]  # first set on top
    colours = ["tab:orange" if kind(q) == "synther" else "tab:blue" for q, _ in sets.values()]
    ks = [q[kind(q)] for q, _ in sets.values()]
    vs = [q["validity"] for q, _ in sets.values()]
    fig, axes = plt.subplots(1, 4, figsize=(17, 6), sharey=True)
    ax1, ax2, ax3, ax4 = axes

    ax1.scatter([k["mean_reward"] for k in ks], y, c=colours, s=45, zorder=3,
                label="r_hat(s'): reward recomputed from the sample's s'")
    ax1.scatter([v["mean_model_reward"] for v in vs], y, facecolors="none", edgecolors=colours, s=45, zorder=3,
                label="the model's own generated r")
    ax1.axvline(real["mean_reward"], color="k", ls="--", lw=1, label=f"real log, mean ({real['mean_reward']:.2f})")
    ax1.axvline(real["top_trajectories_mean_reward"], color="k", ls=":", lw=1,
                label=f"real log, top {real['top_n']} trajectories ({real['top_trajectories_mean_reward']:.2f})")
    ax1.set_yticks(y, labels, fontsize=8)
    ax1.set_ylim(-0.6, len(y) - 0.4)
    ax1.set_xlabel("mean reward per transition (vehicles)\n= −|Σ efficient pressure| of s'; higher = less pressure")
    ax1.set_title("(a) reward of the samples", fontsize=10)
    ax1.grid(axis="x", alpha=0.3)
    below(ax1)

    needed = [100 * v["needed_projection"] for v in vs]
    moved = [100 * v["count_changed_by_more_than_half"] for v in vs]
    h = 0.38
    ax2.barh([v + h / 2 for v in y], needed, h, color="0.7", label="needed the validity projection")
    ax2.barh([v - h / 2 for v in y], moved, h, color=colours, label="had a vehicle count moved by > 0.5 vehicle")
    for v, a, b in zip(y, needed, moved, strict=True):
        ax2.text(a + 1, v + h / 2, f"{a:.1f}", va="center", fontsize=7)
        ax2.text(b + 1, v - h / 2, f"{b:.1f}", va="center", fontsize=7)
    ax2.set_xlim(0, 112)
    ax2.set_xlabel("share of the samples (%)")
    ax2.set_title("(b) samples the projection had to correct", fontsize=10)
    ax2.grid(axis="x", alpha=0.3)
    below(ax2)

    dumbbell(ax3, y, [k["before_projection"]["min_l2"] for k in ks], [k["min_l2"] for k in ks], colours,
             real["heldout_min_l2"], "{:.2f}")
    ax3.set_xlabel("mean distance of a sample's (s, a) to the nearest\nreal (s, a) (min L2, standardised units)")
    ax3.set_title("(c) distance to the real data", fontsize=10)
    below(ax3)

    dumbbell(ax4, y, [k["before_projection"]["dynamics_error"] for k in ks], [k["dynamics_error"] for k in ks],
             colours, real["heldout_dynamics_error"], "{:#.3g}")
    ax4.set_xlabel("dynamics error: MSE of a model trained on real\n(s, a) -> (s', r) (standardised units)")
    ax4.set_title("(d) mismatch with the real traffic dynamics", fontsize=10)
    below(ax4)

    fig.suptitle("Synthetic transitions from jinan_1's fixed-time log (25,920 real transitions): GODA (blue) per count "
                 "transform and goal ranking, SynthER (orange).\nOne sample set per row (augmentation seed 0): no "
                 "whiskers. In (c) and (d) further left is closer to real data.", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", type=Path, default=HERE, help="folder for table.md and quality.png (default: %(default)s)")
    args = p.parse_args(argv)
    sets = {n: load(HERE / n) for n in FOLDERS}
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "table.md").write_text(table(sets))
    figure(sets, args.out / "quality.png")
    print(f"wrote {args.out / 'table.md'} and {args.out / 'quality.png'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
