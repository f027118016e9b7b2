"""Ablation table and figures from an ablation grid's results.csv (experiment with [[variants]]).

Per variant: the learners' travel time (mean ± std over seeds, whisker only with >= 2 seeds), GODA − Original and
GODA − SynthER (95 % bootstrap over seeds, marked * where it excludes 0 and *† where Welch's t interval does too:
with 3 seeds a side the bootstrap covers ~80 %, not 95 %, results/statistics/coverage.md), and the synthetic data's
r_hat (mean reward from s') and min-L2 to the real data (quality.json of each diffusion run). One figure per
ablation family (variants named `lambda=...`, `select=...`, `rank=...`, `cond=...`, `samples=...`, `share=...`, and
the gate switches), each with the default GODA (the variant named `--default`) beside the family, Original and
SynthER as lines; and `ablations.png` with every variant.

Also provenance.json: the grid file, the commands, the grid run's wall time, CPU utilisation and stage seconds
(GRID_DIR/grid.json), the commit and package versions.

Usage: python results/ablations/ablation_tables.py GRID_DIR OUT_DIR [--name ablations] [--default lambda=1.2]
       [--grid-file experiments/X.toml] [--note TEXT] [--also RESULTS_CSV --also-where k=v,...]

With --also, the rows are ordered Original, SynthER, then GODA's variants as --grid-file lists them.

GRID_DIR = OUT_DIR regenerates a committed summary from its own results.csv on a machine where the grid's caches
are gone: each run's r_hat / min-L2 come from quality.json where it still exists, else from the committed
summary.json; provenance.json is kept, with the regenerating command added under `regenerated`.
"""

import argparse
import json
import shutil
import sys
import tomllib
from pathlib import Path

import numpy as np
import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
from tsc_goda.cli import run_main  # noqa: E402
from tsc_goda.experiment import provenance  # noqa: E402
from tsc_goda.report import column_values, mean_diff_ci, significance_mark, spread, welch_diff  # noqa: E402

FAMILIES = {"goal_scale": ("lambda=", "goal scale lambda"), "goal_selection": ("select=", "goal selection"),
            "goal_ranking": ("rank=", "goal ranking"),
            "conditioning": ("cond=", "denoiser conditioning"), "gates": ("gate", "AGC gate switches"),
            "samples": ("samples=", "number of synthetic samples"), "share": ("share=", "synthetic share of a batch")}
"""family -> (what its variant names contain, title)"""
DEFAULT_LABEL = {"goal_scale": None, "goal_selection": "select=return", "goal_ranking": "rank=global",
                 "conditioning": "cond=agc",
                 "gates": "all gates on", "samples": "samples=20K", "share": "share=uniform"}
"""how the default GODA run is labelled in each family's figure (None: it is one of the family); the share family's
label gets the log's own uniform share where quality.json gives the sample counts"""


