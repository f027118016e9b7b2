"""Pictures: network queue maps (and difference maps), travel-time learning curves, whiskers only where a spread is;
and the evaluation's per-intersection values and episode return they are drawn from."""

import csv
import json

import numpy as np
import pytest

from tests.conftest import run_cli, write_csv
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


def test_report_draws_queue_maps_and_travel_time_curves(evals, tmp_path):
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
    res = tmp_path / "res"
    res.mkdir()
    write_csv(res / "results.csv", rows)
    rep = make_report(res, tmp_path / "rep")
    names = {p.name for p in rep["figures"]}
    assert "queue_map_jinan_1_fixed_time_cql.png" in names
    assert "travel_time_curves_jinan_1_fixed_time.png" in names
    for p in rep["figures"]:
        assert p.stat().st_size > 5000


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
