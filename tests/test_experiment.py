import csv
import json
import os
import re
from pathlib import Path

import pytest

from tests.conftest import ROOT, interrupt_when, run_cli
from tsc_goda.errors import UsageError
from tsc_goda.experiment import load_grid, run_grid, validate_grid


def _grid(seeds=(0,)):
    return validate_grid({
        "scenarios": ["single_intersection"], "controllers": ["fixed_time"], "augmentations": ["none", "goda"],
        "learners": ["cql"], "seeds": list(seeds),
        "collect": {"samples": 48, "epsilon": 0.2},
        "augment": {"profile": "test", "samples": 128, "steps": 100, "top_n": 0.5},
        "train": {"steps": 100, "log_every": 50},
        "evaluate": {"episodes": 1},
    })


def _rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


@pytest.fixture(scope="module")
def local_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("grid") / "local"
    stats = run_grid(_grid(), out, "local", workers=2, quiet=True)
    return out, stats


def test_grid_results_have_one_row_per_run(local_run):
    out, stats = local_run
    rows = _rows(out / "results.csv")
    assert len(rows) == 2 and {r["augmentation"] for r in rows} == {"none", "goda"}
    assert {r["augmentation"]: r["augment_seed"] for r in rows} == {"none": "", "goda": "0"}  # the draw
    for r in rows:
        assert float(r["average_travel_time"]) > 0 and float(r["train_seconds"]) > 0
        assert r["policy"].endswith("policy.pt")
        # the log's size travels with the results (the report needs it once the cache is gone)
        meta = json.loads(Path(r["dataset"]).with_name("metadata.json").read_text())
        assert int(r["transitions"]) == meta["counts"]["transitions"] > 0
    assert stats["computed"] == stats["tasks"] == 7  # behaviour eval, collect, augment, 2 train, 2 evaluate
    # utilisation = busy core-seconds (the stage processes' CPU time) / available core-seconds
    assert stats["cpu_seconds"] > 0 and 0 < stats["cpu_utilisation"] <= 1.05
    assert stats["cpu_utilisation"] == pytest.approx(stats["cpu_seconds"] / (stats["wall_seconds"] * stats["cores"]),
                                                     abs=1e-3)
    # the machine's cores were at least as busy as the grid kept them (its stage processes ran on them)
    assert stats["cpu_utilisation"] - 0.05 <= stats["machine_utilisation"] <= 1.0
    assert json.loads((out / "grid.json").read_text())["machine_utilisation"] == stats["machine_utilisation"]
    assert set(stats["stage_seconds"]) == {"collect", "augment", "train", "evaluate"}
    assert len(_rows(out / "behavior.csv")) == 1


def test_machine_utilisation_reads_busy_and_idle_ticks():
    from tsc_goda.experiment import machine_cpu_times, machine_utilisation

    # /proc/stat: user nice system idle iowait irq softirq steal guest guest_nice
    before = machine_cpu_times("cpu  100 0 50 800 50 0 0 0 0 0\ncpu0 50 0 25 400 25 0 0 0 0 0\n")
    after = machine_cpu_times("cpu  400 0 150 900 50 0 0 0 0 0\ncpu0 200 0 75 450 25 0 0 0 0 0\n")
    assert before == (150, 1000) and after == (550, 1500)
    assert machine_utilisation(before, after) == 0.8  # 400 busy ticks of 500
    assert machine_utilisation(None, after) is None and machine_cpu_times("") is None


def test_grid_json_records_what_produced_the_results(local_run):
    """grid.json carries the provenance a committed result needs: the code's commit, the package versions that decide
    the numbers, the machine."""
    import subprocess

    import torch

    out, _ = local_run
    prov = json.loads((out / "grid.json").read_text())["provenance"]
    head = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "HEAD"], capture_output=True, text=True)
    assert prov["commit"] == (head.stdout.strip() if head.returncode == 0 else None)
    assert ("uncommitted_diff_sha256" in prov) == bool(prov["uncommitted_changes"])  # which changes, when any
    assert prov["versions"]["torch"] == torch.__version__ and prov["versions"]["libsumo"]
    assert f"{os.cpu_count()} cores" in prov["machine"]
    # the CPU and torch's kernel level: runs reproduce to the digit only between like CPUs
    assert prov["cpu"].endswith(f"(torch kernels: {torch.backends.cpu.get_cpu_capability()})")
    assert prov["cpu"] != f" (torch kernels: {torch.backends.cpu.get_cpu_capability()})"


def test_grid_json_records_the_code_at_the_grids_start_and_flags_a_change(local_run, tmp_path, monkeypatch):
    """A long grid's provenance is the checkout its stages started from, not the one it finished in; a checkout
    changed while the grid ran is flagged with what it became. (The grid re-run from its cache: no stage runs.)"""
    import shutil

    from tsc_goda import experiment

    out = tmp_path / "again"
    shutil.copytree(local_run[0], out)
    seen = iter([{"commit": "aaa", "uncommitted_changes": False}, {"commit": "aaa", "uncommitted_changes": False},
                 {"commit": "aaa", "uncommitted_changes": False},
                 {"commit": "aaa", "uncommitted_changes": True, "uncommitted_diff_sha256": "d1"}])
    monkeypatch.setattr(experiment, "code_identity", lambda: next(seen))
    run_grid(_grid(), out, "local", workers=1, quiet=True)
    prov = json.loads((out / "grid.json").read_text())["provenance"]
    assert prov["commit"] == "aaa" and not prov["uncommitted_changes"] and "code_changed_during_grid" not in prov
    run_grid(_grid(), out, "local", workers=1, quiet=True)
    prov = json.loads((out / "grid.json").read_text())["provenance"]
    assert prov["commit"] == "aaa" and not prov["uncommitted_changes"]
    assert prov["code_changed_during_grid"] == {"commit": "aaa", "uncommitted_changes": True,
                                                "uncommitted_diff_sha256": "d1"}


def test_grid_reports_what_the_stages_measure_on_its_evaluation_seeds(local_run, tmp_path):
    """Each row's travel times are those of its policy evaluated by hand on the grid's evaluation seed (100, disjoint
    from the collection seeds), and the behaviour row is the controller's own."""
    out, _ = local_run
    row = next(r for r in _rows(out / "results.csv") if r["augmentation"] == "goda")
    run_cli("tsc_goda.evaluate", "--policy", row["policy"], "--scenario", "single_intersection", "--seed", "100",
            "--json", tmp_path / "p.json", "--quiet", check=True)
    by_hand = json.loads((tmp_path / "p.json").read_text())
    for k in ("average_travel_time", "delay_inclusive_travel_time", "insertion_backlog", "scheduled"):
        assert float(row[k]) == pytest.approx(by_hand[k]), k
    beh = _rows(out / "behavior.csv")[0]
    run_cli("tsc_goda.evaluate", "--controller", "fixed_time", "--scenario", "single_intersection", "--seed", "100",
            "--json", tmp_path / "b.json", "--quiet", check=True)
    assert float(beh["average_travel_time"]) == pytest.approx(json.loads((tmp_path / "b.json").read_text())[
        "average_travel_time"])


