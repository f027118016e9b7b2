"""Build the real-shaped test networks: junctions as city networks have them, not as a generated grid.

Each network is written as `<name>/<name>.net.xml`, `<name>.rou.xml` and `<name>.sumocfg` (with `<begin>` and
`<end>`), built by SUMO's `netconvert` from plain node / edge files with its own traffic-light programs:

- `corridor` (07:00-08:00): an arterial with a 4-leg junction whose 2-lane approaches share left + through and
  through + right lanes, a 3-leg T junction and a 5-leg junction (a diagonal street); U-turns everywhere
  (netconvert's turnarounds); `<trip>`s that SUMO routes; cars, buses and trucks.
- `cluster` (17:00-18:00): a divided road crossed by a two-way street: two junctions 20 m apart joined into one
  traffic light (`--tls.join`), then a junction with two roads on its northern approach; vehicles on named
  `<route>`s and `<trip>`s.
- `star` (12:00-13:00): a 5-leg junction and a 3-leg junction on one of its arms; routed `<flow>`s.

Usage: python scenarios/real_shaped/build.py [--out scenarios/real_shaped] (deterministic: seeded demand).
"""

from __future__ import annotations

import argparse
import math
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1]))

from tsc_goda._sumo import sumo_binary  # noqa: E402

VTYPES = """    <vType id="car" vClass="passenger" length="5" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5"/>
    <vType id="bus" vClass="bus" length="12" minGap="3" accel="1.2" decel="4" sigma="0.5"/>
    <vType id="truck" vClass="truck" length="10" minGap="3" accel="1.3" decel="4" sigma="0.5"/>
"""


def _two_way(edges: list[tuple], a: str, b: str, lanes: int, speed: float = 13.89, lanes_back: int | None = None):
    edges.append((f"{a}_{b}", a, b, lanes, speed))
    edges.append((f"{b}_{a}", b, a, lanes if lanes_back is None else lanes_back, speed))


NETWORKS = {
    "corridor": {
        "begin": 25200,
        "nodes": {"W": (-400, 0, "dead_end"), "A": (0, 0, "traffic_light"), "AN": (0, 300, "dead_end"),
                  "AS": (0, -300, "dead_end"), "B": (400, 0, "traffic_light"), "BN": (400, 300, "dead_end"),
                  "C": (800, 0, "traffic_light"), "CN": (800, 300, "dead_end"), "CS": (800, -300, "dead_end"),
                  "CNE": (1050, 250, "dead_end"), "E": (1200, 0, "dead_end")},
        "roads": [("W", "A", 2), ("A", "B", 2), ("B", "C", 2), ("C", "E", 2), ("AN", "A", 1), ("AS", "A", 1),
                  ("BN", "B", 1), ("CN", "C", 1), ("CS", "C", 1), ("CNE", "C", 1)],
        "fringe": ["W", "E", "AN", "AS", "BN", "CN", "CS", "CNE"],
        "weights": {"W": 4, "E": 4},
        "vehicles": 900, "kind": "trip", "netconvert": [],
    },
    "cluster": {
        "begin": 61200,
        "nodes": {"W": (-500, 0, "dead_end"), "S1": (-200, 0, "priority"), "J1": (0, 10, "traffic_light"),
                  "J2": (0, -10, "traffic_light"), "S2": (200, 0, "priority"), "N": (0, 300, "dead_end"),
                  "S": (0, -300, "dead_end"), "K": (500, 0, "traffic_light"), "KNa": (430, 300, "dead_end"),
                  "KNb": (570, 300, "dead_end"), "KS": (500, -300, "dead_end"), "E": (900, 0, "dead_end")},
        "one_way": [("S1", "J1", 2), ("J1", "S2", 2), ("S2", "J2", 2), ("J2", "S1", 2), ("J1", "J2", 1),
                    ("J2", "J1", 1)],
        "roads": [("W", "S1", 2), ("N", "J1", 1), ("J2", "S", 1), ("S2", "K", 2), ("K", "E", 2), ("KNa", "K", 1),
                  ("KNb", "K", 1), ("KS", "K", 1)],
        "fringe": ["W", "N", "S", "KNa", "KNb", "KS", "E"],
        "weights": {"W": 4, "E": 4},
        "vehicles": 850, "kind": "route", "netconvert": ["--tls.join", "true", "--tls.join-dist", "30"],
    },
    "star": {
        "begin": 43200,
        "nodes": {"X": (0, 0, "traffic_light"), "T": (0, 350, "traffic_light"), "TW": (-300, 350, "dead_end"),
                  "TN": (0, 650, "dead_end"),
                  **{f"R{k}": (round(400 * math.cos(math.radians(270 + 72 * k)), 1),
                               round(400 * math.sin(math.radians(270 + 72 * k)), 1), "dead_end")
                     for k in range(1, 5)}},
        "roads": [("T", "X", 2), ("TW", "T", 1), ("TN", "T", 1), *[(f"R{k}", "X", 2 if k % 2 else 1)
                                                                  for k in range(1, 5)]],
        "fringe": ["TW", "TN", "R1", "R2", "R3", "R4"],
        "weights": {},
        "vehicles": 800, "kind": "flow", "netconvert": [],
    },
}


