"""`python -m tsc_goda.experiment GRID.toml --executor {local,ray} --workers N --out DIR`: run an experiment grid.

A grid names scenarios x behaviour controllers x augmentations {none, synther, goda} x learners x seeds and the
budgets of each stage. Every stage runs as its own process (`python -m tsc_goda.<stage>`, libsumo allows one
simulation per process) and its output is cached under DIR/cache/<stage>/<hash of its inputs>/, marked complete by
a `task.json` written last: a re-run after a crash, or of an extended grid, computes only what is missing.
Results: DIR/results.csv, one row per (scenario, controller, augmentation, learner, seed), rewritten as each
evaluation finishes (a grid that fails or is interrupted keeps the rows it reached); DIR/grid.json (timings,
provenance: the code at the grid's start, and what it was at the end if the checkout changed meanwhile) once the
whole grid is done.

Each worker gets an explicit torch thread budget (cores / workers): on 2 cores, two torch processes with 2 threads
each were measured 1.4-50x slower than one at a time.
"""

from __future__ import annotations

import argparse
import csv
import hashlib
import io
import json
import os
import platform
import signal
import subprocess
import sys
import time
import tomllib
from collections.abc import Callable
from concurrent.futures import FIRST_COMPLETED, ThreadPoolExecutor, wait
from contextlib import ExitStack, contextmanager
from dataclasses import dataclass, field
from importlib import metadata
from pathlib import Path

import tsc_goda
from tsc_goda import cli
from tsc_goda.data import atomic_write_bytes, atomic_write_json
from tsc_goda.errors import StageFailed, UsageError, unknown

AUGMENTATIONS = ("none", "synther", "goda", "goda_paper", "synther_paper", "counterfactual")
PAPER_GODA = {"goal_selection": "return", "goal_ranking": "global", "goal_scale": 1.2, "top_n": 0.1,
              "count_transform": "none", "validity": "none"}
"""`goda_paper`: GODA as the paper has it -- its goals (return-prior, global ranking, lambda 1.2, top 10 %) and its
samples used as they come out of the denoiser (no count transform, no validity projection): the column beside our
default GODA, so readers see what this project's changes to the paper's method do"""
SYNTHETIC_ONLY = ("synther_paper",)
"""the paper's protocol for its baselines (Section 5): `synther_paper` is SynthER's samples (the same augment task as
`synther`) with the learners trained on them alone, no real rows; `goda_paper` stays mixed, as the paper trains GODA's
learners on original + synthetic data"""
GATE_SWITCHES = ("no_gated_skip", "no_gated_residual", "skip_without_gate", "residual_without_gate")
"""the AGC denoiser's gate ablations (augment's --no-gated-skip ...): a variant sets one to true"""
GODA_CHOICES = ("goal_ranking", "conditioning", "count_transform", "validity")
"""GODA's [augment] choices that enter the cache key (and its command line) only when set, so that grids from before
each existed keep their cache entries"""
VARIANT_KEYS = ("goal_scale", "top_n", "goal_selection", "goal_ranking", "conditioning", "samples",
                "synthetic_weight", "count_transform", *GATE_SWITCHES)
"""what a `[[variants]]` entry of a grid may override (GODA ablations); synthetic_weight goes to train"""
RESULT_METRICS = ("average_travel_time", "delay_inclusive_travel_time", "full_trip_travel_time", "scheduled",
                  "inserted", "insertion_backlog", "throughput", "teleports", "collisions", "episode_return",
                  "mean_queue", "time_loss", "mean_waiting_time")
BEHAVIOR_COLUMNS = ("scenario", "controller", *RESULT_METRICS)
RESULT_COLUMNS = ("scenario", "controller", "log_fraction", "augmentation", "variant", "augment_seed", "learner",
                  "seed",
                  *RESULT_METRICS,
                  "collect_seconds", "augment_seconds", "train_seconds", "evaluate_seconds", "transitions", "dataset",
                  "augmented_dataset", "policy", "evaluation")


@dataclass
class Task:
    stage: str
    key: dict
    args: list[str]
    deps: list[str] = field(default_factory=list)
    uses_torch: bool = False
    cores: int = 1  # the scheduler's slots it holds while it runs (a collection with --workers N runs N SUMOs)
    origin: str = ""  # the grid settings its options come from (named when the stage would refuse them)

    @property
    def hash(self) -> str:
        blob = json.dumps({"stage": self.stage, "key": self.key, "version": tsc_goda.__version__}, sort_keys=True)
        return hashlib.sha256(blob.encode()).hexdigest()[:16]


SECTION_KEYS = {
    "collect": ("samples", "epsilon", "seed", "workers", "subset_seed"),
    "augment": ("profile", "samples", "goal_scale", "top_n", "goal_selection", *GODA_CHOICES, "seed", "seeds",
                "steps", "heun_steps", "precision", "synther_config", "agreement", "support", *GATE_SWITCHES,
                *("synther", "goda", "counterfactual")),
    "evaluate": ("episodes", "seed"),
}
"""what each stage's table of a grid may set ([train] takes any of train's options: its parser checks them)"""
AUGMENT_METHOD_TABLES = ("synther", "goda", "counterfactual")
"""[augment.<method>]: settings for one generator alone (`steps = 20000` for the counterfactual dynamics model while
SynthER and GODA keep the profile's budget); goda's table serves goda_paper too, synther's synther_paper"""
CURVES_KEYS = ("snapshot_every", "episodes", "seed")
"""[curves]: every training run writes a snapshot every `snapshot_every` steps and `tsc_goda.curve` evaluates each one
on `episodes` SUMO episodes from `seed` (default: [evaluate]'s), so the report draws travel-time learning curves"""
GRID_KEYS = ("scenarios", "controllers", "augmentations", "learners", "seeds", "log_fractions",
             "reference_controllers", "view_learners", "learner_variants", "variants", *SECTION_KEYS, "train",
             "observations", "curves")
STAGE_CHECKED = ("tsc_goda.collect", "tsc_goda.augment", "tsc_goda.train", "tsc_goda.evaluate")
"""stages whose command lines the grid puts through the stage's own parser and option checks before it runs any"""


def _not_a_setting(name: str, where: str, key: str, valid) -> UsageError:
    import difflib

    near = difflib.get_close_matches(key, list(valid), n=1)
    hint = f"did you mean '{near[0]}'? " if near else ""
    return UsageError(f"{name}: '{key}' is not a setting of {where}; {hint}valid: {', '.join(valid)}")


