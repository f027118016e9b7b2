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


def sumo_version() -> str:
    try:
        from importlib.metadata import version

        return version("eclipse-sumo")
    except Exception:  # noqa: BLE001 - a SUMO_HOME install has no wheel metadata
        return "unknown"
