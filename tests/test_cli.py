"""The commands as people type them: default run folders, most recent inputs, never an overwrite."""

import json
import os
import subprocess
import sys

from tests.conftest import ROOT


def _run(runs, *args, check=True):
    env = dict(os.environ, TSC_GODA_RUNS=str(runs))
    res = subprocess.run([sys.executable, "-m", *map(str, args)], capture_output=True, text=True, cwd=ROOT, env=env,
                         timeout=600)
    if check and res.returncode != 0:
        raise AssertionError(f"{args} failed:\n{res.stdout}\n{res.stderr}")
    return res


def test_stages_without_out_or_inputs_use_default_run_folders(tmp_path):
    runs = tmp_path / "runs"
    res = _run(runs, "tsc_goda.augment", check=False)
    assert res.returncode == 2 and "no --dataset given and none found" in res.stderr
    first = runs / "collect" / "single_intersection__fixed_time__eps0.2__seed0"
    common = ("tsc_goda.collect", "--controller", "fixed_time", "--scenario", "single_intersection", "--epsilon",
              "0.2", "--samples", "48", "--quiet")
    res = _run(runs, *common)
    assert (first / "dataset.npz").exists() and str(first) in res.stdout.splitlines()[0]
    res = _run(runs, *common)  # the same command again: a new folder, the first one untouched
    second = first.with_name(first.name + "-2")
    assert (second / "dataset.npz").exists() and str(second) in res.stdout
    res = _run(runs, "tsc_goda.augment", "--profile", "test", "--steps", "30", "--samples", "64", "--top-n", "0.5",
               "--no-quality", "--quiet")
    assert f"most recent log: {second / 'dataset.npz'}" in res.stdout
    aug = runs / "augment" / f"{second.name}__goda__seed0"
    assert (aug / "dataset.npz").exists()
    res = _run(runs, "tsc_goda.train", "--algo", "cql", "--steps", "20", "--quiet")
    run = runs / "train" / f"{second.name}__cql__seed0"
    assert f"most recent log: {second / 'dataset.npz'}" in res.stdout and (run / "policy.pt").exists()
    res = _run(runs, "tsc_goda.evaluate", "--scenario", "single_intersection", "--quiet")
    assert f"most recent policy: {run / 'policy.pt'}" in res.stdout
    m = runs / "evaluate" / f"single_intersection__{run.name}__seed0" / "metrics.json"
    assert json.loads(m.read_text())["inserted"] > 0


def test_a_staged_output_removes_the_staging_folders_killed_processes_left(tmp_path):
    """SIGKILL (or a power cut) gives a stage no chance to remove its staging folder: the next stage writing the same
    output removes the folders of processes that no longer run, and keeps those of a running one (a second stage
    writing there now), those of other outputs, and those made on another machine or in another container (a shared
    filesystem or /tmp), whose process ids mean nothing here."""
    from tsc_goda import cli

    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    running = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)"])
    try:
        out = tmp_path / "log"
        stale = tmp_path / (cli.owned_prefix(".log.partial", dead.pid) + "abc")
        (stale / "episodes").mkdir(parents=True)
        (stale / "episodes" / "episode_0000.npz").write_bytes(b"x")
        live = tmp_path / (cli.owned_prefix(".log.partial", running.pid) + "def")
        other = tmp_path / (cli.owned_prefix(".other.partial", dead.pid) + "ghi")
        elsewhere = "00000000" if cli._machine_tag() != "00000000" else "11111111"  # another machine or container
        foreign = tmp_path / f".log.partial-{dead.pid}-{elsewhere}-jkl"
        for p in (live, other, foreign):
            p.mkdir()
        with cli.staged_output(out, overwrite=False) as stage:
            assert stage.name.startswith(cli.owned_prefix(".log.partial"))
            (stage / "dataset.npz").write_bytes(b"y")
        assert (out / "dataset.npz").read_bytes() == b"y"
        assert not stale.exists() and live.is_dir() and other.is_dir() and foreign.is_dir()
    finally:
        running.kill()
        running.wait()


def test_a_worker_pool_keeps_its_scratch_folder_only_while_it_runs_and_sweeps_those_of_killed_stages(tmp_path,
                                                                                                  monkeypatch):
    """Workers' temporary files go into the pool's scratch folder (in the temp directory, named with the stage's
    process id), removed when the pool closes; a pool removes the scratch folders of stages that no longer run (a
    stage killed outright) and keeps those of running ones."""
    import tempfile

    from tsc_goda import cli, rollout

    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    running = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)"])
    try:
        stale = tmp_path / (cli.owned_prefix("tsc_goda_workers", dead.pid) + "abc")
        (stale / "tsc_goda_sumo-1-x").mkdir(parents=True)
        live = tmp_path / (cli.owned_prefix("tsc_goda_workers", running.pid) + "def")
        live.mkdir()
        with rollout.worker_pool(2) as pool:
            assert pool.scratch.parent == tmp_path
            assert pool.scratch.name.startswith(cli.owned_prefix("tsc_goda_workers"))
            assert pool.submit(tempfile.gettempdir).result() == str(pool.scratch)
            assert not stale.exists() and live.is_dir()
        assert sorted(p.name for p in tmp_path.iterdir()) == [live.name]
    finally:
        running.kill()
        running.wait()


def test_a_sigterm_during_an_import_is_raised_once_the_import_has_finished(tmp_path):
    """SIGTERM raised inside an import can cross an extension's initialisation that cannot carry it (torch's pybind11
    then aborts the process, code 134, with no cleanup): a stage defers it until the import is done, then exits 143."""
    import signal

    from tests.conftest import interrupt_when

    started, done = tmp_path / "started", tmp_path / "done"
    (tmp_path / "slow_module.py").write_text(
        "import pathlib, time\n"
        f"pathlib.Path({str(started)!r}).touch()\n"
        "time.sleep(1.5)\n"
        f"pathlib.Path({str(done)!r}).touch()\n")
    script = tmp_path / "stage.py"
    script.write_text(
        f"import sys, time\nsys.path.insert(0, {str(tmp_path)!r})\nfrom tsc_goda import cli\n"
        "def main(argv):\n    import slow_module\n    time.sleep(30)\n"
        "raise SystemExit(cli.run_main(main, interrupted='x'))\n")
    rc, err = interrupt_when(str(script), sig=signal.SIGTERM, what="the import's start", ready=started.exists,
                             timeout=20)
    assert rc == 143 and "terminated: x" in err, (rc, err)
    assert done.exists(), "the signal was raised inside the import"


def test_a_sigterm_deferred_out_of_an_import_still_ends_a_stage_that_returns_at_once(tmp_path):
    """The deferred SIGTERM must not be lost when the stage finishes before it comes back: exit 143."""
    (tmp_path / "self_kill.py").write_text("import os, signal\nos.kill(os.getpid(), signal.SIGTERM)\n")
    script = tmp_path / "stage.py"
    script.write_text(f"import sys\nsys.path.insert(0, {str(tmp_path)!r})\nfrom tsc_goda import cli\n"
                      "def main(argv):\n    import self_kill\n    return 0\n"
                      "raise SystemExit(cli.run_main(main, interrupted='x'))\n")
    res = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=60, cwd=ROOT)
    assert res.returncode == 143 and "terminated: x" in res.stderr, (res.returncode, res.stderr)
