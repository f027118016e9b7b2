"""Shared command-line plumbing: one-line errors with exit code 2, scenario/env options, output folders."""

from __future__ import annotations

import argparse
import contextvars
import functools
import glob
import hashlib
import os
import re
import shutil
import signal
import socket
import sys
import tempfile
import threading
import types
from collections.abc import Callable
from contextlib import contextmanager
from pathlib import Path

from tsc_goda.errors import StageFailed, UsageError, unknown

_RAISE_PARSE_ERRORS = contextvars.ContextVar("raise_parse_errors", default=False)


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2, as for every other bad value
        if _RAISE_PARSE_ERRORS.get():
            raise UsageError(message)
        print(f"{self.prog}: error: {message}", file=sys.stderr)
        raise SystemExit(2)


@contextmanager
def parse_errors_raise():
    """Inside: a stage's parser raises its error as a UsageError instead of printing and exiting (the grid checks
    every stage's command line before it runs any)."""
    token = _RAISE_PARSE_ERRORS.set(True)
    try:
        yield
    finally:
        _RAISE_PARSE_ERRORS.reset(token)


def require_positive(args: argparse.Namespace, *names: str) -> None:
    """Refuse any of the options `names` (attribute names) that is set and below 1; None (unset: the stage's
    profile decides) passes. The message names the flag as the user typed it."""
    for name in names:
        value = getattr(args, name)
        if value is not None and not value > 0:
            raise UsageError(f"--{name.replace('_', '-')} must be positive; got {value}")


def resolve_device(name: str) -> str:
    """`--device auto|cpu|cuda` of the torch stages: auto is CUDA where a GPU is visible, else the CPU."""
    import torch

    if name == "auto":
        return "cuda" if torch.cuda.is_available() else "cpu"
    if name == "cuda" and not torch.cuda.is_available():
        raise UsageError("--device cuda: no CUDA device is available (use --device cpu or auto)")
    return name


def parser(prog: str, description: str) -> argparse.ArgumentParser:
    return _Parser(prog=prog, description=description, formatter_class=argparse.ArgumentDefaultsHelpFormatter)


# What an interrupted stage leaves, said on Ctrl-C or SIGTERM (each stage's main passes the one that is true of it)
NOTHING_WRITTEN = "nothing was written"
RESUME_CHECKPOINT = ("the last checkpoint, once one was reached, is kept in --out: the same command with --resume "
                     "continues from it")
RESUME_CACHE = "finished tasks are kept in the cache: the same command with the same --out continues from them"
PARTIAL_FILES = "files written before the interrupt are kept; run the same command again for a complete set"


class Terminated(KeyboardInterrupt):
    """SIGTERM (`kill`, `timeout`, a batch system's stop) raised in the main thread, so that a stage cleans up as on
    Ctrl-C (its staging folder, SUMO's output folder; a checkpoint stays) instead of dying mid-write."""


_SIGTERM_SEEN = threading.Event()  # a library that turns Terminated into a plain KeyboardInterrupt (Ray) loses the type


_RETRY_S = 0.05  # how soon a SIGTERM deferred out of an import is raised (if the import has finished by then)


def _inside_import(frame) -> bool:
    while frame is not None:
        if frame.f_code.co_filename.startswith("<frozen importlib._bootstrap"):
            return True
        frame = frame.f_back
    return False


def _raise_terminated(signum, frame):
    """Raise Terminated, but not inside an import: there the exception may cross an extension's initialisation that
    cannot carry it (torch's pybind11 then aborts the whole process, code 134, with no cleanup); it is raised
    `_RETRY_S` later instead, as SIGALRM, once the import has finished."""
    global _PENDING
    _SIGTERM_SEEN.set()
    if _inside_import(frame):
        _PENDING = True
        signal.signal(signal.SIGALRM, _raise_terminated)  # terminate_as_interrupt puts the one before back
        signal.setitimer(signal.ITIMER_REAL, _RETRY_S)
        return
    _PENDING = False
    raise Terminated()


_PENDING = False  # a SIGTERM deferred out of an import and not raised yet


