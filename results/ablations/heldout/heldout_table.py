"""Held-out check of the ablations' best GODA variants against SynthER and the original data: each CQL policy
evaluated again on SUMO seeds 200-202 (the table and the ablations used 100-102), so that a variant picked for
being best on 100-102 is judged on episodes it was not picked on. jobs.json lists (name, training seed, policy);
run.sh evaluated them; this writes heldout.csv (one row per policy) and heldout.md (mean ± std over training seeds,
differences with 95 % bootstrap intervals).

Usage: python results/ablations/heldout/heldout_table.py EVAL_DIR [--out results/ablations/heldout] [--earlier CSV]
"""

import argparse
import csv
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[3]))
from tsc_goda.report import mean_diff_ci  # noqa: E402


def stem(name: str, seed: int) -> str:
    return f"{name.replace(' ', '_').replace('=', '')}_seed{seed}"


def read_rows(path: Path) -> dict[tuple, dict]:
    """(data, seed, policy) -> row of a heldout.csv this script wrote (lists written with ';')."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    out = {}
    for r in rows:
        r["seed"] = int(r["seed"])
        r["eval_seeds"] = json.loads(r["eval_seeds"].replace(";", ","))
        for k in ("average_travel_time", "delay_inclusive_travel_time", "episode_return", "throughput"):
            r[k] = None if r.get(k) in (None, "", "None") else float(r[k])
        out[(r["data"], r["seed"], r["policy"])] = r
    return out


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("evals")
    p.add_argument("--out", default=str(Path(__file__).resolve().parent))
    p.add_argument("--what", default="CQL, fixed-time log", help="what the policies are, for the table's head")
    p.add_argument("--earlier", default=None,
                   help="a heldout.csv written before (on a machine whose policies are gone): a job without an "
                        "evaluation in EVALS takes its row from there (same data, seed and policy)")
    args = p.parse_args()
    out = Path(args.out)
    jobs = json.loads((out / "jobs.json").read_text())
    earlier = read_rows(Path(args.earlier)) if args.earlier else {}
    rows, missing = [], []
    for name, seed, policy in jobs:
        path = Path(args.evals) / f"{stem(name, seed)}.json"
        if not path.is_file():
            if (name, seed, policy) in earlier:
                rows.append(earlier[(name, seed, policy)])
            else:
                missing.append(f"{name} seed {seed} ({path})")
            continue
        m = json.loads(path.read_text())
        rows.append({"data": name, "seed": seed, "policy": policy, "eval_seeds": [e["seed"] for e in m["episodes"]],
                     "average_travel_time": m["average_travel_time"],
                     "delay_inclusive_travel_time": m["delay_inclusive_travel_time"],
                     "episode_return": m.get("episode_return"), "throughput": m["throughput"]})
    if missing:
        raise SystemExit("no held-out evaluation of " + "; ".join(missing))
    keys = list(rows[0])
    lines = [",".join(keys)] + [",".join(json.dumps(r[k]).replace(",", ";") if isinstance(r[k], list) else str(r[k])
                                         for k in keys) for r in rows]
    (out / "heldout.csv").write_text("\n".join(lines) + "\n")
    by: dict[str, np.ndarray] = {}
    for r in rows:
        by.setdefault(r["data"], []).append(r["average_travel_time"])
    by = {k: np.asarray(v, float) for k, v in by.items()}
    md = [f"| data ({args.what}) | travel time, eval seeds 200-202 (s) | vs Original [95 % CI] | "
          "vs SynthER [95 % CI] |", "|---|---|---|---|"]
    for k, v in by.items():
        cells = []
        for ref in ("none", "synther"):
            if k == ref or ref not in by:  # a reference whose policies are not here (another machine's runs)
                cells.append("")
                continue
            d, lo, hi = mean_diff_ci(v, by[ref])
            cells.append(f"{d:+.1f} [{lo:+.1f}, {hi:+.1f}]")
        md.append(f"| {k} | {v.mean():.1f} ± {v.std(ddof=1):.1f} | {cells[0]} | {cells[1]} |")
    (out / "heldout.md").write_text("\n".join(md) + "\n")
    print("\n".join(md))


if __name__ == "__main__":
    main()
