"""CityFlow roadnet + flow -> SUMO scenario folder (`python -m tsc_goda.scenarios import-cityflow`).

- Topology identical: every CityFlow road becomes a SUMO edge with the same id, lanes, length (the road's polyline
  length, set explicitly) and per-lane speed limits; intersections keep their ids; virtual intersections become
  unsignalised dead ends.
- Lanes: CityFlow's lane 0 is the innermost lane, SUMO's lane 0 the outermost, so CityFlow lane i of a road with
  n lanes is SUMO lane n - 1 - i. Every `laneLink` becomes exactly one SUMO connection; no other connection exists.
- Vehicles: each flow record becomes vehicles departing at startTime, startTime + interval, ... <= endTime (an
  open-ended flow, endTime -1, runs up to the episode's horizon, default 3600 s as in the datasets), with the
  record's length, minGap, maxSpeed, accelerations (maxPosAcc -> accel, usualNegAcc -> decel, maxNegAcc ->
  emergencyDecel) and headwayTime -> tau; deterministic drivers (sigma 0); departLane "best" so that the vehicle
  can make its first turn.
The input is validated first (numeric fields included); on any error, and for a flow that yields no vehicle before
the horizon, nothing is written.
"""

from __future__ import annotations

import hashlib
import json
import math
import subprocess
from pathlib import Path
from xml.sax.saxutils import quoteattr

from tsc_goda._sumo import sumo_binary, sumo_version
from tsc_goda.cli import check_out_dir, staged_output
from tsc_goda.errors import UsageError

DEFAULT_HORIZON = 3600  # the published datasets' and the literature's episode length
VEHICLE_DEFAULTS = {"length": 5.0, "minGap": 2.5, "maxSpeed": 11.111, "maxPosAcc": 2.0, "usualNegAcc": 4.5,
                    "maxNegAcc": 4.5, "headwayTime": 2.0}


def _read_json(path: Path, what: str):
    if not Path(path).is_file():
        raise UsageError(f"CityFlow {what} file '{path}' does not exist")
    try:
        return json.loads(Path(path).read_text())
    except json.JSONDecodeError as exc:
        raise UsageError(f"CityFlow {what} file '{path}' is not valid JSON: {exc}") from exc


def _need(obj: dict, keys: tuple[str, ...], where: str) -> None:
    if not isinstance(obj, dict):
        raise UsageError(f"{where}: expected an object, got {type(obj).__name__}")
    missing = [k for k in keys if k not in obj]
    if missing:
        raise UsageError(f"{where}: missing key(s) {', '.join(missing)}")


def polyline_length(points: list[dict]) -> float:
    return sum(math.dist((a["x"], a["y"]), (b["x"], b["y"])) for a, b in zip(points[:-1], points[1:], strict=True))