@contextmanager
def terminate_as_interrupt():
    """Inside: SIGTERM raises Terminated (main thread only; a SIGTERM handler someone else set is kept)."""
    global _PENDING
    if threading.current_thread() is not threading.main_thread() or \
            signal.getsignal(signal.SIGTERM) not in (signal.SIG_DFL, _raise_terminated):
        yield
        return
    before = signal.signal(signal.SIGTERM, _raise_terminated)
    alarm = signal.getsignal(signal.SIGALRM)  # a SIGTERM deferred out of an import comes back as SIGALRM
    try:
        yield
    finally:
        if signal.getsignal(signal.SIGALRM) is _raise_terminated:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, alarm)
        signal.signal(signal.SIGTERM, before)
        if _PENDING:  # deferred out of an import, and the stage ended before it came back: it still ends as SIGTERM
            _PENDING = False
            raise Terminated()


def run_main(main: Callable[[list[str] | None], int | None], argv: list[str] | None = None,
             interrupted: str = PARTIAL_FILES) -> int:
    """Run a stage's main: a UsageError becomes one line on stderr and exit code 2, a StageFailed its message and
    exit code 1; Ctrl-C exits 130 and SIGTERM 143, each with one line that says what the interrupt left
    (`interrupted`: what is true of this stage)."""
    try:
        with terminate_as_interrupt():
            return int(main(argv) or 0)
    except UsageError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except StageFailed as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt as exc:
        if isinstance(exc, Terminated) or _SIGTERM_SEEN.is_set():
            print(f"terminated: {interrupted}", file=sys.stderr)
            return 128 + signal.SIGTERM
        print(f"interrupted: {interrupted}", file=sys.stderr)
        return 130
    except BrokenPipeError:  # output piped into `head` and the like
        sys.stderr.close()
        return 0


class _StageModule(types.ModuleType):
    """A stage's module that is also its API function: `tsc_goda.collect(...)` calls `tsc_goda.api.collect(...)`,
    whether `tsc_goda.collect` was reached as the package's attribute or imported as the module it is."""

    def __call__(self, *args, **kwargs):
        from tsc_goda import api

        return getattr(api, self.__name__.rsplit(".", 1)[-1])(*args, **kwargs)


def callable_stage(module_name: str) -> None:
    """Make the stage module `module_name` callable as its `tsc_goda.api` function (not when run as __main__)."""
    if module_name.startswith("tsc_goda."):  # not as __main__ (python -m) or __mp_main__ (a spawned worker)
        sys.modules[module_name].__class__ = _StageModule


def add_scenario_args(p: argparse.ArgumentParser, env: bool = True) -> None:
    g = p.add_argument_group("scenario (one of --scenario, --scenario-dir, --sumocfg, --net/--routes)")
    g.add_argument("--scenario", default=None, help="embedded scenario name (default jinan_1); see "
                   "`python -m tsc_goda.scenarios list`")
    g.add_argument("--scenario-dir", default=None, help="a folder with one .net.xml and one .rou.xml")
    g.add_argument("--sumocfg", default=None, help="your own SUMO configuration (.sumocfg): its net, route and "
                   "additional files and its <begin>/<end>")
    g.add_argument("--net", default=None, help="your own SUMO network (.net.xml), with --routes")
    g.add_argument("--routes", default=None, help="your own SUMO route file(s) (.rou.xml, comma-separated), with --net")
    g.add_argument("--begin", type=int, default=None, help="simulation second the episodes start at (default: the "
                   ".sumocfg's <begin>, else for your own network the first departure rounded down to the minute, "
                   "else 0); --num-seconds counts from it")
    if not env:
        return
    e = p.add_argument_group("environment")
    e.add_argument("--observation", default="amp", help="observation: amp, datalight, queue")
    e.add_argument("--reward", default="pressure", help="reward: pressure, queue")
    e.add_argument("--delta-time", type=int, default=15, help="seconds per decision step")
    e.add_argument("--yellow-time", type=int, default=5, help="yellow seconds inserted on a phase change")
    e.add_argument("--num-seconds", type=int, default=None, help="episode length (default: the scenario's)")
    e.add_argument("--phases", type=_phase_source, default=None, choices=(4, 8, "program"),
                   help="the actions: a movement phase set of 4 or 8 phases, or each TLS's own program's green "
                        "phases (default: program on your own network, 8 on the embedded ones)")
    e.add_argument("--tls", default=None, help="comma-separated TLS ids to control (default: all)")
    e.add_argument("--depart-offset", type=float, default=10.0,
                   help="seeded random departure delay in [0, X] s per vehicle (0 = replay the route file exactly)")
    e.add_argument("--partial-tls", default="reject", choices=("reject", "subset"),
                   help="a TLS lacking movements of the phase set (3-leg junction): reject it, or control it with "
                        "the phases that exist")
    e.add_argument("--backend", default="libsumo", choices=("libsumo", "traci"), help="SUMO binding")
    e.add_argument("--gui", action="store_true", help="watch in sumo-gui (uses the TraCI backend)")


