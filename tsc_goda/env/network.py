"""Mapping each traffic light's incoming lanes onto movements, and building its phase states.

A movement is (approach, turn): approach = the side a vehicle comes from (N, E, S, W, judged from the heading of
the incoming lane at the stop line), turn = L / T / R from SUMO's connection direction. The environment builds every
signal state itself from this map, so it works on any network whose TLSs have four approaches.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

from tsc_goda.errors import UsageError

APPROACHES = ("N", "E", "S", "W")
TURNS = ("L", "T", "R")
MOVEMENTS = tuple(a + t for a in APPROACHES for t in TURNS)  # 12, fixed order in every observation
PHASE_SETS = {
    8: ("WT+ET", "NT+ST", "WL+EL", "NL+SL", "WL+WT", "EL+ET", "SL+ST", "NL+NT"),
    4: ("WT+ET", "NT+ST", "WL+EL", "NL+SL"),
}
_DIR_TO_TURN = {"s": "T", "l": "L", "L": "L", "r": "R", "R": "R"}


def phase_movements(phase: str) -> tuple[str, ...]:
    return tuple(phase.split("+"))


@dataclass
class IntersectionMap:
    """Everything the environment needs about one controlled traffic light."""

    tls_id: str
    n_links: int
    movement_lanes: dict[str, list[str]]
    """movement -> incoming lanes serving it"""
    movement_out_lanes: dict[str, list[str]]
    """movement -> lanes of the downstream road"""
    link_movement: list[str | None]
    """link index -> movement (None for links that are not part of the 12 movements)"""
    lane_length: dict[str, float]
    speed_limit: float
    phases: tuple[str, ...]
    green_states: list[str] = field(default_factory=list)
    available: list[bool] = field(default_factory=list)
    """per phase: does at least one of its movements exist here (all True unless partial TLSs are allowed)"""

    @property
    def incoming_lanes(self) -> list[str]:
        return sorted({ln for lanes in self.movement_lanes.values() for ln in lanes})

    def yellow_state(self, from_phase: int, to_phase: int) -> str:
        """Links green in `from_phase` and red in `to_phase` turn yellow; right turns stay permissive."""
        old, new = self.green_states[from_phase], self.green_states[to_phase]
        return "".join("y" if o == "G" and n == "r" else o for o, n in zip(old, new, strict=True))


def _heading_approach(shape: list[tuple[float, float]]) -> str:
    (x0, y0), (x1, y1) = shape[-2], shape[-1]
    angle = math.degrees(math.atan2(y1 - y0, x1 - x0)) % 360
    # a vehicle heading east comes from the west, etc.
    return ("W", "S", "E", "N")[int(((angle + 45) % 360) // 90)]


PARTIAL_TLS_RULES = ("reject", "subset")


def build_maps(net_file: str | Path, n_phases: int = 8, tls_ids: list[str] | None = None,
               partial_tls: str = "reject") -> list[IntersectionMap]:
    """Read the network with sumolib and map every (selected) TLS.

    A TLS lacking a movement of the phase set (a 3-leg junction, say) is rejected (`partial_tls="reject"`), or
    (`"subset"`) controlled with the phases of which at least one movement exists: the others stay in the action
    space (so that one network serves every intersection) but are unavailable — `infos["action_mask"]` marks them
    and the environment holds the current phase when one is chosen. A TLS with fewer than two available phases is
    always rejected."""
    if partial_tls not in PARTIAL_TLS_RULES:
        raise UsageError(f"unknown partial-TLS rule '{partial_tls}'; valid: {', '.join(PARTIAL_TLS_RULES)}")
    import sumolib

    if n_phases not in PHASE_SETS:
        raise UsageError(f"unknown phase set '{n_phases}'; valid: 4, 8")
    try:
        net = sumolib.net.readNet(str(net_file), withPrograms=False, withInternal=False)
    except Exception as exc:  # noqa: BLE001 - sumolib raises bare SAX/Value errors on broken XML
        raise UsageError(f"cannot read SUMO network '{net_file}': {exc}") from exc
    all_tls = {t.getID(): t for t in net.getTrafficLights()}
    if not all_tls:
        raise UsageError(f"network '{net_file}' has no traffic lights to control")
    if tls_ids is not None:
        missing = [t for t in tls_ids if t not in all_tls]
        if missing:
            raise UsageError(f"unknown TLS '{missing[0]}'; valid: {', '.join(sorted(all_tls))}")
    phases = PHASE_SETS[n_phases]
    maps = []
    for tid in sorted(tls_ids if tls_ids is not None else all_tls):
        maps.append(_map_tls(all_tls[tid], phases, str(net_file), partial_tls == "subset"))
    return maps


def _map_tls(tls, phases: tuple[str, ...], net_file: str, partial: bool = False) -> IntersectionMap:
    tid = tls.getID()
    conns = tls.getConnections()  # [inLane, outLane, linkIndex]
    n_links = max(c[2] for c in conns) + 1
    link_movement: list[str | None] = [None] * n_links
    movement_lanes: dict[str, list[str]] = {m: [] for m in MOVEMENTS}
    movement_out: dict[str, list[str]] = {m: [] for m in MOVEMENTS}
    approach_of_edge: dict[str, str] = {}
    lane_length: dict[str, float] = {}
    speed = 0.0
    for in_lane, out_lane, link in conns:
        edge = in_lane.getEdge()
        approach = _heading_approach(in_lane.getShape())
        prev = approach_of_edge.setdefault(edge.getID(), approach)
        if prev != approach:
            raise UsageError(f"TLS '{tid}': incoming road '{edge.getID()}' has lanes from two directions")
        direction = next((c.getDirection() for c in in_lane.getOutgoing() if c.getToLane() == out_lane), "s")
        turn = _DIR_TO_TURN.get(direction)
        if turn is None:  # U-turns and partial turns are not part of the movement set
            continue
        movement = approach + turn
        link_movement[link] = movement
        if in_lane.getID() not in movement_lanes[movement]:
            movement_lanes[movement].append(in_lane.getID())
        for ln in out_lane.getEdge().getLanes():
            if ln.getID() not in movement_out[movement]:
                movement_out[movement].append(ln.getID())
            lane_length[ln.getID()] = ln.getLength()
        lane_length[in_lane.getID()] = in_lane.getLength()
        speed = max(speed, in_lane.getSpeed())
    edges_per_approach: dict[str, list[str]] = {}
    for e, a in approach_of_edge.items():
        edges_per_approach.setdefault(a, []).append(e)
    for a, es in edges_per_approach.items():
        if len(es) > 1:
            raise UsageError(f"TLS '{tid}': approach {a} has several incoming roads ({', '.join(sorted(es))}); "
                             "only one road per approach can be mapped onto the phase set")
    needed = sorted({m for p in phases for m in phase_movements(p)})
    missing = [m for m in needed if not movement_lanes[m]]
    available = [any(movement_lanes[m] for m in phase_movements(p)) for p in phases]
    if missing and partial and sum(available) >= 2:
        pass
    elif missing and partial:
        raise UsageError(f"TLS '{tid}' in '{net_file}' cannot be controlled: only {sum(available)} phase(s) of "
                         f"{', '.join(phases)} have an existing movement (missing {', '.join(missing)})")
    elif missing:
        raise UsageError(
            f"TLS '{tid}' in '{net_file}' cannot be controlled: no incoming lane serves movement(s) "
            f"{', '.join(missing)} needed by the phase set {', '.join(phases)} "
            f"(approaches found: {', '.join(sorted(edges_per_approach)) or 'none'}); "
            "use --partial-tls subset to control it with the phases that exist, or --tls to leave it alone")
    imap = IntersectionMap(tid, n_links, movement_lanes, movement_out, link_movement, lane_length, speed, phases,
                           available=available)
    for p in phases:
        green = set(phase_movements(p))
        state = []
        for m in link_movement:
            if m is None:
                state.append("r")
            elif m in green:
                state.append("G")
            elif m.endswith("R"):
                state.append("g")  # right turns always permitted, yielding
            else:
                state.append("r")
        imap.green_states.append("".join(state))
    return imap
