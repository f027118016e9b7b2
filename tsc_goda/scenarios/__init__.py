"""Scenario registry: names -> folders of SUMO files.

Lookup order for a named scenario: `$TSC_GODA_SCENARIOS/NAME`, the repository's `scenarios/NAME` (source checkout
or editable install), then a per-user cache that is filled by the generator on first use (so that a plain
`pip install .` works anywhere: the generator is deterministic given its seed).

A user's network comes as a `.sumocfg` (its net, route and additional files and its `<begin>`/`<end>`, paths relative
to the file) or as `--net` + `--routes`; its episodes start at `begin` (given, the configuration's, or the route
files' earliest departure rounded down to the minute) and its TLSs are controlled with their own programs' phases.
"""

from __future__ import annotations

import json
import math
import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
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
    route_files: tuple[Path, ...] = ()
    """every route file (route_file is the first)"""
    additional_files: tuple[Path, ...] = ()
    begin: int = 0
    """simulation second the episodes start at"""
    end: int | None = None
    """the configuration's end (its episode length is end - begin unless one is asked for)"""
    own_network: bool = False
    """a user's network (--sumocfg, --net/--routes): its TLSs' own programs are the default phases"""
    sumocfg: Path | None = None
    departures: dict | None = field(default=None, repr=False)
    """first / last departure and the departure spans of the route files, where they were read"""

    def __post_init__(self):
        if not self.route_files:
            self.route_files = (self.route_file,)

    def describe(self) -> dict:
        from tsc_goda.scenarios.generator import sha256

        out = {"name": self.name, "net_file": str(self.net_file), "route_file": str(self.route_file),
               "net_sha256": sha256(self.net_file), "routes_sha256": sha256(self.route_file)}
        if len(self.route_files) > 1 or self.additional_files or self.sumocfg or self.begin:
            out.update(route_files=[str(f) for f in self.route_files], begin=self.begin,
                       additional_files=[str(f) for f in self.additional_files],
                       sumocfg=str(self.sumocfg) if self.sumocfg else None)
        return out

    def check_horizon(self, num_seconds: int) -> None:
        """Refuse an episode window [begin, begin + num_seconds) in which no vehicle departs."""
        deps = self.departures or route_departures(self.route_files)
        if deps["first"] is None:
            raise UsageError(f"the route files ({', '.join(map(str, self.route_files))}) schedule no vehicle")
        end = self.begin + num_seconds
        if not any(a < end and b >= self.begin for a, b in deps["spans"]):
            raise UsageError(f"no vehicle departs between {clock(self.begin)} and {clock(end)} "
                             f"({self.begin}-{end} s): the route files' departures run from "
                             f"{clock(deps['first'])} to {clock(deps['last'])} ({deps['first']:g}-{deps['last']:g} s); "
                             "set --begin (or the .sumocfg's <begin>) inside that window")


def clock(seconds: float) -> str:
    """Simulation seconds as the time of day, h:mm:ss."""
    s = int(seconds)
    return f"{s // 3600}:{s % 3600 // 60:02d}:{s % 60:02d}"


def sumo_seconds(text: str | None) -> float | None:
    """A SUMO time value in seconds: plain seconds or [[d:]h:]m:s; None for none or a non-time (`triggered`)."""
    if text is None:
        return None
    try:
        parts = [float(x) for x in text.split(":")]
    except ValueError:
        return None
    total = 0.0
    for part, unit in zip(reversed(parts), (1, 60, 3600, 86400), strict=False):
        total += part * unit
    return total


def read_sumocfg(path: str | Path) -> dict:
    """Net, route and additional files (absolute, relative ones from the file's folder), begin and end of a .sumocfg;
    a file it names that does not exist is an error naming it."""
    path = Path(path)
    if not path.is_file():
        raise UsageError(f"SUMO configuration '{path}' does not exist")
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise UsageError(f"SUMO configuration '{path}' is not valid XML: {exc}") from exc

    def value(*names: str) -> str | None:
        for name in names:
            el = root.find(f".//{name}")
            if el is not None and el.get("value") is not None:
                return el.get("value")
        return None

    def files(*names: str) -> list[Path]:
        text = value(*names)
        out = [(path.parent / f.strip()).resolve() for f in (text or "").split(",") if f.strip()]
        for f in out:
            if not f.is_file():
                raise UsageError(f"SUMO configuration '{path}' names {names[0]} '{f}', which does not exist")
        return out

    nets, routes = files("net-file", "n"), files("route-files", "r")
    if not nets:
        raise UsageError(f"SUMO configuration '{path}' names no net-file")
    if not routes:
        raise UsageError(f"SUMO configuration '{path}' names no route-files (vehicles to simulate)")
    begin, end = sumo_seconds(value("begin", "b")), sumo_seconds(value("end", "e"))
    return {"net": nets[0], "routes": routes, "additional": files("additional-files", "a"),
            "begin": None if begin is None else int(begin), "end": None if end is None or end < 0 else int(end)}