def load_grid(path: str | Path) -> dict:
    path = Path(path)
    if not path.is_file():
        raise UsageError(f"grid file '{path}' does not exist")
    try:
        grid = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise UsageError(f"grid file '{path}' is not valid TOML: {exc}") from exc
    if isinstance(grid.get("scenarios"), list):  # a user's .sumocfg, given relative to the grid file
        grid["scenarios"] = [str((path.parent / s).resolve()) if str(s).endswith(".sumocfg") else s
                             for s in grid["scenarios"]]
    return validate_grid(grid, str(path))


def scenario_args(scenario: str) -> list[str]:
    """The command-line options naming a grid's scenario: an embedded name, or a user's .sumocfg (by its path)."""
    return ["--sumocfg", scenario] if str(scenario).endswith(".sumocfg") else ["--scenario", scenario]


SCENARIO_HASH = " sha256:"  # in a .sumocfg scenario's cache key, between its path and its files' digest


def scenario_key(scenario: str) -> str:
    """A scenario as the cache keys hold it: an embedded one by its name; a user's .sumocfg by its path and the
    sha256 of the configuration and every file it names, so that an edited network or route file is run again."""
    if not str(scenario).endswith(".sumocfg"):
        return scenario
    from tsc_goda.scenarios import read_sumocfg

    cfg = read_sumocfg(scenario)
    digest = hashlib.sha256()
    for f in (Path(scenario), cfg["net"], *cfg["routes"], *cfg["additional"]):
        digest.update(Path(f).read_bytes())
    return f"{scenario}{SCENARIO_HASH}{digest.hexdigest()[:16]}"


def weights_key(controller: str, scenario: str) -> dict:
    """What a controller's shipped file adds to its tasks' keys: Advanced-CoLight's weights for an embedded scenario
    by their sha256, so that logs and evaluations made with other weights are not taken from the cache; {} else."""
    if controller != "advanced_colight" or str(scenario).endswith(".sumocfg"):
        return {}
    from behavior_policies.advanced_colight import shipped_weights

    path = shipped_weights(str(scenario))
    if path is None or not path.is_file():  # the stage itself refuses it, naming how to train weights; no cached
        return {"weights_sha256": "none"}  # task from before weights were keyed is taken for it either
    return {"weights_sha256": hashlib.sha256(path.read_bytes()).hexdigest()[:16]}


def validate_grid(grid: dict, name: str = "grid") -> dict:
    from behavior_policies import CONTROLLERS
    from tsc_goda.algos import ALGOS
    from tsc_goda.scenarios import scenario_names

    for key in grid:  # a misspelt setting would otherwise be ignored, and the grid run without it
        if key not in GRID_KEYS:
            raise _not_a_setting(name, "a grid", key, GRID_KEYS)
    for key in ("scenarios", "controllers", "augmentations", "learners", "seeds"):
        if not grid.get(key):
            raise UsageError(f"{name}: '{key}' must be a non-empty list")
    for s in grid["scenarios"]:
        if str(s).endswith(".sumocfg"):
            if not Path(s).is_file():
                raise UsageError(f"{name}: scenario '{s}' (a .sumocfg) does not exist")
        elif s not in scenario_names():
            raise unknown("scenario", s, scenario_names())
    for c in grid["controllers"]:
        if c not in CONTROLLERS:
            raise unknown("controller", c, CONTROLLERS)
    for a in grid["augmentations"]:
        if a not in AUGMENTATIONS:
            raise unknown("augmentation", a, AUGMENTATIONS)
    fractions = grid.setdefault("log_fractions", [1.0])  # the log-size study: smaller logs cut from each log
    if not isinstance(fractions, list) or not fractions or any(
            isinstance(f, bool) or not isinstance(f, int | float) or not 0 < f <= 1 for f in fractions):
        raise UsageError(f"{name}: 'log_fractions' must be a non-empty list of shares in (0, 1]; got {fractions!r}")
    if len(set(map(float, fractions))) != len(fractions):
        raise UsageError(f"{name}: 'log_fractions' repeats a value")
    for c in grid.setdefault("reference_controllers", []):  # evaluated alongside (table columns), not collected
        if c not in CONTROLLERS:
            raise unknown("controller", c, CONTROLLERS)
    named = grid.setdefault("learner_variants", {})
    for ln, v in named.items():  # a named learner: an algorithm with its own training settings
        if not isinstance(v, dict) or v.get("algo") not in ALGOS:
            raise UsageError(f"{name}: [learner_variants.{ln}] needs algo = one of {', '.join(ALGOS)}")
        if ln in ALGOS:
            raise UsageError(f"{name}: [learner_variants.{ln}] would shadow the learner '{ln}'")
    for learner in grid["learners"]:
        if learner not in ALGOS and learner not in named:
            raise unknown("learner", learner, [*ALGOS, *named])
    for section in ("collect", "augment", "train", "evaluate", "observations"):
        if not isinstance(grid.setdefault(section, {}), dict):
            raise UsageError(f"{name}: '{section}' must be a table ([{section}])")
    for section, keys in SECTION_KEYS.items():
        for k in grid[section]:
            if k not in keys:
                raise _not_a_setting(name, f"[{section}]", k, keys)
            if section == "augment" and k in AUGMENT_METHOD_TABLES:
                table, allowed = grid[section][k], [x for x in keys if x not in (*AUGMENT_METHOD_TABLES, "seed",
                                                                                  "seeds")]
                if not isinstance(table, dict):
                    raise UsageError(f"{name}: [augment] {k} must be a table ([augment.{k}])")
                for kk in table:
                    if kk not in allowed:
                        raise _not_a_setting(name, f"[augment.{k}]", kk, allowed)
    for k in ("synther", "goda"):
        for opt in ("agreement", "support"):
            if opt in grid["augment"].get(k, {}):
                raise UsageError(f"{name}: [augment.{k}] {opt}: {opt} applies to the counterfactual method")
    draws = grid["augment"].get("seeds")
    if draws is not None:  # augmentation draws: every augmented training set generated once per seed
        if "seed" in grid["augment"]:
            raise UsageError(f"{name}: [augment] sets both seed and seeds; seeds = [0] is seed = 0")
        if (not isinstance(draws, list) or not draws or any(isinstance(d, bool) or not isinstance(d, int)
                                                              for d in draws) or len(set(draws)) != len(draws)):
            raise UsageError(f"{name}: [augment] seeds must be a non-empty list of distinct integers; got {draws!r}")
    from tsc_goda.env.observations import OBSERVATIONS

    for k, v in grid["observations"].items():
        if k not in ("default", *ALGOS):
            raise _not_a_setting(name, "[observations]", k, ("default", *ALGOS))
        if v not in OBSERVATIONS:
            raise unknown("observation", v, OBSERVATIONS)
    curves = grid.get("curves")
    if curves is not None:
        if not isinstance(curves, dict):
            raise UsageError(f"{name}: 'curves' must be a table ([curves])")
        for k, v in curves.items():
            if k not in CURVES_KEYS:
                raise _not_a_setting(name, "[curves]", k, CURVES_KEYS)
            if isinstance(v, bool) or not isinstance(v, int) or (k != "seed" and v < 1):
                what = "an integer" if k == "seed" else "a positive integer"
                raise UsageError(f"{name}: [curves] {k} must be {what}; got {v!r}")
        if "snapshot_every" not in curves:
            raise UsageError(f"{name}: [curves] needs snapshot_every (the steps between two evaluated snapshots)")
        tables = [grid["train"], *[v for v in grid["train"].values() if isinstance(v, dict)],
                  *grid.get("learner_variants", {}).values()]
        if any(isinstance(t, dict) and "snapshot_every" in t for t in tables):
            raise UsageError(f"{name}: snapshot_every is [curves]' setting; a grid with [curves] may not set it in "
                             "[train] or a learner's table")
    for k, v in grid["train"].items():
        if isinstance(v, dict) and k not in ALGOS:
            raise UsageError(f"{name}: [train.{k}] is not a learner's table (learners: {', '.join(ALGOS)})")
    variants = grid.setdefault("variants", [])
    names = []
    for v in variants:  # ablations: GODA run once per variant, each overriding some [augment] settings
        if not isinstance(v, dict) or not str(v.get("name", "")).strip():
            raise UsageError(f"{name}: every [[variants]] entry needs a name")
        bad = set(v) - {"name", *VARIANT_KEYS}
        if bad:
            raise UsageError(f"{name}: variant '{v['name']}' sets {', '.join(sorted(bad))}; a variant can set "
                             f"{', '.join(VARIANT_KEYS)}")
        flags = [k for k in GATE_SWITCHES if k in v]
        if any(not isinstance(v[k], bool) for k in flags):
            raise UsageError(f"{name}: variant '{v['name']}': {', '.join(flags)} must be true or false")
        if any(v[k] for k in flags) and v.get("conditioning", "agc") != "agc":
            raise UsageError(f"{name}: variant '{v['name']}': gate switches apply to conditioning = \"agc\" only")
        names.append(str(v["name"]))
    if len(set(names)) != len(names):
        raise UsageError(f"{name}: variant names must be unique")
    check_stage_options(grid, name)
    return grid


