"""Mapping each traffic light's incoming lanes onto movements, and building its phase states.

A movement is (approach, turn): approach = the side a vehicle comes from (N, E, S, W: the 90-degree sector of the
incoming lane's heading at the stop line, so several roads from one side are one approach), turn = L / T / R from
SUMO's connection direction (a U-turn counts with the left turn, which it is served with). A movement that does not
exist at a junction (a 3-leg junction's missing leg) is an empty lane list: zero in every observation.

The phases a TLS is controlled with come from one of two sources:
- a movement phase set (`phases=4` or `8`, the embedded grids'): the environment builds every signal state from the
  movement map. A right turn is always permitted (`g`); a left turn on a lane it shares with the through movement is
  permitted (`g`) while the through is green, so the lane's head vehicle never blocks it; U-turns go with the left.
- the TLS's own program (`phases="program"`, the default on a user's network): the actions are the program's green
  phases (a phase with a `G`/`g` that is not a yellow transition, duplicates merged), each with its program state;
  the yellow on a change is built per link from what loses green, and the program's all-red clearance, where it has
  one, follows it. TLSs with fewer green phases than the network's largest count have the rest masked.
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
_DIR_TO_TURN = {"s": "T", "l": "L", "L": "L", "t": "L", "r": "R", "R": "R"}  # a U-turn ("t") goes with the left
PROGRAM = "program"
PHASE_SOURCES = (4, 8, PROGRAM)
GREEN, YELLOW = "Gg", "yYu"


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
    """per phase: does it exist here (a movement set's phase with an existing movement; a program's green phase)"""
    phase_movements: list[list[int]] = field(default_factory=list)
    """per phase: indices (into MOVEMENTS) of the movements it serves (a movement set's: the movements it names, summed
    for its pressure; a program phase's: every movement with a G or g link, while its pressure sums the lanes its
    green links connect, so that two roads merged into one approach stay apart)"""
    red_time: int = 0
    """all-red clearance seconds after the yellow of a change (the program's all-red phase; 0 without one)"""
    link_lane: list[str | None] = field(default_factory=list)
    """link index -> its incoming lane"""
    link_out_road: list[list[str]] = field(default_factory=list)
    """link index -> the lanes of its downstream road"""
    trap_vias: list[str] = field(default_factory=list)
    """internal (via) lanes of the links that lead into a road between two nodes of this TLS (a joined cluster's
    internal road): a vehicle halted there waits at a link of this same TLS, inside the junction"""
    lane_speed: dict[str, float] = field(default_factory=dict)
    """incoming lane -> its speed limit (m/s): its free-flow time for the delay metric"""
    program: dict | None = None
    """with program phases: {"id": programID, "phases": [[state, duration], ...], "green": program phase index ->
    action (-1 for a transition)}, to hand the TLS back to its own program"""

    @property
    def incoming_lanes(self) -> list[str]:
        return sorted({ln for lanes in self.movement_lanes.values() for ln in lanes})

    def yellow_state(self, from_phase: int, to_phase: int) -> str:
        """Links green in `from_phase` and red in `to_phase` turn yellow; right turns stay permissive."""
        return transition_state(self.green_states[from_phase], self.green_states[to_phase])


def transition_state(shown: str, target: str, red: bool = False) -> str:
    """The signal state between the one `shown` and a `target` green: a link green in both keeps its green, a link
    losing its green (or already yellow) shows yellow (`red`: red, the all-red clearance after the yellow), every
    other link red until the target is shown."""
    out = []
    for c, n in zip(shown, target, strict=True):
        if c in GREEN and n in GREEN:
            out.append(c)
        elif c in GREEN + YELLOW and not red:
            out.append("y")
        else:
            out.append("r")
    return "".join(out)


def _heading_approach(shape: list[tuple[float, float]]) -> str:
    (x0, y0), (x1, y1) = shape[-2], shape[-1]
    angle = math.degrees(math.atan2(y1 - y0, x1 - x0)) % 360
    # a vehicle heading east comes from the west, etc.
    return ("W", "S", "E", "N")[int(((angle + 45) % 360) // 90)]


PARTIAL_TLS_RULES = ("reject", "subset")


def loaded_programs(additional_files=()) -> dict[str, tuple[str, list[tuple[str, int]]]]:
    """TLS id -> (programID, [(state, duration), ...]) of the `<tlLogic>`s in additional files: the program SUMO runs
    for a TLS is the last one it loads (the net's first, then the additional files in their order)."""
    import gzip
    import xml.etree.ElementTree as ET

    out = {}
    for path in additional_files:
        try:
            with open(path, "rb") as raw:
                gz = raw.read(2) == b"\x1f\x8b"  # SUMO reads gzipped files whatever their name
            with (gzip.open if gz else open)(path, "rb") as f:
                for _, el in ET.iterparse(f):
                    if el.tag == "tlLogic":
                        phases = [(ph.get("state"), int(round(float(ph.get("duration"))))) for ph in el.iter("phase")]
                        out[el.get("id")] = (el.get("programID", "0"), phases)
                        el.clear()
                    elif el.tag not in ("phase", "param", "condition", "assignment", "function"):
                        el.clear()  # polygons, detectors, ...: not kept
        except (OSError, EOFError, ET.ParseError) as exc:
            raise UsageError(f"cannot read additional file '{path}': {exc}") from exc
    return out


def build_maps(net_file: str | Path, n_phases: int | str = 8, tls_ids: list[str] | None = None,
               partial_tls: str = "reject", additional_files=()) -> list[IntersectionMap]:
    """Read the network with sumolib and map every (selected) TLS.

    With a movement phase set, a TLS lacking a movement of the set (a 3-leg junction, say) is rejected
    (`partial_tls="reject"`), or (`"subset"`) controlled with the phases of which at least one movement exists: the
    others stay in the action space (so that one network serves every intersection) but are unavailable —
    `infos["action_mask"]` marks them and the environment holds the current phase when one is chosen. A TLS with
    fewer than two available phases is always rejected. With `n_phases="program"` every TLS with at least one green
    phase in its program is controlled with its own phases: the program SUMO runs, the net's or the last one an
    additional file loads (`additional_files`)."""
    if partial_tls not in PARTIAL_TLS_RULES:
        raise UsageError(f"unknown partial-TLS rule '{partial_tls}'; valid: {', '.join(PARTIAL_TLS_RULES)}")
    import sumolib

    if n_phases not in PHASE_SOURCES:
        raise UsageError(f"unknown phase set '{n_phases}'; valid: 4, 8, program")
    try:
        net = sumolib.net.readNet(str(net_file), withPrograms=n_phases == PROGRAM, withInternal=False)
    except Exception as exc:  # noqa: BLE001 - sumolib raises bare SAX/Value errors on broken XML
        raise UsageError(f"cannot read SUMO network '{net_file}': {exc}") from exc
    all_tls = {t.getID(): t for t in net.getTrafficLights()}
    if not all_tls:
        raise UsageError(f"network '{net_file}' has no traffic lights to control")
    if tls_ids is not None:
        missing = [t for t in tls_ids if t not in all_tls]
        if missing:
            raise UsageError(f"unknown TLS '{missing[0]}'; valid: {', '.join(sorted(all_tls))}")
    chosen = sorted(tls_ids if tls_ids is not None else all_tls)
    if n_phases == PROGRAM:
        loaded = loaded_programs(additional_files)
        maps = [_map_program(all_tls[tid], str(net_file), loaded.get(tid)) for tid in chosen]
        width = max(len(m.green_states) for m in maps)
        names = tuple(f"p{k}" for k in range(width))
        for m in maps:  # one action space for the network: the largest phase count, the rest masked
            n = len(m.green_states)
            m.phases, m.available = names, [k < n for k in range(width)]
            m.phase_movements += [[] for _ in range(width - n)]
        return maps
    phases = PHASE_SETS[n_phases]
    return [_map_tls(all_tls[tid], phases, str(net_file), partial_tls == "subset") for tid in chosen]


def _movement_map(tls) -> dict:
    """The movement of every link of a TLS, its incoming and downstream lanes: approaches by heading sector (several
    roads from one side are one approach), turns from SUMO's connection direction (a U-turn with the left)."""
    conns = tls.getConnections()  # [inLane, outLane, linkIndex]
    if not conns:
        raise UsageError(f"TLS '{tls.getID()}' controls no connection between lanes: nothing to control")
    n_links = max(c[2] for c in conns) + 1
    link_movement: list[str | None] = [None] * n_links
    link_lane: list[str | None] = [None] * n_links
    link_out_road: list[list[str]] = [[] for _ in range(n_links)]
    movement_lanes: dict[str, list[str]] = {m: [] for m in MOVEMENTS}
    movement_out: dict[str, list[str]] = {m: [] for m in MOVEMENTS}
    lane_length: dict[str, float] = {}
    lane_speed: dict[str, float] = {}
    speed = 0.0
    in_edges = {in_lane.getEdge().getID() for in_lane, _, _ in conns}
    trap_vias: list[str] = []
    for in_lane, out_lane, link in conns:
        if out_lane.getEdge().getID() in in_edges:  # a road inside a joined cluster: its links are this TLS's too
            via = next((c.getViaLaneID() for c in in_lane.getOutgoing() if c.getToLane() == out_lane), "")
            if via and via not in trap_vias:
                trap_vias.append(via)
        direction = next((c.getDirection() for c in in_lane.getOutgoing() if c.getToLane() == out_lane), "s")
        turn = _DIR_TO_TURN.get(direction)
        if turn is None:  # an invalid or unknown direction: the link is driven by its program state alone
            continue
        movement = _heading_approach(in_lane.getShape()) + turn
        link_movement[link], link_lane[link] = movement, in_lane.getID()
        link_out_road[link] = [ln.getID() for ln in out_lane.getEdge().getLanes()]
        if in_lane.getID() not in movement_lanes[movement]:
            movement_lanes[movement].append(in_lane.getID())
        for ln in out_lane.getEdge().getLanes():
            if ln.getID() not in movement_out[movement]:
                movement_out[movement].append(ln.getID())
            lane_length[ln.getID()] = ln.getLength()
        lane_length[in_lane.getID()] = in_lane.getLength()
        lane_speed[in_lane.getID()] = in_lane.getSpeed()
        speed = max(speed, in_lane.getSpeed())
    return dict(n_links=n_links, link_movement=link_movement, link_lane=link_lane, link_out_road=link_out_road,
                trap_vias=trap_vias, movement_lanes=movement_lanes,
                movement_out=movement_out, lane_length=lane_length, speed=speed, lane_speed=lane_speed)


def _served(state: str, link_movement: list[str | None]) -> list[int]:
    """Indices of the movements a state gives green (any of their links G or g)."""
    idx = {m: i for i, m in enumerate(MOVEMENTS)}
    return sorted({idx[m] for c, m in zip(state, link_movement, strict=True) if c in GREEN and m is not None})


def _map_program(tls, net_file: str, loaded: tuple[str, list] | None = None) -> IntersectionMap:
    """A TLS controlled with the green phases of the program SUMO runs for it: `loaded` (programID, phases) from an
    additional file, else the net file's (the last one it defines, as SUMO loads them)."""
    tid = tls.getID()
    mm = _movement_map(tls)
    programs = tls.getPrograms()
    if loaded is not None:
        pid, phases = loaded
    elif programs:
        pid = list(programs)[-1]
        phases = [(ph.state, int(round(float(ph.duration)))) for ph in programs[pid].getPhases()]
    else:
        raise UsageError(f"TLS '{tid}' in '{net_file}' has no signal program to take its phases from")
    greens: list[str] = []
    for state, _ in phases:
        if any(c in GREEN for c in state) and not any(c in YELLOW for c in state) and state not in greens:
            greens.append(state)
    if not greens:
        raise UsageError(f"TLS '{tid}' in '{net_file}' cannot be controlled: its program '{pid}' has no green phase "
                         "(every phase is yellow or red); use --tls to leave it alone")
    if len(greens[0]) < mm["n_links"]:
        raise UsageError(f"TLS '{tid}' in '{net_file}': its program's states have {len(greens[0])} links, its "
                         f"connections {mm['n_links']}")
    extra = len(greens[0]) - mm["n_links"]  # pedestrian crossings: driven by the program's states alone
    mm.update(n_links=len(greens[0]), link_movement=mm["link_movement"] + [None] * extra,
              link_lane=mm["link_lane"] + [None] * extra, link_out_road=mm["link_out_road"] + [[]] * extra)
    all_red = [d for state, d in phases if all(c in "rs" for c in state)]
    green_of = [greens.index(state) if state in greens else -1 for state, _ in phases]
    imap = IntersectionMap(tid, mm["n_links"], mm["movement_lanes"], mm["movement_out"], mm["link_movement"],
                           mm["lane_length"], mm["speed"], (), lane_speed=mm["lane_speed"], green_states=greens,
                           phase_movements=[_served(g, mm["link_movement"]) for g in greens],
                           red_time=max(all_red, default=0), link_lane=mm["link_lane"],
                           link_out_road=mm["link_out_road"], trap_vias=mm["trap_vias"],
                           program={"id": pid, "phases": [list(p) for p in phases], "green": green_of})
    return imap


def _map_tls(tls, phases: tuple[str, ...], net_file: str, partial: bool = False) -> IntersectionMap:
    tid = tls.getID()
    mm = _movement_map(tls)
    movement_lanes, link_movement = mm["movement_lanes"], mm["link_movement"]
    linked = {c[2] for c in tls.getConnections()}
    unknown = [i for i, m in enumerate(link_movement) if m is None and i in linked]
    if unknown:  # a movement set would keep such a link red for good
        raise UsageError(f"TLS '{tid}' in '{net_file}' cannot be controlled with the phase set {', '.join(phases)}: "
                         f"link(s) {', '.join(map(str, unknown))} have no turn direction SUMO names (s, l, r, t); "
                         "use --phases program to control it with its own program's phases, or --tls to leave it "
                         "alone")
    approaches = sorted({m[0] for m, lanes in movement_lanes.items() if lanes})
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
            f"(approaches found: {', '.join(approaches) or 'none'}); use --phases program to control it with its "
            "own program's phases, --partial-tls subset to control it with the phases that exist, or --tls to "
            "leave it alone")
    # lanes that also carry a through movement: a left turn there is permitted (g) while the through is green
    through_lanes = {ln for m, lanes in movement_lanes.items() if m.endswith("T") for ln in lanes}
    states = []
    for p in phases:
        green = set(phase_movements(p))
        state = []
        for m, lane in zip(link_movement, mm["link_lane"], strict=True):
            if m is None:
                state.append("r")
            elif m in green:
                state.append("G")
            elif m.endswith("R"):
                state.append("g")  # right turns always permitted, yielding
            elif m.endswith("L") and lane in through_lanes and f"{m[0]}T" in green:
                state.append("g")  # a shared lane's left, yielding, while its through is green
            else:
                state.append("r")
        states.append("".join(state))
    return IntersectionMap(tid, mm["n_links"], movement_lanes, mm["movement_out"], link_movement,
                           mm["lane_length"], mm["speed"], phases, lane_speed=mm["lane_speed"], green_states=states,
                           available=available,
                           phase_movements=[[MOVEMENTS.index(m) for m in phase_movements(p)] for p in phases],
                           trap_vias=mm["trap_vias"])
