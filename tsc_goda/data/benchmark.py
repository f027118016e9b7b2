"""`python -m tsc_goda.data benchmark --out DIR`: the evidence grid's behaviour logs as a Minari benchmark.

For every (scenario, controller) -- by default the grid's 5 scenarios x 4 controllers, epsilon 0.1, 24 000 samples,
collection seed 0: the same logs as `experiments/paper_tsc_cpu.toml` -- it collects the log (`DIR/logs/`), exports it
as the Minari dataset `tsc_goda/<scenario>/<controller>-v0` under the datasets root `DIR/minari/`, and writes a
dataset card (`DIR/cards/<scenario>/<controller>.md`: network, demand, controller, size, reference scores, how to
load and evaluate). Reference scores are computed once per network (`DIR/references/<scenario>.json`) and shared by
its datasets. `DIR/README.md` indexes them. Every step is kept when done: the same command continues after a crash.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

from tsc_goda import cli
from tsc_goda import data as tdata
from tsc_goda.errors import UsageError

SCENARIOS = ("jinan_1", "jinan_2", "jinan_3", "hangzhou_1", "hangzhou_2")
CONTROLLERS = ("fixed_time", "max_pressure", "advanced_max_pressure", "advanced_colight")


def _write(path: Path, text: str) -> None:
    """`text` to `path` through tdata.atomic_write_bytes (a crash leaves the old file or the new one)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tdata.atomic_write_bytes(path, lambda f: f.write(text.encode()))


def _collect(scenario: str, controller: str, out: Path, samples: int, epsilon: float, seed: int, workers: int,
             quiet: bool) -> None:
    """The log, in its own process (libsumo: one simulation per process), unless it is there with these settings."""
    if (out / "dataset.npz").is_file():
        _, meta = tdata.load(out)
        have = ((meta.get("scenario") or {}).get("name"), (meta.get("controller") or {}).get("controller"),
                float((meta.get("controller") or {}).get("epsilon", -1)), int(meta.get("seed", -1)))
        if have != (scenario, controller, float(epsilon), int(seed)):
            raise UsageError(f"{out} holds another log ({have}); choose another --out")
        return
    cmd = [sys.executable, "-m", "tsc_goda.collect", "--scenario", scenario, "--controller", controller,
           "--samples", str(samples), "--epsilon", str(epsilon), "--seed", str(seed), "--workers", str(workers),
           "--out", str(out), "--quiet"]
    res = subprocess.run(cmd, capture_output=True, text=True)
    if res.returncode:
        raise UsageError(f"collecting {scenario} / {controller} failed: "
                         f"{(res.stderr.strip().splitlines() or ['exit ' + str(res.returncode)])[-1]}")


def _span(values: list) -> str:
    return f"{min(values)}" if min(values) == max(values) else f"{min(values)}–{max(values)}"


def card(dataset_id: str, meta: dict, references: dict | None) -> str:
    """A dataset card (markdown) from the log's metadata and the network's reference scores."""
    sc, ctl, counts = meta.get("scenario") or {}, meta.get("controller") or {}, meta.get("counts") or {}
    eps = (meta.get("behavior_travel_time") or {}).get("episodes") or []
    inserted = [e.get("inserted") for e in eps if e.get("inserted") is not None]
    att = (meta.get("behavior_travel_time") or {}).get("average_travel_time")
    lines = [f"# `{dataset_id}`", "",
             f"Offline traffic-signal control log: SUMO network `{sc.get('name')}`, behaviour controller "
             f"`{ctl.get('controller')}` with ε {ctl.get('epsilon')} (that share of decisions a random phase).", "",
             "| | |", "|---|---|",
             f"| network | `{sc.get('name')}`: {len(meta.get('intersections') or [])} signalised intersection(s); net "
             f"sha256 `{str(sc.get('net_sha256', ''))[:12]}…` |",
             f"| demand | routes sha256 `{str(sc.get('routes_sha256', ''))[:12]}…`; "
             + (f"{_span(inserted)} vehicles entered per {meta.get('num_seconds')}-s episode |"
                if inserted else f"{meta.get('num_seconds')}-s episodes |"),
             f"| decisions | every {meta.get('delta_time')} s, {meta.get('yellow_time')}-s yellow, "
             f"{meta.get('n_phases')} phases ({', '.join(meta.get('action_phases') or [])}) |",
             f"| observation / reward | `{meta.get('observation')}` ({len(meta.get('observation_features') or [])} "
             f"features) / `{meta.get('reward')}` per intersection |",
             f"| size | {counts.get('transitions')} transitions: {counts.get('episodes')} SUMO episodes (seeds "
             f"{', '.join(map(str, meta.get('sumo_seeds') or []))}) × {counts.get('intersections')} intersections = "
             f"{(counts.get('episodes') or 0) * (counts.get('intersections') or 0)} Minari episodes (one per "
             "intersection trajectory) |",
             f"| behaviour travel time | {att:.1f} s (average over the collection episodes) |" if att else
             "| behaviour travel time | not measured |"]
    if references:
        rets = ", ".join(f"{c} {r:.1f}" for c, r in sorted(references["returns"].items(), key=lambda x: -x[1]))
        lines += [f"| reference scores | `ref_min_score` {references['ref_min_score']:.2f} (fixed time), "
                  f"`ref_max_score` {references['ref_max_score']:.2f} ({references['best']}); mean per-intersection "
                  f"returns on SUMO seeds {references['seed']}–{references['seed'] + references['episodes'] - 1}: "
                  f"{rets} |"]
    lines += ["", "Load, normalise and evaluate with Minari's own functions:", "", "```python",
              "import os, minari, numpy as np",
              "os.environ['MINARI_DATASETS_PATH'] = os.path.abspath('minari')  # run from the benchmark's folder",
              f"ds = minari.load_dataset('{dataset_id}')",
              "env = ds.recover_environment(eval_env=True)  # tsc_goda/TrafficSignal-v0: your policy on every TLS",
              "policy = ...  # yours: one intersection's observation -> a phase index",
              f"obs, info = env.reset(seed={references['seed'] if references else 100})  # a held-out SUMO seed",
              "total, done = 0.0, False",
              "while not done:",
              "    obs, r, terminated, truncated, info = env.step(policy(obs))",
              "    total, done = total + r, terminated or truncated",
              "print(100 * minari.get_normalized_score(ds, np.array([total])))  # 0: fixed time, 100: the best",
              "```", ""]
    return "\n".join(lines)