def _phase_source(text: str) -> int | str:
    return int(text) if text.isdigit() else text


def env_kwargs(args: argparse.Namespace) -> dict:
    """Plain (JSON-able) keyword arguments for `tsc_goda.env.parallel_env`, validated early: the scenario is resolved
    here, once (its files, the second its episodes start at, that vehicles depart in the window and drive on edges
    the network has), so that a bad input is one line before any simulation or worker starts."""
    from tsc_goda import scenarios
    from tsc_goda.env.observations import OBSERVATIONS, REWARDS
    from tsc_goda.scenarios import scenario_names

    if args.observation not in OBSERVATIONS:
        raise unknown("observation", args.observation, OBSERVATIONS)
    if args.reward not in REWARDS:
        raise unknown("reward", args.reward, REWARDS)
    if args.scenario and args.scenario not in scenario_names():
        raise unknown("scenario", args.scenario, scenario_names())
    sumocfg, begin = getattr(args, "sumocfg", None), getattr(args, "begin", None)
    sc = scenarios.resolve(args.scenario, args.net, args.routes, args.scenario_dir, sumocfg, begin)
    if sc.own_network:
        scenarios.check_route_edges(sc.net_file, sc.route_files)
        end = sc.end if sc.end is not None and sc.end > sc.begin else None
        sc.check_horizon(args.num_seconds or (end - sc.begin if end else 3600))
        if begin is None and sc.departures is not None:
            print(f"starting at {sc.begin} s ({scenarios.clock(sc.begin)}), the route files' first departure "
                  "rounded down to the minute (--begin to change it)", flush=True)
    kw = dict(scenario=args.scenario, net_file=args.net, route_file=args.routes, scenario_dir=args.scenario_dir,
              sumocfg=str(Path(sumocfg).resolve()) if sumocfg else None, begin=sc.begin if sc.own_network else begin,
              observation=args.observation, reward=args.reward, delta_time=args.delta_time,
              yellow_time=args.yellow_time, num_seconds=args.num_seconds, phases=args.phases,
              backend=args.backend, gui=args.gui, depart_offset=args.depart_offset, partial_tls=args.partial_tls,
              tls_ids=args.tls.split(",") if args.tls else None)
    if not (kw["scenario"] or kw["net_file"] or kw["route_file"] or kw["scenario_dir"] or kw["sumocfg"]):
        kw["scenario"] = "jinan_1"
    return kw


def check_out_dir(out: str | Path, overwrite: bool) -> Path:
    """Refuse an existing output folder without --overwrite, and a parent we cannot write into."""
    out = Path(out)
    if out.exists() and not overwrite and (not out.is_dir() or any(out.iterdir())):
        raise UsageError(f"output '{out}' already exists; pass --overwrite to replace it")
    parent = out.resolve().parent
    try:
        parent.mkdir(parents=True, exist_ok=True)
        probe = tempfile.NamedTemporaryFile(dir=parent, prefix=".tsc_goda_probe_")
        probe.close()
    except OSError as exc:
        raise UsageError(f"output '{out}' is not writable: {exc.strerror or exc}") from exc
    return out


def resumable_out_dir(out: str | Path, resume: bool, overwrite: bool) -> Path:
    """An output folder that holds `checkpoint.pt` while a stage trains: `--resume` needs the checkpoint, a fresh
    run needs an empty folder or --overwrite. Created here."""
    out = Path(out)
    if resume:
        if not (out / "checkpoint.pt").exists():
            raise UsageError(f"--resume: no checkpoint at {out / 'checkpoint.pt'}")
    else:
        check_out_dir(out, overwrite)
    out.mkdir(parents=True, exist_ok=True)
    return out


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # another user's process
        return True
    return True


@functools.cache
def _machine_tag() -> str:
    """8 hex digits naming this machine (its host name) and PID namespace (its container): a process id means
    something only there, so a sweep judges no folder of another machine (an output folder on a shared filesystem)
    or another container (a shared /tmp), where the same number is someone else's live process."""
    try:
        namespace = os.readlink("/proc/self/ns/pid")
    except OSError:  # no /proc (macOS): the host name alone
        namespace = ""
    return hashlib.sha1(f"{socket.gethostname()}\0{namespace}".encode()).hexdigest()[:8]


