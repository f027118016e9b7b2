import json
from pathlib import Path

import numpy as np
import pytest

from tests.conftest import interrupt_when, run_cli
from tsc_goda import _sumo, data


def test_collected_log_follows_the_schema(single_log):
    d, meta = data.load(single_log / "dataset.npz")
    n_steps = 360 // 15
    assert meta["counts"]["episodes"] == 4 and len(d["actions"]) == 4 * n_steps
    assert set(np.unique(d["timesteps"])) == set(range(n_steps))
    assert d["truncations"].sum() == 4 and not d["terminations"].any()
    assert (d["truncations"] == (d["timesteps"] == n_steps - 1)).all()
    # next observation of step t is the observation of step t+1 within an episode
    for e in range(4):
        m = d["episode_ids"] == e
        np.testing.assert_array_equal(d["next_observations"][m][:-1], d["observations"][m][1:])
    rtg0 = d["returns_to_go"][d["timesteps"] == 0]
    np.testing.assert_allclose(rtg0, [d["rewards"][d["episode_ids"] == e].sum() for e in range(4)], rtol=1e-4)
    for key in ("schema_version", "package_version", "scenario", "sumo_version", "backend", "controller",
                "episode_seeds", "delta_time", "yellow_time", "num_seconds", "phases", "observation_features",
                "observation_spec", "action_phases", "reward", "counts", "behavior_travel_time"):
        assert key in meta, key
    assert meta["episode_seeds"] == [3, 4, 5, 6]
    assert meta["backend"] == "libsumo" and meta["sumo_version"] == _sumo.sumo_version("libsumo")  # not the tools'
    assert meta["controller"] == {"controller": "fixed_time", "epsilon": 0.2, "params": {}}
    assert len(meta["observation_features"]) == d["observations"].shape[1]
    assert len(meta["behavior_travel_time"]["episodes"]) == 4
    assert not any("series" in e for e in meta["behavior_travel_time"]["episodes"])  # the evaluations' pictures only
    # epsilon exploration puts more than the 4 cyclic phases into the log
    assert len(np.unique(d["actions"])) > 4


def test_parallel_workers_give_the_same_log(tmp_path, single_log):
    out = tmp_path / "w2"
    run_cli("tsc_goda.collect", "--scenario", "single_intersection", "--controller", "fixed_time", "--epsilon",
            "0.2", "--samples", "96", "--seed", "3", "--workers", "2", "--out", out, "--quiet", check=True)
    a, _ = data.load(single_log)
    b, _ = data.load(out)
    for k in data.SCHEMA:
        np.testing.assert_array_equal(a[k], b[k])


def test_collecting_without_trip_outputs_gives_the_same_log_and_counts(tmp_path, single_log):
    """--no-travel-time: SUMO writes no vehroute / tripinfo / statistics, the transitions are the same, and the
    per-episode counts read each second equal those SUMO's own files give."""
    out = tmp_path / "plain"
    res = run_cli("tsc_goda.collect", "--scenario", "single_intersection", "--controller", "fixed_time", "--epsilon",
                  "0.2", "--samples", "96", "--seed", "3", "--no-travel-time", "--out", out, "--quiet", check=True)
    assert "vehicles arrived (no travel time" in res.stdout
    a, meta_a = data.load(single_log)
    b, meta_b = data.load(out)
    for k in data.SCHEMA:
        np.testing.assert_array_equal(a[k], b[k])
    assert meta_b["behavior_travel_time"]["average_travel_time"] is None
    counts = ("inserted", "arrived", "throughput", "teleports")
    with_files = [{k: e[k] for k in counts} for e in meta_a["behavior_travel_time"]["episodes"]]
    without = [{k: e[k] for k in counts} for e in meta_b["behavior_travel_time"]["episodes"]]
    assert without == with_files and all(e["arrived"] > 0 for e in without)
    assert "average_travel_time" not in meta_b["behavior_travel_time"]["episodes"][0]
    from tsc_goda.env import parallel_env

    env = parallel_env("single_intersection", travel_time_outputs=False)
    env.reset(seed=0)
    env.step(dict.fromkeys(env.agents, 0))
    assert env._outdir.is_dir() and not list(env._outdir.iterdir())  # SUMO opened no output file
    env.close()


def test_ctrl_c_leaves_no_half_written_dataset(tmp_path):
    """Interrupt once at least one finished episode sits in the staging folder: nothing of it may remain."""
    out = tmp_path / "interrupted"
    rc, err = interrupt_when("tsc_goda.collect", "--scenario", "single_intersection", "--samples", "100000", "--out",
                             out, "--quiet", what="an episode in the staging folder",
                             ready=lambda: list(tmp_path.glob(".interrupted.partial-*/episodes/episode_*.npz")))
    assert rc == 130 and "interrupted: nothing was written" in err, err
    assert not out.exists()
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("sig,group,said", [("SIGTERM", True, "terminated"), ("SIGINT", True, "interrupted"),
                                             ("SIGTERM", False, "terminated")])