def check_stage_options(grid: dict, name: str = "grid") -> None:
    """Put every command line the grid would run through its stage's own parser and option checks, so that a value
    a stage refuses (a [train] option train does not have, a threshold out of range) stops the grid when it is
    loaded, not hours later when that stage's turn comes."""
    import importlib

    seen = set()
    for task in (t for wave in plan(grid, Path("cache"))[0] for t in wave):
        stage = task.args[0]
        options = tuple(a for a in task.args[1:] if not a.startswith(("cache/", "cache\\")))  # paths aside
        if stage not in STAGE_CHECKED or (stage, options) in seen:
            continue
        seen.add((stage, options))
        if stage == "tsc_goda.train" and "--synthetic-only" in options and task.args.count("--dataset") < 2:
            raise UsageError(f"{name}: {task.origin} sets synthetic_only, but augmentation 'none' gives it no "
                             "synthetic rows to train on; run it on augmented data only (augmentations without "
                             "'none', or a [learner_variants] learner beside the plain one)")
        module = importlib.import_module(stage)
        try:
            with cli.parse_errors_raise():
                module.check_options(module.parse_args(task.args[1:]))
        except UsageError as exc:
            raise UsageError(f"{name}: {task.origin or 'the grid'} gives `python -m {stage}` an option it refuses: "
                             f"{exc}") from None


SLICEABLE = ("scenarios", "controllers", "log_fractions", "augmentations", "learners", "seeds", "variants")


def slice_grid(grid: dict, only: str) -> dict:
    """The grid restricted to the values named in `only` ('scenarios=jinan_1;controllers=fixed_time,max_pressure')."""
    grid = dict(grid)
    grid.setdefault("view_learners", list(grid["learners"]))  # a learner slice still collects every view
    for part in filter(None, (x.strip() for x in only.split(";"))):
        key, _, values = part.partition("=")
        key = key.strip()
        if key not in SLICEABLE or not values.strip():
            raise UsageError(f"--only '{part}': expected LIST=V1,V2 with LIST one of {', '.join(SLICEABLE)}")
        want = [v.strip() for v in values.split(",") if v.strip()]
        # an ablation's variants by name ('variants=lambda=1.0,cond=none': the name is all after the first '=')
        name = (lambda v: v["name"]) if key == "variants" else str
        have = {name(v): v for v in grid.get(key, [1.0] if key == "log_fractions" else [])}
        if key == "scenarios":
            want = [_scenario_in(v, have) for v in want]
        missing = [v for v in want if v not in have]
        if missing:
            raise UsageError(f"--only: {key} {', '.join(missing)} not in the grid (it has "
                             f"{', '.join(have) or 'none'})")
        grid[key] = [have[v] for v in want]
    return grid


def _scenario_in(value: str, have: dict) -> str:
    """A grid's scenario named as in the grid, by a path to the same .sumocfg (from the working folder), or by the
    report's label (the file name without its suffix) where one scenario has it."""
    if value in have:
        return value
    if value.endswith(".sumocfg"):
        target = Path(value).resolve()
        same = [h for h in have if h.endswith(".sumocfg") and Path(h).resolve() == target]
        if same:
            return same[0]
    from tsc_goda.report import scenario_labels, scenario_name

    labels = scenario_labels(have)  # as the report shows them ('corridor', or 'mine/corridor' for twins)
    exact = [h for h in have if labels[h] == value]
    if len(exact) == 1:
        return exact[0]
    labelled = [h for h in have if h.endswith(".sumocfg") and scenario_name(h) == value]
    if len(labelled) > 1:
        raise UsageError(f"--only: scenario '{value}' is the label of several .sumocfg files ({', '.join(labelled)}); "
                         "name one by its path")
    return labelled[0] if labelled else value


def algo_of(grid: dict, learner: str) -> str:
    return grid.get("learner_variants", {}).get(learner, {}).get("algo", learner)


def train_settings(grid: dict, learner: str) -> dict:
    """[train] for one learner: the shared settings, then its algorithm's [train.ALGO] table, then (a named learner
    of [learner_variants]) its own settings. A learner without either keeps the cache keys it had before."""
    algo = algo_of(grid, learner)
    shared = {k: v for k, v in grid["train"].items() if not isinstance(v, dict)}
    own = {k: v for k, v in grid.get("learner_variants", {}).get(learner, {}).items() if k != "algo"}
    return dict(shared, **grid["train"].get(algo, {}), **own)