def family_of(variant: str) -> str | None:
    return next((f for f, (key, _) in FAMILIES.items() if key in variant), None)


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("grid")
    p.add_argument("out")
    p.add_argument("--name", default="ablations")
    p.add_argument("--default", default="lambda=1.2", help="the variant that is GODA's default configuration")
    p.add_argument("--grid-file", default=None, help="the grid's TOML file, recorded in provenance.json")
    p.add_argument("--note", default=None, help="free text recorded in provenance.json (what ran where)")
    p.add_argument("--also", action="append", default=[],
                   help="another grid's results.csv whose rows (matching --also-where) join the table where the grid "
                        "has no run of the same data and seed: e.g. the evidence grid's SynthER on the same log")
    p.add_argument("--also-where", default="", help="keep --also rows with these values, e.g. augmentation=synther")
    args = p.parse_args()
    grid, out = Path(args.grid), Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    in_place = grid.resolve() == out.resolve()
    committed = {}  # (scenario, log, learner, data) -> the committed summary's quality fields, when regenerating
    if in_place and (out / "summary.json").is_file():
        committed = {(r["scenario"], r["log"], r["learner"], r["data"]): r
                     for r in json.loads((out / "summary.json").read_text())}
    df = pd.read_csv(grid / "results.csv", dtype={"variant": str})
    df["variant"] = df["variant"].fillna("")
    joined = {}
    if args.also:
        # an --also file that is a committed summary's results.csv: its summary.json gives the joined runs' r_hat /
        # min-L2 where their diffusion runs' quality.json is on another machine (read before OUT is rewritten)
        for f in args.also:
            beside = Path(f).with_name("summary.json")
            for r in json.loads(beside.read_text()) if beside.is_file() else []:
                if isinstance(r, dict) and {"scenario", "log", "learner", "data"} <= set(r):
                    joined.setdefault((r["scenario"], r["log"], r["learner"], r["data"]), r)
        where = column_values(args.also_where, "--also-where")
        df = with_rows_from(df, args.also, where)
        if args.grid_file:
            df = in_variant_order(df, [v["name"] for v in tomllib.loads(Path(args.grid_file).read_text())
                                       .get("variants", [])])
        df.to_csv(out / "results.csv", index=False)  # the table's rows, whichever file each came from
    elif not in_place:
        shutil.copyfile(grid / "results.csv", out / "results.csv")
        if (grid / "behavior.csv").exists():
            shutil.copyfile(grid / "behavior.csv", out / "behavior.csv")
    summary = []
    for (scen, ctrl, ln), sub in df.groupby(["scenario", "controller", "learner"], sort=False):
        base = sub[sub.augmentation == "none"]["average_travel_time"].to_numpy(float)
        synther = sub[sub.augmentation == "synther"]["average_travel_time"].to_numpy(float)
        for (aug, var), g in sub.groupby(["augmentation", "variant"], sort=False):
            x = g["average_travel_time"].to_numpy(float)
            data = {"none": "Original", "synther": "SynthER"}.get(aug, f"GODA {var}")
            rec = {"scenario": scen, "log": ctrl, "learner": ln, "data": data, "variant": var,
                   "family": family_of(var) if aug == "goda" else None, "seeds": len(x),
                   "travel_time_mean": float(x.mean()), "travel_time_std": float(x.std(ddof=1)) if len(x) > 1
                   else None, "delay_inclusive_mean": float(g["delay_inclusive_travel_time"].mean())}
            for key, other, wanted in (("vs_original", base, aug != "none"), ("vs_synther", synther, aug == "goda")):
                if wanted and len(other):
                    d, lo, hi = mean_diff_ci(x, other)
                    _, wlo, whi = welch_diff([x], [other])
                    rec.update({key: d, key + "_ci": [lo, hi], key + "_welch_ci": [_finite(wlo), _finite(whi)]})
            if "source" in g and g["source"].notna().any():  # rows another grid's results.csv gave
                rec["source"] = sorted(g["source"].dropna().unique())
            if aug != "none":
                q = Path(str(g["augmented_dataset"].iloc[0])).with_name("quality.json")
                old = committed.get((scen, ctrl, ln, data), {})
                if not old and "source" in g and g["source"].notna().all():  # every run of it joined from --also
                    old = joined.get((scen, ctrl, ln, data), {})
                if not q.is_file() and "min_l2" in old:  # regenerating where the grid's caches are gone
                    rec.update({k: old[k] for k in ("r_hat", "min_l2", "dynamics_error", "reward_is",
                                                    "uniform_share") if k in old})
                if q.is_file():
                    quality = json.loads(q.read_text())
                    qq = quality[aug]
                    # r_hat(s') where the view's reward is a function of s' (amp); else (DataLight's view) the
                    # synthetic r column itself, said in `reward_is`
                    has_rhat = "mean_rhat" in qq
                    rec.update(r_hat=qq["mean_rhat" if has_rhat else "mean_reward"], min_l2=qq["min_l2"],
                               dynamics_error=qq["dynamics_error"],
                               reward_is="r_hat(s')" if has_rhat else qq.get("mean_reward_is", "r"))
                    real_n = quality.get("real", {}).get("samples")
                    if real_n and qq.get("samples"):  # a batch drawn uniformly over real + synthetic rows
                        rec["uniform_share"] = qq["samples"] / (qq["samples"] + real_n)
            summary.append(rec)
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    write_table(summary, out / "table.md")
    figures(df, summary, out, args.name, args.default)
    if in_place and (out / "provenance.json").is_file():
        prov = json.loads((out / "provenance.json").read_text())
        prov["regenerated"] = provenance(["python", *sys.argv])
        (out / "provenance.json").write_text(json.dumps(prov, indent=2) + "\n")
    else:
        write_provenance(grid, out, args.grid_file, args.note,
                         {"files": args.also, "where": args.also_where} if args.also else None)