def test_rerun_is_all_cached_and_extension_computes_only_the_new(local_run, tmp_path):
    out, _ = local_run
    before = (out / "results.csv").read_text()
    again = run_grid(_grid(), out, "local", workers=2, quiet=True)
    assert again["computed"] == 0 and (out / "results.csv").read_text() == before
    # a crash after one task: its completion mark is missing, so only it runs again
    marks = sorted((out / "cache" / "train").glob("*/task.json"))
    marks[0].unlink()
    resumed = run_grid(_grid(), out, "local", workers=2, quiet=True)
    assert resumed["computed"] == 1
    extended = run_grid(_grid(seeds=(0, 1)), out, "local", workers=2, quiet=True)
    assert extended["computed"] == 4  # two trainings and two evaluations for seed 1
    assert len(_rows(out / "results.csv")) == 4


def test_curves_snapshot_every_training_and_evaluate_each_snapshot_for_the_report(local_run, tmp_path):
    """[curves]: each training run writes snapshots and a curve task evaluates them into the run's
    travel_time_curve.csv, which the report draws as travel-time learning curves; the other tasks (collect,
    augment, evaluations of the behaviour controller) come from the cache, and a grid without [curves] keeps its
    trainings' cache keys."""
    import shutil

    from tsc_goda.experiment import plan
    from tsc_goda.report import make_report

    out, _ = local_run
    grid = _grid()
    with_curves = validate_grid(dict(_grid(), curves={"snapshot_every": 50}))
    trains = {t.hash for w in plan(grid, tmp_path)[0] for t in w if t.stage == "train"}
    waves = plan(with_curves, tmp_path)[0]
    curve_trains = [t for w in waves for t in w if t.stage == "train"]
    assert all(t.args[t.args.index("--snapshot-every") + 1] == "50" for t in curve_trains)
    assert trains <= {p.name for p in (out / "cache" / "train").iterdir()}  # without [curves]: the keys as before
    assert not trains & {t.hash for t in curve_trains}  # snapshots are in the key: those runs are trained again
    curves = [t for w in waves for t in w if t.stage == "curve"]
    assert sorted(c.deps[0] for c in curves) == sorted(t.hash for t in curve_trains)
    assert {(c.key["episodes"], c.key["seed"]) for c in curves} == {(1, 100)}  # [evaluate]'s seed by default
    run = tmp_path / "curves"
    shutil.copytree(out / "cache", run / "cache")
    stats = run_grid(with_curves, run, "local", workers=2, quiet=True)
    assert stats["computed"] == 6  # 2 trainings, their 2 evaluations and 2 curves
    for r in _rows(run / "results.csv"):
        steps = [int(row["step"]) for row in _rows(Path(r["policy"]).with_name("travel_time_curve.csv"))]
        assert steps == [0, 50, 100]
    names = {p.name for p in make_report(run, tmp_path / "rep")["figures"]}
    assert "travel_time_curves_single_intersection_fixed_time.png" in names
    for bad, message in (({"episodes": 2}, "[curves] needs snapshot_every"),
                         ({"snapshot_every": 0}, "[curves] snapshot_every must be a positive integer; got 0"),
                         ({"snapshot_every": 50, "episode": 2}, "'episode' is not a setting of [curves]")):
        with pytest.raises(UsageError, match=re.escape(message)):
            validate_grid(dict(_grid(), curves=bad))
    with pytest.raises(UsageError, match=re.escape("snapshot_every is [curves]' setting")):
        validate_grid(dict(_grid(), curves={"snapshot_every": 50}, train={"steps": 100, "snapshot_every": 10}))
    # another curve setting is another training, so a cached curve never stands for another setting's
    other = validate_grid(dict(_grid(), curves={"snapshot_every": 50, "seed": 200}))
    assert not {t.hash for w in plan(other, tmp_path)[0] for t in w if t.stage == "train"} & {
        t.hash for t in curve_trains}


def test_ray_executor_gives_the_local_results(local_run, tmp_path):
    pytest.importorskip("ray")
    out, _ = local_run
    ray_out = tmp_path / "ray"
    run_grid(_grid(), ray_out, "ray", workers=2, quiet=True)
    local = {(r["augmentation"], r["seed"]): r["average_travel_time"] for r in _rows(out / "results.csv")
             if r["seed"] == "0"}
    remote = {(r["augmentation"], r["seed"]): r["average_travel_time"] for r in _rows(ray_out / "results.csv")}
    assert local == remote


def test_ray_executor_names_the_failed_stage_without_rays_traceback(local_run, tmp_path):
    """A stage that fails under Ray surfaces as the local executor's message (which stage, its log, how its log
    ends), not Ray's wrapper with the worker's traceback; the cached rows stay in results.csv."""
    pytest.importorskip("ray")
    import shutil

    from tsc_goda.errors import StageFailed

    out = tmp_path / "ray_failing"
    shutil.copytree(local_run[0] / "cache", out / "cache")  # CQL seed 0 cached
    grid = _grid()
    grid["learners"] = ["cql", "bcq_bad"]  # a real failure of the real stage: train's loss is NaN at its first step
    grid["learner_variants"] = {"bcq_bad": {"algo": "bcq", "inject_nan_at_step": 0}}
    with pytest.raises(StageFailed) as caught:
        run_grid(validate_grid(grid), out, "ray", workers=2, quiet=True)
    err = str(caught.value)
    assert err.startswith("tsc_goda.train failed (exit code 2); its log: "), err
    assert "training diverged (loss nan) at step 0" in err and "run the same command again" in err
    assert "Traceback" not in err and "Ray" not in err, err
    assert type(caught.value) is StageFailed
    rows = _rows(out / "results.csv")
    assert sorted((r["learner"], r["augmentation"]) for r in rows) == [("cql", "goda"), ("cql", "none")]


def test_grid_files_shipped_are_valid():
    for name in ("smoke.toml", "paper_tsc.toml"):
        grid = load_grid(ROOT / "experiments" / name)
        assert set(grid["augmentations"]) == {"none", "synther", "goda"}
    paper = load_grid(ROOT / "experiments" / "paper_tsc.toml")
    assert len(paper["scenarios"]) == 5 and len(paper["seeds"]) == 3 and paper["augment"]["profile"] == "paper"


def test_bad_grid_names_the_bad_value(tmp_path):
    bad = tmp_path / "g.toml"
    bad.write_text('scenarios = ["x"]\ncontrollers=["fixed_time"]\naugmentations=["none"]\nlearners=["cql"]\n'
                   'seeds=[0]\n')
    with pytest.raises(UsageError, match="unknown scenario 'x'"):
        load_grid(bad)
    (tmp_path / "h.toml").write_text("scenarios = [")
    with pytest.raises(UsageError, match="not valid TOML"):
        load_grid(tmp_path / "h.toml")
    assert json.dumps(_grid())  # grids are plain data