def observation_for(grid: dict, learner: str) -> str:
    obs, algo = grid["observations"], algo_of(grid, learner)
    return obs.get(algo, "datalight" if algo == "datalight" else obs.get("default", "amp"))


def plan(grid: dict, cache: Path) -> tuple[list[list[Task]], list[dict]]:
    """Tasks in dependency waves, and the result rows that point at them."""
    col, aug, ev = grid["collect"], grid["augment"], grid["evaluate"]
    waves: list[dict[str, Task]] = [{}, {}, {}, {}]
    rows = []

    def add(wave: int, task: Task) -> Task:
        waves[wave].setdefault(task.hash, task)
        return waves[wave][task.hash]

    def out(task: Task) -> Path:
        return cache / task.stage / task.hash

    episodes = int(ev.get("episodes", 1))
    behavior: dict[str, str] = {}
    for scenario in grid["scenarios"]:
        skey = scenario_key(scenario)
        for controller in dict.fromkeys(grid["controllers"] + grid.get("reference_controllers", [])):
            beh = Task("evaluate", {"scenario": skey, "controller": controller, "episodes": episodes,
                                    "seed": int(ev.get("seed", 100)), **weights_key(controller, scenario)}, [],
                       origin="[evaluate]")
            beh.args = ["tsc_goda.evaluate", *scenario_args(scenario), "--controller", controller, "--episodes",
                        str(episodes), "--seed", str(beh.key["seed"]), "--quiet", "--json", str(out(beh) / "m.json")]
            behavior[controller] = add(0, beh).hash
        for controller in grid["controllers"]:
            # one collection per (scenario, controller) records every observation its learners read
            views = list(dict.fromkeys(observation_for(grid, ln) for ln in grid.get("view_learners",
                                                                                      grid["learners"])))
            # (a single view keeps the key it had before views existed, so such grids keep their caches)
            ck = {"scenario": skey, "controller": controller,
                  **({"observations": views} if len(views) > 1 else {"observation": views[0]}),
                  "samples": int(col.get("samples", 24000)), "epsilon": float(col.get("epsilon", 0.1)),
                  "seed": int(col.get("seed", 0)), **weights_key(controller, scenario)}
            if "datalight" in views and str(scenario).endswith(".sumocfg"):
                ck["serves"] = True  # program phases' datalight view says what each phase serves (older logs do not)
            c = Task("collect", ck, [], cores=max(int(col.get("workers", 1)), 1), origin="[collect]")
            c.args = ["tsc_goda.collect", *scenario_args(scenario), "--controller", controller, "--observation",
                      views[0], "--samples", str(ck["samples"]), "--epsilon", str(ck["epsilon"]), "--seed",
                      str(ck["seed"]), "--workers", str(int(col.get("workers", 1))), "--quiet", "--overwrite",
                      "--out", str(out(c) / "log")]
            # the behaviour controller's travel time comes from its own evaluation (`beh`), so SUMO need not write
            # trip outputs while collecting; the transitions are the same either way, hence not in the key
            c.args.append("--no-travel-time")
            if len(views) > 1:
                c.args += ["--also-observations", ",".join(views[1:])]
            c = add(0, c)
            for fraction in grid.get("log_fractions", [1.0]):
                src = c  # the whole log, or (log-size study) whole trajectories cut from it, nested by seed
                if float(fraction) < 1:
                    sub = Task("subset", {"dataset": c.hash, "fraction": float(fraction),
                                          "seed": int(col.get("subset_seed", 0))}, [], [c.hash])
                    sub.args = ["tsc_goda.data", "subset", "--dataset", str(out(c) / "log" / "dataset.npz"),
                                "--fraction", str(float(fraction)), "--seed", str(sub.key["seed"]), "--quiet",
                                "--overwrite", "--out", str(out(sub) / "log")]
                    src = add(0, sub)
                rows += _log_runs(grid, scenario, controller, c, src, float(fraction), views, behavior, aug,
                                  episodes, ev, add, out)
    return [list(w.values()) for w in waves], rows