def validate(roadnet: dict, flow: list) -> dict:
    """Check the CityFlow input; returns lookups used by the writer. Raises UsageError naming the offender."""
    _need(roadnet, ("intersections", "roads"), "roadnet")
    inters = {}
    for k, it in enumerate(roadnet["intersections"]):
        _need(it, ("id", "point", "roadLinks", "virtual"), f"roadnet intersection #{k}")
        _need(it["point"], ("x", "y"), f"intersection '{it['id']}' point")
        inters[it["id"]] = it
    roads = {}
    for k, rd in enumerate(roadnet["roads"]):
        _need(rd, ("id", "startIntersection", "endIntersection", "points", "lanes"), f"roadnet road #{k}")
        for end in ("startIntersection", "endIntersection"):
            if rd[end] not in inters:
                raise UsageError(f"road '{rd['id']}' references unknown intersection '{rd[end]}' ({end})")
        if len(rd["points"]) < 2:
            raise UsageError(f"road '{rd['id']}' needs at least two points")
        if not rd["lanes"]:
            raise UsageError(f"road '{rd['id']}' has no lanes")
        for j, ln in enumerate(rd["lanes"]):
            _need(ln, ("maxSpeed",), f"road '{rd['id']}' lane {j}")
        roads[rd["id"]] = rd
    links: dict[tuple[str, str], dict] = {}
    lanes_with_links: set[tuple[str, int]] = set()
    for it in inters.values():
        for j, rl in enumerate(it["roadLinks"]):
            _need(rl, ("type", "startRoad", "endRoad", "laneLinks"), f"intersection '{it['id']}' roadLink #{j}")
            for r in (rl["startRoad"], rl["endRoad"]):
                if r not in roads:
                    raise UsageError(f"intersection '{it['id']}' roadLink #{j} references unknown road '{r}'")
            if roads[rl["startRoad"]]["endIntersection"] != it["id"] or \
                    roads[rl["endRoad"]]["startIntersection"] != it["id"]:
                raise UsageError(f"intersection '{it['id']}' roadLink #{j} ({rl['startRoad']} -> {rl['endRoad']}) "
                                 "does not pass through this intersection")
            for ll in rl["laneLinks"]:
                _need(ll, ("startLaneIndex", "endLaneIndex"), f"roadLink {rl['startRoad']} -> {rl['endRoad']}")
                for r, idx in ((rl["startRoad"], ll["startLaneIndex"]), (rl["endRoad"], ll["endLaneIndex"])):
                    if not 0 <= idx < len(roads[r]["lanes"]):
                        raise UsageError(f"roadLink {rl['startRoad']} -> {rl['endRoad']}: lane {idx} does not exist "
                                         f"on road '{r}' ({len(roads[r]['lanes'])} lanes)")
                lanes_with_links.add((rl["startRoad"], ll["startLaneIndex"]))
            links[(rl["startRoad"], rl["endRoad"])] = rl
    for rd in roads.values():
        if inters[rd["endIntersection"]]["virtual"]:
            continue
        for j in range(len(rd["lanes"])):
            if (rd["id"], j) not in lanes_with_links:
                raise UsageError(f"road '{rd['id']}' lane {j} has no lane link at intersection "
                                 f"'{rd['endIntersection']}'")
    if not isinstance(flow, list) or not flow:
        raise UsageError("flow: expected a non-empty list of flow records")
    for k, rec in enumerate(flow):
        _need(rec, ("vehicle", "route", "interval", "startTime", "endTime"), f"flow record #{k}")
        _numeric(rec, ("interval", "startTime", "endTime"), f"flow record #{k}")
        if not isinstance(rec["vehicle"], dict):
            raise UsageError(f"flow record #{k}: 'vehicle' must be an object")
        _numeric(rec["vehicle"], tuple(f for f in VEHICLE_DEFAULTS if f in rec["vehicle"]), f"flow record #{k} vehicle")
        route = rec["route"]
        if not route:
            raise UsageError(f"flow record #{k}: empty route")
        for r in route:
            if r not in roads:
                raise UsageError(f"flow record #{k}: route references unknown road '{r}'")
        for a, b in zip(route[:-1], route[1:], strict=True):
            if (a, b) not in links:
                raise UsageError(f"flow record #{k}: route is not connected: no road link from '{a}' to '{b}'")
        if rec["interval"] <= 0 and rec["endTime"] > rec["startTime"]:
            raise UsageError(f"flow record #{k}: interval must be positive")
    return {"intersections": inters, "roads": roads, "links": links}


def _numeric(obj: dict, keys: tuple[str, ...], where: str) -> None:
    for key in keys:
        v = obj[key]
        if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
            raise UsageError(f"{where}: '{key}' must be a number; got {json.dumps(v)}")


def departures(rec: dict, horizon: float = DEFAULT_HORIZON) -> list[float]:
    """startTime, startTime + interval, ... <= endTime; an open-ended flow (endTime -1) runs while t < horizon."""
    start, end, step = float(rec["startTime"]), float(rec["endTime"]), float(rec["interval"])
    if end == -1:
        if step <= 0:
            return [start] if start < horizon else []
        n = max(0, math.ceil((horizon - start) / step - 1e-9))
        return [start + i * step for i in range(n)]
    if end < start:
        return []
    if step <= 0:
        return [start]
    n = int(math.floor((end - start) / step + 1e-9)) + 1
    return [start + i * step for i in range(n)]


