"""Locating SUMO at simulation start (never at import) and loading its Python bindings."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

from tsc_goda.errors import UsageError

_INSTALL_HINT = (
    "SUMO was not found: install it with `pip install eclipse-sumo libsumo sumolib` "
    "(or set SUMO_HOME to an existing SUMO installation)"
)


def sumo_home() -> Path:
    """SUMO_HOME from the environment, else the folder of the installed `sumo` package."""
    env = os.environ.get("SUMO_HOME")
    if env and Path(env, "bin").is_dir():
        return Path(env)
    try:
        import sumo  # the eclipse-sumo wheel

        home = Path(sumo.__file__).parent
    except ImportError as exc:
        raise UsageError(_INSTALL_HINT) from exc
    if not (home / "bin").is_dir():
        raise UsageError(_INSTALL_HINT)
    os.environ.setdefault("SUMO_HOME", str(home))
    return home


def sumo_binary(name: str = "sumo") -> str:
    """Absolute path of a SUMO tool (`sumo`, `sumo-gui`, `netconvert`, ...)."""
    exe = sumo_home() / "bin" / name
    if exe.exists():
        return str(exe)
    found = shutil.which(name)
    if found is None:
        raise UsageError(f"SUMO tool '{name}' not found in {sumo_home() / 'bin'}; {_INSTALL_HINT}")
    return found


def load_backend(name: str = "libsumo"):
    """Import the TraCI-compatible module: `libsumo` (fast, in-process) or `traci` (socket; needed for sumo-gui)."""
    sumo_home()
    if name == "libsumo":
        try:
            import libsumo

            return libsumo
        except ImportError:
            name = "traci"
    if name == "traci":
        try:
            import traci

            return traci
        except ImportError as exc:
            raise UsageError(_INSTALL_HINT) from exc
    raise UsageError(f"unknown SUMO backend '{name}'; valid: libsumo, traci")


def sumo_version(backend: str | None = None) -> str:
    """The version of the SUMO that does the work. With backend "libsumo" that is libsumo's own built-in simulator:
    its wheel is released separately from eclipse-sumo's and can lag it (on PyPI on 2026-12-22: libsumo 1.28.0
    beside eclipse-sumo 1.29.0, both admitted by the project's ranges), so a log collected through libsumo records
    libsumo's version, not the tools'. Otherwise (backend "traci", which drives the `sumo` binary, or None for the
    tools: netconvert for the scenario generator and CityFlow import) eclipse-sumo's, or, for a SUMO_HOME install
    without wheel metadata, what `sumo --version` prints."""
    if backend == "libsumo":
        try:
            import libsumo

            return str(libsumo.getVersion()[1]).removeprefix("SUMO").strip() or "unknown"
        except Exception:  # noqa: BLE001 - recorded as unknown rather than stopping a collection
            return "unknown"
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("eclipse-sumo")
    except PackageNotFoundError:
        pass
    import subprocess

    try:
        out = subprocess.run([sumo_binary("sumo"), "--version"], capture_output=True, text=True, timeout=30).stdout
    except Exception:  # noqa: BLE001 - no SUMO found, or it did not answer
        return "unknown"
    first = out.splitlines()[0].split() if out.strip() else []  # "Eclipse SUMO sumo 1.29.0"
    return first[-1] if first else "unknown"
