"""What the synthetic transitions hold, next to the real log's: why does GODA trail SynthER on the fixed-time log?

For the real log and each synthetic set (amp observation: phase one-hot, efficient pressure and running vehicles per
movement): the reward (mean, quartiles), the demand in the state (running vehicles, summed pressure), the action
distribution (entropy; share of actions the fixed-time cycle allows from the state's phase -- keep it or move to
the next main phase; share of the max-pressure phase -- the phase whose movements' efficient pressures sum
highest). No SUMO, no training: it reads the datasets.

Usage: python results/tsc_cpu/why/analyse.py --real LOG/dataset.npz --synthetic SynthER=AUG/dataset.npz
       --synthetic GODA=AUG2/dataset.npz [--out results/tsc_cpu/why] [--name synthetic_data]
"""

import argparse
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[3]))
from tsc_goda import data  # noqa: E402


def movements_of(phase: str) -> list[str]:
    return phase.split("+")


def describe(d: dict, meta: dict) -> dict:
    names = meta["observation_features"]
    phases = meta["action_phases"]
    obs, act, rew = d["observations"], d["actions"], d["rewards"]
    ph_cols = [names.index(f"phase_{p}") for p in phases]
    cur = obs[:, ph_cols].argmax(1)
    pres = {n.split("_", 2)[-1]: obs[:, i] for i, n in enumerate(names) if n.startswith("efficient_pressure_")}
    run_cols = [i for i, n in enumerate(names) if n.startswith("running_")]
    phase_pressure = np.stack([sum(pres[m] for m in movements_of(p)) for p in phases], 1)
    mp = phase_pressure.argmax(1)
    # the fixed-time plan cycles the four main phases, each held two decision steps: from a main phase it keeps the
    # phase or moves to the next one
    plan_ok = (cur < 4) & ((act == cur) | (act == (cur + 1) % 4))
    counts = np.bincount(act, minlength=len(phases)) / len(act)
    nz = counts[counts > 0]
    return {"transitions": int(len(act)), "reward_mean": float(rew.mean()),
            "reward_quartiles": [float(x) for x in np.quantile(rew, [0.25, 0.5, 0.75])],
            "running_vehicles_mean": float(obs[:, run_cols].sum(1).mean()),
            "pressure_sum_mean": float(sum(pres.values()).mean()),
            "action_entropy_bits": float(-(nz * np.log2(nz)).sum()),
            "main_phase_share": float(counts[:4].sum()),
            "follows_fixed_cycle": float(plan_ok.mean()),
            "max_pressure_action": float((act == mp).mean())}


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--real", required=True)
    p.add_argument("--synthetic", action="append", default=[], metavar="NAME=PATH")
    p.add_argument("--out", default=str(Path(__file__).resolve().parent))
    p.add_argument("--name", default="synthetic_data", help="file stem of the table (.md) and numbers (.json)")
    args = p.parse_args()
    real, meta = data.load(args.real)
    rows = {"real log": describe(real, meta)}
    for spec in args.synthetic:
        name, _, path = spec.partition("=")
        syn, _ = data.load(path)
        rows[name] = describe(syn, meta)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / f"{args.name}.json").write_text(json.dumps({"real": str(args.real), "synthetic": args.synthetic,
                                                         "rows": rows}, indent=2) + "\n")
    cols = [("transitions", "{:d}"), ("reward_mean", "{:.2f}"), ("running_vehicles_mean", "{:.1f}"),
            ("pressure_sum_mean", "{:.1f}"), ("action_entropy_bits", "{:.2f}"), ("main_phase_share", "{:.3f}"),
            ("follows_fixed_cycle", "{:.3f}"), ("max_pressure_action", "{:.3f}")]
    lines = ["| data | " + " | ".join(c for c, _ in cols) + " |", "|---|" + "---|" * len(cols)]
    for name, r in rows.items():
        lines.append(f"| {name} | " + " | ".join(f.format(r[c]) for c, f in cols) + " |")
    (out / f"{args.name}.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