def route_departures(route_files) -> dict:
    """When the route files' vehicles depart: `spans` [(first, last)] per vehicle, trip or flow, `first`, `last`
    (None where nothing departs at a time)."""
    spans = []
    for f in route_files:
        try:
            for _, el in ET.iterparse(f):
                tag = el.tag
                if tag in ("vehicle", "trip"):
                    t = sumo_seconds(el.get("depart"))
                    if t is not None:
                        spans.append((t, t))
                elif tag == "flow":  # without an end: `number` vehicles a `period` apart, else SUMO's 24 h
                    b = sumo_seconds(el.get("begin")) or 0.0
                    e = sumo_seconds(el.get("end"))
                    if e is None or math.isinf(e):
                        number, period = el.get("number"), sumo_seconds(el.get("period"))
                        e = b + float(number) * period if number and period else 86400.0
                    spans.append((b, max(b, e)))
                if tag in ("vehicle", "trip", "flow"):
                    el.clear()
        except ET.ParseError as exc:
            raise UsageError(f"route file '{f}' is not valid XML: {exc}") from exc
    return {"spans": spans, "first": min((a for a, _ in spans), default=None),
            "last": max((b for _, b in spans), default=None)}


def check_route_edges(net_file: Path, route_files) -> None:
    """Refuse a route file whose vehicle, trip, flow or route names an edge the network does not have."""
    import sumolib

    try:
        edges = {e.getID() for e in sumolib.net.readNet(str(net_file), withInternal=False).getEdges()}
    except Exception as exc:  # noqa: BLE001 - sumolib raises bare SAX/Value errors on broken XML
        raise UsageError(f"cannot read SUMO network '{net_file}': {exc}") from exc
    for f in route_files:
        for _, el in ET.iterparse(f):
            if el.tag in ("vehicle", "trip", "flow") or (el.tag == "route" and el.get("id")):
                inner = el.find("route")  # a vehicle's own route: checked as the vehicle's
                named = [*(el.get("edges") or "").split(), *(el.get("via") or "").split(),
                         *[el.get(k) for k in ("from", "to") if el.get(k)],
                         *((inner.get("edges") or "").split() if inner is not None else [])]
                bad = [e for e in named if e not in edges]
                if bad:
                    raise UsageError(f"route file '{f}': {el.tag} '{el.get('id')}' uses edge '{bad[0]}', which "
                                     f"network '{net_file}' does not have")
                el.clear()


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
            scenario_dir: str | None = None, sumocfg: str | None = None, begin: int | None = None) -> Scenario:
    """One of: a scenario name, a scenario folder, a `.sumocfg`, or a user's own `net_file` + `route_file`. A user's
    network starts at `begin`, else its configuration's `<begin>`, else the route files' earliest departure rounded
    down to the minute (reading the route files); the others at `begin` or 0."""
    if sumocfg:
        if net_file or route_file or scenario_dir:
            raise UsageError("--sumocfg names the network and routes itself: drop --net/--routes/--scenario-dir")
        cfg = read_sumocfg(sumocfg)
        sc = Scenario(Path(sumocfg).name.split(".")[0], cfg["net"], cfg["routes"][0], None,
                      route_files=tuple(cfg["routes"]), additional_files=tuple(cfg["additional"]), end=cfg["end"],
                      own_network=True, sumocfg=Path(sumocfg).resolve())
        begin = cfg["begin"] if begin is None else begin
    elif net_file or route_file:
        if not (net_file and route_file):
            raise UsageError("--net and --routes must be given together")
        routes = [Path(r) for r in str(route_file).split(",")]
        for label, f in (("network", Path(net_file)), *(("route", r) for r in routes)):
            if not f.is_file():
                raise UsageError(f"{label} file '{f}' does not exist")
        sc = Scenario(Path(net_file).name.split(".")[0], Path(net_file), routes[0], None, route_files=tuple(routes),
                      own_network=True)
    elif scenario_dir:
        sc = from_folder(scenario_dir)
    else:
        sc = from_folder(scenario_folder(scenario or "jinan_1"))
    if begin is None and sc.own_network:
        sc.departures = route_departures(sc.route_files)
        first = sc.departures["first"]
        begin = 0 if first is None else int(first // 60 * 60)
    if begin is not None and begin < 0:
        raise UsageError(f"--begin must be >= 0; got {begin}")
    sc.begin = int(begin or 0)
    return sc
