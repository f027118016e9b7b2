"""Travel-time metrics from SUMO's own outputs (vehroute with exit times, tripinfo, statistics).

- `average_travel_time` (the TSC literature's metric, as in GODA's tables): per vehicle that entered the network,
  the time spent on the incoming roads of the signalised intersections it crossed, from entering each such road to
  leaving it; a vehicle still on such a road at the end counts up to the end. Averaged over vehicles that entered.
- `full_trip_travel_time`: arrival (or end of simulation) minus departure, over all inserted vehicles.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

METRIC_NAMES = ("average_travel_time", "full_trip_travel_time", "inserted", "scheduled", "arrived",
                "insertion_backlog", "teleports", "collisions", "mean_waiting_time", "throughput")
_DEPART = re.compile(r'<(?:vehicle|trip)\b[^>]*\bdepart="([0-9.]+)"')


def scheduled_departures(route_file: str | Path) -> np.ndarray:
    """Departure times of all vehicles in a route file (flows are not expanded)."""
    text = Path(route_file).read_text()
    return np.array([float(t) for t in _DEPART.findall(text)])


def episode_metrics(vehroute: Path, tripinfo: Path, statistics: Path, end_time: float, controlled_edges: set[str],
                    scheduled: int) -> dict:
    per_vehicle_tt, full_tt, arrived = [], [], 0
    for _, el in ET.iterparse(vehroute):
        if el.tag != "vehicle":
            continue
        depart = float(el.get("depart"))
        route = el.find("route")
        if route is None:  # a vehicle rerouted: its last route element holds the exit times
            el.clear()
            continue
        edges = route.get("edges").split()
        exits = [float(x) for x in (route.get("exitTimes") or "").split()] or [-1.0] * len(edges)
        arrival = el.get("arrival")
        arrived_here = arrival is not None and float(arrival) >= 0
        arrived += arrived_here
        entry, tt = depart, 0.0
        for edge, ex in zip(edges, exits, strict=False):
            leave = ex if ex >= 0 else end_time
            if edge in controlled_edges:
                tt += leave - entry
            if ex < 0:
                break
            entry = ex
        per_vehicle_tt.append(tt)
        full_tt.append((float(arrival) if arrived_here else end_time) - depart)
        el.clear()
    waiting = [float(el.get("waitingTime")) for _, el in ET.iterparse(tripinfo) if el.tag == "tripinfo"]
    stats = ET.parse(statistics).getroot()
    tele = stats.find("teleports")
    safety = stats.find("safety")
    inserted = len(per_vehicle_tt)
    return {
        "average_travel_time": float(np.mean(per_vehicle_tt)) if per_vehicle_tt else 0.0,
        "full_trip_travel_time": float(np.mean(full_tt)) if full_tt else 0.0,
        "inserted": inserted,
        "scheduled": int(scheduled),
        "arrived": int(arrived),
        "insertion_backlog": int(scheduled) - inserted,
        "teleports": int(tele.get("total")) if tele is not None else 0,
        "collisions": int(safety.get("collisions")) if safety is not None else 0,
        "mean_waiting_time": float(np.mean(waiting)) if waiting else 0.0,
        "throughput": int(arrived),
    }


def mean_metrics(episodes: list[dict]) -> dict:
    out = {k: float(np.mean([e[k] for e in episodes])) for k in METRIC_NAMES}
    out["episodes"] = episodes
    return out