def build_net(name: str, spec: dict, out: Path) -> Path:
    edges: list[tuple] = []
    for a, b, lanes in spec["roads"]:
        _two_way(edges, a, b, lanes)
    for a, b, lanes in spec.get("one_way", []):
        edges.append((f"{a}_{b}", a, b, lanes, 13.89))
    with tempfile.TemporaryDirectory() as tmp:
        nod, edg = Path(tmp) / "n.nod.xml", Path(tmp) / "e.edg.xml"
        nod.write_text("<nodes>\n" + "".join(f'    <node id="{n}" x="{x}" y="{y}" type="{t}"/>\n'
                                               for n, (x, y, t) in spec["nodes"].items()) + "</nodes>\n")
        edg.write_text("<edges>\n" + "".join(f'    <edge id="{e}" from="{a}" to="{b}" numLanes="{k}" speed="{v}"/>\n'
                                               for e, a, b, k, v in edges) + "</edges>\n")
        net = out / f"{name}.net.xml"
        cmd = [sumo_binary("netconvert"), "-n", str(nod), "-e", str(edg), "-o", str(net), "--no-warnings",
               "--tls.default-type", "static", "--junctions.join", "false", "--offset.disable-normalization", "true",
               *spec["netconvert"]]
        res = subprocess.run(cmd, capture_output=True, text=True)
        if res.returncode:
            raise RuntimeError(f"netconvert failed for {name}: {res.stderr.strip()}")
    return net


def fringe_edges(spec: dict) -> tuple[list[str], list[str]]:
    """Edges leaving each fringe node (origins) and entering it (destinations)."""
    out, into = [], []
    for a, b, _ in spec["roads"]:
        if a in spec["fringe"]:
            out.append(f"{a}_{b}")
            into.append(f"{b}_{a}")
        if b in spec["fringe"]:
            out.append(f"{b}_{a}")
            into.append(f"{a}_{b}")
    return out, into


def write_routes(name: str, spec: dict, out: Path, seed: int = 0) -> Path:
    rng = np.random.default_rng(seed)
    origins, dests = fringe_edges(spec)
    w = np.array([spec["weights"].get(e.split("_")[0], 1.0) for e in origins], float)
    begin, n = spec["begin"], spec["vehicles"]
    lines = ["<routes>", VTYPES.rstrip("\n")]
    if spec["kind"] == "flow":
        pairs = [(o, d) for o in origins for d in dests if o.split("_")[0] != d.split("_")[1]]
        for i, (o, d) in enumerate(pairs):
            rate = n / len(pairs) * (1.6 if i % 3 == 0 else 0.7)
            vt = "bus" if i % 11 == 0 else "car"
            lines.append(f'    <flow id="f{i}" type="{vt}" begin="{begin}" end="{begin + 3600}" from="{o}" to="{d}" '
                         f'vehsPerHour="{rate:.1f}" departLane="best" departSpeed="max"/>')
    else:
        times = np.sort(rng.uniform(begin, begin + 3600, n))
        if spec["kind"] == "route":
            lines.append('    <route id="through_e" edges="W_S1 S1_J1 J1_S2 S2_K K_E"/>')
            lines.append('    <route id="through_w" edges="E_K K_S2 S2_J2 J2_S1 S1_W"/>')
        for i, t in enumerate(times):
            vt = "bus" if i % 25 == 0 else "truck" if i % 17 == 0 else "car"
            if spec["kind"] == "route" and i % 4 == 0:
                lines.append(f'    <vehicle id="v{i}" type="{vt}" depart="{t:.2f}" route="through_{"ew"[i % 8 == 0]}" '
                             'departLane="best"/>')
                continue
            o = origins[rng.choice(len(origins), p=w / w.sum())]
            d = rng.choice([e for e in dests if e.split("_")[1] != o.split("_")[0]])
            lines.append(f'    <trip id="v{i}" type="{vt}" depart="{t:.2f}" from="{o}" to="{d}" departLane="best"/>')
    lines.append("</routes>")
    path = out / f"{name}.rou.xml"
    path.write_text("\n".join(lines) + "\n")
    return path


def write_config(name: str, spec: dict, out: Path) -> Path:
    path = out / f"{name}.sumocfg"
    path.write_text(f"""<configuration>
    <input>
        <net-file value="{name}.net.xml"/>
        <route-files value="{name}.rou.xml"/>
    </input>
    <time>
        <begin value="{spec['begin']}"/>
        <end value="{spec['begin'] + 3600}"/>
    </time>
</configuration>
""")
    return path


def build(name: str, root: Path) -> Path:
    spec = NETWORKS[name]
    out = root / name
    out.mkdir(parents=True, exist_ok=True)
    build_net(name, spec, out)
    write_routes(name, spec, out)
    return write_config(name, spec, out)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", default=str(HERE), help="root folder for the network folders")
    p.add_argument("names", nargs="*", default=list(NETWORKS), help="networks to build (default: all)")
    args = p.parse_args(argv)
    for name in args.names:
        print(f"wrote {build(name, Path(args.out))}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
