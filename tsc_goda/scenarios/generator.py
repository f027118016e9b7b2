"""Reproducible Jinan-like / Hangzhou-like SUMO grids built with SUMO's own `netconvert`.

Geometry and demand statistics follow the public Jinan (3x4) and Hangzhou (4x4) datasets used throughout the
TSC literature (see the foundation issue / scenario READMEs). Node and road ids follow CityFlow's convention:
intersection `intersection_{col}_{row}` (1-based; column 0 / C+1 and row 0 / R+1 are the boundary dead ends) and
road `road_{col}_{row}_{heading}` leaving that node, heading 0 = east, 1 = north, 2 = west, 3 = south.
Lanes: 3 per approach, SUMO lane 0 (outermost) = right turn, 1 = through, 2 (innermost) = left; no U-turns.
"""

from __future__ import annotations

import hashlib
import json
import subprocess
import tempfile
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from tsc_goda._sumo import sumo_binary, sumo_version

SPEED = 11.111
VTYPE = dict(id="standard", length="5", minGap="2.5", accel="2.0", decel="4.5", maxSpeed="11.111", tau="2",
             sigma="0", speedDev="0")
HEADING_VEC = {0: (1, 0), 1: (0, 1), 2: (-1, 0), 3: (0, -1)}
HEADING_NAME = {0: "E", 1: "N", 2: "W", 3: "S"}
TURN_SHARES = {"through": 0.595, "right": 0.29, "left": 0.115}
MAX_ROUTE_EDGES = 17


@dataclass
class GridSpec:
    """One generated scenario: a grid and its demand."""

    name: str
    columns: int
    rows: int
    ew_length: float
    """spacing between intersections along x (east-west links), metres"""
    ns_length: float
    """spacing along y (north-south links), metres"""
    bins: list[int]
    """vehicles per 5-minute bin, in order"""
    heading_shares: dict[str, float]
    """share of vehicles entering east/west/north/south-bound (keys E, W, N, S)"""
    entries: dict[str, list[int]] | None = None
    """entry roads used per heading (column or row indices, 1-based); None = all"""
    entry_weights: dict[str, list[float]] | None = None
    """relative load of each used entry within its heading; None = even"""
    bin_seconds: int = 300
    seed: int = 0
    description: str = ""
    horizon: int | None = None
    """episode length in seconds (default: the demand's span)"""
    cv_target: float = 1.6
    """coefficient of variation of inter-arrival times per entry (over-dispersed: > 1)"""
    extra: dict = field(default_factory=dict)


_JINAN_SHARES = {"E": 1985 / 6295, "W": 800 / 6295, "N": 1852 / 6295, "S": 1658 / 6295}
_HZ_ENTRIES = {"E": [1, 2, 3, 4], "W": [2, 3], "S": [2, 3], "N": [2]}
_HZ_SHARES = {"E": 0.46, "W": 0.34, "N": 0.08, "S": 0.12}


def _jinan(name: str, bins: list[int], seed: int) -> GridSpec:
    return GridSpec(name, 4, 3, 400.0, 800.0, bins, _JINAN_SHARES, seed=seed,
                    description="Jinan-like 3x4 grid (12 signalised 4-leg intersections), all 14 entries loaded")


SPECS: dict[str, GridSpec] = {
    "jinan_1": _jinan("jinan_1", [509, 617, 584, 471, 256, 540, 591, 672, 489, 550, 521, 495], 1),
    "jinan_2": _jinan("jinan_2", [493, 444, 423, 387, 357, 348, 448, 343, 304, 318, 263, 237], 2),
    "jinan_3": _jinan("jinan_3", [544, 424, 466, 363, 486, 479, 497, 491, 429, 402, 447, 466], 3),
    "hangzhou_1": GridSpec(
        "hangzhou_1", 4, 4, 800.0, 600.0, [242, 272, 326, 333, 230, 258, 228, 217, 241, 212, 212, 212],
        _HZ_SHARES, entries=_HZ_ENTRIES, seed=4,
        description="Hangzhou-like 4x4 grid (16 signalised intersections), 9 of 16 entries, east-west dominated"),
    "hangzhou_2": GridSpec(
        "hangzhou_2", 4, 4, 800.0, 600.0, [225, 203, 288, 295, 312, 596, 469, 670, 943, 851, 986, 1146],
        {"E": 0.50, "W": 0.30, "N": 0.08, "S": 0.12}, entries=_HZ_ENTRIES,
        entry_weights={"E": [0.12, 0.70, 0.09, 0.09]}, seed=5,
        description="Hangzhou-like 4x4 grid, over-saturated by construction: one east-bound entry carries "
                    "~2,450 veh/h, so vehicles queue for insertion (reported as insertion_backlog)"),
    "single_intersection": GridSpec(
        "single_intersection", 1, 1, 300.0, 300.0, [30, 35, 30, 25], {"E": 0.3, "W": 0.3, "N": 0.2, "S": 0.2},
        bin_seconds=60, horizon=360, seed=6,
        description="One signalised 4-leg intersection with four minutes of demand, for fast tests"),
}


