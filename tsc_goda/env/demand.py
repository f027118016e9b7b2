"""Demand read from a SUMO route file: vehicles per hour on each movement of each controlled intersection, and the
saturation flow its drivers allow. Used by the Webster controller, which plans from the demand a traffic engineer
would have counted.

Route files: `<vehicle>` with an inline `<route>` or a `route="id"` reference, and `<flow>` elements (`number`,
`vehsPerHour`, `period` or `probability` over `begin`..`end`) are counted over the episode [0, horizon). `<trip>`
elements (origin and destination only, no route) cannot be put on movements: they are counted and reported, and a
file made only of them is refused (route it with duarouter first).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from tsc_goda.env.network import MOVEMENTS, IntersectionMap
from tsc_goda.errors import UsageError

# SUMO's defaults for a passenger car when a route file does not define its vType
_DEFAULT_VTYPE = {"length": 5.0, "minGap": 2.5, "tau": 1.0, "maxSpeed": 55.56}


@dataclass
class Demand:
    flows: dict[str, np.ndarray]
    """TLS id -> vehicles per hour on each of the 12 movements: the rate in that TLS's peak `peak_minutes` window
    (by departure time; the whole horizon when peak_minutes is None)"""
    headway: float
    """saturation headway in seconds per vehicle and lane: tau + (length + minGap) / speed"""
    vehicles: float
    """vehicles counted over the horizon (flows expanded)"""
    unrouted: int
    """trips without an explicit route, which could not be counted"""


_TIMES = ("depart", "begin", "end", "period")


def _float(el, key, default=None):
    """A number attribute; a time (`depart`, `begin`, `end`, `period`) also as SUMO writes it, [[d:]h:]m:s."""
    v = el.get(key)
    if v is None:
        return default
    if key in _TIMES:
        from tsc_goda.scenarios import sumo_seconds

        t = sumo_seconds(v)
        return default if t is None else t
    try:
        return float(v)
    except ValueError:
        return default


def _flow_count(el, lo_t: float, hi_t: float) -> float:
    """Vehicles of a <flow> departing in [lo_t, hi_t)."""
    begin = _float(el, "begin", 0.0)
    end = _float(el, "end", 86400.0)
    lo, hi = max(begin, lo_t), min(end, hi_t)
    if hi <= lo or end <= begin:
        return 0.0
    overlap = hi - lo
    if el.get("number") is not None:
        return _float(el, "number", 0.0) * overlap / (end - begin)
    if el.get("vehsPerHour") is not None:
        return _float(el, "vehsPerHour", 0.0) * overlap / 3600.0
    if el.get("period") is not None:
        period = el.get("period")
        if period.startswith("exp(") and period.endswith(")"):  # Poisson with rate
            return float(period[4:-1]) * overlap
        return overlap / _float(el, "period", float("inf"))
    if el.get("probability") is not None:
        return _float(el, "probability", 0.0) * overlap
    return 0.0


def _shortest_paths(net_file: str | Path | None):
    """`(from, to) -> edge ids` of the network's fastest route at free speed (none without a network)."""
    if net_file is None:
        return lambda a, b: []
    import functools

    import sumolib

    net = sumolib.net.readNet(str(net_file), withInternal=False)

    @functools.cache
    def between(a: str, b: str) -> list[str]:
        if not (net.hasEdge(a) and net.hasEdge(b)):
            return []
        path, _ = net.getFastestPath(net.getEdge(a), net.getEdge(b))
        return [e.getID() for e in path or []]

    return between


def _edge_pairs(imap: IntersectionMap) -> dict[tuple[str, str], int]:
    pairs = {}
    for i, m in enumerate(MOVEMENTS):
        ins = {ln.rsplit("_", 1)[0] for ln in imap.movement_lanes[m]}
        outs = {ln.rsplit("_", 1)[0] for ln in imap.movement_out_lanes[m]}
        for a in ins:
            for b in outs:
                pairs[(a, b)] = i
    return pairs