def test_a_stopped_collection_with_workers_stops_at_once_leaving_no_files(tmp_path, sig, group, said):
    """Stopped while two worker processes each run a SUMO episode and a finished one sits in the staging folder:
    by `kill -- -PGID` (how `timeout` and batch systems stop a job), by a terminal's Ctrl-C (SIGINT to the group),
    or by `kill PID` of the stage alone. It stops at once (the episodes still to run would take minutes), says what
    it left, exits 143 / 130, and neither the staging folder nor any SUMO output folder (in the temp directory the
    job was given) remains."""
    import signal

    out, tmp = tmp_path / "killed", tmp_path / "tmp"
    tmp.mkdir()
    signum = getattr(signal, sig)
    rc, err = interrupt_when("tsc_goda.collect", "--scenario", "single_intersection", "--samples", "100000",
                             "--workers", "2", "--out", out, "--quiet", sig=signum, group=group,
                             env={"TMPDIR": str(tmp)}, what="an episode staged while both workers run SUMO",
                             ready=lambda: list(tmp_path.glob(".killed.partial-*/episodes/episode_*.npz"))
                             and len(list(tmp.glob("*/tsc_goda_sumo-*"))) >= 2, timeout=30)
    assert rc == (143 if sig == "SIGTERM" else 130) and f"{said}: nothing was written" in err, err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["tmp"]
    assert list(tmp.iterdir()) == []


def test_a_worker_killed_outright_fails_the_collection_and_leaves_no_files(tmp_path):
    """A worker killed with SIGKILL in mid-episode (the out-of-memory killer) cannot remove its SUMO output folder
    itself: the stage fails, says why, and its workers' scratch folder goes with everything in it."""
    import signal

    def a_worker(pid: int) -> int:
        children = Path(f"/proc/{pid}/task/{pid}/children").read_text().split()
        workers = [int(c) for c in children if b"spawn_main" in Path(f"/proc/{c}/cmdline").read_bytes()]
        assert len(workers) == 2, children
        return workers[0]

    out, tmp = tmp_path / "failed", tmp_path / "tmp"
    tmp.mkdir()
    rc, err = interrupt_when("tsc_goda.collect", "--scenario", "single_intersection", "--samples", "100000",
                             "--workers", "2", "--out", out, "--quiet", sig=signal.SIGKILL, target=a_worker,
                             env={"TMPDIR": str(tmp)}, what="two workers running SUMO at once",
                             ready=lambda: len(list(tmp.glob("*/tsc_goda_sumo-*"))) >= 2)
    assert rc == 1 and "terminated abruptly" in err, err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["tmp"]
    assert list(tmp.iterdir()) == []


def test_what_a_stage_killed_outright_leaves_is_removed_by_the_next_run(tmp_path):
    """A one-process collection SIGKILLed in mid-episode runs no cleanup: its staging folder and SUMO's output
    folder stay. The next collection into the same place removes both (they are named with a process id that no
    longer runs) and leaves only its own log."""
    import signal

    out, tmp = tmp_path / "log", tmp_path / "tmp"
    tmp.mkdir()
    rc, _ = interrupt_when("tsc_goda.collect", "--scenario", "single_intersection", "--samples", "100000",
                           "--workers", "1", "--out", out, "--quiet", sig=signal.SIGKILL,
                           env={"TMPDIR": str(tmp)}, what="SUMO running in the stage's own process",
                           ready=lambda: list(tmp.glob("tsc_goda_sumo-*/")))
    assert rc == -signal.SIGKILL
    assert len(list(tmp.glob("tsc_goda_sumo-*"))) == 1 and len(list(tmp_path.glob(".log.partial-*"))) == 1
    run_cli("tsc_goda.collect", "--scenario", "single_intersection", "--samples", "48", "--out", out, "--quiet",
            env={"TMPDIR": str(tmp)}, check=True)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["log", "tmp"]
    assert list(tmp.iterdir()) == []


def test_dry_run_prints_the_resolved_config():
    res = run_cli("tsc_goda.collect", "--scenario", "jinan_2", "--out", "x", "--dry-run", check=True)
    cfg = json.loads(res.stdout)
    assert cfg["env"]["scenario"] == "jinan_2" and cfg["samples"] == 24000


def test_reward_is_the_declared_function_of_the_next_observation(single_log):
    """amp + pressure: r = -|sum of efficient pressures in s'|, exactly, on a real SUMO log."""
    from tsc_goda.env.observations import reward_from_next

    d, meta = data.load(single_log / "dataset.npz")
    spec = meta["reward_spec"]
    assert spec["form"] == "neg_abs_sum" and len(spec["features"]) == 12
    r_hat = reward_from_next(d["next_observations"], spec, meta["observation_features"])
    np.testing.assert_allclose(r_hat, d["rewards"], atol=1e-4)
    assert d["rewards"].min() < 0


def test_one_collection_records_every_view_as_separate_runs_would(tmp_path):
    """`--also-observations`: the datalight view written beside an amp log is, array for array and in its metadata,
    the log a separate datalight collection with the same seeds gives."""
    common = ["--scenario", "single_intersection", "--controller", "fixed_time", "--epsilon", "0.2", "--samples",
              "48", "--seed", "3", "--quiet"]
    run_cli("tsc_goda.collect", *common, "--also-observations", "datalight,amp", "--out", tmp_path / "one",
            check=True)
    run_cli("tsc_goda.collect", *common, "--observation", "datalight", "--out", tmp_path / "dl", check=True)
    run_cli("tsc_goda.collect", *common, "--out", tmp_path / "amp", check=True)
    one = tmp_path / "one"
    for got, want in ((one / "views" / "datalight", tmp_path / "dl"), (one, tmp_path / "amp")):
        a, ma = data.load(got)
        b, mb = data.load(want)
        for k in data.SCHEMA:
            assert np.array_equal(a[k], b[k]), (got, k)
        for k in ("observation", "observation_features", "observation_spec", "reward_spec"):
            assert ma[k] == mb[k], (got, k)
    assert sorted(p.name for p in (tmp_path / "one" / "views").iterdir()) == ["datalight"]
    res = run_cli("tsc_goda.collect", *common, "--also-observations", "pixels", "--out", tmp_path / "bad")
    assert res.returncode == 2 and "unknown observation 'pixels'" in res.stderr