def _log_runs(grid, scenario, controller, c, src, fraction, views, behavior, aug, episodes, ev, add, out) -> list:
    """The augment, train and evaluate tasks of one log (`src`: the collection `c` or a subset of it)."""
    rows = []
    skey = scenario_key(scenario)
    # [curves] in every training's key: a curve is written into its training's folder, so one training per curve
    # setting, and a changed setting cannot leave another setting's curve behind a cached curve task
    curves, table = None, grid.get("curves")
    if table:
        curves = {"snapshot_every": int(table["snapshot_every"]),
                  "curve": {"episodes": int(table.get("episodes", 1)),
                            "seed": int(table.get("seed", ev.get("seed", 100)))}}
    for learner in grid["learners"]:
        obs = observation_for(grid, learner)
        trn = train_settings(grid, learner)
        log = out(src) / "log" / ("dataset.npz" if obs == views[0] else f"views/{obs}/dataset.npz")
        runs = [(a_, {"name": ""}) for a_ in grid["augmentations"]
                if a_ != "goda" or not grid["variants"]]
        if "goda" in grid["augmentations"]:
            runs += [("goda", v) for v in grid["variants"]]
        draws = [int(d) for d in aug["seeds"]] if "seeds" in aug else [int(aug.get("seed", 0))]
        runs = [(a_, v, d) for a_, v in runs for d in (draws if a_ != "none" else [None])]
        for augmentation, variant, draw in runs:
            over = {k: v for k, v in variant.items() if k != "name"}
            trn_over = {k: over.pop(k) for k in ("synthetic_weight",) if k in over}
            if augmentation in SYNTHETIC_ONLY:
                trn_over["synthetic_only"] = True
            method = {"goda_paper": "goda", "synther_paper": "synther"}.get(augmentation, augmentation)
            own = aug.get(method, {}) if method in AUGMENT_METHOD_TABLES else {}
            augv = dict({k: v for k, v in aug.items() if k not in AUGMENT_METHOD_TABLES}, **own, **over,
                        **(PAPER_GODA if augmentation == "goda_paper" else {}))
            datasets, a = [str(log)], None
            if augmentation != "none":
                ak = {"dataset": src.hash, **({"observation": obs} if len(views) > 1 else {}),
                      "method": method,
                      "profile": augv.get("profile", "cpu"),
                      "samples": int(augv.get("samples", 20000)),
                      "goal_scale": float(augv.get("goal_scale", 1.2)),
                      "top_n": augv.get("top_n", 0.1),
                      "goal_selection": augv.get("goal_selection", "return"),
                      "seed": draw, "steps": augv.get("steps")}
                if augv.get("heun_steps") is not None:  # only when set: grids from before keep their caches
                    ak["heun_steps"] = int(augv["heun_steps"])
                if augv.get("precision") not in (None, "fp32"):  # likewise: fp32 is the default and keeps the key
                    ak["precision"] = str(augv["precision"])
                for k in GODA_CHOICES:  # only when set
                    if augv.get(k) is not None and ak["method"] == "goda":
                        ak[k] = augv[k]
                for k in GATE_SWITCHES:  # likewise: only a switch that is on enters the key
                    if augv.get(k) and ak["method"] == "goda":
                        ak[k] = True
                if method in ("synther", "counterfactual"):  # no goals
                    for k in ("goal_scale", "top_n", "goal_selection"):
                        ak.pop(k)
                if method == "counterfactual" and augv.get("agreement") is not None:  # only when set
                    ak["agreement"] = float(augv["agreement"])
                if method == "counterfactual":  # always: sets made before the option asked for every phase
                    ak["support"] = str(augv.get("support", "log"))
                    if ak["support"] == "log":  # states drawn until "all"'s pair count (sets before: fewer pairs)
                        ak["fill"] = True
                if method == "synther":  # its own denoiser configuration
                    ak["synther_config"] = augv.get("synther_config",
                                                   "published" if ak["profile"] == "paper" else "matched")
                a = Task("augment", ak, [], [src.hash], uses_torch=True, origin="[augment]" + (
                    f" with [[variants]] '{variant['name']}'" if variant["name"] else ""))
                a.args = ["tsc_goda.augment", "--dataset", str(log), "--method", ak["method"], "--profile",
                          ak["profile"], "--samples", str(ak["samples"]), "--seed", str(ak["seed"]), "--quiet",
                          "--out", str(out(a) / "aug")]
                if ak["method"] == "goda":
                    a.args += ["--goal-scale", str(ak["goal_scale"]), "--top-n", str(ak["top_n"]),
                               "--goal-selection", ak["goal_selection"]]
                    for k in GODA_CHOICES:
                        if k in ak:
                            a.args += [f"--{k.replace('_', '-')}", str(ak[k])]
                    a.args += [f"--{k.replace('_', '-')}" for k in GATE_SWITCHES if k in ak]
                elif method == "synther":
                    a.args += ["--synther-config", ak["synther_config"]]
                if "agreement" in ak:
                    a.args += ["--agreement", str(ak["agreement"])]
                if "support" in ak:
                    a.args += ["--support", ak["support"]]
                if ak["steps"] is not None:
                    a.args += ["--steps", str(ak["steps"])]
                if "heun_steps" in ak:
                    a.args += ["--heun-steps", str(ak["heun_steps"])]
                if "precision" in ak:
                    a.args += ["--precision", ak["precision"]]
                a = add(1, a)
                datasets.append(str(out(a) / "aug" / "dataset.npz"))
            for seed in grid["seeds"]:
                tk = {"algo": algo_of(grid, learner), "datasets": [src.hash] + ([a.hash] if a else []),
                      "steps": int(trn.get("steps", 20000)), "seed": int(seed),
                      "params": {k: v for k, v in dict(trn, **trn_over).items() if k != "steps"}}
                if curves:  # only then in the key: a grid without [curves] keeps its trainings' cache
                    tk.update(curves)
                t = Task("train", tk, [], [src.hash] + ([a.hash] if a else []), uses_torch=True,
                         origin=f"learner '{learner}' ([train], [train.{tk['algo']}]" + (
                             f", [learner_variants.{learner}])" if learner != tk["algo"] else ")"))
                t.args = ["tsc_goda.train", "--algo", tk["algo"], "--steps", str(tk["steps"]), "--seed",
                          str(seed), "--quiet", "--out", str(out(t) / "run")]
                for d in datasets:
                    t.args += ["--dataset", d]
                for k, v in tk["params"].items():  # a true switch (synthetic_only = true) is its flag alone
                    flag = f"--{k.replace('_', '-')}"
                    t.args += [flag] if v is True else [] if v is False else [flag, str(v)]
                if curves:
                    t.args += ["--snapshot-every", str(tk["snapshot_every"])]
                t = add(2, t)
                cur = None
                if curves:  # the curve is written into the training run's folder, where the report reads it
                    ck = {"run": t.hash, **tk["curve"]}
                    cur = Task("curve", ck, [], [t.hash], uses_torch=True, origin="[curves]")
                    cur.args = ["tsc_goda.curve", str(out(t) / "run"), "--episodes", str(ck["episodes"]), "--seed",
                                str(ck["seed"]), "--quiet"]
                    cur = add(3, cur)
                ek = {"policy": t.hash, "scenario": skey, "episodes": episodes,
                      "seed": int(ev.get("seed", 100))}
                e = Task("evaluate", ek, [], [t.hash], uses_torch=True, origin="[evaluate]")
                e.args = ["tsc_goda.evaluate", "--policy", str(out(t) / "run" / "policy.pt"),
                          *scenario_args(scenario), "--episodes", str(episodes), "--seed", str(ek["seed"]), "--quiet",
                          "--json", str(out(e) / "m.json")]
                e = add(3, e)
                rows.append({"scenario": scenario, "controller": controller, "log_fraction": fraction,
                             "augmentation": augmentation, "variant": variant["name"], "augment_seed": draw,
                             "learner": learner,
                             "log": str(log), "seed": seed, "tasks": {
                                 "collect": c.hash, "augment": a.hash if a else None, "train": t.hash,
                                 "evaluate": e.hash, "behavior": behavior[controller],
                                 **({"curve": cur.hash} if cur else {})}})
    return rows


_RUNNING: set[subprocess.Popen] = set()
"""the stage processes this process's run_task calls wait for (a terminated grid passes its SIGTERM on to them)"""


@contextmanager
def stage_threads(workers: int):
    """Threads that each wait for stage processes (`run_task`). Left by an exception, the calls not started are
    cancelled, and on SIGTERM the running stages are terminated too (each removes its staging folder and keeps its
    checkpoint) rather than awaited; on Ctrl-C the terminal has interrupted them already."""
    pool = ThreadPoolExecutor(max_workers=max(workers, 1))
    try:
        yield pool
    except BaseException as exc:
        pool.shutdown(wait=False, cancel_futures=True)
        if isinstance(exc, cli.Terminated):
            for proc in list(_RUNNING):
                proc.terminate()
        raise
    finally:
        pool.shutdown(wait=True)