@pytest.mark.parametrize("change, message", [
    ({"seed": [1]}, "'seed' is not a setting of a grid; did you mean 'seeds'?"),
    ({"collect": {"sample": 10}}, "'sample' is not a setting of [collect]; did you mean 'samples'?"),
    ({"augment": {"goal_scal": 1.0}}, "'goal_scal' is not a setting of [augment]; did you mean 'goal_scale'?"),
    ({"evaluate": {"episode": 3}}, "'episode' is not a setting of [evaluate]; did you mean 'episodes'?"),
    ({"observations": {"cq": "amp"}}, "'cq' is not a setting of [observations]"),
    ({"train": {"stepz": 3}}, "learner 'cql' ([train], [train.cql]) gives `python -m tsc_goda.train` an option it "
                              "refuses: unrecognized arguments: --stepz 3"),
    ({"train": {"log_every": 0}}, "--log-every must be positive; got 0"),
    ({"learners": ["cql", "bcq_bad"], "learner_variants": {"bcq_bad": {"algo": "bcq", "bcq_threshold": 2.0}}},
     "learner 'bcq_bad' ([train], [train.bcq], [learner_variants.bcq_bad]) gives `python -m tsc_goda.train` an "
     "option it refuses: --bcq-threshold must be in (0, 1]; got 2.0"),
    ({"collect": {"epsilon": 3}}, "[collect] gives `python -m tsc_goda.collect` an option it refuses: --epsilon must "
                                  "be in [0, 1]; got 3.0"),
    ({"augment": {"steps": 0}}, "[augment] gives `python -m tsc_goda.augment` an option it refuses: --steps must be "
                                "positive; got 0"),
    ({"variants": [{"name": "far", "goal_scale": -1}]},
     "[augment] with [[variants]] 'far' gives `python -m tsc_goda.augment` an option it refuses: --goal-scale must "
     "be positive"),
    ({"evaluate": {"episodes": 0}}, "[evaluate] gives `python -m tsc_goda.evaluate` an option it refuses: "
                                    "--episodes must be positive; got 0"),
    ({"train": {"synthetic_only": True}}, "learner 'cql' ([train], [train.cql]) sets synthetic_only, but "
                                          "augmentation 'none' gives it no synthetic rows"),
])
def test_a_grid_a_stage_would_refuse_fails_when_loaded_naming_the_setting(tmp_path, change, message):
    """A misspelt setting is refused rather than ignored, and a value a stage refuses stops the grid when it is
    loaded (the stage's own parser and checks, run on each command line the grid would start), not when that
    stage's turn comes; nothing runs."""
    grid = {k: v for k, v in _grid().items() if k in ("scenarios", "controllers", "augmentations", "learners",
                                                        "seeds", "collect", "augment", "train", "evaluate")}
    grid.update(change)
    with pytest.raises(UsageError) as caught:
        validate_grid(grid, "g.toml")
    assert str(caught.value).startswith("g.toml: ") and message in str(caught.value), caught.value


def test_a_grid_with_a_refused_setting_exits_2_before_any_stage(tmp_path):
    toml = tmp_path / "g.toml"
    toml.write_text('scenarios = ["single_intersection"]\ncontrollers = ["fixed_time"]\naugmentations = ["none"]\n'
                    'learners = ["cql"]\nseeds = [0]\n[train]\nsteps = 100\nbatch_size = 0\n')
    res = run_cli("tsc_goda.experiment", toml, "--out", tmp_path / "out")
    assert res.returncode == 2, res.stderr
    assert res.stderr.strip() == (f"error: {toml}: learner 'cql' ([train], [train.cql]) gives `python -m "
                                  "tsc_goda.train` an option it refuses: --batch-size must be positive; got 0")
    assert not (tmp_path / "out").exists()


def test_a_true_train_switch_reaches_train_as_its_flag(tmp_path):
    from tsc_goda.experiment import plan

    grid = dict(_grid(), augmentations=["goda"], train={"steps": 100, "synthetic_only": True})
    trains = [t for wave in plan(validate_grid(grid), tmp_path)[0] for t in wave if t.stage == "train"]
    assert trains and all(t.args.count("--synthetic-only") == 1 and "True" not in t.args for t in trains)
    assert all(t.key["params"] == {"synthetic_only": True} for t in trains)  # the cache key keeps the setting
    off = dict(_grid(), train={"steps": 100, "synthetic_only": False})
    assert not any("--synthetic-only" in t.args for wave in plan(validate_grid(off), tmp_path)[0] for t in wave)


def test_variants_run_goda_once_each_and_keep_old_cache_keys(tmp_path):
    from tsc_goda.experiment import load_grid, plan

    base = (ROOT / "experiments" / "smoke.toml").read_text()
    plain = tmp_path / "plain.toml"
    plain.write_text(base)
    with_variants = tmp_path / "variants.toml"
    with_variants.write_text(base + '\n[[variants]]\nname = "l1"\ngoal_scale = 1.0\n\n[[variants]]\nname = "l15"\n'
                             'goal_scale = 1.5\nsynthetic_weight = 0.25\n')
    waves_p, rows_p = plan(load_grid(plain), tmp_path / "c")
    waves_v, rows_v = plan(load_grid(with_variants), tmp_path / "c")
    goda_p = [t for t in waves_p[1] if t.key["method"] == "goda"]
    goda_v = [t for t in waves_v[1] if t.key["method"] == "goda"]
    assert len(goda_p) == 2 and len(goda_v) == 4  # per observation (amp, datalight) x variant
    scales = sorted(t.args[t.args.index("--goal-scale") + 1] for t in goda_v)
    assert scales == ["1.0", "1.0", "1.5", "1.5"]
    # runs without variants keep their cache entries: the same task hashes as before variants existed
    synther_p = {t.hash for t in waves_p[1] if t.key["method"] == "synther"}
    assert synther_p == {t.hash for t in waves_v[1] if t.key["method"] == "synther"}
    assert set(goda_p[0].key) == {"dataset", "observation", "method", "profile", "samples", "goal_scale", "top_n",
                                  "goal_selection", "seed", "steps"}  # variant-only settings stay out of the key
    # [augment] heun_steps: in the key and on the command line when set (both methods), absent otherwise
    heun = load_grid(plain)
    heun["augment"] = dict(heun["augment"], heun_steps=16)
    augs = [t for t in plan(heun, tmp_path / "c")[0][1] if t.stage == "augment"]
    assert {t.key["method"] for t in augs} == {"goda", "synther"}
    assert all(t.key["heun_steps"] == 16 and t.args[t.args.index("--heun-steps") + 1] == "16" for t in augs)
    assert not {t.hash for t in augs} & {t.hash for t in waves_p[1]}
    assert all("--heun-steps" not in t.args for t in waves_p[1] if t.stage == "augment")
    # [augment] precision: bf16 enters the key and the command line; fp32 (the default) leaves both as they were
    for precision, changed in (("bf16", True), ("fp32", False)):
        g = load_grid(plain)
        g["augment"] = dict(g["augment"], precision=precision)
        augs = [t for t in plan(g, tmp_path / "c")[0][1] if t.stage == "augment"]
        assert bool({t.hash for t in augs} & {t.hash for t in waves_p[1]}) is not changed
        assert all(("--precision" in t.args) is changed for t in augs)
        assert all(t.args[t.args.index("--precision") + 1] == "bf16" for t in augs if changed)
    # one collection per (scenario, controller) records both observations its learners read
    collects = [t for t in waves_p[0] if t.stage == "collect"]
    assert len(collects) == 1 and collects[0].args[collects[0].args.index("--also-observations") + 1] == "datalight"
    # the behaviour controller is evaluated on its own: collecting skips SUMO's trip outputs, outside the cache key
    assert "--no-travel-time" in collects[0].args and set(collects[0].key) == {
        "scenario", "controller", "observations", "samples", "epsilon", "seed"}
    dl = next(t for t in waves_p[2] if t.key["algo"] == "datalight")
    assert any(a.endswith("log/views/datalight/dataset.npz") for a in dl.args)
    assert {r["variant"] for r in rows_v if r["augmentation"] == "goda"} == {"l1", "l15"}
    trains = [t for t in waves_v[2] if "--synthetic-weight" in t.args]
    assert trains and all(t.args[t.args.index("--synthetic-weight") + 1] == "0.25" for t in trains)
    _refused(tmp_path, base + '\n[[variants]]\nname = "x"\nlearning_rate = 1\n', "variant 'x' sets learning_rate")