def _sumo_lane(n_lanes: int, cityflow_index: int) -> int:
    return n_lanes - 1 - cityflow_index


def write_plain(lookups: dict, flow: list, folder: Path, name: str,
                horizon: float = DEFAULT_HORIZON) -> tuple[Path, dict]:
    inters, roads, links = lookups["intersections"], lookups["roads"], lookups["links"]
    nod = ["<nodes>"]
    for it in inters.values():
        kind = "dead_end" if it["virtual"] else "traffic_light"
        nod.append(f'  <node id={quoteattr(it["id"])} x="{it["point"]["x"]}" y="{it["point"]["y"]}" type="{kind}"/>')
    nod.append("</nodes>")
    edg = ["<edges>"]
    for rd in roads.values():
        pts = rd["points"]
        shape = " ".join(f'{p["x"]},{p["y"]}' for p in pts)
        n = len(rd["lanes"])
        edg.append(f'  <edge id={quoteattr(rd["id"])} from={quoteattr(rd["startIntersection"])} '
                   f'to={quoteattr(rd["endIntersection"])} numLanes="{n}" shape="{shape}" '
                   f'length="{polyline_length(pts):.3f}">')
        for j, ln in enumerate(rd["lanes"]):
            edg.append(f'    <lane index="{_sumo_lane(n, j)}" speed="{ln["maxSpeed"]}" '
                       f'width="{ln.get("width", 3.2)}"/>')
        edg.append("  </edge>")
    edg.append("</edges>")
    con = ["<connections>"]
    for (a, b), rl in links.items():
        na, nb = len(roads[a]["lanes"]), len(roads[b]["lanes"])
        for ll in rl["laneLinks"]:
            con.append(f'  <connection from={quoteattr(a)} to={quoteattr(b)} '
                       f'fromLane="{_sumo_lane(na, ll["startLaneIndex"])}" toLane="{_sumo_lane(nb, ll["endLaneIndex"])}"/>')
    con.append("</connections>")
    # vehicles
    vtypes: dict[tuple, str] = {}
    vehicles = []
    for k, rec in enumerate(flow):
        v = {**VEHICLE_DEFAULTS, **rec["vehicle"]}
        key = tuple(float(v[f]) for f in ("length", "minGap", "maxSpeed", "maxPosAcc", "usualNegAcc", "maxNegAcc",
                                          "headwayTime"))
        vt = vtypes.setdefault(key, f"cityflow_{len(vtypes)}")
        for t in departures(rec, horizon):
            vehicles.append((t, k, vt, rec["route"]))
    vehicles.sort(key=lambda x: (x[0], x[1]))
    if not any(t < horizon for t, *_ in vehicles):
        raise UsageError(f"the flow file yields no vehicle departing before the horizon ({horizon:g} s): check the "
                         "records' startTime / endTime / interval (or --num-seconds)")
    rou = ["<routes>"]
    for key, vid in vtypes.items():
        length, min_gap, vmax, acc, dec, emerg, tau = key
        rou.append(f'  <vType id="{vid}" length="{length}" minGap="{min_gap}" maxSpeed="{vmax}" accel="{acc}" '
                   f'decel="{dec}" emergencyDecel="{max(emerg, dec)}" tau="{tau}" sigma="0" speedDev="0"/>')
    for i, (t, k, vt, route) in enumerate(vehicles):
        rou.append(f'  <vehicle id="flow_{k}_{i}" type="{vt}" depart="{t:.2f}" departLane="best" '
                   f'departSpeed="max"><route edges="{" ".join(route)}"/></vehicle>')
    rou.append("</routes>")
    for suffix, lines in ((".nod.xml", nod), (".edg.xml", edg), (".con.xml", con), (".rou.xml", rou)):
        (folder / f"{name}{suffix}").write_text("\n".join(lines) + "\n")
    net = folder / f"{name}.net.xml"
    cmd = [sumo_binary("netconvert"), "-n", str(folder / f"{name}.nod.xml"), "-e", str(folder / f"{name}.edg.xml"),
           "-x", str(folder / f"{name}.con.xml"), "-o", str(net), "--no-turnarounds", "true",
           "--offset.disable-normalization", "true", "--tls.default-type", "static", "--precision", "3",
           "--no-warnings", "true"]
    res = subprocess.run(cmd, capture_output=True, text=True)
    if res.returncode != 0:
        raise UsageError(f"netconvert rejected the converted network: {res.stderr.strip()[-500:]}")
    for suffix in (".nod.xml", ".edg.xml", ".con.xml"):
        (folder / f"{name}{suffix}").unlink()
    signalised = sum(1 for it in inters.values() if not it["virtual"])
    summary = {"intersections": len(inters), "signalised": signalised, "virtual": len(inters) - signalised,
               "roads": len(roads), "lanes": sum(len(r["lanes"]) for r in roads.values()),
               "vehicles": len(vehicles), "first_departure": round(vehicles[0][0], 2) if vehicles else None,
               "last_departure": round(vehicles[-1][0], 2) if vehicles else None}
    return net, summary