def with_rows_from(df: pd.DataFrame, files: list[str], where: dict[str, str]) -> pd.DataFrame:
    """`df` with the rows of other results.csv files that match `where` (string comparison) and whose (scenario,
    controller, learner, augmentation, variant, seed) `df` lacks, marked with their file in a `source` column;
    sorted Original, SynthER, then the rest (stable), as a grid writes its rows."""
    key = ["scenario", "controller", "learner", "augmentation", "variant", "seed"]
    have = set(map(tuple, df[key].astype(str).to_numpy()))
    parts = [df]
    for f in files:
        o = pd.read_csv(f, dtype={"variant": str})
        o["variant"] = o["variant"].fillna("")
        keep = np.ones(len(o), bool)
        for k, v in where.items():
            if k not in o:
                raise SystemExit(f"--also-where {k}: {f} has no column {k}")
            keep &= o[k].astype(str).to_numpy() == v
        o = o[keep]
        o = o[[tuple(r) not in have for r in o[key].astype(str).to_numpy()]].copy()
        # a row keeps the file it first came from where `f` is itself a summary that joined it (its `source`)
        first = o["source"] if "source" in o else pd.Series(np.nan, index=o.index)
        o["source"] = first.where(first.notna() & (first.astype(str) != ""), str(f))
        have |= set(map(tuple, o[key].astype(str).to_numpy()))
        parts.append(o)
    df = pd.concat(parts, ignore_index=True)
    rank = df["augmentation"].map({"none": 0, "synther": 1}).fillna(2)
    return df.iloc[np.argsort(rank.to_numpy(), kind="stable")].reset_index(drop=True)


def in_variant_order(df: pd.DataFrame, names: list[str]) -> pd.DataFrame:
    """Rows with the grid file's variants in its order (joined runs among the grid's own), others after; stable."""
    rank = df["variant"].map({n: i for i, n in enumerate(names)}).fillna(len(names))
    rank = rank.where(~df["augmentation"].isin(["none", "synther"]), -1)
    return df.iloc[np.argsort(rank.to_numpy(), kind="stable")].reset_index(drop=True)


def _finite(v: float) -> float | None:
    return None if v != v else float(v)  # NaN (fewer than two seeds, or no spread): no interval, JSON null


def write_provenance(grid: Path, out: Path, grid_file: str | None, note: str | None, also: dict | None = None) -> None:
    run = json.loads((grid / "grid.json").read_text()) if (grid / "grid.json").is_file() else {}
    here = provenance(["python", *sys.argv])
    ran = run.pop("provenance", None) or {}
    spec = run.pop("grid", None)
    prov = {"commit": ran.get("commit") or here["commit"], "grid": grid_file,
            "commands": [c for c in (ran.get("command"), here["command"]) if c],
            "run": run, "versions": ran.get("versions") or here["versions"],
            "machine": ran.get("machine") or here["machine"]}
    if not ran:
        prov["note_on_versions"] = "the grid's grid.json records no provenance: commit and versions are the " \
                                   "summarising checkout's"
    if spec:
        prov["evaluation_seeds"] = [spec["evaluate"]["seed"] + k for k in range(spec["evaluate"]["episodes"])]
    if note:
        prov["note"] = note
    if also:
        prov["also"] = also
    (out / "provenance.json").write_text(json.dumps(prov, indent=2) + "\n")
    print(f"wrote {out / 'provenance.json'}")


def _ci(r: dict, key: str) -> str:
    """"d [lo, hi]" with * where the bootstrap interval excludes 0 and † where Welch's does too; no interval (and no
    mark) for a one-seed side, whose bootstrap interval has zero width."""
    if key not in r:
        return ""
    lo, hi = r[key + "_ci"]
    if r["seeds"] < 2 or lo == hi:
        return f"{r[key]:+.1f} (one seed: no interval)"
    welch = [float("nan") if v is None else v for v in r.get(key + "_welch_ci") or (None, None)]
    return f"{r[key]:+.1f} [{lo:+.1f}, {hi:+.1f}]{significance_mark((lo, hi), welch)}"


def write_table(summary: list[dict], path: Path) -> None:
    sources = sorted({f for r in summary for f in r.get("source", [])})
    lines = ["\\* the 95 % bootstrap interval excludes 0; † Welch's t interval does too (the bootstrap covers ~80 % "
             "with 3 seeds a side: results/statistics/coverage.md).", ""]
    if sources:
        lines += [f"‡ runs from another grid's results.csv ({', '.join(sources)}), joined for the comparison "
                  "(provenance.json: also).", ""]
    lines += ["| log | learner | data | seeds | travel time (s) | vs Original [95 % CI] | vs SynthER [95 % CI] | r_hat "
              "| min-L2 |", "|---|---|---|---|---|---|---|---|---|"]
    for r in summary:
        tt = f"{r['travel_time_mean']:.1f}" + (f" ± {r['travel_time_std']:.1f}" if r["travel_time_std"] else "")
        data = r["data"] + (" ‡" if r.get("source") else "")
        lines.append(f"| {r['log']} | {r['learner'].upper()} | {data} | {r['seeds']} | {tt} | "
                     f"{_ci(r, 'vs_original')} | {_ci(r, 'vs_synther')} | {r.get('r_hat', float('nan')):.2f} | "
                     f"{r.get('min_l2', float('nan')):.2f} |")
    path.write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


