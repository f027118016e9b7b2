"""Commit-ready copy of the evidence grid's results: results.csv, behavior.csv, the report and provenance.json.

Usage: python results/tsc_cpu/merge_grid.py GRID_DIR [--also RESULTS_CSV_OR_GRID_DIR ...] [--parts PARTS_DIR]
       [--out results/tsc_cpu]

GRID_DIR is the experiment's --out after a run covering every finished slice (a rerun of the union of the slices
is all cache hits: `python -m tsc_goda.experiment experiments/paper_tsc_cpu.toml --only "scenarios=jinan_1;
controllers=fixed_time,advanced_max_pressure" --out GRID_DIR`); PARTS_DIR holds each slice's grid.json as it was
when the slice finished (its wall time, CPU utilisation, stage seconds), recorded in provenance.json. --also adds
the rows of other grids' results.csv run into the same cache (the log-size study, experiments/log_size.toml: its
whole-log runs are the evidence grid's own, so a run appears once); an --also folder is a slice run into its own
--out over the same cache (slices that do not make one rectangle: e.g. other scenarios with fewer learners), whose
behavior.csv merges too. --onto DIR merges onto results committed before (DIR/results.csv, behavior.csv and the
parts in DIR/provenance.json, e.g. results/tsc_cpu on a machine whose grid folders are gone): its rows come first
and are kept where a new run repeats one (the behaviour controllers' evaluations), its parts stay in provenance.json
ahead of the new ones, and its note is kept unless --note replaces it; --add-note appends a sentence to it.
"""

import argparse
import json
import platform
import sys
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
from tsc_goda.experiment import provenance  # noqa: E402
from tsc_goda.report import make_report  # noqa: E402


def join_committed(new, old, key: list[str], suffixes=("", "_committed")):
    """`new`'s rows beside `old`'s on `key` (a results.csv or behavior.csv against the committed one): an empty
    log_fraction reads as 1.0 (the whole log), an empty variant or other text key as "". Returns (the rows found in
    both, with `old`'s columns under the second suffix; the key of each row of `new` that `old` lacks)."""
    import pandas as pd

    def keyed(df):
        df = df.copy()
        for k in key:
            if k == "log_fraction":
                df[k] = (df[k] if k in df else pd.Series(1.0, index=df.index)).fillna(1.0)
            elif k == "variant" or df[k].dtype == object:
                v = df[k] if k in df else pd.Series("", index=df.index)
                df[k] = v.astype(object).where(v.notna(), "")
        return df

    merged = keyed(new).merge(keyed(old), on=key, how="left", suffixes=suffixes, indicator=True)
    missing = [dict(zip(key, r, strict=True)) for r in merged.loc[merged._merge == "left_only", key]
               .itertuples(index=False)]
    return merged[merged._merge == "both"].drop(columns="_merge").reset_index(drop=True), missing


