import json

import pytest

from tests.conftest import run_cli
from tsc_goda.env.metrics import METRIC_NAMES


def test_evaluate_json_holds_every_metric(tmp_path):
    out = tmp_path / "m.json"
    run_cli("tsc_goda.evaluate", "--scenario", "single_intersection", "--controller", "advanced_max_pressure",
            "--episodes", "2", "--json", out, "--quiet", check=True)
    m = json.loads(out.read_text())
    for k in METRIC_NAMES:
        assert isinstance(m[k], float), k
    assert len(m["episodes"]) == 2 and m["episodes"][0]["seed"] == 0 and m["episodes"][1]["seed"] == 1
    assert m["scheduled"] == 120 and m["inserted"] <= m["scheduled"]


def test_max_pressure_beats_fixed_time_on_jinan_1(tmp_path):
    tt = {}
    for c in ("fixed_time", "max_pressure"):
        out = tmp_path / f"{c}.json"
        run_cli("tsc_goda.evaluate", "--scenario", "jinan_1", "--controller", c, "--json", out, "--quiet",
                check=True)
        tt[c] = json.loads(out.read_text())["average_travel_time"]
    assert 150 < tt["max_pressure"] < tt["fixed_time"] < 700


def test_evaluate_many_runs_each_job_on_the_seeds_asked_and_resumes(tmp_path):
    from tsc_goda.errors import UsageError
    from tsc_goda.evaluate import evaluate_many

    jobs = [{"scenario": "single_intersection", "controller": c, "json": tmp_path / f"{c}.json"}
            for c in ("fixed_time", "max_pressure")]
    ms = evaluate_many(jobs, seed=200, episodes=2, workers=2, quiet=True)
    assert [[e["seed"] for e in m["episodes"]] for m in ms] == [[200, 201], [200, 201]]
    assert [m["controller"]["controller"] for m in ms] == ["fixed_time", "max_pressure"]
    stamp = jobs[0]["json"].stat().st_mtime_ns
    assert evaluate_many(jobs, seed=200, episodes=2, workers=2, quiet=True) == ms  # nothing run again
    assert jobs[0]["json"].stat().st_mtime_ns == stamp
    m = evaluate_many(jobs[:1], seed=300, episodes=1, workers=1, quiet=True)[0]  # other seeds: run again
    assert [e["seed"] for e in m["episodes"]] == [300]
    other = [{"scenario": "single_intersection", "controller": "max_pressure", "json": jobs[0]["json"]}]
    with pytest.raises(UsageError, match="holds the evaluation of"):  # another policy's file is not taken for its own
        evaluate_many(other, seed=300, episodes=1, workers=1, quiet=True)
    bad = [{"scenario": "single_intersection", "controller": "no_such_controller", "json": tmp_path / "x.json"}]
    with pytest.raises(RuntimeError, match="no_such_controller"):
        evaluate_many(bad, seed=0, episodes=1, workers=1, quiet=True)


def test_heldout_jobs_from_a_grids_results_name_each_policy_by_its_data(tmp_path):
    """results/ablations/heldout/run.py --from-results: original data "none", SynthER "synther", the default variant
    "goda", other variants by name (with the prefix), only those asked for, each seed once."""
    import csv
    import subprocess
    import sys
    from pathlib import Path

    data = [("none", ""), ("synther", ""), ("goda", "lambda=1.2"), ("goda", "lambda=1.0"), ("goda", "cond=none")]
    rows = [(aug, var, k) for aug, var in data for k in (1, 0)]
    with open(tmp_path / "results.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["augmentation", "variant", "seed", "policy"])
        w.writerows([aug, var, k, f"/p/{aug}{var}{k}.pt"] for aug, var, k in rows)
    root = Path(__file__).resolve().parents[1]
    res = subprocess.run([sys.executable, str(root / "results" / "ablations" / "heldout" / "run.py"), "--from-results",
                          str(tmp_path / "results.csv"), "--variants", "cond=none", "--prefix", "goda ", "--jobs",
                          str(tmp_path / "jobs.json"), "--jobs-only"], capture_output=True, text=True, cwd=root)
    assert res.returncode == 0, res.stderr
    jobs = json.loads((tmp_path / "jobs.json").read_text())
    names = ("none", "synther", "goda", "goda cond=none")
    assert [(n, s) for n, s, _ in jobs] == [(n, s) for n in names for s in (0, 1)]
    assert jobs[4] == ["goda", 0, "/p/godalambda=1.20.pt"]
