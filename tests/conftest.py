import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
os.environ.setdefault("TSC_GODA_SCENARIOS", str(ROOT / "scenarios"))


def write_csv(path: Path, rows, header=None) -> Path:
    """A CSV from dict rows (header: their keys) or from tuples under `header`."""
    import csv

    with open(path, "w", newline="") as f:
        if header is None:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
        else:
            w = csv.writer(f)
            w.writerow(header)
        w.writerows(rows)
    return path


def run_cli(module: str, *args: str, timeout: float = 600, check: bool = False,
            env: dict | None = None) -> subprocess.CompletedProcess:
    """Run `python -m module args` in a fresh process (libsumo allows one simulation per process); `env`: extra
    environment variables."""
    res = subprocess.run([sys.executable, "-m", module, *map(str, args)], capture_output=True, text=True,
                         timeout=timeout, cwd=ROOT, env=dict(os.environ, **env) if env else None)
    if check and res.returncode != 0:
        raise AssertionError(f"{module} {args} failed ({res.returncode}):\n{res.stdout}\n{res.stderr}")
    return res


def interrupt_when(module: str, *args: str, ready, what: str, sig: int | None = None, group: bool = False,
                   env: dict | None = None, timeout: float = 60, target=None) -> tuple[int, str]:
    """Run `python -m module args` (`python module args` for a .py file), send it `sig` (default SIGINT, a
    terminal's Ctrl-C) once `ready()` is true, and return its exit code and stderr. `what` names the awaited state
    in the failure message; `group`: the signal goes to the process and every process it started (`kill -- -PGID`,
    as `timeout` and batch systems stop a job); `env`: extra environment variables; `timeout`: seconds it may take
    to exit after the signal; `target`: a function of the stage's pid giving the pid to signal instead (one of its
    workers)."""
    import signal
    import time

    sig = signal.SIGINT if sig is None else sig
    # a suite started in the background of a non-interactive shell inherits SIGINT ignored (POSIX), and Python keeps
    # an ignored SIGINT ignored: give the child the default disposition, as a terminal's Ctrl-C would find it
    cmd = [sys.executable, module] if module.endswith(".py") else [sys.executable, "-m", module]
    proc = subprocess.Popen([*cmd, *map(str, args)], cwd=ROOT, stderr=subprocess.PIPE,
                            stdout=subprocess.DEVNULL, text=True, start_new_session=True,
                            env=dict(os.environ, **(env or {})),
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    try:
        deadline = time.time() + 120
        while not ready():
            assert time.time() < deadline and proc.poll() is None, f"{module}: {what} never happened"
            time.sleep(0.2)
        if target is not None:
            os.kill(target(proc.pid), sig)
        elif group:
            os.killpg(proc.pid, sig)
        else:
            proc.send_signal(sig)
        _, err = proc.communicate(timeout=timeout)
    finally:  # its own session: a failed wait leaves no process of it running
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        proc.wait()
    return proc.returncode, err


@pytest.fixture(scope="session")
def single_log(tmp_path_factory) -> Path:
    """A small fixed-time log (epsilon 0.2) on single_intersection, collected once per test session."""
    out = tmp_path_factory.mktemp("logs") / "single"
    run_cli("tsc_goda.collect", "--scenario", "single_intersection", "--controller", "fixed_time", "--epsilon",
            "0.2", "--samples", "96", "--seed", "3", "--out", out, "--quiet", check=True)
    return out