def node_id(col: int, row: int) -> str:
    return f"intersection_{col}_{row}"


def road_id(col: int, row: int, heading: int) -> str:
    return f"road_{col}_{row}_{heading}"


def _is_inner(spec: GridSpec, col: int, row: int) -> bool:
    return 1 <= col <= spec.columns and 1 <= row <= spec.rows


def _nodes(spec: GridSpec) -> list[tuple[int, int]]:
    nodes = [(c, r) for c in range(1, spec.columns + 1) for r in range(1, spec.rows + 1)]
    nodes += [(0, r) for r in range(1, spec.rows + 1)] + [(spec.columns + 1, r) for r in range(1, spec.rows + 1)]
    nodes += [(c, 0) for c in range(1, spec.columns + 1)] + [(c, spec.rows + 1) for c in range(1, spec.columns + 1)]
    return nodes


def _edges(spec: GridSpec) -> list[tuple[int, int, int]]:
    """(col, row, heading) of every road; a road leaves its node towards the neighbour in `heading`."""
    node_set = set(_nodes(spec))
    out = []
    for c, r in node_set:
        for h, (dc, dr) in HEADING_VEC.items():
            nb = (c + dc, r + dr)
            if nb in node_set and (_is_inner(spec, c, r) or _is_inner(spec, *nb)):
                out.append((c, r, h))
    return sorted(out)


def write_plain_xml(spec: GridSpec, folder: Path) -> list[Path]:
    nod = ['<nodes>']
    for c, r in sorted(_nodes(spec)):
        kind = "traffic_light" if _is_inner(spec, c, r) else "dead_end"
        nod.append(f'  <node id="{node_id(c, r)}" x="{c * spec.ew_length:.2f}" y="{r * spec.ns_length:.2f}" '
                   f'type="{kind}"/>')
    nod.append('</nodes>')
    edg = ['<edges>']
    con = ['<connections>']
    for c, r, h in _edges(spec):
        dc, dr = HEADING_VEC[h]
        edg.append(f'  <edge id="{road_id(c, r, h)}" from="{node_id(c, r)}" to="{node_id(c + dc, r + dr)}" '
                   f'numLanes="3" speed="{SPEED}" width="4"/>')
        to_c, to_r = c + dc, r + dr
        if not _is_inner(spec, to_c, to_r):
            continue
        # lane 0 = right (heading-1), lane 1 = through, lane 2 = left (heading+1)
        for lane, turn in ((0, 3), (1, 0), (2, 1)):
            nh = (h + turn) % 4
            ndc, ndr = HEADING_VEC[nh]
            if (to_c + ndc, to_r + ndr) in set(_nodes(spec)):
                con.append(f'  <connection from="{road_id(c, r, h)}" to="{road_id(to_c, to_r, nh)}" '
                           f'fromLane="{lane}" toLane="{lane}"/>')
    edg.append('</edges>')
    con.append('</connections>')
    paths = []
    for suffix, lines in ((".nod.xml", nod), (".edg.xml", edg), (".con.xml", con)):
        p = folder / f"{spec.name}{suffix}"
        p.write_text("\n".join(lines) + "\n")
        paths.append(p)
    return paths


def build_network(spec: GridSpec, out_net: Path) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        nod, edg, con = write_plain_xml(spec, Path(tmp))
        cmd = [sumo_binary("netconvert"), "-n", str(nod), "-e", str(edg), "-x", str(con), "-o", str(out_net),
               "--no-turnarounds", "true", "--offset.disable-normalization", "true", "--tls.default-type", "static",
               "--junctions.corner-detail", "5", "--precision", "3", "--default.lanewidth", "4", "--no-warnings", "true"]
        res = subprocess.run(cmd, capture_output=True, text=True)
        if res.returncode != 0:
            raise RuntimeError(f"netconvert failed for {spec.name}: {res.stderr.strip()}")