def _refused(tmp_path, text: str, match: str) -> None:
    """The grid file `text` is refused with a UsageError matching `match`."""
    from tsc_goda.experiment import load_grid

    bad = tmp_path / "refused.toml"
    bad.write_text(text)
    with pytest.raises(UsageError, match=match):
        load_grid(bad)


def test_gate_switch_variants_reach_augment_and_their_own_cache_keys(tmp_path):
    from tsc_goda.experiment import load_grid, plan

    base = (ROOT / "experiments" / "smoke.toml").read_text()
    toml = tmp_path / "gates.toml"
    toml.write_text(base + '\n[[variants]]\nname = "agc"\n\n[[variants]]\nname = "noskip"\nno_gated_skip = true\n'
                    '\n[[variants]]\nname = "plainres"\nresidual_without_gate = true\n')
    waves, _ = plan(load_grid(toml), tmp_path / "c")
    goda = {t.args[t.args.index("--out") + 1]: t for t in waves[1] if t.key["method"] == "goda"}
    flags = sorted(tuple(a for a in t.args if a.startswith("--no-gated") or a.endswith("-without-gate"))
                   for t in goda.values())
    assert flags == [(), (), ("--no-gated-skip",), ("--no-gated-skip",), ("--residual-without-gate",),
                     ("--residual-without-gate",)]  # x 2 observations
    assert len({t.hash for t in goda.values()}) == 6
    plain = next(t for t in goda.values() if "--no-gated-skip" not in t.args and "--residual-without-gate" not in
                 t.args)
    assert not any(k in plain.key for k in ("no_gated_skip", "residual_without_gate"))  # old keys unchanged
    _refused(tmp_path, base + '\n[[variants]]\nname = "x"\nconditioning = "adaln"\nno_gated_skip = true\n',
             "gate switches apply to conditioning")
    _refused(tmp_path, base + '\n[[variants]]\nname = "x"\nno_gated_skip = 1\n', "must be true or false")


def test_log_fractions_cut_each_log_and_keep_the_whole_logs_cache_keys(tmp_path):
    from tsc_goda.experiment import load_grid, plan, slice_grid

    base = (ROOT / "experiments" / "smoke.toml").read_text()
    plain = tmp_path / "plain.toml"
    plain.write_text(base)
    sized = tmp_path / "sized.toml"
    sized.write_text("log_fractions = [0.25, 1.0]\n" + base)
    waves_p, rows_p = plan(load_grid(plain), tmp_path / "c")
    waves_s, rows_s = plan(load_grid(sized), tmp_path / "c")
    every_p = {t.hash for w in waves_p for t in w}
    every_s = [t for w in waves_s for t in w]
    assert every_p <= {t.hash for t in every_s}  # the whole log's runs keep their cache entries
    subs = [t for t in every_s if t.stage == "subset"]
    collect = next(t for t in every_s if t.stage == "collect")
    assert len(subs) == 1 and subs[0].deps == [collect.hash] and subs[0].key["fraction"] == 0.25
    assert subs[0].args[:2] == ["tsc_goda.data", "subset"]
    small = [t for t in every_s if t.hash not in every_p and t.stage != "subset"]
    assert small and all(subs[0].hash in t.deps for t in small if t.stage in ("augment", "train"))
    assert all(any(f"subset/{subs[0].hash}/log/" in a for a in t.args) for t in small if t.stage == "augment")
    assert {r["log_fraction"] for r in rows_s} == {0.25, 1.0} and len(rows_s) == 2 * len(rows_p)
    one = slice_grid(load_grid(sized), "log_fractions=0.25")
    assert one["log_fractions"] == [0.25]
    for bad in ("[0.0]", "[1.5]", "[0.5, 0.5]", "[]", '["a"]'):
        _refused(tmp_path, f"log_fractions = {bad}\n" + base, "log_fractions")


