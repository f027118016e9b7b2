"""Small CityFlow roadnet/flow files in CityFlow's exact schema, written by the tests themselves."""

from __future__ import annotations

import json

DIRS = {0: (1, 0), 1: (0, 1), 2: (-1, 0), 3: (0, -1)}  # CityFlow road suffix: 0 east, 1 north, 2 west, 3 south
VEHICLE = {"length": 5.0, "width": 2.0, "maxPosAcc": 2.0, "maxNegAcc": 4.5, "usualPosAcc": 2.0, "usualNegAcc": 4.5,
           "minGap": 2.5, "maxSpeed": 11.111, "headwayTime": 2}


def grid_roadnet(cols: int, rows: int, spacing: float = 300.0) -> dict:
    """CityFlow-style grid: intersections intersection_{x}_{y} (1..cols, 1..rows), virtual ones around it;
    3 lanes per road, CityFlow lane 0 = innermost = left turns, 1 = straight, 2 = right."""
    nodes = {}
    for x in range(cols + 2):
        for y in range(rows + 2):
            inner = 1 <= x <= cols and 1 <= y <= rows
            edge = (x in (0, cols + 1)) != (y in (0, rows + 1))
            if inner or edge:
                nodes[(x, y)] = inner
    roads = []
    for (x, y), _ in nodes.items():
        for d, (dx, dy) in DIRS.items():
            nb = (x + dx, y + dy)
            if nb in nodes and (nodes[(x, y)] or nodes[nb]):
                roads.append({"id": f"road_{x}_{y}_{d}", "startIntersection": f"intersection_{x}_{y}",
                              "endIntersection": f"intersection_{nb[0]}_{nb[1]}",
                              "points": [{"x": x * spacing, "y": y * spacing},
                                         {"x": nb[0] * spacing, "y": nb[1] * spacing}],
                              "lanes": [{"width": 4, "maxSpeed": 11.111} for _ in range(3)]})
    by_id = {r["id"]: r for r in roads}
    inters = []
    for (x, y), inner in nodes.items():
        iid = f"intersection_{x}_{y}"
        links = []
        if inner:
            for d, (dx, dy) in DIRS.items():
                src = f"road_{x - dx}_{y - dy}_{d}"  # arriving heading d
                for kind, nd, lane in (("turn_left", (d + 1) % 4, 0), ("go_straight", d, 1),
                                       ("turn_right", (d + 3) % 4, 2)):
                    dst = f"road_{x}_{y}_{nd}"
                    if src in by_id and dst in by_id:
                        links.append({"type": kind, "startRoad": src, "endRoad": dst, "direction": nd,
                                      "laneLinks": [{"startLaneIndex": lane, "endLaneIndex": e, "points": []}
                                                    for e in range(3)]})
        inters.append({"id": iid, "point": {"x": x * spacing, "y": y * spacing}, "width": 20 if inner else 0,
                       "roads": [r["id"] for r in roads if iid in (r["startIntersection"], r["endIntersection"])],
                       "roadLinks": links,
                       "trafficLight": {"roadLinkIndices": list(range(len(links))),
                                        "lightphases": [{"time": 30, "availableRoadLinks": list(range(len(links)))}]},
                       "virtual": not inner})
    return {"intersections": inters, "roads": roads}


def flows(routes: list[list[str]], interval: float = 20.0, end: float = 120.0) -> list[dict]:
    return [{"vehicle": dict(VEHICLE), "route": r, "interval": interval, "startTime": 5.0 * k,
             "endTime": 5.0 * k + end} for k, r in enumerate(routes)]


def write(folder, roadnet: dict, flow: list) -> tuple:
    folder.mkdir(parents=True, exist_ok=True)
    rn, fl = folder / "roadnet.json", folder / "flow.json"
    rn.write_text(json.dumps(roadnet))
    fl.write_text(json.dumps(flow))
    return rn, fl
