"""Which (shown phase, next phase) switches a log holds, and how many rows of a counterfactual set ask about others.

    python results/counterfactual/support.py GRID/results.csv [GRID2/results.csv ...] --out support.json

For every (log, counterfactual set) the grids' rows name (their `dataset` and `augmented_dataset` columns): how many
of the phases x actions switches the log holds at least once (a row's shown phase is the argmax of its observation's
`phase` one-hot group), and the share of the set's rows whose switch is not among them -- rows the dynamics model
was asked about without ever having seen that switch.
"""

from __future__ import annotations

import argparse
import hashlib
import json
from pathlib import Path

import pandas as pd

from tsc_goda import data
from tsc_goda.diffusion.dynamics import observed_switches


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("results", nargs="+", type=Path)
    p.add_argument("--out", type=Path, required=True)
    a = p.parse_args(argv)
    rows = pd.concat([pd.read_csv(f) for f in a.results], ignore_index=True)
    rows = rows[rows["augmentation"] == "counterfactual"].drop_duplicates(["dataset", "augmented_dataset"])
    out = []
    for _, r in rows.iterrows():
        log, meta = data.load(r["dataset"])
        cf, cf_meta = data.load(r["augmented_dataset"])
        spec, n_actions = meta["observation_spec"], len(meta["action_phases"])  # as dynamics.run reads it
        _, seen = observed_switches(log, spec, n_actions)  # the method's own reading of the log's switches
        shown, _ = observed_switches(cf, spec, n_actions)
        outside = ~seen[shown, cf["actions"]]
        report = cf_meta.get("counterfactual") or {}
        out.append({"scenario": r["scenario"], "controller": r["controller"],
                    "epsilon": float(meta["controller"]["epsilon"]),
                    "log_sha256": hashlib.sha256(Path(r["dataset"]).read_bytes()).hexdigest(),
                    "switches_in_log": int(seen.sum()), "switches_possible": int(seen.size),
                    "support": (cf_meta.get("settings") or {}).get("support", "all (before the option)"),
                    "set_rows": len(shown), "share_outside_log": round(float(outside.mean()), 4),
                    "pairs_asked": report.get("pairs"), "pairs_kept": report.get("kept")})
    a.out.write_text(json.dumps(out, indent=1) + "\n")
    for o in out:
        print(f"{o['scenario']:12s} {o['controller']:22s} eps {o['epsilon']:<4g} switches {o['switches_in_log']:2d}/"
              f"{o['switches_possible']}  support {o['support']:24s} rows {o['set_rows']:6d}  outside the log "
              f"{o['share_outside_log']:.3f}")


if __name__ == "__main__":
    main()
