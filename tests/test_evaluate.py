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


def test_a_terminated_evaluate_many_stops_its_running_job_and_starts_no_more(tmp_path):
    """`kill PID` of a batch of 40 evaluations (one at a time) while its second runs: that evaluation is terminated
    too (its log says nothing was written), not awaited, and no other job starts; the batch exits 143."""
    import signal
    import time

    from tests.conftest import interrupt_when

    out = tmp_path / "evals"
    script = tmp_path / "batch.py"
    script.write_text(
        "from tsc_goda import cli\nfrom tsc_goda.evaluate import evaluate_many\n"
        f"jobs = [{{'json': f'{out}/j{{i:02d}}.json', 'scenario': 'jinan_1', 'controller': 'fixed_time'}}"
        " for i in range(40)]\n"
        "raise SystemExit(cli.run_main(lambda argv: evaluate_many(jobs, 100, episodes=1, workers=1, quiet=True) and 0,"
        " interrupted=cli.PARTIAL_FILES))\n")
    log, seen = out / "logs" / "j01" / "stdout.log", []

    def second_running() -> bool:  # its log opened a second ago (a jinan_1 episode takes 4.5 s or more: SUMO alone
        # runs it in 4.6 s on the fastest machine measured, results/throughput/bench_env.json; single_intersection's
        # ended within the second there)
        if log.exists() and not seen:
            seen.append(time.time())
        return bool(seen) and time.time() > seen[0] + 1.0

    rc, err = interrupt_when(str(script), sig=signal.SIGTERM, what="the second evaluation's start",
                             ready=second_running, timeout=30)
    assert rc == 143 and "terminated:" in err, err
    assert "terminated: nothing was written" in log.read_text(), log.read_text()
    assert sorted(p.name for p in (out / "logs").iterdir()) == ["j00", "j01"]
    assert (out / "j00.json").exists() and not (out / "j01.json").exists()


def test_evaluate_many_evaluates_again_a_policy_file_that_changed(tmp_path, single_log):
    """A policy's evaluation is reused only while its file holds the same bytes: a run folder trained again in place
    (same path, another policy) is evaluated again, not credited with the old policy's travel time."""
    import shutil

    from tsc_goda.evaluate import evaluate_many

    for name, steps in (("a", 40), ("b", 80)):
        run_cli("tsc_goda.train", "--algo", "bc", "--dataset", single_log / "dataset.npz", "--steps", str(steps),
                "--seed", "1", "--out", tmp_path / name, "--quiet", check=True)
    pol = tmp_path / "a" / "policy.pt"
    job = [{"scenario": "single_intersection", "policy": pol, "json": tmp_path / "m.json"}]
    first = evaluate_many(job, seed=200, episodes=1, workers=1, quiet=True)[0]
    stamp = job[0]["json"].stat().st_mtime_ns
    evaluate_many(job, seed=200, episodes=1, workers=1, quiet=True)
    assert job[0]["json"].stat().st_mtime_ns == stamp  # the same file: not run again
    shutil.copyfile(tmp_path / "b" / "policy.pt", pol)  # retrained in place
    again = evaluate_many(job, seed=200, episodes=1, workers=1, quiet=True)[0]
    assert job[0]["json"].stat().st_mtime_ns != stamp
    assert again["policy_sha256"] != first["policy_sha256"]


