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


def run_cli(module: str, *args: str, timeout: float = 600, check: bool = False) -> subprocess.CompletedProcess:
    """Run `python -m module args` in a fresh process (libsumo allows one simulation per process)."""
    res = subprocess.run([sys.executable, "-m", module, *map(str, args)], capture_output=True, text=True,
                         timeout=timeout, cwd=ROOT)
    if check and res.returncode != 0:
        raise AssertionError(f"{module} {args} failed ({res.returncode}):\n{res.stdout}\n{res.stderr}")
    return res


def interrupt_when(module: str, *args: str, ready, what: str) -> tuple[int, str]:
    """Run `python -m module args`, send it SIGINT (a terminal's Ctrl-C) once `ready()` is true, and return its exit
    code and stderr. `what` names the awaited state in the failure message."""
    import signal
    import time

    # a suite started in the background of a non-interactive shell inherits SIGINT ignored (POSIX), and Python keeps
    # an ignored SIGINT ignored: give the child the default disposition, as a terminal's Ctrl-C would find it
    proc = subprocess.Popen([sys.executable, "-m", module, *map(str, args)], cwd=ROOT, stderr=subprocess.PIPE,
                            stdout=subprocess.DEVNULL, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.time() + 120
    while not ready():
        assert time.time() < deadline and proc.poll() is None, f"{module}: {what} never happened"
        time.sleep(0.2)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    return proc.returncode, err


@pytest.fixture(scope="session")
def single_log(tmp_path_factory) -> Path:
    """A small fixed-time log (epsilon 0.2) on single_intersection, collected once per test session."""
    out = tmp_path_factory.mktemp("logs") / "single"
    run_cli("tsc_goda.collect", "--scenario", "single_intersection", "--controller", "fixed_time", "--epsilon",
            "0.2", "--samples", "96", "--seed", "3", "--out", out, "--quiet", check=True)
    return out