def test_paper_cpu_grid_slices_goda_paper_and_reference_controllers(tmp_path):
    from tsc_goda.experiment import plan, slice_grid

    grid = load_grid(ROOT / "experiments" / "paper_tsc_cpu.toml")
    part = slice_grid(grid, "scenarios=jinan_1;controllers=fixed_time")
    waves, rows = plan(part, tmp_path / "c")
    full_waves, _ = plan(grid, tmp_path / "c")
    # a slice's tasks are the whole grid's tasks (same cache keys): slices add up to the grid
    assert {t.hash for w in waves for t in w} <= {t.hash for w in full_waves for t in w}
    assert len(rows) == 4 * 4 * 3  # augmentations x learners (BCQ at two thresholds) x seeds
    # a learner slice is part of the same grid: its collection still records every view the grid's learners read
    two = plan(slice_grid(grid, "scenarios=jinan_1;controllers=fixed_time;learners=cql"), tmp_path / "c")[0]
    assert {t.hash for w in two for t in w} <= {t.hash for w in waves for t in w}
    assert not any(t.key.get("observation") == "datalight" for t in two[1])
    paper = [t for t in waves[1] if "--validity" in t.args]
    assert len(paper) == 2  # GODA-paper per observation view: raw samples, the paper's goals
    a = paper[0].args
    assert a[a.index("--validity") + 1] == "none" and a[a.index("--count-transform") + 1] == "none"
    assert a[a.index("--goal-ranking") + 1] == "global" and a[a.index("--method") + 1] == "goda"
    default = [t for t in waves[1] if t.key["method"] == "goda" and "--validity" not in t.args]
    assert len(default) == 2 and {t.hash for t in default}.isdisjoint(t.hash for t in paper)
    refs = sorted(t.key["controller"] for t in waves[0] if t.stage == "evaluate")
    assert refs == ["advanced_colight", "advanced_max_pressure", "fixed_time", "max_pressure"]
    assert {r["tasks"]["behavior"] for r in rows} == {next(t.hash for t in waves[0] if t.stage == "evaluate"
                                                          and t.key["controller"] == "fixed_time")}
    # [train.LEARNER] tables: one learner's budget changes only its own tasks
    own = slice_grid(dict(grid, train=dict(grid["train"], cql={"steps": 15000})), "scenarios=jinan_1;"
                     "controllers=fixed_time")
    w_own = plan(own, tmp_path / "c")[0]
    changed = {t.hash for w in w_own for t in w} - {t.hash for w in waves for t in w}
    cql = [t for t in w_own[2] if t.key["algo"] == "cql"]
    assert all(t.args[t.args.index("--steps") + 1] == "15000" for t in cql) and len(changed) == 2 * len(cql)
    with pytest.raises(UsageError, match=r"\[train.bogus\] is not a learner's table"):
        validate_grid(dict(grid, train={"steps": 10, "bogus": {"steps": 1}}))
    # a named learner: BCQ at another threshold, its own tasks, the plain BCQ's untouched
    tau = plan(slice_grid(grid, "scenarios=jinan_1;controllers=fixed_time;learners=bcq,bcq_tau0.1"), tmp_path / "c")
    named = [t for t in tau[0][2] if "--bcq-threshold" in t.args]
    assert len(named) == 4 * 3 and all(t.args[t.args.index("--algo") + 1] == "bcq" for t in named)
    assert {r["learner"] for r in tau[1]} == {"bcq", "bcq_tau0.1"}
    plain_bcq = {t.hash for t in waves[2] if t.key["algo"] == "bcq" and "--bcq-threshold" not in t.args}
    assert len(plain_bcq) == 4 * 3
    assert plain_bcq <= {t.hash for t in tau[0][2]} and not plain_bcq & {t.hash for t in named}
    with pytest.raises(UsageError, match="needs algo"):
        validate_grid(dict(grid, learner_variants={"x": {"bcq_threshold": 0.1}}))
    with pytest.raises(UsageError, match="controllers bogus not in the grid"):
        slice_grid(grid, "controllers=bogus")
    with pytest.raises(UsageError, match="expected LIST=V1,V2"):
        slice_grid(grid, "scenario=jinan_1")
    res = run_cli("tsc_goda.experiment", str(ROOT / "experiments" / "paper_tsc_cpu.toml"), "--only",
                  "colours=red", "--out", str(tmp_path / "o"))
    assert res.returncode == 2 and "--only 'colours=red'" in res.stderr


@pytest.mark.parametrize("executor", ["local", "ray"])
def test_scheduler_starts_a_task_when_its_inputs_exist_longest_path_first(tmp_path, monkeypatch, executor):
    """Both executors: a task starts once its own inputs exist, not when its whole dependency level has finished,
    and the task that gates most work starts first. The slow augmentation holds its worker until a training and a
    policy's evaluation have finished on the other (or 60 s, which only a level-by-level scheduler waits out): no
    fixed pause, so a loaded machine cannot make it fail."""
    import time

    from tsc_goda import experiment

    if executor == "ray":
        pytest.importorskip("ray")
    waves, _ = experiment.plan(load_grid(ROOT / "experiments" / "smoke.toml"), tmp_path / "c")
    every = {t.hash: t for w in waves for t in w}
    slow = next(h for h, t in every.items() if t.key.get("method") == "goda" and t.key.get("observation") ==
                "datalight")
    marks = tmp_path / "marks"
    marks.mkdir()

    def fake(args, out_dir, threads, key):  # (runs in Ray's worker processes too: the times go through files)
        t0, out = time.time(), Path(out_dir)
        if out.name == slow:
            deadline = t0 + 60
            while time.time() < deadline and not all((marks / m).exists() for m in ("train", "evaluate")):
                time.sleep(0.05)
        else:
            time.sleep(0.02)
        out.mkdir(parents=True, exist_ok=True)
        (out / "times.json").write_text(json.dumps([t0, time.time()]))
        if out.parent.name == "train" or (out.parent.name == "evaluate" and "policy" in key):
            (marks / out.parent.name).touch()
        return {"args": args, "wall_seconds": 1.0, "cpu_seconds": 0.5}

    monkeypatch.setattr(experiment, "run_task", fake)
    stats = experiment.execute(waves, tmp_path / "c", executor, workers=2, quiet=True)
    times = {h: json.loads((tmp_path / "c" / t.stage / h / "times.json").read_text()) for h, t in every.items()}
    assert stats["cpu_seconds"] == 0.5 * len(every)
    for h, t in every.items():
        assert all(times[d][1] <= times[h][0] for d in t.deps)  # never before its inputs exist
    first = min(times, key=lambda h: times[h][0])
    assert every[first].stage == "collect" or every[first].key.get("controller")  # the gate, or a filler
    # once the log exists, the slow augmentation (most work behind it) is among the first `workers` tasks started
    # (the two slots fill at once, so which of the pair starts first is a race), ahead of the "none" trainings and
    # the other augmentations that plan order would start first
    log = next(h for h, t in every.items() if t.stage == "collect")
    after = sorted((times[h][0], h) for h in every if times[h][0] >= times[log][1])
    assert every[slow].stage == "augment" and slow in [h for _, h in after[:2]]
    # not wave by wave: while the slow augmentation runs, the other worker trains and evaluates what it can
    assert any(t.stage == "train" and times[h][0] < times[slow][1] for h, t in every.items())
    assert any(t.stage == "evaluate" and "policy" in t.key and times[h][0] < times[slow][1]
               for h, t in every.items())


def test_a_collection_with_two_workers_holds_both_slots(tmp_path, monkeypatch):
    """[collect] workers = 2 runs two SUMOs: the scheduler counts it as two of its slots, so nothing runs beside it
    on a 2-slot grid (the behaviour controller's evaluation, ready from the start, waits), and a 1-worker collection
    leaves the other slot to that evaluation."""
    import time

    from tsc_goda import experiment

    def spans(workers: int) -> tuple[list, list]:
        grid = load_grid(ROOT / "experiments" / "smoke.toml")
        grid["collect"] = dict(grid["collect"], workers=workers)
        cache = tmp_path / f"w{workers}"
        waves, _ = experiment.plan(grid, cache)
        every = {t.hash: t for w in waves for t in w}
        assert {t.cores for t in every.values() if t.stage == "collect"} == {workers}

        def fake(args, out_dir, threads, key):
            t0 = time.time()
            time.sleep(0.3 if Path(out_dir).parent.name == "collect" else 0.02)
            Path(out_dir).mkdir(parents=True, exist_ok=True)
            (Path(out_dir) / "times.json").write_text(json.dumps([t0, time.time()]))
            return {"args": args, "wall_seconds": 1.0, "cpu_seconds": 0.5}

        monkeypatch.setattr(experiment, "run_task", fake)
        experiment.execute(waves, cache, "local", workers=2, quiet=True)
        times = {h: json.loads((cache / t.stage / h / "times.json").read_text()) for h, t in every.items()}
        logs = [times[h] for h, t in every.items() if t.stage == "collect"]
        return logs, [times[h] for h, t in every.items() if t.stage != "collect"]

    logs, others = spans(2)
    assert logs and not any(o[0] < c[1] and c[0] < o[1] for c in logs for o in others)
    logs, others = spans(1)
    assert any(o[0] < c[1] and c[0] < o[1] for c in logs for o in others)