def import_cityflow(roadnet_path: str | Path, flow_path: str | Path, out: str | Path, name: str | None = None,
                    num_seconds: int | None = None, overwrite: bool = False) -> tuple[Path, dict]:
    roadnet = _read_json(Path(roadnet_path), "roadnet")
    flow = _read_json(Path(flow_path), "flow")
    lookups = validate(roadnet, flow)
    out = check_out_dir(out, overwrite)
    name = name or out.name
    horizon = int(num_seconds or DEFAULT_HORIZON)
    with staged_output(out, overwrite) as stage:
        net, summary = write_plain(lookups, flow, stage, name, horizon)
        (stage / f"{name}.sumocfg").write_text(
            f'<configuration>\n  <input>\n    <net-file value="{name}.net.xml"/>\n'
            f'    <route-files value="{name}.rou.xml"/>\n  </input>\n  <time>\n    <begin value="0"/>\n'
            f'    <end value="{horizon}"/>\n  </time>\n</configuration>\n')
        src = {"roadnet": str(Path(roadnet_path).resolve()), "flow": str(Path(flow_path).resolve()),
               "roadnet_sha256": hashlib.sha256(Path(roadnet_path).read_bytes()).hexdigest(),
               "flow_sha256": hashlib.sha256(Path(flow_path).read_bytes()).hexdigest()}
        tls = sorted(i for i, it in lookups["intersections"].items() if not it["virtual"])
        meta = {"name": name, "generator": "tsc_goda.scenarios.cityflow", "sumo_version": sumo_version(),
                "source": src, "num_seconds": horizon, "tls_ids": tls, "summary": summary}
        (stage / "scenario.json").write_text(json.dumps(meta, indent=2) + "\n")
        (stage / "README.md").write_text(
            f"# {name}\n\nConverted from CityFlow by `python -m tsc_goda.scenarios import-cityflow`.\n\n"
            f"- roadnet: `{src['roadnet']}` (sha256 `{src['roadnet_sha256']}`)\n"
            f"- flow: `{src['flow']}` (sha256 `{src['flow_sha256']}`)\n"
            f"- {summary['signalised']} signalised and {summary['virtual']} virtual intersections, {summary['roads']} "
            f"roads, {summary['lanes']} lanes, {summary['vehicles']} vehicles (departures "
            f"{summary['first_departure']}..{summary['last_departure']} s); episode {horizon} s.\n"
            f"- TLS ids: {', '.join(tls)}.\n"
            "- CityFlow lane i of an n-lane road is SUMO lane n - 1 - i (CityFlow counts from the inside).\n")
    return out, summary
