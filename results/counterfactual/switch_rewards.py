"""What a counterfactual set tells a learner about holding against switching: per set, the log's mean reward where it
held the shown phase and where it switched, and the set's mean r_hat for each (shown phase kept or not) at states
where the log held or switched, with the paired difference r_hat(hold) - r_hat(switch) at states asked both.

    python results/counterfactual/switch_rewards.py --set NAME=LOG/dataset.npz,SET_DIR [--set ...] \
        --out results/counterfactual/switch_rewards.json

SET_DIR is an `augment --method counterfactual` output (dataset.npz, sources.npz: each row's source row in the log).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
from tsc_goda import data  # noqa: E402
from tsc_goda.diffusion.dynamics import observed_switches  # noqa: E402


def summary(log: Path, set_dir: Path) -> dict:
    real, meta = data.load(log)
    syn, smeta = data.load(set_dir / "dataset.npz")
    src = np.load(set_dir / "sources.npz", allow_pickle=False)["source_rows"]
    shown, _ = observed_switches(real, meta["observation_spec"], len(meta["action_phases"]))
    held = real["actions"] == shown  # the log kept the phase it showed
    hold = syn["actions"] == shown[src]  # the set's row keeps it
    at_held = held[src]
    r, rs = real["rewards"], syn["rewards"]
    by_state: dict[int, dict[bool, float]] = {}
    for s, h, x in zip(src.tolist(), hold.tolist(), rs.tolist(), strict=True):
        by_state.setdefault(s, {})[h] = x
    paired = [(v[True] - v[False], bool(held[s])) for s, v in by_state.items() if len(v) == 2]
    diff = np.array([p[0] for p in paired])
    where_held = np.array([p[1] for p in paired], bool)
    f = lambda x: round(float(np.mean(x)), 3)  # noqa: E731
    return {"rows": int(len(rs)), "states": int(len(by_state)), "settings_seed": smeta["settings"]["seed"],
            "log_reward_held": f(r[held]), "log_reward_switched": f(r[~held]),
            "set_reward": f(rs), "log_reward": f(r),
            "set_hold_where_log_held": f(rs[hold & at_held]), "set_hold_where_log_switched": f(rs[hold & ~at_held]),
            "set_switch_where_log_switched": f(rs[~hold & ~at_held]),
            "set_switch_where_log_held": f(rs[~hold & at_held]),
            "paired_states": int(len(diff)),
            "paired_hold_minus_switch_where_log_held": f(diff[where_held]),
            "paired_hold_minus_switch_where_log_switched": f(diff[~where_held]),
            "share_switch_better": f(diff < 0)}


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--set", action="append", required=True, metavar="NAME=LOG,SET_DIR")
    p.add_argument("--out", type=Path, required=True)
    a = p.parse_args(argv)
    out = {}
    for spec in a.set:
        name, paths = spec.split("=", 1)
        log, set_dir = paths.split(",")
        out[name] = summary(Path(log), Path(set_dir))
        print(name, out[name])
    a.out.write_text(json.dumps(out, indent=1) + "\n")


if __name__ == "__main__":
    main()