def run_task(args: list[str], out_dir: str, threads: int, key: dict) -> dict:
    """Run one stage process; on success write task.json (the cache's completion mark) with its wall and CPU
    seconds (the child's and its children's user + system time, from wait4)."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ, OMP_NUM_THREADS=str(threads), MKL_NUM_THREADS=str(threads),
               TSC_GODA_TORCH_THREADS=str(threads))
    cmd = [sys.executable, "-m", *args]
    if args[0] in ("tsc_goda.augment", "tsc_goda.train"):
        cmd += ["--threads", str(threads)]
        resumable = (out / ("aug" if args[0] == "tsc_goda.augment" else "run") / "checkpoint.pt").exists()
        cmd += ["--resume"] if resumable else ["--overwrite"]
    t0 = time.perf_counter()
    with open(out / "stdout.log", "w") as log:
        proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=env)
        _RUNNING.add(proc)
        try:
            _, status, usage = os.wait4(proc.pid, 0)
        finally:
            _RUNNING.discard(proc)
        proc.returncode = os.waitstatus_to_exitcode(status)
    wall = time.perf_counter() - t0
    if proc.returncode != 0:
        tail = "\n".join((out / "stdout.log").read_text(errors="replace").strip().splitlines()[-8:])
        raise StageFailed(f"{args[0]} failed (exit code {proc.returncode}); its log: {out / 'stdout.log'}; it "
                          f"ends:\n{tail}")
    info = {"key": key, "args": args, "wall_seconds": round(wall, 2),
            "cpu_seconds": round(usage.ru_utime + usage.ru_stime, 2), "threads": threads}
    atomic_write_json(out / "task.json", info)
    return info


COST_GUESS = {"collect": 150.0, "subset": 5.0, "augment": 300.0, "train": 45.0, "evaluate": 30.0, "curve": 90.0}
"""seconds per stage on 2 cores (jinan_1, the cpu budgets; results/throughput/): only their order matters"""


def priorities(tasks: list[Task]) -> dict[str, float]:
    """Longest path to the end of the grid through each task (its cost + its longest dependant's): a scheduler
    that starts the highest first starts the collections and augmentations that gate most work early and leaves
    the behaviour evaluations, which nothing waits for, to fill the gaps."""
    by = {t.hash: t for t in tasks}
    dependants: dict[str, list[str]] = {h: [] for h in by}
    for t in tasks:
        for d in t.deps:
            if d in dependants:
                dependants[d].append(t.hash)
    memo: dict[str, float] = {}

    def path(h: str) -> float:
        if h not in memo:
            t = by[h]
            cost = COST_GUESS.get(t.stage, 30.0) * (1.5 if t.key.get("method") == "goda" else 1.0) \
                * (12.0 if t.key.get("algo") == "datalight" else 1.0)  # measured: ~700 s vs CQL's ~45 s
            memo[h] = cost + max((path(x) for x in dependants[h]), default=0.0)
        return memo[h]

    return {h: path(h) for h in by}


def execute(waves: list[list[Task]], cache: Path, executor: str, workers: int, address: str | None = None,
            quiet: bool = False, on_done: Callable[[Task], None] | None = None) -> dict:
    """Run the tasks the cache lacks on `workers` slots (a task holds `Task.cores` of them); `on_done(task)` after
    each one finishes."""
    threads = max(1, (os.cpu_count() or 1) // max(workers, 1))
    every = [t for w in waves for t in w]
    done = {t.hash for t in every if (cache / t.stage / t.hash / "task.json").exists()}
    todo = [t for t in every if t.hash not in done]
    prio = priorities(every)
    stats = {"tasks": len(every), "computed": len(todo), "cached": len(every) - len(todo)}
    infos: list[dict] = []
    bar = cli.progress(len(todo), f"experiment ({executor})", quiet, unit="task")
    failed = None  # the first stage that failed: the grid starts nothing more and says so once the running finish
    # Both executors run one loop: each task is submitted as soon as its inputs exist (not when its whole dependency
    # level has finished), highest priority first, at most `slots` at a time; after a failure nothing more is
    # submitted and the tasks running finish into the cache.
    with ExitStack() as stack:
        if executor == "ray":
            try:
                import ray
            except ImportError as exc:
                raise UsageError("--executor ray needs Ray: pip install 'tsc_goda[ray]'") from exc
            if not ray.is_initialized():
                before = signal.getsignal(signal.SIGTERM)
                ray.init(address=address, num_cpus=None if address else workers, include_dashboard=False,
                         log_to_driver=False)
                signal.signal(signal.SIGTERM, before)  # Ray's own handler aborts the driver with a stack dump
                stack.callback(ray.shutdown)
            remote = ray.remote(num_cpus=1)(run_task)
            # a cluster (--address) runs as many at once as it has CPUs; a local Ray, `workers`
            slots = max(1, int(ray.cluster_resources().get("CPU", workers))) if address else max(workers, 1)
            # a task books its cores on one node: at most the largest node's CPUs (more could never be placed)
            widest = max((int(n.get("Resources", {}).get("CPU", 1)) for n in ray.nodes() if n.get("Alive")),
                         default=1) if address else slots

            def submit(t: Task):
                return remote.options(num_cpus=max(1, min(t.cores, widest))).remote(
                    t.args, str(cache / t.stage / t.hash), threads, t.key)

            def finished_of(handles) -> list:
                return ray.wait(list(handles), num_returns=1)[0]

            def result(handle) -> dict:
                try:
                    return ray.get(handle)
                except StageFailed as exc:  # Ray's wrapper (a StageFailed too) carries the worker's traceback
                    raise (getattr(exc, "cause", None) or exc) from None
        elif executor == "local":
            pool = stack.enter_context(stage_threads(workers))
            slots = max(workers, 1)

            def submit(t: Task):
                return pool.submit(run_task, t.args, str(cache / t.stage / t.hash), threads, t.key)

            def finished_of(handles) -> list:
                return list(wait(handles, return_when=FIRST_COMPLETED)[0])

            def result(handle) -> dict:
                return handle.result()
        else:
            raise unknown("executor", executor, ("local", "ray"))
        pending = {t.hash: t for t in todo}
        running: dict = {}
        while pending or running:
            ready = sorted((t for t in pending.values() if all(d in done for d in t.deps)),
                           key=lambda t: -prio[t.hash])
            # highest first while its cores fit; one that does not fit waits for them and nothing lower passes it
            # (a lower one could take each freed core in turn and starve it); one wider than `slots` runs alone
            for t in ready:
                if running and sum(r.cores for r in running.values()) + t.cores > slots:
                    break
                del pending[t.hash]
                running[submit(t)] = t
            if not running:
                raise RuntimeError(f"{len(pending)} task(s) wait for inputs no task makes")
            for handle in finished_of(running):
                t = running.pop(handle)
                try:
                    infos.append(dict(result(handle), kind=task_kind(t), stage=t.stage))
                except StageFailed as exc:  # start nothing more; the tasks running finish into the cache
                    failed = failed or exc
                    if running and not quiet:
                        bar.write(f"{t.args[0]} failed: waiting for the {len(running)} task(s) still running to "
                                  "finish into the cache", file=sys.stderr)
                    pending.clear()
                    continue
                done.add(t.hash)
                bar.update(1)
                if on_done:
                    on_done(t)
    bar.close()
    if failed:
        raise StageFailed(f"{failed}\n(the tasks that finished are in the cache and results.csv; run the same "
                          "command again to continue)")
    stats["stage_seconds"] = {}
    for i in infos:
        st = i["stage"]
        stats["stage_seconds"][st] = round(stats["stage_seconds"].get(st, 0.0) + i["wall_seconds"], 1)
    stats["cpu_seconds"] = round(sum(i.get("cpu_seconds", 0.0) for i in infos), 1)
    kinds: dict[str, dict] = {}
    for i in infos:
        k = kinds.setdefault(i["kind"], {"tasks": 0, "wall_seconds": 0.0})
        k["tasks"] += 1
        k["wall_seconds"] = round(k["wall_seconds"] + i["wall_seconds"], 1)
    stats["kind_seconds"] = kinds
    return stats


def task_kind(t: Task) -> str:
    """What a task is, in a few words ("train datalight", "augment goda datalight", "evaluate policy")."""
    k = t.key
    if t.stage == "augment":
        return f"augment {k.get('method')} {k.get('observation', '')}".strip()
    if t.stage == "train":
        return f"train {k.get('algo')}"
    if t.stage == "evaluate":
        return "evaluate policy" if "policy" in k else "evaluate controller"
    return t.stage


def _log_transitions(log: str) -> int | None:
    """Transitions of a real log, from its metadata (recorded in results.csv: the cache it sits in may be gone when
    the report is regenerated)."""
    meta = Path(log).with_name("metadata.json")
    if not meta.is_file():
        return None
    return json.loads(meta.read_text()).get("counts", {}).get("transitions")


def collect_results(rows: list[dict], cache: Path, finished_only: bool = False) -> list[dict]:
    """One results.csv row per planned run; `finished_only`: only the runs whose evaluation has finished (while
    the grid still runs, or after it failed)."""
    out = []
    for r in rows:
        tk = r["tasks"]
        if finished_only and not (cache / "evaluate" / tk["evaluate"] / "task.json").exists():
            continue

        def info(stage, h):
            p = cache / stage / h / "task.json" if h else None
            return json.loads(p.read_text()) if p and p.exists() else {}

        m = json.loads((cache / "evaluate" / tk["evaluate"] / "m.json").read_text())
        out.append({
            "scenario": r["scenario"], "controller": r["controller"], "log_fraction": r["log_fraction"],
            "augmentation": r["augmentation"],
            "variant": r["variant"], "augment_seed": r.get("augment_seed"), "learner": r["learner"],
            "seed": r["seed"],
            **{k: m.get(k) for k in RESULT_METRICS},
            "collect_seconds": info("collect", tk["collect"]).get("wall_seconds"),
            "augment_seconds": info("augment", tk["augment"]).get("wall_seconds"),
            "train_seconds": info("train", tk["train"]).get("wall_seconds"),
            "evaluate_seconds": info("evaluate", tk["evaluate"]).get("wall_seconds"),
            "transitions": _log_transitions(r["log"]),
            "dataset": r["log"],
            "augmented_dataset": str(cache / "augment" / tk["augment"] / "aug" / "dataset.npz")
            if tk["augment"] else "",
            "policy": str(cache / "train" / tk["train"] / "run" / "policy.pt"),
            "evaluation": str(cache / "evaluate" / tk["evaluate"] / "m.json"),
        })
    return out


def behavior_results(grid: dict, waves, cache: Path, finished_only: bool = False) -> list[dict]:
    rows = []
    for t in waves[0]:
        if finished_only and not (cache / t.stage / t.hash / "task.json").exists():
            continue
        if t.stage == "evaluate" and "controller" in t.key:
            m = json.loads((cache / "evaluate" / t.hash / "m.json").read_text())
            rows.append({"scenario": t.key["scenario"].split(SCENARIO_HASH)[0], "controller": t.key["controller"],
                         **{k: m.get(k) for k in RESULT_METRICS}})
    return rows


def write_csv(path: Path, rows: list[dict], columns) -> None:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=list(columns))
    w.writeheader()
    w.writerows(rows)
    atomic_write_bytes(path, lambda f: f.write(buf.getvalue().encode()))


PROVENANCE_PACKAGES = ("torch", "numpy", "pandas", "eclipse-sumo", "libsumo", "sumolib", "pettingzoo")


def cpu_model() -> str:
    """The CPU's model name ('AMD EPYC', 'Intel(R) Xeon(R) ...'; platform.processor() where /proc/cpuinfo is
    missing, 'unknown' where that is empty too)."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.lower().startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def changed_since(start: dict) -> dict:
    """For a script that writes its results into the checkout: {"code_changed_during_run": the commit now} where
    the commit moved since `start` (its code_identity() as it began), else {}. Only the commit is compared: the
    script's own outputs are uncommitted changes by then."""
    now = code_identity()["commit"]
    return {"code_changed_during_run": {"commit": now}} if now != start.get("commit") else {}