def _entries(spec: GridSpec) -> dict[str, list[tuple[int, int, int]]]:
    """Entry roads per heading as (col, row, heading) of the road leaving the boundary node."""
    all_entries = {
        "E": [(0, r, 0) for r in range(1, spec.rows + 1)],
        "W": [(spec.columns + 1, r, 2) for r in range(1, spec.rows + 1)],
        "N": [(c, 0, 1) for c in range(1, spec.columns + 1)],
        "S": [(c, spec.rows + 1, 3) for c in range(1, spec.columns + 1)],
    }
    if spec.entries is None:
        return all_entries
    out = {}
    for hd, idx in spec.entries.items():
        out[hd] = [e for e in all_entries[hd] if (e[1] if hd in "EW" else e[0]) in idx]
    return out


def _route(spec: GridSpec, entry: tuple[int, int, int], rng: np.random.Generator) -> list[str]:
    """Random walk with the measured turn shares until the vehicle leaves the grid; no U-turns."""
    turns = np.array([0, 3, 1])  # through, right, left as heading offsets
    probs = np.array([TURN_SHARES["through"], TURN_SHARES["right"], TURN_SHARES["left"]])
    node_set = set(_nodes(spec))
    while True:
        c, r, h = entry
        edges = [road_id(c, r, h)]
        while True:
            dc, dr = HEADING_VEC[h]
            c, r = c + dc, r + dr
            if not _is_inner(spec, c, r):
                break
            h = int((h + rng.choice(turns, p=probs)) % 4)
            edges.append(road_id(c, r, h))
            ndc, ndr = HEADING_VEC[h]
            assert (c + ndc, r + ndr) in node_set
        if len(edges) <= MAX_ROUTE_EDGES:
            return edges


def _arrival_times(n: int, start: float, length: float, cv: float, rng: np.random.Generator) -> np.ndarray:
    """n arrival times in [start, start+length): gamma renewal gaps (shape 1/cv^2) rescaled to the bin."""
    if n == 0:
        return np.zeros(0)
    k = 1.0 / cv**2
    gaps = rng.gamma(k, 1.0, size=n + 1)
    times = np.cumsum(gaps)[:-1] / gaps.sum()
    return start + times * length


def generate_demand(spec: GridSpec) -> list[tuple[float, str, list[str]]]:
    """(depart, entry heading, edges) per vehicle, sorted by departure."""
    rng = np.random.default_rng(spec.seed)
    entries = _entries(spec)
    headings = list(entries)
    shares = np.array([spec.heading_shares[hd] for hd in headings])
    shares /= shares.sum()
    vehicles = []
    for b, count in enumerate(spec.bins):
        per_heading = rng.multinomial(count, shares)
        for hd, n_hd in zip(headings, per_heading, strict=True):
            w = np.array((spec.entry_weights or {}).get(hd, [1.0] * len(entries[hd])), dtype=float)
            per_entry = rng.multinomial(n_hd, w / w.sum())
            for entry, n in zip(entries[hd], per_entry, strict=True):
                for t in _arrival_times(int(n), b * spec.bin_seconds, spec.bin_seconds, spec.cv_target, rng):
                    vehicles.append((float(t), hd, _route(spec, entry, rng)))
    vehicles.sort(key=lambda v: v[0])
    return vehicles


def write_routes(spec: GridSpec, path: Path) -> dict:
    vehicles = generate_demand(spec)
    vt = " ".join(f'{k}="{v}"' for k, v in VTYPE.items())
    lines = ['<routes>', f'  <vType {vt}/>']
    for i, (t, _, edges) in enumerate(vehicles):
        lines.append(f'  <vehicle id="flow_{i}" type="standard" depart="{t:.2f}" departLane="best" '
                     f'departSpeed="max"><route edges="{" ".join(edges)}"/></vehicle>')
    lines.append('</routes>')
    path.write_text("\n".join(lines) + "\n")
    return demand_summary(spec, vehicles)