def test_heldout_jobs_from_a_grids_results_name_each_policy_by_its_data(tmp_path):
    """results/ablations/heldout/evaluate_heldout.py --from-results: original data "none", SynthER "synther", the
    default variant "goda", other variants by name (with the prefix) in the order asked, only those asked for,
    each seed once; a second grid's file adds what the first lacks (goda_paper, a run without variants), rows
    outside --where left out."""
    import csv
    import subprocess
    import sys
    from pathlib import Path

    def write(path, data, learner="cql"):  # the other learner's rows first: --where must leave them out
        with open(path, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["augmentation", "variant", "learner", "seed", "policy"])
            w.writerows([aug, var, lr, k, f"/{path.stem}/{aug}{var}{lr}{k}.pt"]
                        for aug, var in data for lr in ("bcq", learner) for k in (1, 0))

    write(tmp_path / "abl.csv", [("none", ""), ("synther", ""), ("goda", "lambda=1.2"), ("goda", "lambda=1.0"),
                                 ("goda", "cond=none"), ("goda", "rank=within")])
    write(tmp_path / "grid.csv", [("none", ""), ("goda_paper", "")])
    root = Path(__file__).resolve().parents[1]
    script = root / "results" / "ablations" / "heldout" / "evaluate_heldout.py"
    res = subprocess.run([sys.executable, str(script), "--from-results",
                          str(tmp_path / "abl.csv"), "--from-results", str(tmp_path / "grid.csv"), "--where",
                          "learner=cql", "--variants", "cond=none,lambda=1.0", "--prefix", "goda ", "--jobs",
                          str(tmp_path / "jobs.json"), "--jobs-only"], capture_output=True, text=True, cwd=root)
    assert res.returncode == 0, res.stderr
    jobs = json.loads((tmp_path / "jobs.json").read_text())
    names = ("none", "synther", "goda", "goda_paper", "goda cond=none", "goda lambda=1.0")
    assert [(n, s) for n, s, _ in jobs] == [(n, s) for n in names for s in (0, 1)]
    assert jobs[0] == ["none", 0, "/abl/nonecql0.pt"]  # the first file's run where both have one
    assert jobs[4] == ["goda", 0, "/abl/godalambda=1.2cql0.pt"]
    assert jobs[6] == ["goda_paper", 0, "/grid/goda_papercql0.pt"]