def test_a_task_waiting_for_cores_is_not_passed_and_a_wider_one_runs_alone(tmp_path, monkeypatch):
    """Three ready tasks on 2 slots, priorities 3 > 2 > 1: `first` (1 core) starts; `wide` (2 cores) waits for both
    and the 1-core `last` does not pass it (it could take each freed core in turn and starve it); a 3-core task on 2
    slots runs alone instead of waiting for ever."""
    import time

    from tsc_goda import experiment

    tasks = [experiment.Task("evaluate", {"name": n}, [n], cores=c) for n, c in (("first", 1), ("wide", 2),
                                                                                   ("last", 1), ("huge", 3))]
    rank = {t.hash: p for t, p in zip(tasks, (3, 2, 1, 0), strict=True)}
    monkeypatch.setattr(experiment, "priorities", lambda every: rank)

    def fake(args, out_dir, threads, key):
        t0 = time.time()
        time.sleep(0.3)
        Path(out_dir).mkdir(parents=True, exist_ok=True)
        (Path(out_dir) / "times.json").write_text(json.dumps([t0, time.time()]))
        return {"args": args, "wall_seconds": 0.3, "cpu_seconds": 0.1}

    monkeypatch.setattr(experiment, "run_task", fake)
    experiment.execute([tasks], tmp_path, "local", workers=2, quiet=True)
    t = {k.key["name"]: json.loads((tmp_path / "evaluate" / k.hash / "times.json").read_text()) for k in tasks}
    assert t["wide"][0] >= t["first"][1] and t["last"][0] >= t["wide"][0]
    assert t["huge"][0] >= max(t[n][1] for n in ("first", "wide", "last"))


def test_the_pipeline_prints_where_its_time_went(tmp_path, monkeypatch):
    """The pipeline's last lines: per stage the summed wall seconds of its tasks and, per kind of task, how many
    ran and how long one took (here every fake task takes 2 s: a DataLight training 4 x 2 s, not another kind's)."""
    from tsc_goda import experiment
    from tsc_goda.pipeline import stage_breakdown

    waves, _ = experiment.plan(load_grid(ROOT / "experiments" / "smoke.toml"), tmp_path / "c")
    every = [t for w in waves for t in w]

    def fake(args, out_dir, threads, key):
        Path(out_dir).mkdir(parents=True, exist_ok=True)
        return {"args": args, "wall_seconds": 2.0, "cpu_seconds": 1.0}

    monkeypatch.setattr(experiment, "run_task", fake)
    stats = dict(experiment.execute(waves, tmp_path / "c", "local", workers=2, quiet=True), cores=2,
                 cpu_utilisation=0.9)
    kinds = stats["kind_seconds"]
    assert sum(k["tasks"] for k in kinds.values()) == len(every)
    dl = sum(1 for t in every if t.stage == "train" and t.key["algo"] == "datalight")
    assert dl and kinds["train datalight"] == {"tasks": dl, "wall_seconds": 2.0 * dl}
    text = stage_breakdown(stats, 2)
    lines = {line.split()[0]: line for line in text.splitlines()[1:]}
    assert set(lines) == {t.stage for t in every}
    assert f"datalight {dl} x 2 s" in lines["train"] and "datalight" not in lines["evaluate"]
    n_train = sum(1 for t in every if t.stage == "train")
    assert lines["train"].split()[1] == f"{2 * n_train}"
    assert stage_breakdown({"computed": 0}, 2) == "stages: every task came from the cache"


def test_quick_pipeline_trains_each_learner_at_the_evidence_grids_budget(tmp_path):
    """The budgets came from learning curves (results/tsc_cpu/budgets): CQL needs 10 000 steps where the others
    plateau at 5 000; the quick pipeline must not train CQL mid-oscillation (it gave 536 s at 5 000, behaviour 378)."""
    from tsc_goda.experiment import plan
    from tsc_goda.pipeline import pipeline_grid

    paper = load_grid(ROOT / "experiments" / "paper_tsc_cpu.toml")
    waves = plan(pipeline_grid("quick", "jinan_1", "fixed_time", 0.1), tmp_path / "c")[0]
    trains = [t for w in waves for t in w if t.stage == "train"]
    assert {t.key["algo"] for t in trains} == {"bcq", "cql", "datalight"}
    for t in trains:
        want = paper["train"].get(t.key["algo"], {}).get("steps", paper["train"]["steps"])
        assert t.args[t.args.index("--steps") + 1] == str(want), t.key["algo"]


def test_committed_grids_plan_and_share_the_evidence_grids_cache_keys(tmp_path):
    """Every grid under experiments/ plans; the studies that say they reuse the evidence grid's runs (the DataLight
    ablations, the seeds study, the log-size study) do: their whole-log Original / SynthER / default-GODA tasks are
    paper_tsc_cpu.toml's own (the same cache keys), so those runs are cache hits and their results are the table's."""
    from tsc_goda.experiment import plan

    tasks = {}
    for path in sorted((ROOT / "experiments").glob("*.toml")):
        waves, rows = plan(load_grid(path), tmp_path / "c")
        assert rows, path.name
        tasks[path.stem] = [t for w in waves for t in w]
    paper = {t.hash for t in tasks["paper_tsc_cpu"]}

    def shared(name: str, learner: str) -> set[str]:
        return {t.hash for t in tasks[name] if t.stage == "train" and t.key["algo"] == learner}

    for name in ("ablations_datalight", "ablations_datalight_share"):
        dl = shared(name, "datalight")
        assert len(dl & paper) == 3 * 3, name  # Original, SynthER, default GODA x 3 seeds
        assert len(dl - paper) == 3 * (len(load_grid(ROOT / "experiments" / f"{name}.toml")["variants"]) - 1)
    # the share ablation's variant is the full DataLight ablation's own run
    assert shared("ablations_datalight_share", "datalight") <= shared("ablations_datalight", "datalight")
    # an ablation runs in slices of its variants (by name), each with the whole ablation's cache keys
    from tsc_goda.experiment import slice_grid

    ablation = load_grid(ROOT / "experiments" / "ablations_datalight.toml")
    part = slice_grid(ablation, "variants=lambda=1.0, no gated skip")
    assert [v["name"] for v in part["variants"]] == ["lambda=1.0", "no gated skip"]
    waves, rows = plan(part, tmp_path / "c")
    sliced = [t for w in waves for t in w]
    assert {t.hash for t in sliced} < {t.hash for t in tasks["ablations_datalight"]}
    assert {r["variant"] for r in rows if r["augmentation"] == "goda"} == {"lambda=1.0", "no gated skip"}
    assert len([t for t in sliced if t.stage == "augment" and t.key["method"] == "goda"]) == 2
    with pytest.raises(UsageError, match="variants lambda=9 not in the grid"):
        slice_grid(ablation, "variants=lambda=9")
    seeds = shared("seeds_fixed_time", "cql")
    assert len(seeds & paper) == 2 * 3 * 3  # jinan_1, jinan_2 x Original / SynthER / GODA x seeds 0-2
    whole = shared("log_size", "cql") & paper  # the 100 % cells: fixed-time and Advanced-MP logs of jinan_1
    assert len(whole) == 2 * 3 * 3