def paper_order(df) -> list[int]:
    """Row positions in the paper grid's order of scenarios (Jinan 1-3, then Hangzhou 1-2) and of behaviour logs
    (fixed time, Advanced-MP, Advanced-CoLight, max pressure), others after; stable within."""
    grid = tomllib.loads((ROOT / "experiments" / "paper_tsc_cpu.toml").read_text())
    scen = {s: i for i, s in enumerate(grid["scenarios"])}
    ctrl = {c: i for i, c in enumerate(dict.fromkeys(grid["controllers"] + grid["reference_controllers"]))}
    return sorted(range(len(df)), key=lambda i: (scen.get(df["scenario"].iloc[i], len(scen)),
                                                 ctrl.get(df["controller"].iloc[i], len(ctrl))))


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("grid")
    p.add_argument("--also", action="append", default=[],
                   help="another grid's results.csv, or its --out folder (results.csv and behavior.csv), to merge")
    p.add_argument("--parts", default=None)
    p.add_argument("--out", default=str(ROOT / "results" / "tsc_cpu"))
    p.add_argument("--note", default=None, help="free text recorded in provenance.json (what ran where)")
    p.add_argument("--add-note", default=None, help="a sentence appended to the note (--note's, or the --onto one)")
    p.add_argument("--onto", default=None,
                   help="committed results folder (results.csv, behavior.csv, provenance.json) to merge onto")
    args = p.parse_args()
    grid, out = Path(args.grid), Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    import pandas as pd

    also = [Path(f) for f in args.also]
    onto, onto_prov = None, {}
    if args.onto:
        onto = Path(args.onto)
        # read everything now: --out may be the same folder, rewritten below
        onto_prov = json.loads((onto / "provenance.json").read_text())
        onto_frames = (pd.read_csv(onto / "results.csv"), pd.read_csv(onto / "behavior.csv"))
    # a folder is another grid's --out (run into the same cache): its results.csv and behavior.csv both merge
    behs = [pd.read_csv(grid / "behavior.csv")] + [pd.read_csv(f / "behavior.csv") for f in also
                                                    if f.is_dir() and (f / "behavior.csv").is_file()]
    if onto is not None:
        behs.insert(0, onto_frames[1])
    beh = pd.concat(behs, ignore_index=True).drop_duplicates(subset=["scenario", "controller"], keep="first")
    beh.iloc[paper_order(beh)].to_csv(out / "behavior.csv", index=False)
    frames = [pd.read_csv(grid / "results.csv")] + [pd.read_csv(f / "results.csv" if f.is_dir() else f)
                                                     for f in also]
    if onto is not None:
        frames.insert(0, onto_frames[0])
    merged = pd.concat(frames, ignore_index=True)
    if "log_fraction" in merged:
        merged["log_fraction"] = merged["log_fraction"].fillna(1.0)
    key = [k for k in ("scenario", "controller", "log_fraction", "augmentation", "variant", "learner", "seed")
           if k in merged]
    merged = merged.drop_duplicates(subset=key, keep="first")
    merged = merged.iloc[paper_order(merged)]
    merged.to_csv(out / "results.csv", index=False)
    run = json.loads((grid / "grid.json").read_text())
    def part_order(f: Path) -> tuple:  # 0_..., 1_..., 10_...: by the number the part's name starts with
        head = f.stem.split("_")[0]
        return (int(head) if head.isdigit() else float("inf"), f.stem)

    parts = [json.loads(f.read_text()) | {"part": f.stem}
             for f in sorted(Path(args.parts).glob("*.json"), key=part_order)] if args.parts else []
    kept = onto_prov.get("parts", [])
    parts = kept + [x for x in parts if x["part"] not in {k["part"] for k in kept}]
    here = provenance()
    prov = {
        "commit": here["commit"],
        "command": "python -m tsc_goda.experiment experiments/paper_tsc_cpu.toml --only 'scenarios=...;"
                   "controllers=...' --executor local --workers 2 --out GRID (one slice per part below; the log-size "
                   "study: experiments/log_size.toml into the same GRID), then python results/tsc_cpu/merge_grid.py "
                   "GRID [--also LOG_SIZE_RESULTS_CSV] [--also OTHER_SLICE_GRID_DIR ...] --parts PARTS",
        "grid": run["grid"],
        "parts": [{k: v for k, v in x.items() if k != "grid"} | {"only": x.get("only")} for x in parts],
        "versions": here["versions"],
        "machine": (run.get("provenance") or {}).get("machine") or \
            f"{platform.machine()}, {run.get('cores')} cores, no GPU",  # grids before provenance in grid.json
        "evaluation_seeds": [run["grid"]["evaluate"]["seed"] + k for k in range(run["grid"]["evaluate"]["episodes"])],
    }
    note = " ".join(filter(None, (args.note or onto_prov.get("note"), args.add_note)))
    if note:
        prov["note"] = note
    (out / "provenance.json").write_text(json.dumps(prov, indent=2) + "\n")
    make_report(out, out / "report")
    print(f"wrote {out}/results.csv, behavior.csv, provenance.json and report/")


if __name__ == "__main__":
    main()