def _panel(axes, df, rows, labels, refs, title):
    xs = np.arange(len(rows))
    groups = [df[(df.augmentation == "goda") & (df.variant == r["variant"])]["average_travel_time"].to_numpy(float)
              for r in rows]
    axes[0].bar(xs, [r["travel_time_mean"] for r in rows], yerr=spread(groups), capsize=3, color="C2",
                label="GODA")
    for r, color in zip(refs, ("C0", "C1"), strict=False):
        sd = f" ± {r['travel_time_std']:.0f}" if r["travel_time_std"] else ""
        axes[0].axhline(r["travel_time_mean"], color=color, ls="--", label=f"{r['data']} ({r['travel_time_mean']:.0f}"
                        f"{sd})")
    axes[0].set_xticks(xs, labels, rotation=20, fontsize=8)
    axes[0].set_ylabel("average travel time (s)")
    low = min([r["travel_time_mean"] for r in rows + refs])
    axes[0].set_ylim(bottom=low * 0.9)
    axes[0].legend(fontsize=7)
    axes[0].set_title(title, fontsize=9)
    ax2 = axes[1]
    ax2.plot(xs, [r.get("r_hat", np.nan) for r in rows], "o-", color="C3")
    model_r = any(r.get("reward_is", "r_hat(s')") != "r_hat(s')" for r in rows)
    ax2.set_ylabel("mean r of the synthetic data (the model's)" if model_r else "mean r_hat of the synthetic data",
                   color="C3")
    ax3 = ax2.twinx()
    ax3.plot(xs, [r.get("min_l2", np.nan) for r in rows], "s--", color="C4")
    ax3.set_ylabel("min-L2 to the real data", color="C4")
    ax2.set_xticks(xs, labels, rotation=20, fontsize=8)
    ax2.set_title(f"synthetic data ({'mean r' if model_r else 'r_hat'}: higher is better-controlled)", fontsize=9)


def _number(variant: str) -> float | None:
    """The value of a `name=VALUE` variant when VALUE is a number (5K -> 5000), else None."""
    value = variant.partition("=")[2].strip().upper()
    scale = 1000.0 if value.endswith("K") else 1.0
    try:
        return float(value.rstrip("K")) * scale
    except ValueError:
        return None


def figures(df, summary, out: Path, name: str, default: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    goda = [r for r in summary if r["data"].startswith("GODA")]
    if not goda:
        return
    refs = [r for r in summary if r["data"] in ("Original", "SynthER")]
    where = f"{goda[0]['learner'].upper()} on {goda[0]['scenario']}, {goda[0]['log']} log"
    fig, axes = plt.subplots(1, 2, figsize=(11, 3.8))
    _panel(axes, df, goda, [r["variant"] for r in goda], refs, where)
    fig.tight_layout()
    fig.savefig(out / f"{name}.png", dpi=110)
    plt.close(fig)
    print(f"wrote {out / (name + '.png')}")
    base = next((r for r in goda if r["variant"] == default), None)
    for fam, (_, title) in FAMILIES.items():
        rows = [r for r in goda if r["family"] == fam]
        if not rows or rows == [base]:  # no family, or only the default named as one of it: nothing ablated
            continue
        if all(_number(r["variant"]) is not None for r in rows):  # lambda=..., samples=...: in value order
            rows = sorted(rows, key=lambda r: _number(r["variant"]))
        labels = [r["variant"] for r in rows]
        if base is not None and base not in rows:
            label = DEFAULT_LABEL[fam] or default
            if fam == "share" and base.get("uniform_share"):
                label += f" ({base['uniform_share']:.2f})"
            rows, labels = [base, *rows], [label, *labels]
        fig, axes = plt.subplots(1, 2, figsize=(9, 3.6))
        _panel(axes, df, rows, labels, refs, f"{title}: {where}")
        fig.tight_layout()
        fig.savefig(out / f"{fam}.png", dpi=110)
        plt.close(fig)
        print(f"wrote {out / (fam + '.png')}: {', '.join(labels)}")


if __name__ == "__main__":
    sys.exit(run_main(lambda _argv: main()))  # a UsageError is one line on stderr, exit code 2