def test_a_grid_that_fails_keeps_the_results_it_reached(local_run, tmp_path, monkeypatch, capsys):
    """results.csv grows as evaluations finish: when one training fails, the rows finished before it (cached and
    newly computed) are on disk, though the grid never reached its end; the command says which stage failed and
    where its log is, without a traceback, and exits with code 1."""
    import shutil
    import time

    from tsc_goda import cli, experiment
    from tsc_goda.errors import StageFailed

    out = tmp_path / "failing"
    shutil.copytree(local_run[0] / "cache", out / "cache")  # seed 0 cached; seed 2 to compute (other tests add seed 1)
    real = experiment.run_task

    def run_task(args, out_dir, threads, key):
        if args[0] == "tsc_goda.train" and key["seed"] == 2 and len(key["datasets"]) == 2:  # GODA, seed 2
            deadline = time.time() + 120
            while len(_rows(out / "results.csv") if (out / "results.csv").exists() else []) < 3:
                assert time.time() < deadline, "the seed-2 'none' evaluation never reached results.csv"
                time.sleep(0.2)  # fail only once the other seed-2 run is evaluated
            args = [*args, "--dataset", str(tmp_path / "no_such_log.npz")]  # a real failure of the real stage
        return real(args, out_dir, threads, key)

    monkeypatch.setattr(experiment, "run_task", run_task)
    with pytest.raises(StageFailed, match="tsc_goda.train failed"):
        run_grid(_grid(seeds=(0, 2)), out, "local", workers=2, quiet=True)
    rows = _rows(out / "results.csv")
    assert sorted((r["augmentation"], r["seed"]) for r in rows) == [("goda", "0"), ("none", "0"), ("none", "2")]
    assert all(float(r["average_travel_time"]) > 0 for r in rows) and len(_rows(out / "behavior.csv")) == 1
    assert not (out / "grid.json").exists()
    toml = tmp_path / "g.toml"
    toml.write_text('scenarios = ["single_intersection"]\ncontrollers = ["fixed_time"]\n'
                    'augmentations = ["none", "goda"]\nlearners = ["cql"]\nseeds = [0, 2]\n'
                    '[collect]\nsamples = 48\nepsilon = 0.2\n'
                    '[augment]\nprofile = "test"\nsamples = 128\nsteps = 100\ntop_n = 0.5\n'
                    '[train]\nsteps = 100\nlog_every = 50\n[evaluate]\nepisodes = 1\n')
    capsys.readouterr()
    assert cli.run_main(experiment.main, [str(toml), "--out", str(out), "--quiet"]) == 1
    err = capsys.readouterr().err
    log = next(p for p in (out / "cache" / "train").glob("*/stdout.log") if "no_such_log" in p.read_text())
    assert err.startswith("error: tsc_goda.train failed (exit code 2)") and str(log) in err, err
    assert "no_such_log" in err and "run the same command again" in err


@pytest.mark.parametrize("executor", ["local", "ray"])
def test_a_terminated_grid_stops_the_stage_it_runs(tmp_path, executor):
    """`kill PID` of the grid alone, while a training runs: the grid does not wait for the training (which would
    run for hours here) but stops it, and exits 143 saying that the same command continues; no stage process of it
    is left running. The local executor passes SIGTERM on, so the training says in its log that its checkpoint is
    kept; Ray stops its own workers (Ray's SIGTERM handler, which aborts the driver, is not left in place)."""
    import signal
    import subprocess
    import time

    toml = tmp_path / "g.toml"
    toml.write_text('scenarios = ["single_intersection"]\ncontrollers = ["fixed_time"]\naugmentations = ["none"]\n'
                    'learners = ["cql"]\nseeds = [0]\n[collect]\nsamples = 48\nepsilon = 0.2\n'
                    '[train]\nsteps = 10000000\nlog_every = 50\ncheckpoint_every = 50\n[evaluate]\nepisodes = 1\n')
    out = tmp_path / "out"
    rc, err = interrupt_when("tsc_goda.experiment", toml, "--out", out, "--workers", "1", "--executor", executor,
                             "--quiet", sig=signal.SIGTERM, what="a training checkpoint",
                             ready=lambda: list(out.glob("cache/train/*/run/checkpoint.pt")))
    assert rc == 128 + signal.SIGTERM and "terminated: finished tasks are kept in the cache" in err, err
    deadline = time.time() + 20
    while subprocess.run(["pgrep", "-f", f"tsc_goda.train .*{out}"], capture_output=True).returncode == 0:
        assert time.time() < deadline, "the training outlived the grid"
        time.sleep(0.5)
    if executor == "local":
        log = next(out.glob("cache/train/*/stdout.log")).read_text()
        assert "terminated: the last checkpoint" in log, log


def test_only_names_a_sumocfg_scenario_by_its_path_or_label(tmp_path, monkeypatch):
    """A grid holds a .sumocfg as the absolute path it resolved; `--only scenarios=` takes it as written in the grid,
    as a path from the working folder, or by the report's label, and refuses a label two files share."""
    from tsc_goda.experiment import load_grid, slice_grid

    grid = load_grid(ROOT / "experiments" / "smoke_real.toml")
    full = grid["scenarios"][0]
    monkeypatch.chdir(ROOT / "experiments")
    for name in (full, "../scenarios/real_shaped/corridor/corridor.sumocfg", "corridor"):
        assert slice_grid(grid, f"scenarios={name}")["scenarios"] == [full], name
    twin = str(tmp_path / "corridor.sumocfg")
    with pytest.raises(UsageError, match="label of several"):
        slice_grid(dict(grid, scenarios=[full, twin]), "scenarios=corridor")
    both = dict(grid, scenarios=[full, twin])
    assert slice_grid(both, f"scenarios={tmp_path.name}/corridor")["scenarios"] == [twin]  # the report's label
    with pytest.raises(UsageError, match="not in the grid"):
        slice_grid(grid, "scenarios=star")


def test_synther_paper_trains_on_synthers_samples_alone_and_shares_synthers_augment_task(tmp_path):
    from tsc_goda.experiment import plan

    grid = validate_grid(dict(_grid(seeds=(0, 1)), augmentations=["none", "synther", "synther_paper"]))
    waves, rows = plan(grid, tmp_path)
    tasks = {t.hash: t for wave in waves for t in wave}
    by_aug = {}
    for r in rows:
        by_aug.setdefault(r["augmentation"], []).append(r)
    assert len(by_aug["synther_paper"]) == len(by_aug["synther"]) == 2
    # one SynthER run serves both columns; only the paper protocol's learners drop the real rows
    paper, mixed = by_aug["synther_paper"], by_aug["synther"]
    assert {r["tasks"]["augment"] for r in paper} == {r["tasks"]["augment"] for r in mixed}
    assert tasks[by_aug["synther"][0]["tasks"]["augment"]].key["method"] == "synther"
    assert all("--synthetic-only" in tasks[r["tasks"]["train"]].args for r in by_aug["synther_paper"])
    assert not any("--synthetic-only" in tasks[r["tasks"]["train"]].args for r in by_aug["synther"] + by_aug["none"])
    assert {r["tasks"]["train"] for r in paper}.isdisjoint(r["tasks"]["train"] for r in mixed)


