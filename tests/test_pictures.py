"""Pictures: network delay maps (and difference maps), travel-time learning curves, whiskers only where a spread is;
and the evaluation's per-intersection values and episode return they are drawn from."""

import csv
import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from tests.conftest import ROOT, run_cli, write_csv
from tsc_goda.experiment import PAPER_GODA
from tsc_goda.report import make_report, spread


def _eval(tmp_path, name, controller):
    out = tmp_path / f"{name}.json"
    run_cli("tsc_goda.evaluate", "--scenario", "jinan_1", "--controller", controller, "--num-seconds", "300",
            "--episodes", "2", "--seed", "100", "--json", out, "--quiet", check=True)
    return out


@pytest.fixture(scope="module")
def evals(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("evals")
    return {"ft": _eval(tmp, "ft", "fixed_time"), "mp": _eval(tmp, "mp", "max_pressure")}


def test_evaluation_records_return_queue_and_per_intersection_values(evals):
    m = json.loads(evals["mp"].read_text())
    assert m["reward"] == "pressure" and len(m["per_intersection"]) == 12
    per = m["per_intersection"]
    assert m["mean_queue"] == pytest.approx(np.mean([v["mean_queue"] for v in per.values()]))
    assert m["episode_return"] == pytest.approx(np.mean([v["return"] for v in per.values()]))
    assert m["episode_return"] < 0 and all(v["mean_queue"] >= 0 for v in per.values())
    ft = json.loads(evals["ft"].read_text())
    assert ft["mean_queue"] > m["mean_queue"]  # max pressure queues less than the fixed plan


def test_network_maps_from_the_sumo_geometry(evals, tmp_path):
    from tsc_goda import scenarios
    from tsc_goda.netmap import network_geometry

    lines, where = network_geometry(scenarios.resolve("jinan_1").net_file)
    assert len(where) == 12 and len(lines) > 24
    assert where["intersection_2_1"][0] - where["intersection_1_1"][0] == pytest.approx(400, abs=1)
    run_cli("tsc_goda.netmap", evals["mp"], "--out", tmp_path / "mp.png", check=True)
    run_cli("tsc_goda.netmap", evals["mp"], "--versus", evals["ft"], "--out", tmp_path / "diff.png", check=True)
    for p in ("mp.png", "diff.png"):
        assert (tmp_path / p).stat().st_size > 10_000
    res = run_cli("tsc_goda.netmap", tmp_path / "missing.json", "--out", tmp_path / "x.png")
    assert res.returncode == 2 and "does not exist" in res.stderr


def test_whiskers_only_where_there_is_a_spread():
    s = spread([np.array([300.0, 310.0]), np.array([250.0])])
    assert s[0] == pytest.approx(7.071, abs=1e-3) and np.isnan(s[1])


def test_curve_matrix_keeps_the_steps_every_seed_has_and_aligns_them():
    from tsc_goda.report import curve_matrix

    a = [{"step": "0", "average_travel_time": "900"}, {"step": "2000", "average_travel_time": "300"},
         {"step": "4000", "average_travel_time": "280"}]
    b = [{"step": "4000", "average_travel_time": "290"}, {"step": "0", "average_travel_time": "950"}]  # out of order
    steps, ys = curve_matrix([a, b])
    assert steps == [0, 4000]
    assert ys.tolist() == [[900.0, 280.0], [950.0, 290.0]]


def test_report_draws_delay_maps_and_travel_time_curves(evals, tmp_path, monkeypatch):
    rows, runs = [], {}
    for aug, ev in (("none", evals["ft"]), ("goda", evals["mp"])):
        for seed in (0, 1):
            run = tmp_path / f"run_{aug}_{seed}"
            run.mkdir()
            with open(run / "travel_time_curve.csv", "w", newline="") as f:
                w = csv.DictWriter(f, fieldnames=["step", "average_travel_time", "average_travel_time_std"])
                w.writeheader()
                w.writerows([{"step": s, "average_travel_time": 300 - s / 100 + seed, "average_travel_time_std": ""}
                             for s in (0, 1000, 2000)])
            runs[(aug, seed)] = run
            rows.append({"scenario": "jinan_1", "controller": "fixed_time", "augmentation": aug, "learner": "cql",
                         "seed": seed, "average_travel_time": 290 + seed, "policy": str(run / "policy.pt"),
                         "evaluation": str(ev)})
    # Original's second run: twice the delays, and one TLS its evaluation lacks (left out of the map)
    m = json.loads(evals["ft"].read_text())
    del m["per_intersection"]["intersection_4_3"]
    for v in m["per_intersection"].values():
        v["delay"] *= 2
    rows[1]["evaluation"] = str(tmp_path / "ft_twice.json")
    Path(rows[1]["evaluation"]).write_text(json.dumps(m))
    res = tmp_path / "res"
    res.mkdir()
    write_csv(res / "results.csv", rows)
    rep = make_report(res, tmp_path / "rep")
    names = {p.name for p in rep["figures"]}
    assert "delay_map_jinan_1_fixed_time_cql.png" in names
    assert "travel_time_curves_jinan_1_fixed_time.png" in names
    for p in rep["figures"]:
        assert p.stat().st_size > 5000
    # the map is the delay one: GODA's policies' absolute delay beside the mean over Original's, per TLS
    from tsc_goda import pictures

    drawn_with = []
    monkeypatch.setattr(pictures, "plot_delay_map", lambda net, runs, ref, title, label, out: drawn_with.append(
        (runs, ref, label)) or out)
    make_report(res, tmp_path / "rep2")
    (runs_of, ref, label), = drawn_with
    ft, mp = (json.loads(evals[k].read_text())["per_intersection"] for k in ("ft", "mp"))
    assert len(runs_of) == 2 and runs_of[0]["per_intersection"] == mp  # GODA's rows are the max-pressure runs
    # the mean over Original's two runs, on the 11 TLSs both have
    assert ref["per_intersection"] == {t: {"delay": pytest.approx(1.5 * v["delay"])} for t, v in ft.items()
                                       if t != "intersection_4_3"}
    # the map draws the TLSs the reference and every run have: here a run lacks one the reference has
    from tsc_goda import netmap

    monkeypatch.undo()
    panels = []
    monkeypatch.setattr(netmap, "draw", lambda ax, net, values, *a, **k: panels.append(values))
    short = {"per_intersection": {t: v for t, v in mp.items() if t != "intersection_1_1"}}
    pictures.plot_delay_map(netmap.net_file_of(runs_of[0]), [runs_of[0], short], {"per_intersection": ft}, "t",
                            label, tmp_path / "m.png")
    assert len(panels) == 3 and all(set(v) == set(mp) - {"intersection_1_1"} for v in panels)
    assert "Original" in label and all(v["delay"] > 0 for v in mp.values())
    # evaluations without per-intersection delay (older grids: queue only) draw no map
    for r in rows:
        m = json.loads(Path(r["evaluation"]).read_text())
        for v in m["per_intersection"].values():
            v.pop("delay")
        r["evaluation"] = str(tmp_path / f"queue_only_{r['augmentation']}.json")
        Path(r["evaluation"]).write_text(json.dumps(m))
    write_csv(res / "results.csv", rows)
    drawn_with.clear()
    make_report(res, tmp_path / "rep3")
    assert drawn_with == []
    # a cell's curves drawn on their own name the logs' exploration rate (results/learning_curves/curves.py)
    from tsc_goda.report import plot_learning_curves

    (tmp_path / "cell").mkdir()
    drawn = plot_learning_curves(pd.DataFrame(rows), tmp_path / "cell", epsilon=0.1)
    assert [p.name for p in drawn] == ["travel_time_curves_jinan_1_fixed_time_eps0.1.png"]


def test_learning_curves_draw_the_logs_controller_and_max_pressure(tmp_path, monkeypatch):
    from tsc_goda import report

    rows = []
    for seed in (0, 1):
        run = tmp_path / f"run_{seed}"
        run.mkdir()
        write_csv(run / "travel_time_curve.csv", [{"step": s, "average_travel_time": 300 - s / 100 + seed if s
                                                   else 1200.0} for s in (0, 1000, 2000)])  # untrained: off the axis
        rows.append({"scenario": "jinan_1", "controller": "fixed_time", "augmentation": "none", "learner": "cql",
                     "seed": seed, "policy": str(run / "policy.pt")})
    beh = pd.DataFrame([{"scenario": "jinan_1", "controller": "fixed_time", "average_travel_time": 378.2},
                        {"scenario": "jinan_1", "controller": "max_pressure", "average_travel_time": 251.0}])
    figs = []
    monkeypatch.setattr(report, "_save", lambda fig, path, paths: figs.append(fig))
    report.plot_learning_curves(pd.DataFrame(rows), tmp_path, beh=beh)
    labels = [ln.get_label() for ln in figs[0].axes[0].get_lines()]
    assert "the log's controller (378 s)" in labels and "max pressure (251 s)" in labels, labels
    lo, hi = figs[0].axes[0].get_ylim()
    assert 251 > lo > 200 and 378 < hi < 1200  # the axis fits the trained snapshots and both lines


def test_travel_time_curve_of_a_training_run(single_log, tmp_path):
    run = tmp_path / "cql"
    run_cli("tsc_goda.train", "--algo", "cql", "--dataset", single_log / "dataset.npz", "--steps", "200",
            "--snapshot-every", "100", "--out", run, "--quiet", check=True)
    assert sorted(p.name for p in (run / "snapshots").iterdir()) == [
        "policy_step0000000.pt", "policy_step0000100.pt", "policy_step0000200.pt"]
    run_cli("tsc_goda.curve", run, "--episodes", "2", "--seed", "100", "--quiet", check=True)
    rows = list(csv.DictReader(open(run / "travel_time_curve.csv")))
    assert [int(r["step"]) for r in rows] == [0, 100, 200]
    assert all(float(r["average_travel_time"]) > 0 and r["average_travel_time_std"] != "" for r in rows)
    assert (run / "travel_time_curve.png").stat().st_size > 5000
    # the final snapshot is the trained policy: its curve point is what evaluate says of policy.pt
    run_cli("tsc_goda.evaluate", "--policy", run / "policy.pt", "--scenario", "single_intersection", "--episodes",
            "2", "--seed", "100", "--json", tmp_path / "m.json", "--quiet", check=True)
    m = json.loads((tmp_path / "m.json").read_text())
    assert float(rows[-1]["average_travel_time"]) == pytest.approx(m["average_travel_time"], abs=1e-3)
    res = run_cli("tsc_goda.curve", tmp_path / "nothing")
    assert res.returncode == 2 and "does not exist" in res.stderr


def test_learning_curve_cell_grows_by_a_set_without_its_earlier_runs(single_log, tmp_path, monkeypatch):
    """results/learning_curves/curves.py --add: it trains and evaluates the named set only, keeps the sets the cell's
    values file holds, and draws the figure from the file; it refuses a cell that is not there or was evaluated
    otherwise."""
    meta = json.loads((single_log / "metadata.json").read_text())
    scen, ctrl = meta["scenario"]["name"], meta["controller"]["controller"]
    eps = float(meta["controller"]["epsilon"])
    out = tmp_path / "out"
    out.mkdir()
    none = {"steps": [0, 100, 200], "mean": [900.0, 51.0, 52.0], "std": [0.0, 1.0, 1.0],
            "seeds": [0, 1], "per_seed": [[900.0, 50.0, 51.0], [900.0, 52.0, 53.0]],
            "evaluation": "1 episode, SUMO seed 100, per snapshot", "training_set": None}
    values = out / f"travel_time_curves_{scen}_{ctrl}_eps{eps:g}_cql.json"
    cell = {"scenario": scen, "controller": ctrl, "epsilon": eps, "learner": "cql", "sets": {"none": none},
            "controllers": {ctrl: 60.0, "max_pressure": 55.0}}
    script = ROOT / "results" / "learning_curves" / "curves.py"
    extra = tmp_path / "my_set" / "aug"
    extra.mkdir(parents=True)
    shutil.copy(single_log / "dataset.npz", extra / "dataset.npz")
    shutil.copy(single_log / "metadata.json", extra / "metadata.json")
    cmd = [sys.executable, str(script), "--log", str(single_log / "dataset.npz"), "--set",
           f"synther={extra / 'dataset.npz'}", "--add", "--steps", "200", "--snapshot-every", "100", "--seeds", "0",
           "1", "--work", str(tmp_path / "work"), "--out", str(out)]
    res = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
    assert res.returncode != 0 and "is not there" in res.stderr, res.stderr
    values.write_text(json.dumps({**cell, "sets": {"none": {**none, "evaluation": "3 episodes, SUMO seed 100+"}}}))
    res = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
    assert res.returncode != 0 and "holds sets evaluated on" in res.stderr, res.stderr
    values.write_text(json.dumps(cell))
    dl = {**cell, "learner": "datalight"}  # the cell's DataLight, from its own view's log: drawn beside, not changed
    (out / values.name.replace("_cql.", "_datalight.")).write_text(json.dumps(dl))
    other = {**cell, "learner": "bcq", "sets": {"none": {**none, "evaluation": "3 episodes, SUMO seed 100+"}}}
    (out / values.name.replace("_cql.", "_bcq.")).write_text(json.dumps(other))  # evaluated otherwise: left out
    import importlib.util

    from tsc_goda import report

    spec = importlib.util.spec_from_file_location("learning_curves_curves", script)
    curves = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(curves)
    drawn = []
    monkeypatch.setattr(curves, "draw_learning_curves",
                        lambda *args, **kw: drawn.append(args[2]) or report.draw_learning_curves(*args, **kw))
    curves.main(cmd[2:])
    assert sorted(drawn[0]) == [("cql", "none"), ("cql", "synther"), ("datalight", "none")]
    assert json.loads((out / values.name.replace("_cql.", "_datalight.")).read_text()) == dl
    assert not (tmp_path / "work" / "cql" / "none_s0").exists()  # the log alone is not run again
    got = json.loads(values.read_text())
    assert list(got["sets"]) == ["none", "synther"] and got["sets"]["none"] == none
    assert got["controllers"] == cell["controllers"]
    syn = got["sets"]["synther"]
    assert syn["steps"] == [0, 100, 200] and syn["training_set"] == "my_set" and len(syn["per_seed"]) == 2
    for seed, ys in zip((0, 1), syn["per_seed"], strict=True):  # each seed's curve, as tsc_goda.curve wrote it
        rows = list(csv.DictReader(open(tmp_path / "work" / "cql" / f"synther_s{seed}" / "travel_time_curve.csv")))
        assert ys == pytest.approx([float(r["average_travel_time"]) for r in rows], abs=1e-3)
    assert (out / f"travel_time_curves_{scen}_{ctrl}_eps{eps:g}.png").stat().st_size > 5000


def test_ablation_summary_has_one_figure_per_ablation_and_synther_differences(tmp_path):
    """results/ablations/ablation_tables.py: a figure per ablation family (with the default GODA beside it), the table's
    GODA - Original and GODA - SynthER columns, r_hat / min-L2 from each run's quality.json."""
    grid = tmp_path / "grid"
    grid.mkdir()
    rows, tt = [], {("none", ""): 300.0, ("synther", ""): 280.0, ("goda", "lambda=1.2"): 270.0,
                    ("goda", "lambda=1.5"): 290.0, ("goda", "no gated skip"): 285.0, ("goda", "share=0.75"): 275.0}
    for (aug, var), t in tt.items():
        q = tmp_path / "q" / f"{aug}{var}" / "dataset.npz"
        q.parent.mkdir(parents=True)
        (q.parent / "quality.json").write_text(json.dumps({aug: {"mean_rhat": -t / 40, "min_l2": t / 100,
                                                                 "dynamics_error": 0.3}}))
        for seed in range(3):
            rows.append({"scenario": "jinan_1", "controller": "fixed_time", "augmentation": aug, "variant": var,
                         "learner": "cql", "seed": seed, "average_travel_time": t + seed,
                         "delay_inclusive_travel_time": t + 10, "augmented_dataset": "" if aug == "none" else q})
    write_csv(grid / "results.csv", rows)
    (grid / "grid.json").write_text(json.dumps({"grid": {"evaluate": {"seed": 100, "episodes": 3}}, "wall_seconds": 9.0,
                                                "provenance": {"commit": "abc", "command": ["python", "-m", "x"],
                                                               "versions": {"torch": "9"}, "machine": "m"}}))
    out = tmp_path / "out"
    res = subprocess.run([sys.executable, str(ROOT / "results" / "ablations" / "ablation_tables.py"), grid, out,
                          "--grid-file", "experiments/a.toml"], capture_output=True, text=True, cwd=ROOT)
    assert res.returncode == 0, res.stderr
    assert sorted(p.name for p in out.glob("*.png")) == ["ablations.png", "gates.png", "goal_scale.png", "share.png"]
    summary = {r["data"]: r for r in json.loads((out / "summary.json").read_text())}
    assert summary["GODA lambda=1.2"]["vs_synther"] == pytest.approx(-10.0)
    assert summary["GODA lambda=1.5"]["vs_original"] == pytest.approx(-10.0)
    assert summary["SynthER"]["r_hat"] == pytest.approx(-7.0) and "vs_synther" not in summary["SynthER"]
    assert summary["GODA no gated skip"]["family"] == "gates"
    assert "| fixed_time | CQL | GODA share=0.75 | 3 | 276.0 ± 1.0 | -25.0" in (out / "table.md").read_text()
    prov = json.loads((out / "provenance.json").read_text())  # the grid run's, not the summarising checkout's
    assert (prov["commit"], prov["versions"], prov["grid"], prov["run"]["wall_seconds"]) == ("abc", {"torch": "9"},
                                                                                           "experiments/a.toml", 9.0)
    assert prov["commands"][0] == ["python", "-m", "x"] and prov["evaluation_seeds"] == [100, 101, 102]


def test_ablation_summary_of_a_view_without_r_hat_uses_the_model_reward_and_its_own_uniform_share(tmp_path):
    """DataLight's view has no reward function of s' (quality.json has no mean_rhat): the summary takes the model's
    r and says so, and the share figure labels the default with this log's own uniform share."""
    grid = tmp_path / "grid"
    grid.mkdir()
    rows = []
    for aug, var, t in (("none", "", 250.0), ("synther", "", 260.0), ("goda", "lambda=1.2", 259.0),
                        ("goda", "share=0.25", 252.0)):
        q = tmp_path / "q" / f"{aug}{var}" / "dataset.npz"
        q.parent.mkdir(parents=True)
        (q.parent / "quality.json").write_text(json.dumps({
            "real": {"samples": 30000}, aug: {"samples": 10000, "mean_reward": -t / 50,
                                              "mean_reward_is": "the model's r", "min_l2": 1.0,
                                              "dynamics_error": 0.2}}))
        rows += [{"scenario": "jinan_1", "controller": "fixed_time", "augmentation": aug, "variant": var,
                  "learner": "datalight", "seed": k, "average_travel_time": t + k, "delay_inclusive_travel_time": t,
                  "augmented_dataset": "" if aug == "none" else q} for k in range(3)]
    write_csv(grid / "results.csv", rows)
    out = tmp_path / "out"
    res = subprocess.run([sys.executable, str(ROOT / "results" / "ablations" / "ablation_tables.py"), grid, out],
                         capture_output=True, text=True, cwd=ROOT)
    assert res.returncode == 0, res.stderr
    summary = {r["data"]: r for r in json.loads((out / "summary.json").read_text())}
    assert summary["GODA share=0.25"]["r_hat"] == pytest.approx(-252.0 / 50)
    assert summary["GODA share=0.25"]["reward_is"] == "the model's r"
    assert summary["GODA lambda=1.2"]["uniform_share"] == pytest.approx(0.25)
    assert "share=uniform (0.25)" in res.stdout
    assert sorted(p.name for p in out.glob("*.png")) == ["ablations.png", "share.png"]  # lambda=1.2 alone: none


def test_ablation_summary_marks_welch_and_regenerates_in_place_without_the_caches(tmp_path):
    """The table marks * where the bootstrap interval excludes 0 and *† where Welch's t interval does too; run with
    GRID_DIR = OUT_DIR after the diffusion runs' quality.json are gone, it rebuilds table and figures from the
    committed results.csv, keeps r_hat / min-L2 from the committed summary.json and keeps provenance.json."""
    grid = tmp_path / "grid"
    grid.mkdir()
    runs = {("none", ""): [300.0, 301.0, 302.0], ("synther", ""): [296.0, 299.0, 300.0],
            ("goda", "lambda=1.2"): [270.0, 271.0, 272.0], ("goda", "lambda=1.5"): [280.0, 290.0, 285.0]}
    rows = []
    for (aug, var), tts in runs.items():
        q = tmp_path / "q" / f"{aug}{var}" / "dataset.npz"
        q.parent.mkdir(parents=True)
        (q.parent / "quality.json").write_text(json.dumps({aug: {"mean_rhat": -tts[0] / 40, "min_l2": 1.5,
                                                                 "dynamics_error": 0.3}}))
        rows += [{"scenario": "jinan_1", "controller": "fixed_time", "augmentation": aug, "variant": var,
                  "learner": "cql", "seed": k, "average_travel_time": t, "delay_inclusive_travel_time": t,
                  "augmented_dataset": "" if aug == "none" else q} for k, t in enumerate(tts)]
    write_csv(grid / "results.csv", rows)
    (grid / "grid.json").write_text(json.dumps({"grid": {"evaluate": {"seed": 100, "episodes": 3}},
                                                "wall_seconds": 9.0}))
    out = tmp_path / "out"
    script = str(ROOT / "results" / "ablations" / "ablation_tables.py")
    res = subprocess.run([sys.executable, script, grid, out], capture_output=True, text=True, cwd=ROOT)
    assert res.returncode == 0, res.stderr
    table = (out / "table.md").read_text()
    # SynthER - Original: -2.7, bootstrap [-5.0, -0.7] excludes 0, Welch [-7.0, +1.7] does not
    assert "| SynthER | 3 | 298.3 ± 2.1 | -2.7 [-5.0, -0.7] * |" in table
    assert "| GODA lambda=1.2 | 3 | 271.0 ± 1.0 | -30.0 [-31.3, -28.7] *† |" in table
    summary = json.loads((out / "summary.json").read_text())
    first = {r["data"]: r for r in summary}
    assert first["SynthER"]["vs_original_welch_ci"][1] > 0 > first["SynthER"]["vs_original_ci"][1]
    prov = (out / "provenance.json").read_text()
    shutil.rmtree(tmp_path / "q")  # the grid's caches gone: regenerate the committed folder from itself
    (out / "table.md").unlink()
    res = subprocess.run([sys.executable, script, out, out], capture_output=True, text=True, cwd=ROOT)
    assert res.returncode == 0, res.stderr
    assert (out / "table.md").read_text() == table
    again = {r["data"]: r for r in json.loads((out / "summary.json").read_text())}
    assert again["GODA lambda=1.5"]["min_l2"] == 1.5 and again["SynthER"]["r_hat"] == first["SynthER"]["r_hat"]
    regenerated = json.loads((out / "provenance.json").read_text())
    assert "regenerated" in regenerated and regenerated["run"] == json.loads(prov)["run"]


def summarize_with_also(grid, out, also, where, *more) -> dict:
    """results/ablations/ablation_tables.py GRID OUT --also ALSO --also-where WHERE [MORE]; its summary.json by data."""
    res = subprocess.run([sys.executable, str(ROOT / "results" / "ablations" / "ablation_tables.py"), grid, out,
                          "--also", also, "--also-where", where, *more], capture_output=True, text=True, cwd=ROOT)
    assert res.returncode == 0, res.stderr
    return {r["data"]: r for r in json.loads((out / "summary.json").read_text())}


def test_ablation_summary_joins_another_grids_runs_where_the_grid_has_none(tmp_path):
    """--also RESULTS_CSV --also-where controller=amp: the other grid's SynthER runs on the same log join the
    table (marked ‡, the file in provenance.json) so GODA - SynthER is computed; its rows of another log, and runs
    the grid has itself (the original data), are left out."""
    grid = tmp_path / "grid"
    grid.mkdir()
    mine = [("none", "", 230.0), ("goda", "lambda=1.2", 228.0), ("goda", "cond=none", 229.0)]
    write_csv(grid / "results.csv", [{"scenario": "jinan_1", "controller": "amp", "augmentation": a, "variant": v,
                                      "learner": "datalight", "seed": k, "average_travel_time": t + k,
                                      "delay_inclusive_travel_time": t, "augmented_dataset": ""}
                                     for a, v, t in mine for k in range(3)])
    other = [("jinan_1", "amp", "none", 300.0), ("jinan_1", "amp", "synther", 231.0),
             ("jinan_1", "fixed_time", "synther", 400.0)]
    write_csv(tmp_path / "evidence.csv", [{"scenario": sc, "controller": c, "augmentation": a, "variant": "",
                                           "learner": "datalight", "seed": k, "average_travel_time": t + k,
                                           "delay_inclusive_travel_time": t, "augmented_dataset": ""}
                                          for sc, c, a, t in other for k in range(3)])
    out = tmp_path / "out"
    summary = summarize_with_also(grid, out, tmp_path / "evidence.csv", "controller=amp")
    assert list(summary) == ["Original", "SynthER", "GODA lambda=1.2", "GODA cond=none"]
    assert summary["Original"]["travel_time_mean"] == pytest.approx(231.0)  # the grid's own, not the file's 301
    assert summary["SynthER"]["travel_time_mean"] == pytest.approx(232.0) and "source" in summary["SynthER"]
    assert summary["GODA lambda=1.2"]["vs_synther"] == pytest.approx(-3.0) and "source" not in summary["Original"]
    assert "| amp | DATALIGHT | SynthER ‡ | 3 | 232.0 ± 1.0 |" in (out / "table.md").read_text()
    assert json.loads((out / "provenance.json").read_text())["also"]["files"] == [str(tmp_path / "evidence.csv")]
    import pandas as pd

    assert list(pd.read_csv(out / "results.csv")["augmentation"]) == ["none"] * 3 + ["synther"] * 3 + ["goda"] * 6


def test_ablation_summary_joins_a_committed_summary_with_its_sources_and_sample_quality(tmp_path):
    """--also a committed summary's results.csv (on a machine where its caches are gone): its runs join the new
    grid's, a row it had itself joined from a third file keeps that file as its source, and a joined GODA run's
    r_hat / min-L2 come from the summary.json beside it -- but never for a run of the grid's own; GODA's rows in the
    grid file's order of variants."""
    committed = tmp_path / "committed"
    committed.mkdir()
    rows = [("none", "", 230.0, ""), ("synther", "", 231.0, "evidence.csv"), ("goda", "lambda=1.2", 228.0, "")]
    write_csv(committed / "results.csv", [{"scenario": "jinan_1", "controller": "amp", "augmentation": a,
                                           "variant": v, "learner": "datalight", "seed": k,
                                           "average_travel_time": t + k, "delay_inclusive_travel_time": t,
                                           "augmented_dataset": "/gone/goda/samples.npz", "source": src}
                                          for a, v, t, src in rows for k in range(3)])
    (committed / "summary.json").write_text(json.dumps([
        {"scenario": "jinan_1", "log": "amp", "learner": "datalight", "data": "GODA lambda=1.2", "r_hat": -3.5,
         "min_l2": 7.3},
        {"scenario": "jinan_1", "log": "amp", "learner": "datalight", "data": "GODA lambda=1.0", "r_hat": -9.0,
         "min_l2": 9.0}]))  # an older lambda=1.0 that the grid's own run must not take
    grid = tmp_path / "grid"
    grid.mkdir()
    write_csv(grid / "results.csv", [{"scenario": "jinan_1", "controller": "amp", "augmentation": "goda",
                                      "variant": "lambda=1.0", "learner": "datalight", "seed": k,
                                      "average_travel_time": 229.0 + k, "delay_inclusive_travel_time": 229.0,
                                      "augmented_dataset": "/gone/too/samples.npz"} for k in range(3)])
    out = tmp_path / "out"
    (tmp_path / "grid.toml").write_text('[[variants]]\nname = "lambda=1.2"\n\n[[variants]]\nname = "lambda=1.0"\n')
    summary = summarize_with_also(grid, out, committed / "results.csv", "learner=datalight", "--grid-file",
                                  tmp_path / "grid.toml")
    assert list(summary) == ["Original", "SynthER", "GODA lambda=1.2", "GODA lambda=1.0"]  # as the grid file
    assert summary["SynthER"]["source"] == ["evidence.csv"]
    assert summary["Original"]["source"] == [str(committed / "results.csv")]
    assert (summary["GODA lambda=1.2"]["r_hat"], summary["GODA lambda=1.2"]["min_l2"]) == (-3.5, 7.3)
    assert "r_hat" not in summary["GODA lambda=1.0"] and "source" not in summary["GODA lambda=1.0"]
    assert summary["GODA lambda=1.0"]["vs_original"] == pytest.approx(-1.0)


def test_finish_merges_slices_run_into_their_own_folders(tmp_path):
    """results/tsc_cpu/merge_grid.py: a slice in its own --out folder (another scenario) adds its runs and its
    controllers; a run already in the main grid appears once; the parts' grid.json go to provenance."""
    def grid(folder, scenario, att, behaviour):
        folder.mkdir()
        write_csv(folder / "results.csv", [{"scenario": s, "controller": "fixed_time", "augmentation": a,
                                            "learner": "cql", "seed": k, "average_travel_time": att + 10 * i + k}
                                           for s in scenario for i, a in enumerate(("none", "synther", "goda"))
                                           for k in range(2)])
        write_csv(folder / "behavior.csv", [{"scenario": s, "controller": "fixed_time", "average_travel_time": b}
                                            for s, b in zip(scenario, behaviour, strict=True)])
        (folder / "grid.json").write_text(json.dumps({"grid": {"evaluate": {"seed": 100, "episodes": 3}},
                                                      "cores": 2, "wall_seconds": 9.0}))
        return folder

    main = grid(tmp_path / "main", ["jinan_1"], 300.0, [400.0])
    other = grid(tmp_path / "other", ["jinan_1", "jinan_2"], 200.0, [999.0, 350.0])  # jinan_1: a duplicate
    parts = tmp_path / "parts"
    parts.mkdir()
    for name in ("10_c", "0_a", "2_b"):
        (parts / f"{name}.json").write_text((main / "grid.json").read_text())
    out = tmp_path / "out"
    res = subprocess.run([sys.executable, str(ROOT / "results" / "tsc_cpu" / "merge_grid.py"), main, "--also", other,
                          "--parts", parts, "--out", out], capture_output=True, text=True, cwd=ROOT)
    assert res.returncode == 0, res.stderr
    with open(out / "results.csv") as f:
        runs = list(csv.DictReader(f))
    assert len(runs) == 12
    assert {float(r["average_travel_time"]) for r in runs if r["scenario"] == "jinan_1"} == {300, 301, 310, 311, 320,
                                                                                              321}
    with open(out / "behavior.csv") as f:
        beh = {r["scenario"]: float(r["average_travel_time"]) for r in csv.DictReader(f)}
    assert beh == {"jinan_1": 400.0, "jinan_2": 350.0}
    assert [p["part"] for p in json.loads((out / "provenance.json").read_text())["parts"]] == ["0_a", "2_b", "10_c"]
    assert "jinan_2" in (out / "report" / "cells.md").read_text()

    # a later machine without these grid folders: a new slice merged onto the committed copy
    new = grid(tmp_path / "new", ["jinan_1", "jinan_3"], 100.0, [111.0, 333.0])  # jinan_1 repeats committed runs
    (parts / "0_a.json").unlink()
    (parts / "16_new.json").write_text((new / "grid.json").read_text())
    res = subprocess.run([sys.executable, str(ROOT / "results" / "tsc_cpu" / "merge_grid.py"), new, "--onto", out,
                          "--parts", parts, "--out", out], capture_output=True, text=True, cwd=ROOT)
    assert res.returncode == 0, res.stderr
    with open(out / "results.csv") as f:
        runs = list(csv.DictReader(f))
    assert len(runs) == 18  # the committed 12 (kept where repeated) and jinan_3's 6
    assert {float(r["average_travel_time"]) for r in runs if r["scenario"] == "jinan_1"} == {300, 301, 310, 311, 320,
                                                                                              321}
    with open(out / "behavior.csv") as f:
        beh = {r["scenario"]: float(r["average_travel_time"]) for r in csv.DictReader(f)}
    assert beh == {"jinan_1": 400.0, "jinan_2": 350.0, "jinan_3": 333.0}
    # the committed parts stay (0_a though its file is gone), the new part after them, none twice
    assert [p["part"] for p in json.loads((out / "provenance.json").read_text())["parts"]] == ["0_a", "2_b", "10_c",
                                                                                                "16_new"]
    assert "jinan_3" in (out / "report" / "cells.md").read_text()


def test_throughput_cell_sums_each_kind_of_task(tmp_path):
    """results/throughput/cell_cost.py: a bench_grid cell's tasks summed per kind (a policy's evaluation named by the
    learner that trained it, GODA-paper told from GODA by its settings, BCQ's tau variant by its params)."""
    cell = tmp_path / "cell"

    def task(stage, name, key, wall, cpu):
        (cell / "cache" / stage / name).mkdir(parents=True)
        (cell / "cache" / stage / name / "task.json").write_text(json.dumps(
            {"key": key, "wall_seconds": wall, "cpu_seconds": cpu, "threads": 1}))

    task("collect", "c", {"controller": "fixed_time", "observations": ["amp", "datalight"]}, 90.0, 120.0)
    goda = {"method": "goda", "observation": "amp", "goal_selection": "return", "goal_scale": 1.2, "top_n": 0.1}
    task("augment", "g", goda, 500.0, 480.0)
    task("augment", "gp", {**goda, **PAPER_GODA}, 500.0, 480.0)
    task("augment", "gv", {**goda, "validity": "none"}, 500.0, 480.0)  # one of the paper's settings is not enough
    task("augment", "s", {"method": "synther", "observation": "datalight"}, 300.0, 290.0)
    task("train", "t1", {"algo": "bcq", "params": {"bcq_threshold": 0.1}}, 50.0, 49.0)
    task("train", "t2", {"algo": "bcq", "params": {}}, 40.0, 39.0)
    task("train", "t3", {"algo": "bcq", "params": {}}, 44.0, 43.0)
    task("evaluate", "e1", {"policy": "t1", "scenario": "jinan_1"}, 30.0, 29.0)
    task("evaluate", "e2", {"controller": "max_pressure", "scenario": "jinan_1"}, 20.0, 19.0)
    (cell / "cache" / "train" / "running").mkdir()  # a task without task.json is not finished: left out
    (cell / "grid.json").write_text(json.dumps({
        "only": "scenarios=jinan_1;controllers=fixed_time", "workers": 2, "cores": 2, "wall_seconds": 700.0,
        "cpu_utilisation": 0.8, "machine_utilisation": 0.81, "computed": 9, "cached": 0,
        "stage_seconds": {"collect": 90.0}, "provenance": {"commit": "abc", "cpu": "AMD EPYC (avx2)"}}))
    res = subprocess.run([sys.executable, str(ROOT / "results" / "throughput" / "cell_cost.py"), cell, "--out",
                          tmp_path / "out"], capture_output=True, text=True, cwd=ROOT)
    assert res.returncode == 0, res.stderr
    md = (tmp_path / "out" / "cell.md").read_text()
    for row in ("| augment | GODA, amp view | 2 | 1000 | 960 |", "| augment | GODA-paper, amp view | 1 | 500 |",
                "| augment | SynthER, datalight view | 1 | 300 |", "| train | training bcq | 2 | 84 | 82 | 42.0 |",
                "| train | training bcq tau 0.1 | 1 | 50 |",
                "| evaluate | evaluation of a bcq tau 0.1 policy | 1 | 30 |",
                "| evaluate | evaluation of a controller | 1 | 20 |", "cell_wall_s=700", "AMD EPYC (avx2)"):
        assert row in md, (row, md)
    summary = json.loads((tmp_path / "out" / "cell.json").read_text())
    assert summary["tasks"] == 10 and summary["busy_core_seconds"] == 120 + 480 * 3 + 290 + 49 + 39 + 43 + 29 + 19


def test_reproduced_compare_finds_every_difference_from_the_committed_runs(tmp_path):
    """results/tsc_cpu/reproduced/compare.py: a rerun's runs and controllers beside the committed ones; a changed
    value shows as its difference, a rerun row the committed results lack is refused."""
    def write(folder, att, beh, seeds=(0, 1)):
        folder.mkdir()
        write_csv(folder / "results.csv", [{"scenario": "jinan_1", "controller": "fixed_time", "log_fraction": 1.0,
                                            "augmentation": "none", "variant": "", "learner": "cql", "seed": k,
                                            "average_travel_time": att + k, "throughput": 100} for k in seeds])
        write_csv(folder / "behavior.csv", [{"scenario": "jinan_1", "controller": "fixed_time",
                                             "average_travel_time": beh}])
        (folder / "grid.json").write_text(json.dumps({"provenance": {"command": ["python"], "commit": "abc"}}))
        return folder

    committed = write(tmp_path / "committed", 270.0, 378.9)
    script = str(ROOT / "results" / "tsc_cpu" / "reproduced" / "compare.py")
    for rerun, expect in ((write(tmp_path / "same", 270.0, 378.9), "| learned policies (results.csv) | 2 | 0 |"),
                          (write(tmp_path / "off", 270.5, 379.9), "| learned policies (results.csv) | 2 | 0.5 |")):
        res = subprocess.run([sys.executable, script, rerun, "--committed", committed, "--out", rerun / "cmp"],
                             capture_output=True, text=True, cwd=ROOT)
        assert res.returncode == 0, res.stderr
        text = (rerun / "cmp" / "comparison.md").read_text()
        assert expect in text and "| jinan_1 | fixed_time | none | cql | 1 | 271.000000 | 271.000000 |" in text \
            or "271.500000 | 271.000000" in text
    assert "| controllers (behavior.csv) | 1 | 1 |" in (tmp_path / "off" / "cmp" / "comparison.md").read_text()
    extra = write(tmp_path / "extra", 270.0, 378.9, seeds=(0, 1, 2))
    res = subprocess.run([sys.executable, script, extra, "--committed", committed, "--out", extra / "cmp"],
                         capture_output=True, text=True, cwd=ROOT)
    assert res.returncode != 0 and "not in the committed results" in res.stderr


def test_why_cells_relate_how_much_goda_lightens_the_states_to_its_gap(tmp_path):
    """results/tsc_cpu/why/analyse.py --cells: per whole log, the summed pressure of the real / SynthER / GODA states
    and the share of max-pressure actions, beside GODA - SynthER; the rank correlation across logs."""
    from tsc_goda import data

    phases = ["A", "B"]
    meta = {"observation_features": ["phase_A", "phase_B", "efficient_pressure_A", "efficient_pressure_B",
                                     "running_A"], "action_phases": phases}

    def dataset(folder, pressure, mp_share):
        n = 100
        obs = np.zeros((n, 5), np.float32)
        obs[:, 0] = 1.0
        obs[:, 2] = pressure  # movement A carries all the pressure: phase A is the max-pressure phase
        act = np.where(np.arange(n) < mp_share * n, 0, 1).astype(np.int64)
        arrays = {"observations": obs, "actions": act, "rewards": -np.full(n, pressure, np.float32),
                  "next_observations": obs, "terminations": np.zeros(n, bool), "truncations": np.zeros(n, bool),
                  "episode_ids": np.zeros(n, np.int32), "timesteps": np.arange(n, dtype=np.int32),
                  "intersection_ids": np.zeros(n, np.int16), "returns_to_go": np.zeros(n, np.float32)}
        return data.save(folder, arrays, meta)

    rows = []
    # (GODA pressure / SynthER pressure, GODA - SynthER): the lighter GODA's states, the larger its gap
    for scen, ratio, gap, mp in (("s1", 0.25, 9.0, 0.2), ("s2", 0.5, 2.0, 0.4), ("s3", 1.0, -1.0, 0.5)):
        real = dataset(tmp_path / scen / "real", 4.0, mp)
        aug = {"synther": dataset(tmp_path / scen / "synther", 4.0, 0.4),
               "goda": dataset(tmp_path / scen / "goda", 4.0 * ratio, 0.3)}
        for a, t in (("none", 300.0), ("synther", 280.0), ("goda", 280.0 + gap)):
            rows += [{"scenario": scen, "controller": "fixed_time", "augmentation": a, "variant": "", "learner": "cql",
                      "seed": k, "average_travel_time": t, "dataset": real, "augmented_dataset": aug.get(a, "")}
                     for k in range(2)]
    rows.append(dict(rows[0], learner="bcq", average_travel_time=1.0))  # another learner: not in the CQL table
    write_csv(tmp_path / "results.csv", rows)
    out = tmp_path / "why"
    res = subprocess.run([sys.executable, str(ROOT / "results" / "tsc_cpu" / "why" / "analyse.py"), "--cells",
                          tmp_path / "results.csv", "--out", out], capture_output=True, text=True, cwd=ROOT)
    assert res.returncode == 0, res.stderr
    cells = json.loads((out / "cells.json").read_text())
    assert [r["goda_minus_synther_s"] for r in cells["rows"]] == pytest.approx([9.0, 2.0, -1.0])
    assert [r["goda_pressure_vs_synther"] for r in cells["rows"]] == pytest.approx([0.25, 0.5, 1.0])
    assert cells["spearman_pressure_ratio_vs_gap"] == pytest.approx(-1.0)
    assert cells["spearman_real_max_pressure_share_vs_gap"] == pytest.approx(-1.0)
    table = (out / "cells.md").read_text()
    assert "| s1 | fixed_time | 4.0 / 4.0 / 1.0 | 0.25 | 0.200 / 0.400 / 0.300 | +9.0 |" in table
    # s1's datasets gone (it ran on another machine): --keep carries its committed row, the others are read again
    shutil.rmtree(tmp_path / "s1")
    again = tmp_path / "again"
    script = [sys.executable, str(ROOT / "results" / "tsc_cpu" / "why" / "analyse.py"), "--cells",
              tmp_path / "results.csv", "--out", again]
    res = subprocess.run(script + ["--keep", out / "cells.json"], capture_output=True, text=True, cwd=ROOT)
    assert res.returncode == 0, res.stderr
    kept = json.loads((again / "cells.json").read_text())
    assert kept["rows"] == cells["rows"] and kept["kept_from_earlier_analysis"] == 1
    assert "1 of the 3 rows are kept" in (again / "cells.md").read_text()
    res = subprocess.run(script, capture_output=True, text=True, cwd=ROOT)  # without --keep s1 drops out
    assert res.returncode == 0 and json.loads((again / "cells.json").read_text())["logs"] == 2
    for r in rows:  # results that no longer match the kept row are refused
        if r["scenario"] == "s1" and r["augmentation"] == "goda":
            r["average_travel_time"] += 5.0
    write_csv(tmp_path / "results.csv", rows)
    res = subprocess.run(script + ["--keep", out / "cells.json"], capture_output=True, text=True, cwd=ROOT)
    assert res.returncode != 0 and "not" in res.stderr and "s1 fixed_time" in res.stderr


def test_share_dose_fits_the_excess_over_the_same_seed_against_the_synthetic_share(tmp_path):
    """results/ablations/share_dose.py: only the default GODA and the samples= / share= variants are points, each
    seed's travel time minus the same seed's original run, and the slope through the origin is per 10 % synthetic."""
    folder = tmp_path / "abl"
    folder.mkdir()
    excess = {"lambda=1.2": (0.4, 8.0), "samples=5K": (0.2, 4.0), "share=0.75": (0.75, 15.0),
              "lambda=1.5": (0.4, 50.0)}  # a goal variant: not a point, whatever its travel time
    rows = [{"scenario": "s", "controller": "c", "augmentation": "none", "variant": "", "learner": "l", "seed": k,
             "average_travel_time": 200.0 + 10 * k} for k in range(3)]
    summary = []
    for var, (share, ex) in excess.items():
        rows += [{"scenario": "s", "controller": "c", "augmentation": "goda", "variant": var, "learner": "l",
                  "seed": k, "average_travel_time": 200.0 + 10 * k + ex + (k - 1) * 0.5} for k in range(3)]
        summary.append({"scenario": "s", "log": "c", "learner": "l", "data": f"GODA {var}", "variant": var,
                        **({} if var.startswith("share=") else {"uniform_share": share})})
    write_csv(folder / "results.csv", rows)
    (folder / "summary.json").write_text(json.dumps(summary))
    res = subprocess.run([sys.executable, str(ROOT / "results" / "ablations" / "share_dose.py"), str(folder)],
                         capture_output=True, text=True, cwd=ROOT)
    assert res.returncode == 0, res.stderr
    out = json.loads((folder / "share_dose.json").read_text())
    assert {q["variant"] for q in out["points"]} == {"lambda=1.2", "samples=5K", "share=0.75"}
    assert out["mean_excess_by_share"] == {"0.2": pytest.approx(4.0), "0.4": pytest.approx(8.0),
                                           "0.75": pytest.approx(15.0)}
    assert out["per_10pct_s"] == pytest.approx(2.0)  # 20 s per 100 %: every point on the line
    lo, hi = out["per_10pct_ci"]
    assert lo < 2.0 < hi and hi - lo < 0.2


def test_emb_dim_summary_compares_the_two_embeddings_over_augmentation_seeds(tmp_path):
    """results/throughput/emb_dim/emb_dim_table.py: per embedding the mean ± std of each quality measure over the
    augmentation seeds and 32 − 128 with Welch's interval; a CQL figure first averaged over its augmentation's CQL
    seeds; the log-alone policies beside."""
    aug, down = tmp_path / "aug", tmp_path / "down"
    for v, base in (("e128", -7.0), ("e32", -8.0)):
        for s in range(3):
            (aug / f"{v}_s{s}").mkdir(parents=True)
            (aug / f"{v}_s{s}" / "quality.json").write_text(json.dumps({
                "real": {"heldout_min_l2": 2.3},
                "goda": {"mean_rhat": base + 0.1 * s, "min_l2": 2.0, "dynamics_error_vs_real": 1.0,
                         "before_projection": {"dynamics_error_vs_real": 1.0, "min_l2": 2.1}},
                "validity": {"needed_projection": 0.3}}))
            (aug / f"{v}_s{s}" / "metadata.json").write_text(json.dumps({"timings": {"train_seconds": 400.0}}))
            for c in range(3):  # CQL seeds: travel time 260 + 10 s (e32) + c + s
                (down / f"{v}_a{s}_c{c}").mkdir(parents=True)
                (down / f"{v}_a{s}_c{c}" / "m.json").write_text(json.dumps(
                    {"average_travel_time": 260.0 + (10 if v == "e32" else 0) + c + s}))
    (down / "none_anone_c0").mkdir()
    (down / "none_anone_c0" / "m.json").write_text(json.dumps({"average_travel_time": 271.0}))
    script = ROOT / "results" / "throughput" / "emb_dim" / "emb_dim_table.py"
    res = subprocess.run([sys.executable, str(script), aug, down, "--out", tmp_path / "out"], capture_output=True,
                         text=True, cwd=ROOT)
    assert res.returncode == 0, res.stderr
    md = (tmp_path / "out" / "emb_dim.md").read_text()
    assert "| -6.9 ± 0.1 | -7.9 ± 0.1 | -1 [" in md, md  # r-hat: seeds 0-2 at -7.0, -6.9, -6.8
    assert "| 262 ± 1 | 272 ± 1 | +10 [" in md, md  # CQL: each augmentation's 3 seeds averaged first
    assert "CQL on the log alone: 271 s over 1 seeds." in md
    rows = list(csv.DictReader(open(tmp_path / "out" / "emb_dim.csv")))
    assert len(rows) == 6 and {r["cql_seeds"] for r in rows} == {"3"}


def test_why_counts_an_action_as_advanced_mp_s_where_its_own_rule_with_ties_would_take_it(tmp_path):
    """analyse.py's `advanced_mp_rule_tol*`: on a log Advanced-MP wrote without exploration, (nearly) every action is
    its rule's, while the argmax-first share of max-pressure actions misses its keeps and its ties."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("why_analyse", ROOT / "results" / "tsc_cpu" / "why" / "analyse.py")
    why = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(why)
    pressure = np.array([[2.0, 2.0], [1.0, 3.0], [1.0, 3.0], [1.0, 1.2]])
    demand = np.array([[0.0, 0.0], [4.0, 0.0], [0.5, 0.0], [0.0, 0.0]])
    cur, act = np.array([1, 0, 0, 0]), np.array([1, 0, 0, 0])
    # a tie kept (row 0); a keep the demand allows (1); a keep it does not (2); within 0.5 of the max (3)
    assert why.rule_shares(act, cur, pressure, demand, 0.0) == {"max_pressure_action": 0.25, "advanced_mp_rule": 0.5}
    assert why.rule_shares(act, cur, pressure, demand, 0.5) == {"max_pressure_action": 0.5, "advanced_mp_rule": 0.75}
    log = tmp_path / "log"
    run_cli("tsc_goda.collect", "--scenario", "jinan_1", "--controller", "advanced_max_pressure", "--observation",
            "amp", "--samples", "600", "--epsilon", "0", "--seed", "0", "--quiet", "--out", log, "--no-travel-time",
            check=True)
    from tsc_goda import data

    d, meta = data.load(log / "dataset.npz")
    got = why.describe(d, meta)
    assert got["advanced_mp_rule_tol0"] >= 0.98 > got["max_pressure_action"] + 0.2


def test_evaluation_records_delay_per_intersection_and_the_network_over_time(evals):
    m = json.loads(evals["ft"].read_text())
    per = m["per_intersection"]
    assert all(v["delay"] >= 0 and v["vehicles"] > 0 for v in per.values())
    series = m["series"]
    assert series["time"] == [15.0 * (k + 1) for k in range(20)]  # 300 s in 15-s decisions
    assert len(series["queue"]) == len(series["arrived"]) == 20
    assert np.all(np.diff(series["arrived"]) >= 0) and series["arrived"][-1] == pytest.approx(m["throughput"])
    assert json.loads(evals["mp"].read_text())["series"]["queue"][-1] < series["queue"][-1]  # MP queues less


def test_pictures_of_a_grid_cell_delay_maps_and_the_network_over_time(single_log, tmp_path):
    rows = []
    for seed in (0, 1):
        run = tmp_path / f"cql{seed}"
        run_cli("tsc_goda.train", "--algo", "cql", "--dataset", single_log / "dataset.npz", "--steps", "20",
                "--seed", str(seed), "--out", run, "--quiet", check=True)
        rows.append({"scenario": "single_intersection", "controller": "fixed_time", "augmentation": "none",
                     "learner": "cql", "seed": seed, "average_travel_time": 80.0, "policy": str(run / "policy.pt")})
    grid = tmp_path / "grid"
    grid.mkdir()
    write_csv(grid / "results.csv", rows)
    out = tmp_path / "pics"
    run_cli("tsc_goda.pictures", grid, "--scenario", "single_intersection", "--log", "fixed_time", "--learner", "cql",
            "--episodes", "1", "--out", out, check=True)
    summary = json.loads((out / "pictures_single_intersection_fixed_time_cql.json").read_text())
    assert summary["best"] == "none" and summary["sets"]["none"]["policies"] == 2
    assert set(summary["sets"]["none"]["delay_per_intersection"]) == {"intersection_1_1"}
    from tsc_goda import pictures

    cached = [pictures.evaluation_path({"policy": str(tmp_path / f"cql{seed}" / "policy.pt"),
                                        "scenario": "single_intersection"}, out / "evaluations", 1, summary["seed"])
              for seed in (0, 1)]
    assert all(f.is_file() for f in cached)
    delays = [json.loads(f.read_text())["per_intersection"]["intersection_1_1"]["delay"] for f in cached]
    assert summary["sets"]["none"]["delay_per_intersection"]["intersection_1_1"] == pytest.approx(np.mean(delays))
    # one policy's evaluation without vehicles at the TLS (NaN): the set's delay is the other's, as the map takes it
    second = json.loads(cached[1].read_text())
    second["per_intersection"]["intersection_1_1"]["delay"] = float("nan")
    cached[1].write_text(json.dumps(second))
    run_cli("tsc_goda.pictures", grid, "--scenario", "single_intersection", "--log", "fixed_time", "--learner", "cql",
            "--episodes", "1", "--out", out, check=True)  # the cached evaluations are reused
    summary = json.loads((out / "pictures_single_intersection_fixed_time_cql.json").read_text())
    assert summary["sets"]["none"]["delay_per_intersection"]["intersection_1_1"] == pytest.approx(delays[0])
    for name in summary["figures"]:
        assert (out / name).stat().st_size > 10_000
    assert len(list((out / "evaluations").glob("*.json"))) == 3  # the controller and the two policies, kept
    res = run_cli("tsc_goda.pictures", grid, "--scenario", "jinan_1", "--log", "fixed_time", "--learner", "cql",
                  "--out", out)
    assert res.returncode == 2 and "no rows" in res.stderr


def test_learning_curve_summary_compares_sets_at_the_first_and_last_snapshot(tmp_path):
    """results/learning_curves/summary.py: per set the first, best and last snapshot, its drift from the first to
    the last (paired t); SynthER − Original and GODA − SynthER at the first and last trained snapshot (Welch); each
    with its 95 % interval and p, marked where it survives Benjamini–Hochberg over its family."""
    def curve(base, slope):  # 3 seeds, steps 0, 2000, 4000; seed k adds k s, and 2k at the last step
        ys = [[900.0 + k, base + k, base + slope + 2 * k] for k in range(3)]
        return {"steps": [0, 2000, 4000], "per_seed": ys}
    cell = {"scenario": "jinan_1", "controller": "fixed_time", "epsilon": 0.0, "learner": "cql",
            "sets": {"none": curve(350, 10), "synther": curve(290, 0), "goda": curve(280, 60)}}
    (tmp_path / "travel_time_curves_jinan_1_fixed_time_eps0_cql.json").write_text(json.dumps(cell))
    script = ROOT / "results" / "learning_curves" / "summary.py"
    res = subprocess.run([sys.executable, str(script), "--folder", tmp_path], capture_output=True, text=True, cwd=ROOT)
    assert res.returncode == 0, res.stderr
    md = (tmp_path / "summary.md").read_text()
    # GODA: first 280-282, best at 2000, last 340-344
    assert "| GODA | 281.0 ± 1.0 (2000) | 281.0 ± 1.0 (2000) | 342.0 ± 2.0 (4000) |" in md, md
    assert "| Original | 351.0 ± 1.0 (2000) | 351.0 ± 1.0 (2000) | 362.0 ± 2.0 (4000) |" in md, md
    # the drift last − first trained snapshot, paired over the seeds: 60, 61, 62 s, so +61 ± t(0.975, 2) / sqrt(3),
    # t = 61 sqrt(3) (p ~ 1e-4), a test that survives Benjamini–Hochberg over the 3 sets; the log alone's +10, 11, 12
    # (p = 0.003) too; SynthER's 0, 1, 2 s: +1 ± 2.5, t = sqrt(3), p = 1 - t / sqrt(2 + t^2) = 0.225 (df 2), no mark
    assert "| GODA | 2000 → 4000 | +61.0 [+58.5, +63.5] * ‡ | < 0.001 |" in md, md
    assert "| SynthER | 2000 → 4000 | +1.0 [-1.5, +3.5] | 0.225 |" in md, md
    assert "over the family's 3 tests (2 have p < 0.05, 2 survive)" in md, md
    rows = json.loads((tmp_path / "summary.json").read_text())["differences"]
    got = {(r["a"], r["b"], r["step"]): r["difference"] for r in rows}
    assert got == {("synther", "none", 2000): -60.0, ("synther", "none", 4000): -70.0,  # seeds paired away
                   ("goda", "synther", 2000): -10.0, ("goda", "synther", 4000): 50.0}
    assert "over the family's 4 tests" in md
    assert all(r["low"] < r["difference"] < r["high"] for r in rows)
    # each difference's 95 % Welch interval: GODA − SynthER at 4000, (342, 344, 346) vs (292, 294, 296): sd 2 a side
    # over 3 seeds, half width t(0.975, 4) sqrt(8 / 3) = 4.53
    budget = next(r for r in rows if (r["a"], r["step"]) == ("goda", 4000))
    assert [budget["low"], budget["high"]] == pytest.approx([45.5, 54.5], abs=0.06), budget
    assert budget["p"] < 0.001 and budget["survives_bh"]


def test_learning_curve_summary_pools_the_cells_with_a_hierarchical_interval(tmp_path):
    """summary.py pooled over the cells: each cell's relative drift and relative difference between sets, averaged
    over the cells, with a bootstrap over the cells and then the seeds, so the interval spans the cells' spread."""
    def curve(base, slope):  # 3 seeds, steps 0, 2000, 4000; seed k adds k s, and 2k at the last step
        return {"steps": [0, 2000, 4000], "per_seed": [[900.0 + k, base + k, base + slope + 2 * k] for k in range(3)]}
    cells = []
    for scenario, none in (("jinan_1", 350), ("hangzhou_1", 390)):
        for ln, base in (("cql", none), ("bcq_tau0.1", 350)):  # BCQ's two cells alike: only its seeds vary
            cells.append({"scenario": scenario, "controller": "fixed_time", "epsilon": 0.0, "learner": ln,
                          "sets": {"none": curve(base, 10), "synther": curve(290, 0)}})
            (tmp_path / f"travel_time_curves_{scenario}_fixed_time_eps0_{ln}.json").write_text(json.dumps(cells[-1]))
    # a learner on one cell has its per-cell rows but no pooled one (nor a place in the pooled families' Bonferroni)
    one = {"scenario": "jinan_1", "controller": "fixed_time", "epsilon": 0.0, "learner": "datalight",
           "sets": {"none": curve(300, 10), "synther": curve(250, 0)}}
    (tmp_path / "travel_time_curves_jinan_1_fixed_time_eps0_datalight.json").write_text(json.dumps(one))
    script = ROOT / "results" / "learning_curves" / "summary.py"
    res = subprocess.run([sys.executable, str(script), "--folder", tmp_path], capture_output=True, text=True, cwd=ROOT)
    assert res.returncode == 0, res.stderr
    numbers = json.loads((tmp_path / "summary.json").read_text())
    assert not [r for r in numbers["pooled_drift"] + numbers["pooled_between"] if r["learner"] == "datalight"]
    assert {r["learner"] for r in numbers["differences"]} >= {"datalight"}
    bcq = {r["snapshot"]: r for r in numbers["pooled_between"] if r["learner"] == "bcq_tau0.1"}
    # alike cells leave only the seeds to resample: 290-292 against 350-352 at 2000 steps, -17.6 … -16.6 %
    assert -17.6 <= bcq["first"]["low_pct"] < -17.3 and -16.9 < bcq["first"]["high_pct"] <= -16.5, bcq
    # each family is Bonferroni-corrected: 4 differences (2 learners x first, budget), 4 drifts (2 learners x 2 sets)
    import importlib.util

    from tsc_goda.report import hierarchical_draws

    spec = importlib.util.spec_from_file_location("learning_curves_summary", script)
    summary = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(summary)

    pairs = [(summary.at(c["sets"]["synther"], 2000), summary.at(c["sets"]["none"], 2000)) for c in cells
             if c["learner"] == "bcq_tau0.1"]  # the first row: BCQ's first snapshot, drawn first from seed 0
    q = np.quantile(hierarchical_draws(pairs, np.random.default_rng(0), 10_000), [0.05 / 8, 1 - 0.05 / 8])
    assert [bcq["first"]["low_pct"], bcq["first"]["high_pct"]] == pytest.approx(np.round(q, 2).tolist(), abs=0.005)
    d = next(r for r in numbers["pooled_drift"] if r["learner"] == "bcq_tau0.1" and r["set"] == "none")
    assert 100 * 10 / 351 <= d["low_pct"] < 100 * 11 / 351 < d["high_pct"] <= 100 * 12 / 351
    # the drift family's own level: its first row (BCQ, the log alone) drawn first from seed 0, cells then seeds,
    # at 1 - 0.05 / 4 (2 learners x 2 sets); the seeds' +10, 11, 12 s leave the 95 % and the corrected bounds apart
    # (the draws are discrete, so nearby levels give the same bounds; BCQ's two cells are alike, so their order in
    # per_cell does not matter)
    per_cell = [100 * (summary.at(c["sets"]["none"], 4000) - summary.at(c["sets"]["none"], 2000))
                / summary.at(c["sets"]["none"], 2000).mean() for c in cells if c["learner"] == "bcq_tau0.1"]
    rng = np.random.default_rng(0)
    pick = rng.integers(0, 2, (10_000, 2))
    draws = np.empty(pick.shape)
    for i, x in enumerate(per_cell):
        draws[pick == i] = x[rng.integers(0, 3, (int((pick == i).sum()), 3))].mean(1)
    q = np.quantile(draws.mean(1), [0.05 / 8, 1 - 0.05 / 8])
    assert [d["low_pct"], d["high_pct"]] == pytest.approx(np.round(q, 2).tolist(), abs=0.005), (d, q)
    assert [d["low_pct"], d["high_pct"]] != pytest.approx(
        np.round(np.quantile(draws.mean(1), [0.025, 0.975]), 2).tolist(), abs=0.005)
    between = {r["snapshot"]: r for r in numbers["pooled_between"] if r["learner"] == "cql"}
    assert set(between) == {"first", "budget"} and all(r["cells"] == 2 for r in between.values())
    # SynthER − Original at 2000: 291 vs 351 (-17.09 %) and vs 391 (-25.58 %); at 4000: 292 vs 362 and vs 402
    assert between["first"]["difference_pct"] == pytest.approx(-21.33, abs=0.01)
    assert between["budget"]["difference_pct"] == pytest.approx(-23.35, abs=0.01)
    # resampling the two cells spans both cells' values, and the seeds (290-292 vs 350-352, ...) bound each cell's
    for r, (lo, hi) in ((between["first"], ((-26.0, -25.2), (-17.6, -16.6))),
                        (between["budget"], ((-28.2, -26.5), (-20.3, -18.3)))):
        assert lo[0] <= r["low_pct"] <= lo[1] and hi[0] <= r["high_pct"] <= hi[1], r
    drift = {r["set"]: r for r in numbers["pooled_drift"] if r["learner"] == "cql"}
    # the log alone: +10, 11, 12 s on 351 and on 391 s; SynthER: +0, 1, 2 s on 291
    assert drift["none"]["drift_pct"] == pytest.approx((100 * 11 / 351 + 100 * 11 / 391) / 2, abs=0.01)
    assert drift["synther"]["drift_pct"] == pytest.approx(100 / 291, abs=0.01)
    # both cells' SynthER runs are alike, so only the seeds (+0, 1, 2 s) give the drift its interval
    assert 0 <= drift["synther"]["low_pct"] < 0.3 and 0.4 < drift["synther"]["high_pct"] <= 100 * 2 / 291
    md = (tmp_path / "summary.md").read_text()
    assert "| CQL | SynthER − Original | budget | 2 | -23.4 [" in md and "Bonferroni over the 4 rows" in md, md


def test_learning_curve_summary_tests_the_controller_split_on_new_cells_only(tmp_path):
    """summary.py's split named in advance: GODA − SynthER at the budget by the log's controller, the cells it was
    seen on (EXPLORATORY) described apart, a verdict from the cells added since (a t interval over the cells,
    Bonferroni over 4 rows), none under MIN_CONFIRM, logs of neither group left out."""
    def curve(base):  # 3 seeds, steps 0, 2000, 4000; seed k adds k s: the budget's mean is base + 1
        return {"steps": [0, 2000, 4000], "per_seed": [[900.0 + k, base + 5 + k, base + k] for k in range(3)]}

    def write(scenario, controller, eps, learner, goda):
        cell = {"scenario": scenario, "controller": controller, "epsilon": eps, "learner": learner,
                "sets": {"none": curve(320), "synther": curve(300), "goda": curve(goda)}}
        (tmp_path / f"travel_time_curves_{scenario}_{controller}_eps{eps:g}_{learner}.json").write_text(
            json.dumps(cell))
    # exploratory (committed when the split was named): GODA far behind on responsive logs, against the prediction
    for scenario, controller in (("jinan_1", "max_pressure"), ("jinan_2", "advanced_max_pressure")):
        write(scenario, controller, 0.1, "cql", 360)
    # new cells: responsive logs with GODA 30-40 s ahead (predicted); fixed-plan logs with GODA ahead (not predicted),
    # one of them hangzhou_1's eps 0 log, committed at 47c5188 without a GODA set, so a test cell
    for scenario, goda in (("jinan_3", 260), ("jinan_2", 270), ("hangzhou_2", 265)):
        write(scenario, "max_pressure", 0.1, "cql", goda)
    for scenario, goda in (("hangzhou_1", 260), ("jinan_2", 270), ("jinan_3", 265)):
        write(scenario, "fixed_time", 0.0, "cql", goda)
    for scenario, goda in (("jinan_3", 260), ("jinan_2", 340), ("hangzhou_2", 300)):  # -40, +40, 0 s: no verdict
        write(scenario, "max_pressure", 0.1, "bcq_tau0.1", goda)
    for scenario in ("jinan_3", "jinan_2"):  # two cells: an interval, no verdict
        write(scenario, "webster", 0.1, "bcq_tau0.1", 280 if scenario == "jinan_3" else 290)
    write("jinan_3", "random", 0.1, "cql", 100)  # neither group
    script = ROOT / "results" / "learning_curves" / "summary.py"
    res = subprocess.run([sys.executable, str(script), "--folder", tmp_path], capture_output=True, text=True, cwd=ROOT)
    assert res.returncode == 0, res.stderr
    text = (tmp_path / "summary.json").read_text()
    assert "NaN" not in text
    rows = {(r["learner"], r["group"], r["cells_of"]): r for r in json.loads(text)["controller_split"]}
    assert len(rows) == 8  # 2 learners x 2 groups x (exploratory, test), empty ones included
    explored = rows["cql", "responsive", "exploratory"]
    assert explored["cells"] == 2 and explored["with_predicted_sign"] == 0 and "verdict" not in explored
    assert explored["difference_pct"] == pytest.approx(100 * 60 / 301, abs=0.01)  # 361 vs 301
    assert explored["low_pct"] is None  # the two cells alike: no spread, no interval
    from tsc_goda.report import t_quantile

    def t_bounds(values):  # the t interval over the cells at 1 - 0.05 / 4
        v = np.array(values) / 301 * 100
        half = t_quantile(1 - 0.05 / 8, len(v) - 1) * v.std(ddof=1) / np.sqrt(len(v))
        return [round(v.mean() - half, 2), round(v.mean() + half, 2)]
    test = rows["cql", "responsive", "test"]
    assert test["cells"] == 3 and test["with_predicted_sign"] == 3 and test["verdict"] == "supported", test
    assert test["difference_pct"] == pytest.approx(100 * np.mean([-40, -30, -35]) / 301, abs=0.01)
    assert [test["low_pct"], test["high_pct"]] == pytest.approx(t_bounds([-40, -30, -35]), abs=0.011)
    fixed = rows["cql", "fixed", "test"]
    assert fixed["cells"] == 3 and fixed["with_predicted_sign"] == 0 and fixed["verdict"] == "contradicted", fixed
    mixed = rows["bcq_tau0.1", "responsive", "test"]
    assert mixed["cells"] == 3 and mixed["with_predicted_sign"] == 1 and mixed["verdict"] == "not settled", mixed
    assert [mixed["low_pct"], mixed["high_pct"]] == pytest.approx(t_bounds([-40, 40, 0]), abs=0.011)
    two = rows["bcq_tau0.1", "fixed", "test"]
    assert two["cells"] == 2 and two["verdict"] == "too few cells" and two["low_pct"] < two["high_pct"], two
    assert rows["bcq_tau0.1", "fixed", "exploratory"] == {"learner": "bcq_tau0.1", "group": "fixed",
                                                          "cells_of": "exploratory", "cells": 0,
                                                          "predicted_sign": 1, "with_predicted_sign": 0}
    md = (tmp_path / "summary.md").read_text()
    assert "| CQL | state-responsive | 3 test | 3 of 3 | -11.6 [" in md and "| supported |" in md, md
    assert "| CQL | state-responsive | 2 exploratory | 0 of 2 | +19.9 (no interval) | described only |" in md, md


def test_learning_curve_summary_marks_benjamini_hochberg_not_bonferroni(tmp_path):
    """summary.py's per-cell mark ‡ is Benjamini–Hochberg's step-up at 5 %: p = 0.01, 0.02, 0.03, 0.04 all survive
    (Bonferroni would keep 0.01 alone, Holm none past it); * reads the unrounded bounds."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("learning_curves_summary",
                                                  ROOT / "results" / "learning_curves" / "summary.py")
    summary = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(summary)
    rows = [([f"row {i}"], 1.0, 0.01, 2.0, p) for i, p in enumerate((0.04, 0.01, 0.03, 0.02))]
    rows += [(["just above"], 1.0, -0.04, 2.0, 0.06), (["no spread"], 0.0, float("nan"), float("nan"), float("nan"))]
    lines, keep = summary._cell_section("intro", ["what", "d"], rows, 0.95)
    assert keep.tolist() == [True, True, True, True, False, False]
    assert "over the family's 5 tests (4 have p < 0.05, 4 survive)" in lines[1]
    assert "| row 0 | +1.0 [+0.0, +2.0] * ‡ | 0.040 |" in lines  # the bound 0.01 shows as +0.0, still excludes 0
    assert "| just above | +1.0 [-0.0, +2.0] | 0.060 |" in lines
    rows[0] = (["row 0"], 1.0, 0.01, 2.0, 0.051)  # 0.051 > 0.05: BH keeps 0.01, 0.02, 0.03 (0.03 <= 0.05 * 3 / 5)
    assert summary._cell_section("intro", ["what", "d"], rows, 0.95)[1].tolist() == [False, True, True, True,
                                                                                    False, False]
