"""Where one cell of the evidence grid spends its CPU time (cell_cost.png), from the committed
jinan_1_fixed_time/cell.json that `cell_cost.py` wrote; nothing is run or timed again.

Usage: python results/throughput/figure.py [--out DIR]   (default DIR: results/throughput)

Per kind of task (a collection, an augmentation per method and observation view, a training per learner, an
evaluation) its share of the cell's CPU seconds, which is `cell.md`'s "share of CPU" column: the task records' summed
CPU seconds over all the cell's tasks' (`busy_core_seconds`); the bar's label gives the CPU seconds and the number of
tasks. One timed run of the cell, so there are no whiskers.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = Path(__file__).resolve().parent
STAGES = ("collect", "augment", "train", "evaluate")
COLOURS = {"collect": "tab:green", "augment": "tab:orange", "train": "tab:red", "evaluate": "tab:blue"}


def figure(cell: dict, path: Path) -> None:
    rows = sorted(cell["by_kind"], key=lambda k: STAGES.index(k["stage"]))  # cell.md's order: stage, then kind
    total = cell["busy_core_seconds"]
    c = cell["cell"]
    y = list(range(len(rows)))[::-1]
    share = [100 * k["cpu_seconds"] / total for k in rows]
    fig, ax = plt.subplots(figsize=(10, 0.3 * len(rows) + 2.0))
    ax.barh(y, share, color=[COLOURS[k["stage"]] for k in rows], height=0.7)
    for v, s, k in zip(y, share, rows, strict=True):
        ax.text(s + 0.6, v, f"{s:.1f} %  ({k['cpu_seconds']:,.0f} CPU s, {k['tasks']} task{'s' * (k['tasks'] != 1)})",
                va="center", fontsize=7.5)
    ax.set_yticks(y, [k["kind"] for k in rows], fontsize=8)
    ax.set_ylim(-0.7, len(rows) - 0.3)
    ax.set_xlim(0, max(share) * 1.45)
    ax.set_xlabel("share of the cell's CPU seconds (%)")
    ax.grid(axis="x", alpha=0.3)
    stage_share = {s: 100 * sum(k["cpu_seconds"] for k in rows if k["stage"] == s) / total for s in STAGES}
    handles = [plt.Rectangle((0, 0), 1, 1, color=COLOURS[s], label=f"{s} ({stage_share[s]:.1f} %)") for s in STAGES
               if any(k["stage"] == s for k in rows)]
    ax.legend(handles=handles, title="stage (its total share)", fontsize=8, title_fontsize=8, loc="lower right")
    fig.suptitle(f"Where one grid cell's CPU time goes ({c['only'].replace(';', ', ')}): {cell['tasks']} tasks, "
                 f"{total:,.0f} CPU s in all,\n{c['wall_seconds']:,.0f} s wall with {c['workers']} workers on "
                 f"{c['cores']} cores (CPU utilisation {c['cpu_utilisation']}); one timed run, so no whiskers",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--cell", type=Path, default=HERE / "jinan_1_fixed_time" / "cell.json",
                   help="cell_cost.py's cell.json (default: %(default)s)")
    p.add_argument("--out", type=Path, default=HERE, help="folder for cell_cost.png (default: %(default)s)")
    args = p.parse_args(argv)
    cell = json.loads(args.cell.read_text())
    args.out.mkdir(parents=True, exist_ok=True)
    figure(cell, args.out / "cell_cost.png")
    print(f"wrote {args.out / 'cell_cost.png'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
