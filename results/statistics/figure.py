"""Interval coverage with few seeds, and the seeds each grid cell needs (coverage.png), parsed from the committed
coverage.md and seeds_needed.md tables; nothing is simulated again.

Usage: python results/statistics/figure.py [--out DIR]   (default DIR: results/statistics)

(a) The share of simulated null comparisons whose 95 % interval holds 0, per interval and design (cells pooled x
seeds a side); whiskers: 95 % binomial interval of that share over coverage.md's number of simulations (normal
approximation). (b) Per whole-log cell of results/tsc_cpu, the seeds a side that bring Welch's interval to 1 % and 3 %
of the cell's mean travel time, against its seed-to-seed spread (pooled seed std / mean travel time); "> 200" cells
are drawn at 200 with an upward triangle. The std in seeds_needed.md is rounded to 0.1 s, so the smallest spreads
are coarse.
"""

from __future__ import annotations

import argparse
import math
import re
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import FixedLocator, FuncFormatter, NullFormatter  # noqa: E402

HERE = Path(__file__).resolve().parent
LOGS = ["fixed_time", "max_pressure", "advanced_max_pressure", "advanced_colight"]
COLOURS = {"fixed_time": "tab:red", "max_pressure": "tab:green", "advanced_max_pressure": "tab:purple",
           "advanced_colight": "tab:brown"}
GRID_SEEDS = 3  # seeds per training set in results/tsc_cpu
CAP = 200  # seeds_needed.py searches n up to 200


def md_table(text: str) -> list[dict[str, str]]:
    """The first markdown table of `text` as rows of {header: cell}."""
    lines = [ln.strip() for ln in text.splitlines() if ln.strip().startswith("|")]
    if len(lines) < 3:
        raise SystemExit("no markdown table found")
    cells = [[c.strip() for c in ln.strip("|").split("|")] for ln in lines]
    header, body = cells[0], [r for r in cells[1:] if not all(set(c) <= set("-: ") for c in r)]
    return [dict(zip(header, r, strict=True)) for r in body]


def seeds(cell: str) -> tuple[int, bool]:
    """'57' -> (57, False); '> 200' -> (200, True)."""
    m = re.fullmatch(r"(>\s*)?(\d+)", cell)
    if not m:
        raise SystemExit(f"not a seed count: {cell!r}")
    return int(m.group(2)), bool(m.group(1))


def coverage_panel(ax, text: str) -> None:
    rows = md_table(text)
    sims = int(re.search(r"share of (\d+) simulated", text).group(1))
    cols = [c for c in rows[0] if c not in ("cells pooled", "seeds a side")]
    labels = [f"{r['cells pooled']} cell{'s' if r['cells pooled'] != '1' else ''},\n{r['seeds a side']} seeds a side"
              for r in rows]
    for j, (col, colour, marker) in enumerate(zip(cols, ("tab:orange", "tab:blue"), ("o", "s"), strict=False)):
        p = [float(r[col]) for r in rows]
        half = [1.96 * math.sqrt(v * (1 - v) / sims) for v in p]
        x = [i + (j - 0.5) * 0.25 for i in range(len(rows))]
        ax.errorbar(x, p, yerr=half, fmt=marker, color=colour, capsize=3, label=col)
        for xi, v in zip(x, p, strict=True):
            ax.annotate(f"{v:.3f}", (xi, v), textcoords="offset points", xytext=(6, 0), va="center", fontsize=7,
                        color=colour)
    ax.axhline(0.95, color="k", ls="--", lw=1, label="nominal 0.95")
    ax.set_xticks(range(len(rows)), labels, fontsize=8)
    ax.set_xlim(-0.5, len(rows) - 0.3)
    ax.set_ylabel("share of null comparisons whose interval holds 0")
    lo = min(float(r[c]) for r in rows for c in cols)
    ax.set_ylim(lo - 0.04, 1.0)
    ax.set_title(f"(a) coverage of the report's 95 % intervals ({sims} simulations a design;\n"
                 "whiskers: 95 % binomial interval of the simulated share)", fontsize=10)
    ax.legend(fontsize=8, loc="lower right")
    ax.grid(axis="y", alpha=0.3)


def seeds_panel(ax, text: str) -> None:
    rows = md_table(text)
    for log in [g for g in LOGS if any(r["log"] == g for r in rows)]:
        sub = [r for r in rows if r["log"] == log]
        cv = [100 * float(r["pooled seed std (s)"]) / float(r["mean (s)"]) for r in sub]
        for col, filled in (("seeds for 1 %", True), ("seeds for 3 %", False)):
            for x, r in zip(cv, sub, strict=True):
                n, capped = seeds(r[col])
                ax.plot(x, n, "^" if capped else "o", color=COLOURS[log], mfc=COLOURS[log] if filled else "white",
                        ms=6 if capped else 5, alpha=0.85)
        ax.plot([], [], "o", color=COLOURS[log], label=f"{log} log ({len(sub)} cells)")
    ax.plot([], [], "o", color="0.3", label="to resolve 1 % of the mean")
    ax.plot([], [], "o", color="0.3", mfc="white", label="to resolve 3 % of the mean")
    ax.plot([], [], "^", color="0.3", label=f"more than {CAP} (search limit)")
    ax.axhline(GRID_SEEDS, color="k", ls="--", lw=1, label=f"the grid's {GRID_SEEDS} seeds")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.xaxis.set_major_locator(FixedLocator([0.05, 0.1, 0.2, 0.5, 1, 2, 5, 10]))
    ax.yaxis.set_major_locator(FixedLocator([2, 3, 5, 10, 20, 50, 100, 200]))
    ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.yaxis.set_minor_formatter(NullFormatter())
    ax.annotate(f"above the line: {GRID_SEEDS} seeds are too few", (1, GRID_SEEDS), xycoords=("axes fraction", "data"),
                textcoords="offset points", xytext=(-4, 4), ha="right", fontsize=7)
    ax.set_xlabel("seed-to-seed spread: pooled seed std / mean travel time (%, log scale)")
    ax.set_ylabel("training seeds needed per side (log scale)")
    ax.set_title(f"(b) seeds a cell needs, {len(rows)} whole-log cells of results/tsc_cpu\n"
                 "(Welch 95 % interval half-width ≤ 1 % or 3 % of the mean)", fontsize=10)
    ax.legend(fontsize=7, loc="upper left")
    ax.grid(which="both", alpha=0.3)


def figure(coverage_md: str, seeds_md: str, path: Path) -> None:
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(13, 5.2))
    coverage_panel(ax1, coverage_md)
    seeds_panel(ax2, seeds_md)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", type=Path, default=HERE, help="folder for coverage.png (default: %(default)s)")
    args = p.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    figure((HERE / "coverage.md").read_text(), (HERE / "seeds_needed.md").read_text(), args.out / "coverage.png")
    print(f"wrote {args.out / 'coverage.png'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