def read_demand(route_file: str | Path | list, maps: list[IntersectionMap], horizon: float,
                peak_minutes: float | None = 15.0, begin: float = 0.0, net_file: str | Path | None = None) -> Demand:
    """Movement flows (veh/h) per TLS and the saturation headway of the files' main vType, over the `horizon`
    seconds from `begin`.

    With `peak_minutes` (default 15, the HCM's analysis period) each TLS's flows are the rates of its busiest
    window of that length (windows by departure time, which for these networks is within a few minutes of the
    arrival at the junction); None gives the mean rate over the whole horizon. With `net_file`, trips and flows that
    give only `from` / `to` (routed by SUMO at insertion) are counted on the network's shortest path between them."""
    files = [route_file] if isinstance(route_file, str | Path) else list(route_file)
    try:
        roots = [ET.parse(f).getroot() for f in files]
    except (ET.ParseError, OSError) as exc:
        raise UsageError(f"cannot read route file '{files}': {exc}") from exc
    routes = {r.get("id"): r.get("edges", "").split() for root in roots for r in root.iter("route") if r.get("id")}
    vtypes = {t.get("id"): t for root in roots for t in root.iter("vType")}
    route_between = _shortest_paths(net_file)
    window = horizon if peak_minutes is None else min(float(peak_minutes) * 60.0, horizon)
    n_win = max(1, int(np.ceil(horizon / window - 1e-9)))
    bounds = [(k * window, min((k + 1) * window, horizon)) for k in range(n_win)]
    counts: list[tuple[list[str], np.ndarray, str | None]] = []  # (edges, vehicles per window, vType)
    unrouted = 0
    for el in (el for root in roots for el in root):
        if el.tag not in ("vehicle", "flow", "trip"):
            continue
        child = el.find("route")
        edges = child.get("edges", "").split() if child is not None else routes.get(el.get("route"), [])
        if not edges and el.get("from") and el.get("to"):
            edges = route_between(el.get("from"), el.get("to"))
        n = np.zeros(n_win)
        if el.tag == "flow":
            n[:] = [_flow_count(el, begin + lo, begin + hi) for lo, hi in bounds]
        else:
            depart = _float(el, "depart")
            if depart is not None and 0 <= depart - begin < horizon:
                n[min(int((depart - begin) // window), n_win - 1)] = 1.0
        if n.sum() <= 0:
            continue
        if not edges:
            unrouted += 1
            continue
        counts.append((edges, n, el.get("type")))
    if not counts:
        raise UsageError(f"route file '{route_file}' has no routed vehicles before {horizon:g} s"
                         + (f" ({unrouted} trips without a route: route them with duarouter first)" if unrouted
                            else ""))
    pairs = {m.tls_id: _edge_pairs(m) for m in maps}
    per_window = {m.tls_id: np.zeros((n_win, len(MOVEMENTS))) for m in maps}
    type_use: dict[str | None, float] = {}
    for edges, n, vtype in counts:
        type_use[vtype] = type_use.get(vtype, 0.0) + float(n.sum())
        for a, b in zip(edges, edges[1:], strict=False):
            for tid, pm in pairs.items():
                i = pm.get((a, b))
                if i is not None:
                    per_window[tid][:, i] += n
    widths = np.array([hi - lo for lo, hi in bounds])
    flows = {}
    for tid, c in per_window.items():
        peak = int(np.argmax(c.sum(1) / widths))  # the TLS's busiest window
        flows[tid] = c[peak] * 3600.0 / widths[peak]
    main = max(type_use, key=type_use.get)
    vt = {k: _float(vtypes[main], k, d) if main in vtypes else d for k, d in _DEFAULT_VTYPE.items()}
    speed = min(vt["maxSpeed"], max(m.speed_limit for m in maps))
    headway = vt["tau"] + (vt["length"] + vt["minGap"]) / speed
    return Demand(flows, headway, float(sum(n.sum() for _, n, _ in counts)), unrouted)