def owned_prefix(prefix: str, pid: int | None = None) -> str:
    """`PREFIX-PID-TAG-`: the start of a temporary folder's name that says which process (default this one) on which
    machine and container owns it, so that `remove_dead_folders` can tell when its owner is gone."""
    return f"{prefix}-{os.getpid() if pid is None else pid}-{_machine_tag()}-"


def remove_dead_folders(parent: Path, prefix: str) -> list[Path]:
    """Remove the folders `parent/PREFIX-PID-TAG-*` (`owned_prefix`) of this machine and container whose process no
    longer runs: one killed outright (SIGKILL, out of memory, a power cut) had no chance to remove its own. Folders
    of other machines or containers are left alone: their process ids cannot be checked from here. Returns those
    removed."""
    pattern = re.compile(rf"{re.escape(prefix)}-(\d+)-([0-9a-f]{{8}})-")
    stale = [p for p in Path(parent).glob(f"{glob.escape(prefix)}-*")
             if (m := pattern.match(p.name)) and m.group(2) == _machine_tag()
             and int(m.group(1)) != os.getpid() and not _alive(int(m.group(1)))]
    for p in stale:
        shutil.rmtree(p, ignore_errors=True)
    return stale


def owned_folder(parent: Path, prefix: str) -> Path:
    """A new folder `parent/PREFIX-PID-TAG-*` of this process's; those that processes no longer running left under the
    same prefix (killed outright) are removed first."""
    remove_dead_folders(parent, prefix)
    return Path(tempfile.mkdtemp(prefix=owned_prefix(prefix), dir=parent))


@contextmanager
def staged_output(out: Path, overwrite: bool):
    """Yield a temporary folder beside `out` (named with this process's id); on success it replaces `out` in one
    rename, else it is removed. Staging folders of `out` left by killed processes are removed first."""
    out = Path(out).resolve()
    stage = owned_folder(out.parent, f".{out.name}.partial")
    try:
        yield stage
        if out.exists():
            if not overwrite and any(out.iterdir()):
                raise UsageError(f"output '{out}' appeared while running; pass --overwrite to replace it")
            backup = out.with_name(f".{out.name}.old")
            shutil.rmtree(backup, ignore_errors=True)
            out.rename(backup)
            stage.rename(out)
            shutil.rmtree(backup, ignore_errors=True)
        else:
            stage.rename(out)
    finally:
        if stage.exists():
            shutil.rmtree(stage, ignore_errors=True)


def progress(total: int | float, desc: str, quiet: bool = False, unit: str = "it"):
    from tqdm.auto import tqdm

    return tqdm(total=total, desc=desc, unit=unit, disable=quiet or not sys.stderr.isatty(), dynamic_ncols=True)


# --- default run folders ----------------------------------------------------------------------------------------
def runs_root() -> Path:
    """Where stages put their output when no --out is given: `$TSC_GODA_RUNS`, else `./runs`."""
    import os

    return Path(os.environ.get("TSC_GODA_RUNS", "runs"))


def _slug(text: str) -> str:
    return "".join(c if c.isalnum() or c in "-_.+" else "-" for c in str(text)).strip("-") or "run"


def default_run_dir(stage: str, *parts) -> Path:
    """`runs/<stage>/<part>__<part>...`; if that folder exists (and is not empty) the next free `-2`, `-3`, ...
    is used instead, so a default folder is never overwritten. Printed by the caller at the start and the end."""
    base = runs_root() / stage / "__".join(_slug(p) for p in parts)
    out, k = base, 1
    while out.exists() and (not out.is_dir() or any(out.iterdir())):
        k += 1
        out = base.with_name(f"{base.name}-{k}")
    return out


def latest_run_file(stage: str, filename: str, what: str, hint: str | None) -> Path | None:
    """The most recently written `runs/<stage>/*/filename`; if there is none, a UsageError saying how to make one
    (or None when `hint` is None: the caller has a fallback)."""
    root = runs_root() / stage
    found = sorted(root.glob(f"*/{filename}"), key=lambda p: p.stat().st_mtime) if root.is_dir() else []
    if not found:
        if hint is None:
            return None
        raise UsageError(f"no {what} given and none found under {root}/: {hint}")
    return found[-1]


def scenario_label(args: argparse.Namespace) -> str:
    if getattr(args, "sumocfg", None):
        return Path(args.sumocfg).name.split(".")[0]
    if getattr(args, "scenario_dir", None):
        return Path(args.scenario_dir).name
    if getattr(args, "net", None):
        return Path(args.net).name.split(".")[0]
    return getattr(args, "scenario", None) or "jinan_1"