def code_identity() -> dict:
    """The code's git commit, whether the checkout has uncommitted changes to tracked files, and if so the sha256
    of `git diff HEAD` (which changes: tells two runs of one dirty checkout apart). Cheap: three git calls."""
    root = Path(tsc_goda.__file__).resolve().parents[1]
    git = ["git", "-C", str(root)]
    head = subprocess.run([*git, "rev-parse", "HEAD"], capture_output=True, text=True)
    commit = head.stdout.strip() if head.returncode == 0 else None
    dirty = diff = None
    if commit:
        status = subprocess.run([*git, "status", "--porcelain", "--untracked-files=no"], capture_output=True,
                                text=True)
        dirty = bool(status.stdout.strip()) if status.returncode == 0 else None
        if dirty:
            changes = subprocess.run([*git, "diff", "HEAD"], capture_output=True)
            diff = hashlib.sha256(changes.stdout).hexdigest() if changes.returncode == 0 else None
    return {"commit": commit, "uncommitted_changes": dirty, **({"uncommitted_diff_sha256": diff} if diff else {})}


def provenance(command: list[str] | None = None, code: dict | None = None) -> dict:
    """What produced a result: the code (`code`, default `code_identity()` now), the versions of Python, tsc_goda
    and the packages that decide the numbers, the machine, the CPU (its model and the vector instructions torch's
    kernels use: float results of the diffusion and learner stages differ between CPUs whose kernels differ, so a run
    reproduces to the digit on a like machine only), and the command line."""
    def version(pkg: str) -> str | None:
        try:
            return metadata.version(pkg)
        except metadata.PackageNotFoundError:
            return None

    try:  # the grid's parent process does not load torch; its stage processes do, on this machine's device
        import torch

        gpu = torch.cuda.get_device_name(0) if torch.cuda.is_available() else None
        kernels = torch.backends.cpu.get_cpu_capability()
    except ImportError:
        gpu, kernels = None, None
    return {**(code_identity() if code is None else code),
            "versions": {"python": platform.python_version(), "tsc_goda": tsc_goda.__version__,
                         **{k: version(k) for k in PROVENANCE_PACKAGES}},
            "machine": f"{platform.machine()}, {os.cpu_count() or 1} cores, " + (gpu or "no GPU"),
            "cpu": cpu_model() + (f" (torch kernels: {kernels})" if kernels else ""),
            "command": command}


