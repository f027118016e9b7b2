"""Travel-time metrics from SUMO's own outputs (vehroute with exit times, tripinfo with unfinished and undeparted
vehicles, statistics).

- `average_travel_time` (the TSC literature's metric, as in GODA's tables and the XLight code bases): per vehicle
  that entered the network, the time spent on the incoming roads of the signalised intersections it crossed, from
  entering each such road to leaving it; a vehicle still on such a road at the end counts up to the end. Averaged
  over vehicles that entered. It cannot see vehicles that never entered: a policy that jams the entries of an
  over-saturated network keeps them out of the average.
- `delay_inclusive_travel_time`: the same, but each vehicle's clock starts at its *scheduled* departure
  (SUMO's `depart - departDelay`, which includes the random depart offset), so the wait for insertion counts; every
  vehicle scheduled before the end but never inserted counts `end - scheduled`. Averaged over scheduled vehicles.
  Blocking entries scores worse on it, not better.
- `full_trip_travel_time`: arrival (or end of simulation) minus departure, over all inserted vehicles.
- `time_loss`: SUMO's `timeLoss` (the time lost against driving at the desired speed, the "delay" SUMO TSC
  benchmarks report) and `mean_waiting_time`: SUMO's `waitingTime` (seconds at a speed below 0.1 m/s), each the mean
  over inserted vehicles, those still driving at the end up to the end (tripinfo with `write-unfinished`).
- `scheduled` / `inserted` / `insertion_backlog`: SUMO's own accounting (tripinfo with
  `--tripinfo-output.write-undeparted`): a vehicle is scheduled when its departure (after the random offset) is
  before the end; flows in route files are counted as SUMO expands them.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

METRIC_NAMES = ("average_travel_time", "delay_inclusive_travel_time", "full_trip_travel_time", "inserted",
                "scheduled", "arrived", "insertion_backlog", "teleports", "collisions", "mean_waiting_time",
                "throughput", "time_loss")


def _tripinfos(tripinfo: Path, end_time: float) -> tuple[dict[str, dict], list[float]]:
    """Departed vehicles by id ({depart, delay, waiting, time_loss, duration}) and the scheduled times of undeparted
    ones (< end)."""
    departed, undeparted = {}, []
    for _, el in ET.iterparse(tripinfo):
        if el.tag != "tripinfo":
            continue
        depart, delay = float(el.get("depart")), float(el.get("departDelay", 0.0))
        if depart >= 0:
            departed[el.get("id")] = {"depart": depart, "delay": delay, "waiting": float(el.get("waitingTime")),
                                      "time_loss": float(el.get("timeLoss", 0.0)),
                                      "duration": float(el.get("duration", 0.0))}
        else:  # written by write-undeparted: departDelay = end - scheduled
            scheduled = end_time - delay
            if scheduled < end_time:
                undeparted.append(scheduled)
        el.clear()
    return departed, undeparted


def episode_metrics(vehroute: Path, tripinfo: Path, statistics: Path, end_time: float,
                    controlled_edges: set[str], approaches: dict[str, tuple[str, float]] | None = None) -> dict:
    """The metrics above; with `approaches` (incoming road -> (its TLS, free-flow seconds on it)) also
    `per_intersection_delay`: per TLS, the mean over the vehicles that drove one of its incoming roads of the time
    on its incoming roads beyond their free-flow time (s/veh; a vehicle still there at the end counts up to the end;
    NaN where no vehicle came), and how many vehicles that is."""
    departed, undeparted = _tripinfos(tripinfo, end_time)
    per_vehicle_tt, delay_tt, full_tt, arrived = [], [], [], 0
    delay_sum, delay_n = {}, {}
    for _, el in ET.iterparse(vehroute):
        if el.tag != "vehicle":
            continue
        trip = departed.get(el.get("id"))
        route = el.find("route")
        if trip is None or route is None:  # not inserted, or a rerouted vehicle whose last route holds exit times
            el.clear()
            continue
        depart = float(el.get("depart"))
        edges = route.get("edges").split()
        exits = [float(x) for x in (route.get("exitTimes") or "").split()] or [-1.0] * len(edges)
        arrival = el.get("arrival")
        arrived_here = arrival is not None and float(arrival) >= 0
        arrived += arrived_here
        entry, tt, mine = depart, 0.0, {}
        for edge, ex in zip(edges, exits, strict=False):
            leave = ex if ex >= 0 else end_time
            if edge in controlled_edges:
                tt += leave - entry
            if approaches is not None and edge in approaches:
                tls, free = approaches[edge]
                mine[tls] = mine.get(tls, 0.0) + max(leave - entry - free, 0.0)
            if ex < 0:
                break
            entry = ex
        for tls, d in mine.items():  # a vehicle counts once per intersection, its roads there summed
            delay_sum[tls] = delay_sum.get(tls, 0.0) + d
            delay_n[tls] = delay_n.get(tls, 0) + 1
        per_vehicle_tt.append(tt)
        delay_tt.append(tt + trip["delay"])
        full_tt.append((float(arrival) if arrived_here else end_time) - depart)
        el.clear()
    delay_tt += [end_time - s for s in undeparted]
    stats = ET.parse(statistics).getroot()
    tele = stats.find("teleports")
    safety = stats.find("safety")
    inserted = len(per_vehicle_tt)
    waiting = [t["waiting"] for t in departed.values()]
    time_loss = [t["time_loss"] for t in departed.values()]
    out = {
        "average_travel_time": float(np.mean(per_vehicle_tt)) if per_vehicle_tt else 0.0,
        "delay_inclusive_travel_time": float(np.mean(delay_tt)) if delay_tt else 0.0,
        "full_trip_travel_time": float(np.mean(full_tt)) if full_tt else 0.0,
        "inserted": inserted,
        "scheduled": inserted + len(undeparted),
        "arrived": int(arrived),
        "insertion_backlog": len(undeparted),
        "teleports": int(tele.get("total")) if tele is not None else 0,
        "collisions": int(safety.get("collisions")) if safety is not None else 0,
        "mean_waiting_time": float(np.mean(waiting)) if waiting else 0.0,
        "throughput": int(arrived),
        "time_loss": float(np.mean(time_loss)) if time_loss else 0.0,
    }
    if approaches is not None:
        out["per_intersection_delay"] = {
            tls: {"delay": delay_sum.get(tls, 0.0) / delay_n[tls] if delay_n.get(tls) else float("nan"),
                  "vehicles": int(delay_n.get(tls, 0))} for tls in dict.fromkeys(t for t, _ in approaches.values())}
    return out


ROLLOUT_METRICS = ("episode_return", "mean_queue")
"""added by `tsc_goda.rollout.run_episode`: the env reward's undiscounted episode return (mean over intersections)
and the mean queue (halting vehicles on an intersection's incoming lanes, over decision steps and intersections)"""


def tripinfo_summary(tripinfo: Path, end_time: float) -> dict:
    """What SUMO's own tripinfo says of a run, the same way for the env's and for `sumo -c`'s: inserted vehicles,
    their mean duration, time loss and waiting time (unfinished ones up to the end), and the never inserted."""
    departed, undeparted = _tripinfos(tripinfo, end_time)
    trips = list(departed.values())
    return {"inserted": len(trips), "not_inserted": len(undeparted),
            **{k: float(np.mean([t[f] for t in trips])) if trips else 0.0
               for k, f in (("duration", "duration"), ("time_loss", "time_loss"), ("waiting", "waiting"))}}


def mean_metrics(episodes: list[dict]) -> dict:
    """Means over episodes of every metric (and, where the episodes have them, of the rollout's return, queue and
    per-intersection values); the episodes themselves under "episodes"."""
    out = {k: float(np.mean([e[k] for e in episodes])) for k in METRIC_NAMES if all(k in e for e in episodes)}
    for k in ROLLOUT_METRICS:
        if all(k in e for e in episodes):
            out[k] = float(np.mean([e[k] for e in episodes]))
    if all("per_intersection" in e for e in episodes):
        tls = list(episodes[0]["per_intersection"])
        out["per_intersection"] = {a: {f: float(np.mean([e["per_intersection"][a][f] for e in episodes]))
                                       for f in episodes[0]["per_intersection"][a]
                                       if all(f in e["per_intersection"][a] for e in episodes)} for a in tls}
    if episodes and all("series" in e for e in episodes):  # the same decision times in every episode
        times = episodes[0]["series"]["time"]
        if all(e["series"]["time"] == times for e in episodes):
            out["series"] = {"time": times, **{k: np.mean([e["series"][k] for e in episodes], axis=0).tolist()
                                               for k in episodes[0]["series"] if k != "time"}}
    if episodes and "reward" in episodes[0]:
        out["reward"] = episodes[0]["reward"]
    out["episodes"] = episodes
    return out