def demand_summary(spec: GridSpec, vehicles: list[tuple[float, str, list[str]]]) -> dict:
    departs = np.array([v[0] for v in vehicles])
    lengths = np.array([len(v[2]) for v in vehicles])
    counts, _ = np.histogram(departs, bins=len(spec.bins), range=(0, len(spec.bins) * spec.bin_seconds))
    turns = {"through": 0, "left": 0, "right": 0}
    for _, _, edges in vehicles:
        hs = [int(e.rsplit("_", 1)[1]) for e in edges]
        for a, b in zip(hs[:-1], hs[1:], strict=False):
            turns[{0: "through", 1: "left", 3: "right"}[(b - a) % 4]] += 1
    n_turn = max(sum(turns.values()), 1)
    # per-entry inter-arrival coefficient of variation, averaged over entries with enough vehicles
    cvs = []
    by_entry: dict[str, list[float]] = {}
    for t, _, edges in vehicles:
        by_entry.setdefault(edges[0], []).append(t)
    for ts in by_entry.values():
        if len(ts) > 20:
            gaps = np.diff(np.sort(ts))
            cvs.append(float(gaps.std() / gaps.mean()))
    return {
        "vehicles": len(vehicles),
        "vehicles_per_bin": counts.tolist(),
        "entering_by_heading": {hd: sum(1 for v in vehicles if v[1] == hd) for hd in "EWNS"},
        "entries_used": len(by_entry),
        "turn_shares": {k: round(v / n_turn, 3) for k, v in turns.items()},
        "route_edges_min_max_mode": [int(lengths.min()), int(lengths.max()), int(np.bincount(lengths).argmax())],
        "interarrival_cv_mean": round(float(np.mean(cvs)), 3) if cvs else None,
    }


def sha256(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def build_scenario(name: str, out_root: Path) -> Path:
    """(Re)generate one scenario folder: .net.xml, .rou.xml, .sumocfg, scenario.json and README.md."""
    spec = SPECS[name]
    folder = Path(out_root) / name
    folder.mkdir(parents=True, exist_ok=True)
    net, rou, cfg = folder / f"{name}.net.xml", folder / f"{name}.rou.xml", folder / f"{name}.sumocfg"
    build_network(spec, net)
    summary = write_routes(spec, rou)
    horizon = spec.horizon or len(spec.bins) * spec.bin_seconds
    cfg.write_text(
        "<configuration>\n  <input>\n"
        f'    <net-file value="{net.name}"/>\n    <route-files value="{rou.name}"/>\n'
        f'  </input>\n  <time>\n    <begin value="0"/>\n    <end value="{horizon}"/>\n  </time>\n'
        '</configuration>\n')
    tls = [node_id(c, r) for r in range(1, spec.rows + 1) for c in range(1, spec.columns + 1)]
    meta = {"name": name, "generator": "tsc_goda.scenarios.generator", "sumo_version": sumo_version(),
            "spec": {k: v for k, v in asdict(spec).items() if k != "extra"}, "num_seconds": horizon,
            "tls_ids": tls, "demand": summary, "net_sha256": sha256(net), "routes_sha256": sha256(rou)}
    (folder / "scenario.json").write_text(json.dumps(meta, indent=2) + "\n")
    (folder / "README.md").write_text(_readme(spec, meta))
    return folder


def _readme(spec: GridSpec, meta: dict) -> str:
    d = meta["demand"]
    from tsc_goda.env.network import PHASE_SETS

    phases = "\n".join(f"{i}. {p}" for i, p in enumerate(PHASE_SETS[8]))
    return f"""# {spec.name}

{spec.description}.

- Source: generated by `python -m tsc_goda.scenarios build {spec.name}` (seed {spec.seed}) with SUMO's
  `netconvert` {meta['sumo_version']}; statistics modelled on the public Jinan/Hangzhou datasets.
- Grid: {spec.columns} columns x {spec.rows} rows; east-west links {spec.ew_length:.0f} m, north-south links
  {spec.ns_length:.0f} m; entry/exit roads as long as the spacing in their direction.
- Lanes: 3 per approach, 4 m wide; lane 0 (outer) right, lane 1 through, lane 2 (inner) left; no U-turns;
  speed limit 11.111 m/s.
- Vehicles: length 5 m, minGap 2.5 m, accel 2.0, decel 4.5 m/s^2, max speed 11.111 m/s, tau 2 s, sigma 0.
- Demand: {d['vehicles']} vehicles over {len(spec.bins) * spec.bin_seconds} s (episode {meta['num_seconds']} s); per {spec.bin_seconds}-s bin:
  {' '.join(map(str, d['vehicles_per_bin']))}.
  Entering by heading (E/W/N/S-bound): {'/'.join(str(d['entering_by_heading'][h]) for h in 'EWNS')};
  entries used: {d['entries_used']}; turn shares: {d['turn_shares']};
  route length in roads (min, max, mode): {d['route_edges_min_max_mode']};
  mean inter-arrival coefficient of variation per entry: {d['interarrival_cv_mean']}.
- TLS ids ({len(meta['tls_ids'])}): {', '.join(meta['tls_ids'])}.
- Phase set (`phases=8`; `phases=4` uses the first four; right turns always permitted; yellow inserted by the
  environment):
{phases}
"""