def build(out: str | Path, scenarios=SCENARIOS, controllers=CONTROLLERS, samples: int = 24000, epsilon: float = 0.1,
          seed: int = 0, workers: int = 2, reference_episodes: int = 3, reference_seed: int = 100,
          quiet: bool = False) -> list[dict]:
    from tsc_goda.data.minari_io import _datasets_root, _exists, export_minari, reference_scores

    out = Path(out)
    root = out / "minari"
    settings = {"samples": samples, "epsilon": epsilon, "seed": seed}
    fixed = out / "settings.json"  # what the logs here were collected with: a rerun must ask for the same
    if fixed.is_file() and json.loads(fixed.read_text()) != settings:
        raise UsageError(f"{out} holds a benchmark collected with {json.loads(fixed.read_text())}, not {settings}; "
                         "choose another --out")
    for left in out.glob(".staging-*"):  # a crashed run's half export
        shutil.rmtree(left, ignore_errors=True)
    _write(fixed, json.dumps(settings) + "\n")
    todo = [(s, c) for s in scenarios for c in controllers]
    bar = cli.progress(len(todo), "benchmark", quiet, unit="dataset")
    rows = []
    for scenario in scenarios:
        refs = None
        for controller in controllers:
            log = out / "logs" / scenario / controller
            bar.set_postfix(dataset=f"{scenario}/{controller}")
            _collect(scenario, controller, log, samples, epsilon, seed, workers, quiet)
            _, meta = tdata.load(log)
            ref_file = out / "references" / f"{scenario}.json"
            if refs is None and reference_episodes > 0:
                if ref_file.is_file():
                    refs = json.loads(ref_file.read_text())
                    if (refs.get("episodes"), refs.get("seed")) != (reference_episodes, reference_seed):
                        raise UsageError(f"{ref_file} holds reference scores over {refs.get('episodes')} episodes "
                                         f"from seed {refs.get('seed')}, not {reference_episodes} from "
                                         f"{reference_seed}; choose another --out")
                else:
                    refs = reference_scores(dict(meta["env_kwargs"]), reference_episodes, reference_seed)
                    _write(ref_file, json.dumps(refs, indent=1) + "\n")
            dataset_id = f"tsc_goda/{scenario}/{controller}-v0"
            with _datasets_root(root):
                there = _exists(dataset_id)
            if not there:  # written in a staging root and moved in whole: a crash leaves no half dataset
                staging = out / f".staging-{os.getpid()}"
                shutil.rmtree(staging, ignore_errors=True)
                _, written = export_minari(log, staging, dataset_id, references=refs, reference_episodes=0)
                rel = Path(written).relative_to(staging.resolve())
                for ns in staging.rglob("namespace_metadata.json"):  # Minari's namespace files, where missing
                    dest = root / ns.relative_to(staging)
                    if not dest.is_file():
                        dest.parent.mkdir(parents=True, exist_ok=True)
                        shutil.copy2(ns, dest)
                target = root / rel
                target.parent.mkdir(parents=True, exist_ok=True)
                shutil.rmtree(target, ignore_errors=True)
                os.replace(written, target)
                shutil.rmtree(staging, ignore_errors=True)
            card_file = out / "cards" / scenario / f"{controller}.md"
            _write(card_file, card(dataset_id, meta, refs))
            rows.append({"dataset_id": dataset_id, "scenario": scenario, "controller": controller,
                         "epsilon": epsilon, "transitions": (meta.get("counts") or {}).get("transitions"),
                         **{k: (refs or {}).get(k) for k in ("ref_min_score", "ref_max_score", "best")},
                         "card": str(card_file.relative_to(out))})
            bar.update(1)
    bar.close()
    index = ["# tsc_goda offline traffic-signal benchmark", "",
             f"Minari datasets root: `minari/` (set `MINARI_DATASETS_PATH` to it). Behaviour logs with ε {epsilon}, "
             f"{samples} samples requested, collection seed {seed}. Reference scores: mean per-intersection episode "
             "return of the fixed-time (`ref_min_score`) and the best reference controller (`ref_max_score`) in "
             "`tsc_goda/TrafficSignal-v0`.", "",
             "| dataset | transitions | ref_min_score | ref_max_score (controller) | card |", "|---|---|---|---|---|"]
    for r in rows:
        refs_txt = (" | " if r["ref_min_score"] is None
                    else f"{r['ref_min_score']:.2f} | {r['ref_max_score']:.2f} ({r['best']})")
        index.append(f"| `{r['dataset_id']}` | {r['transitions']} | {refs_txt} | [{r['card']}]({r['card']}) |")
    _write(out / "README.md", "\n".join(index) + "\n")
    _write(out / "benchmark.json", json.dumps(rows, indent=1) + "\n")
    return rows