def machine_cpu_times(stat: str | None = None) -> tuple[int, int] | None:
    """(busy, total) clock ticks of all this machine's cores since boot, from /proc/stat's first line (Linux), or
    None where there is none. Busy = total - idle - iowait; guest time is already inside user/nice."""
    if stat is None:
        try:
            stat = Path("/proc/stat").read_text()
        except OSError:
            return None
    fields = stat.splitlines()[0].split() if stat.strip() else []
    if not fields or fields[0] != "cpu":
        return None
    ticks = [int(v) for v in fields[1:9]]  # user nice system idle iowait irq softirq steal
    total = sum(ticks)
    return total - ticks[3] - ticks[4], total


def machine_utilisation(before: tuple[int, int] | None, after: tuple[int, int] | None) -> float | None:
    """Share of the machine's core-time busy between two `machine_cpu_times` readings, whoever used it: beside the
    grid's own cpu_utilisation it tells a grid that shared the cores (both low: the cores idled; the machine's
    high: another job held them) from one that left them idle."""
    if before is None or after is None or after[1] <= before[1]:
        return None
    return round((after[0] - before[0]) / (after[1] - before[1]), 3)


def run_grid(grid: dict, out: Path, executor: str = "local", workers: int = 1, address: str | None = None,
             quiet: bool = False, only: str | None = None, command: list[str] | None = None) -> dict:
    out.mkdir(parents=True, exist_ok=True)
    cache = out / "cache"
    waves, rows = plan(grid, cache)
    # the code that runs the grid is the code at its start; a checkout changed while it ran is flagged at the end
    code = code_identity()
    t0, ticks0 = time.perf_counter(), machine_cpu_times()

    def reached() -> None:  # the rows of the evaluations finished so far, cached ones included
        write_csv(out / "results.csv", collect_results(rows, cache, finished_only=True), RESULT_COLUMNS)
        write_csv(out / "behavior.csv", behavior_results(grid, waves, cache, finished_only=True), BEHAVIOR_COLUMNS)

    # results.csv and behavior.csv grow as evaluations finish: a grid that fails or is interrupted leaves every
    # result it reached
    try:
        stats = execute(waves, cache, executor, workers, address, quiet,
                        on_done=lambda task: reached() if task.stage == "evaluate" else None)
    except (StageFailed, KeyboardInterrupt):
        reached()
        raise
    stats["machine_utilisation"] = machine_utilisation(ticks0, machine_cpu_times()) if stats["computed"] else None
    results = collect_results(rows, cache)
    write_csv(out / "results.csv", results, RESULT_COLUMNS)
    write_csv(out / "behavior.csv", behavior_results(grid, waves, cache), BEHAVIOR_COLUMNS)
    stats["wall_seconds"] = round(time.perf_counter() - t0, 2)
    stats["cores"] = os.cpu_count() or 1
    # busy core-seconds / available core-seconds over the grid's wall time (computed tasks only)
    stats["cpu_utilisation"] = round(stats["cpu_seconds"] / max(stats["wall_seconds"] * stats["cores"], 1e-9), 3) \
        if stats["computed"] else None
    prov, end = provenance(command, code), code_identity()
    if end != code:  # stages started after the change ran the changed code
        prov["code_changed_during_grid"] = end
    atomic_write_json(out / "grid.json", {"grid": grid, "only": only, "executor": executor, "workers": workers,
                                          **stats, "provenance": prov})
    return stats


def build_parser() -> argparse.ArgumentParser:
    p = cli.parser("python -m tsc_goda.experiment", __doc__.splitlines()[0])
    p.add_argument("grid", help="grid file (TOML), e.g. experiments/smoke.toml")
    p.add_argument("--executor", default="local", choices=("local", "ray"))
    p.add_argument("--address", default=None, help="Ray cluster address HOST:PORT (default: a local Ray)")
    p.add_argument("--workers", type=int, default=2, help="parallel tasks (local) / CPUs of a local Ray")
    p.add_argument("--out", required=True, help="results folder (re-use it to resume or extend a grid)")
    p.add_argument("--only", default=None, metavar="LIST=V1,V2[;LIST=...]",
                   help="run a slice of the grid, e.g. 'scenarios=jinan_1;controllers=fixed_time' (lists: "
                        f"{', '.join(SLICEABLE)}); a slice's tasks have the whole grid's cache keys, so slices run "
                        "into one --out add up to the whole grid")
    p.add_argument("--quiet", action="store_true")
    return p


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    grid = load_grid(args.grid)
    if args.only:
        grid = slice_grid(grid, args.only)
    stats = run_grid(grid, Path(args.out), args.executor, args.workers, args.address, args.quiet, args.only,
                     ["python", "-m", "tsc_goda.experiment", *(sys.argv[1:] if argv is None else argv)])
    print(f"{stats['tasks']} tasks: {stats['computed']} computed, {stats['cached']} from cache, "
          f"{stats['wall_seconds']} s; results in {Path(args.out) / 'results.csv'}")
    if stats["computed"]:
        print(f"cpu_utilisation={stats['cpu_utilisation']} ({stats['cpu_seconds']} busy core-seconds of "
              f"{stats['wall_seconds'] * stats['cores']:.0f} on {stats['cores']} cores; the machine's cores "
              f"{stats['machine_utilisation']} busy, whoever used them); stage seconds: "
              + ", ".join(f"{k} {v}" for k, v in stats["stage_seconds"].items()))
    return 0


if __name__ == "__main__":
    raise SystemExit(cli.run_main(main, interrupted=cli.RESUME_CACHE))