def test_augment_seeds_give_each_augmented_set_one_draw_per_seed_and_the_log_alone_one(tmp_path):
    from tsc_goda.experiment import plan

    base = _grid(seeds=(0, 1, 2))
    one = {r["augmentation"]: r for r in plan(base, tmp_path)[1]}
    assert one["goda"]["augment_seed"] == 0 and one["none"]["augment_seed"] is None
    grid = validate_grid(dict(base, augment=dict({k: v for k, v in base["augment"].items() if k != "seed"},
                                                 seeds=[0, 1])))
    waves, rows = plan(grid, tmp_path)
    augments = [t for wave in waves for t in wave if t.stage == "augment"]
    assert sorted(t.key["seed"] for t in augments) == [0, 1]
    assert all(t.args[t.args.index("--seed") + 1] == str(t.key["seed"]) for t in augments)
    goda = [r for r in rows if r["augmentation"] == "goda"]
    assert sorted((r["augment_seed"], r["seed"]) for r in goda) == [(d, s) for d in (0, 1) for s in (0, 1, 2)]
    assert {r["augment_seed"] for r in rows if r["augmentation"] == "none"} == {None}
    assert len([r for r in rows if r["augmentation"] == "none"]) == 3
    # draw 0 is the same task (and cache entry) as a grid with seed = 0
    assert {t.hash for t in augments if t.key["seed"] == 0} == {one["goda"]["tasks"]["augment"]}
    with pytest.raises(UsageError, match="both seed and seeds"):
        validate_grid(dict(base, augment=dict(base["augment"], seed=0, seeds=[0, 1])))
    with pytest.raises(UsageError, match="distinct integers"):
        validate_grid(dict(base, augment=dict(base["augment"], seeds=[1, 1])))


def test_counterfactual_is_an_augmentation_of_the_grid_without_goals(tmp_path):
    from tsc_goda.experiment import plan

    grid = validate_grid(dict(_grid(), augmentations=["none", "counterfactual"]))
    augments = [t for wave in plan(grid, tmp_path)[0] for t in wave if t.stage == "augment"]
    assert len(augments) == 1 and augments[0].key["method"] == "counterfactual"
    assert not {"goal_scale", "top_n", "goal_selection", "synther_config"} & set(augments[0].key)
    args = augments[0].args
    assert args[args.index("--method") + 1] == "counterfactual" and "--goal-scale" not in args
    assert "--synther-config" not in args


def test_an_augment_method_table_sets_that_generator_alone(tmp_path):
    from tsc_goda.experiment import plan

    base = _grid()
    grid = validate_grid(dict(base, augmentations=["none", "synther", "synther_paper", "counterfactual"],
                              augment=dict(base["augment"], agreement=3.0,
                                           counterfactual={"steps": 400}, synther={"samples": 64})))
    augments = {t.key["method"]: t for wave in plan(grid, tmp_path)[0] for t in wave if t.stage == "augment"}
    assert set(augments) == {"synther", "counterfactual"}  # synther_paper shares synther's task
    cf, sy = augments["counterfactual"], augments["synther"]
    assert (cf.key["steps"], cf.key["samples"], cf.key["agreement"], cf.key["support"]) == (400, 128, 3.0, "log")
    assert cf.args[cf.args.index("--support") + 1] == "log"
    assert cf.args[cf.args.index("--steps") + 1] == "400" and cf.args[cf.args.index("--agreement") + 1] == "3.0"
    assert (sy.key["steps"], sy.key["samples"]) == (100, 64) and "agreement" not in sy.key
    assert "--agreement" not in sy.args and sy.args[sy.args.index("--samples") + 1] == "64"
    # without the tables the keys are those grids had before tables existed (and, for counterfactual, its support:
    # sets made before the option asked for every phase, so they are not reused)
    plain = validate_grid(dict(base, augmentations=["none", "counterfactual"]))
    (old,) = [t for wave in plan(plain, tmp_path)[0] for t in wave if t.stage == "augment"]
    assert set(old.key) == {"dataset", "method", "profile", "samples", "seed", "steps", "support", "fill"}
    every = validate_grid(dict(base, augmentations=["counterfactual"], augment=dict(base["augment"], support="all")))
    (allk,) = [t for wave in plan(every, tmp_path)[0] for t in wave if t.stage == "augment"]
    assert allk.key["support"] == "all" and "fill" not in allk.key and allk.hash != old.hash
    with pytest.raises(UsageError, match=r"\[augment.counterfactual\]"):
        validate_grid(dict(base, augment=dict(base["augment"], counterfactual={"seeds": [0, 1]})))
    with pytest.raises(UsageError, match="counterfactual method"):
        validate_grid(dict(base, augment=dict(base["augment"], goda={"agreement": 1.0})))
    with pytest.raises(UsageError, match="must be a table"):
        validate_grid(dict(base, augment=dict(base["augment"], synther=3)))


def test_advanced_colight_tasks_are_keyed_by_the_shipped_weights_they_use(tmp_path, monkeypatch):
    """Shipping new Advanced-CoLight weights changes the keys of the tasks that run it (its log, its evaluation and
    everything downstream), so the cache never serves a log collected with the old weights; other controllers'
    tasks keep their keys."""
    import shutil

    import behavior_policies.advanced_colight as acl
    from tsc_goda.experiment import plan

    weights = tmp_path / "weights"
    shutil.copytree(acl.WEIGHTS_DIR, weights)
    monkeypatch.setattr(acl, "WEIGHTS_DIR", weights)
    grid = validate_grid(dict(_grid(), scenarios=["jinan_1"], controllers=["fixed_time", "advanced_colight"],
                              augmentations=["none"]))

    def keys():
        waves, rows = plan(grid, tmp_path / "c")
        tasks = {t.hash: t for w in waves for t in w}
        # per log's controller: its collection, its own evaluation, and what its learners' runs depend on
        return {r["controller"]: {r["tasks"]["collect"], r["tasks"]["behavior"], r["tasks"]["train"],
                                  r["tasks"]["evaluate"]} for r in rows}, tasks

    before, tasks = keys()
    target = weights / json.loads((weights / "index.json").read_text())["jinan_1"]["file"]
    target.write_bytes(target.read_bytes() + b"\0")  # other weights under the same name
    after, _ = keys()
    assert before["fixed_time"] == after["fixed_time"]
    assert before["advanced_colight"].isdisjoint(after["advanced_colight"])
    assert {tasks[h].stage for h in before["advanced_colight"]} == {"collect", "evaluate", "train"}
