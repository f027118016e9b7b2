"""Scenario registry: names -> folders of SUMO files.

Lookup order for a named scenario: `$TSC_GODA_SCENARIOS/NAME`, the repository's `scenarios/NAME` (source checkout
or editable install), then a per-user cache that is filled by the generator on first use (so that a plain
`pip install .` works anywhere: the generator is deterministic given its seed).
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from pathlib import Path

from tsc_goda.errors import UsageError, unknown

REPO_SCENARIOS = Path(__file__).resolve().parents[2] / "scenarios"


def scenario_names() -> list[str]:
    from tsc_goda.scenarios.generator import SPECS

    return list(SPECS)


@dataclass
class Scenario:
    name: str
    net_file: Path
    route_file: Path
    num_seconds: int | None
    folder: Path | None = None
    sha256: dict | None = None

    def describe(self) -> dict:
        from tsc_goda.scenarios.generator import sha256

        return {"name": self.name, "net_file": str(self.net_file), "route_file": str(self.route_file),
                "net_sha256": sha256(self.net_file), "routes_sha256": sha256(self.route_file)}


def _cache_root() -> Path:
    return Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "tsc_goda" / "scenarios"


def scenario_folder(name: str) -> Path:
    if name not in scenario_names():
        raise unknown("scenario", name, scenario_names())
    roots = [Path(p) for p in [os.environ.get("TSC_GODA_SCENARIOS")] if p] + [REPO_SCENARIOS, _cache_root()]
    for root in roots:
        if (root / name / "scenario.json").exists():
            return root / name
    from tsc_goda.scenarios.generator import build_scenario

    return build_scenario(name, _cache_root())


def from_folder(folder: str | Path) -> Scenario:
    """A scenario folder: `*.net.xml` + `*.rou.xml` (+ optional scenario.json with num_seconds)."""
    folder = Path(folder)
    if not folder.is_dir():
        raise UsageError(f"scenario folder '{folder}' does not exist")
    nets, routes = sorted(folder.glob("*.net.xml")), sorted(folder.glob("*.rou.xml"))
    if len(nets) != 1 or len(routes) != 1:
        raise UsageError(f"scenario folder '{folder}' must hold exactly one .net.xml and one .rou.xml "
                         f"(found {len(nets)} and {len(routes)})")
    meta_file = folder / "scenario.json"
    meta = json.loads(meta_file.read_text()) if meta_file.exists() else {}
    return Scenario(meta.get("name", folder.name), nets[0], routes[0], meta.get("num_seconds"), folder)


def resolve(scenario: str | None = None, net_file: str | None = None, route_file: str | None = None,
            scenario_dir: str | None = None) -> Scenario:
    """One of: a scenario name, a scenario folder, or a user's own `net_file` + `route_file`."""
    if net_file or route_file:
        if not (net_file and route_file):
            raise UsageError("--net and --routes must be given together")
        for label, f in (("network", net_file), ("route", route_file)):
            if not Path(f).is_file():
                raise UsageError(f"{label} file '{f}' does not exist")
        return Scenario(Path(net_file).name.split(".")[0], Path(net_file), Path(route_file), None)
    if scenario_dir:
        return from_folder(scenario_dir)
    return from_folder(scenario_folder(scenario or "jinan_1"))