def test_heldout_table_joins_an_earlier_machines_rows_to_new_evaluations(tmp_path):
    """evaluate_heldout.py --jobs-from keeps an earlier jobs.json's jobs first and adds the new grid's variants;
    --skip-absent evaluates none of the policies that are not on this machine; heldout_table.py --earlier takes
    those jobs' rows from the heldout.csv the earlier machine wrote, the new ones from EVALS, and stops naming any job
    that has neither."""
    import csv
    import subprocess
    import sys
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    here = root / "results" / "ablations" / "heldout"
    out = tmp_path / "heldout"
    out.mkdir()
    old = [["none", 0, "/gone/none0.pt"], ["none", 1, "/gone/none1.pt"], ["goda", 0, "/gone/goda0.pt"],
           ["goda", 1, "/gone/goda1.pt"]]
    (tmp_path / "old_jobs.json").write_text(json.dumps(old))
    with open(out / "heldout.csv", "w", newline="") as f:  # as heldout_table.py wrote it on the earlier machine
        w = csv.writer(f)
        w.writerow(["data", "seed", "policy", "eval_seeds", "average_travel_time", "delay_inclusive_travel_time",
                    "episode_return", "throughput"])
        w.writerows([n, s, p, "[200; 201; 202]", 230.0 + s if n == "none" else 228.0 + s, 0.0, -1.0, 10.0]
                    for n, s, p in old)
    with open(tmp_path / "new.csv", "w", newline="") as f:  # the new grid: its own Original (the old one wins)
        w = csv.writer(f)
        w.writerow(["augmentation", "variant", "learner", "seed", "policy"])
        w.writerows([a, v, "datalight", k, f"/gone/new_{a}{v}{k}.pt"] for a, v in (("none", ""), ("goda", "lambda=1.0"))
                    for k in (0, 1))
    res = subprocess.run([sys.executable, str(here / "evaluate_heldout.py"), "--jobs-from",
                          str(tmp_path / "old_jobs.json"),
                          "--from-results", str(tmp_path / "new.csv"), "--variants", "lambda=1.0", "--jobs",
                          str(out / "jobs.json"), "--evals", str(tmp_path / "evals"), "--skip-absent"],
                         capture_output=True, text=True, cwd=root)
    assert res.returncode == 0, res.stderr
    assert "6 of 6 policies are not on this machine" in res.stdout
    jobs = json.loads((out / "jobs.json").read_text())
    assert jobs == old + [["lambda=1.0", 0, "/gone/new_godalambda=1.00.pt"], ["lambda=1.0", 1,
                                                                             "/gone/new_godalambda=1.01.pt"]]
    evals = tmp_path / "evals"
    assert not list(evals.glob("*.json"))
    summarize = [sys.executable, str(here / "heldout_table.py"), str(evals), "--out", str(out), "--earlier",
                 str(out / "heldout.csv")]
    (evals / "lambda1.0_seed0.json").write_text(json.dumps(
        {"episodes": [{"seed": 200}], "average_travel_time": 229.0, "delay_inclusive_travel_time": 0.0,
         "throughput": 10.0}))
    res = subprocess.run(summarize, capture_output=True, text=True, cwd=root)
    assert res.returncode != 0 and "lambda=1.0 seed 1" in res.stderr and "seed 0" not in res.stderr
    (evals / "lambda1.0_seed1.json").write_text(json.dumps(
        {"episodes": [{"seed": 200}], "average_travel_time": 231.0, "delay_inclusive_travel_time": 0.0,
         "throughput": 10.0}))
    res = subprocess.run(summarize, capture_output=True, text=True, cwd=root)
    assert res.returncode == 0, res.stderr
    with open(out / "heldout.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert [(r["data"], r["seed"], float(r["average_travel_time"])) for r in rows] == [
        ("none", "0", 230.0), ("none", "1", 231.0), ("goda", "0", 228.0), ("goda", "1", 229.0),
        ("lambda=1.0", "0", 229.0), ("lambda=1.0", "1", 231.0)]
    table = (out / "heldout.md").read_text()
    assert "| goda | 228.5 ± 0.7 | -2.0 [" in table and "| lambda=1.0 | 230.0 ± 1.4 | -0.5 [" in table


def _tsc_rows(tt):
    return [{"scenario": "jinan_1", "controller": c, "log_fraction": 1.0, "augmentation": a, "variant": "",
             "learner": "cql", "seed": k, "average_travel_time": tt + k + (a == "goda"), "throughput": 5000.0,
             "episode_return": -700.0, "policy": f"/gone/{c}_{a}{k}.pt"}
            for c in ("advanced_max_pressure", "fixed_time") for a in ("goda", "goda_paper") for k in (0, 1)]


def test_retrained_policies_are_checked_against_the_committed_table(tmp_path):
    """results/tsc_cpu/heldout/retrained.py: policies trained again that equal the committed runs on every metric
    are written with an entry saying so; one value off refuses, writing nothing; --accept-differences writes them,
    says by how much they differ, and evaluate_heldout.py's held-out table then marks their log (‡), in the paper's
    order."""
    import subprocess
    import sys
    from pathlib import Path

    import pandas as pd

    root = Path(__file__).resolve().parents[1]
    here = root / "results" / "tsc_cpu" / "heldout"
    committed, grid, out = tmp_path / "committed", tmp_path / "grid", tmp_path / "heldout"
    for d in (committed, grid, out):
        d.mkdir()
    pd.DataFrame(_tsc_rows(220.0)).to_csv(committed / "results.csv", index=False)
    pd.DataFrame(_tsc_rows(220.0)).to_csv(grid / "results.csv", index=False)
    beh = pd.DataFrame([{"scenario": "jinan_1", "controller": "fixed_time", "average_travel_time": 378.9}])
    beh.to_csv(committed / "behavior.csv", index=False)
    beh.to_csv(grid / "behavior.csv", index=False)
    (grid / "grid.json").write_text(json.dumps({"only": "scenarios=jinan_1", "tasks": 9, "wall_seconds": 1.0}))
    check = [sys.executable, str(here / "retrained.py"), str(grid), "--committed", str(committed), "--out", str(out)]

    res = subprocess.run(check, capture_output=True, text=True, cwd=root)
    assert res.returncode == 0, res.stderr
    name = "retrained_jinan_1_fixed_time_advanced_max_pressure.csv"  # the paper's order of logs
    entry = json.loads((out / "provenance.json").read_text())["retrained"][0]
    assert entry["file"] == name and entry["equal"] and entry["differences"] == 0 and (out / name).exists()
    (out / name).unlink()

    pd.DataFrame(_tsc_rows(220.0)).assign(throughput=lambda d: d.throughput + (d.index == 5) * 1e-3).to_csv(
        grid / "results.csv", index=False)
    res = subprocess.run(check, capture_output=True, text=True, cwd=root)
    assert res.returncode != 0 and "throughput" in res.stdout and "seed=1" in res.stdout and not (out / name).exists()

    moved = pd.DataFrame(_tsc_rows(220.0)).assign(average_travel_time=lambda d: d.average_travel_time
                                                  + (d.controller == "fixed_time") * 2.5)
    moved.to_csv(grid / "results.csv", index=False)
    later = {"file": "retrained_jinan_2_fixed_time.csv", "equal": True, "logs": ["jinan_2 fixed_time"]}
    (out / "provenance.json").write_text(json.dumps({"retrained": [later]}))  # a check that ran first
    res = subprocess.run([*check, "--accept-differences"], capture_output=True, text=True, cwd=root)
    assert res.returncode == 0, res.stderr
    entries = json.loads((out / "provenance.json").read_text())["retrained"]
    assert [e["logs"][0] for e in entries] == ["jinan_1 fixed_time", "jinan_2 fixed_time"]  # the paper's order
    assert not entries[0]["equal"] and entries[0]["max_abs_travel_time_difference"] == 2.5
    written = pd.read_csv(out / name)
    assert (written.average_travel_time - written.committed_average_travel_time).round(6).tolist() == [
        0.0] * 4 + [2.5] * 4

    # evaluate_heldout.py on a machine without any of the policy files: the kept rows, in the paper's order, the
    # differing retrained log marked (here only fixed_time's rows differ, but the entry names both logs it retrained)
    entries[0]["logs"] = ["jinan_1 fixed_time"]
    prov = json.loads((out / "provenance.json").read_text())
    (out / "provenance.json").write_text(json.dumps(dict(prov, retrained=entries)))
    pd.DataFrame([{"scenario": "jinan_1", "controller": c, "augmentation": a, "seed": k, "policy": "/gone/p.pt",
                   "eval_seeds": "200;201;202", "average_travel_time": 220.0 + k + (a == "goda"),
                   "table_average_travel_time": 220.0 + k} for c in ("advanced_max_pressure", "fixed_time")
                  for a in ("goda", "goda_paper") for k in (0, 1)]).to_csv(out / "heldout.csv", index=False)
    res = subprocess.run([sys.executable, str(here / "evaluate_heldout.py"), "--results", str(grid / "results.csv"),
                          "--keep",
                          "--out", str(out), "--evals", str(tmp_path / "evals")], capture_output=True, text=True,
                         cwd=root)
    assert res.returncode == 0, res.stderr
    table = (out / "heldout.md").read_text()
    assert table.index("| jinan_1 | fixed_time ‡ |") < table.index("| jinan_1 | advanced_max_pressure |")
    assert "‡ policies trained again" in table and name in table and "+1.0 [" in table
    assert "held out: GODA-paper ahead in 2 of 2 logs (sign test p 0.500), GODA − GODA-paper +1.0 [+1.0, +1.0]" in table
    assert json.loads((out / "provenance.json").read_text())["retrained"] == entries
