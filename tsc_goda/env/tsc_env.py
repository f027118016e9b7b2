"""PettingZoo ParallelEnv over SUMO: one agent per signalised intersection (agent id = TLS id).

Each decision step lasts `delta_time` simulated seconds. When an agent changes phase, the links that lose their
green show yellow for the first `yellow_time` seconds of the step (then red for the TLS's all-red clearance, where
its program has one). The episode starts at the scenario's `begin` and ends by time: all agents are truncated
`num_seconds` later, terminations are always False.

With program phases (`phases="program"`, the default on a user's network) the action `RUN_PROGRAM` (-1) lets the
TLS run its own program for the step (it resumes where the program's clock stands, after a yellow), so a log of the
city's own plan is the plan itself; the phase recorded for such a step is the green phase shown longest in it.

At the end of an episode `last_episode_metrics` holds the travel-time metrics of `tsc_goda.env.metrics`, computed
from the vehroute / tripinfo / statistics files SUMO writes. Those outputs cost SUMO 11-29 % of its run; with
`travel_time_outputs=False` SUMO writes none (nothing else changes: the same simulation, the same transitions) and
the metrics are the counts the env reads every second anyway (inserted, arrived, teleports) - what a collection
run needs, whose behaviour controller is evaluated on its own.
"""

from __future__ import annotations

import atexit
import functools
import shutil
import tempfile
import warnings
from pathlib import Path

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from tsc_goda import cli, scenarios
from tsc_goda._sumo import load_backend, sumo_binary
from tsc_goda.env.metrics import episode_metrics
from tsc_goda.env.network import MOVEMENTS, PROGRAM, build_maps, transition_state
from tsc_goda.env.observations import (
    N_SEGMENTS,
    SEGMENT_LENGTH,
    AMPObservation,
    IntersectionState,
    get_observation,
    get_reward,
)
from tsc_goda.errors import UsageError

RUN_PROGRAM = -1
"""the action that lets a TLS run its own program for the step (program phases only)"""
SUMO_PREFIX = "tsc_goda_sumo"  # the temp-directory folders SUMO writes an episode's outputs into: SUMO_PREFIX-PID-TAG-*
_ACTIVE: list[TrafficSignalEnv] = []  # libsumo runs one simulation per process


def close_all() -> None:
    """Close every open simulation of this process (at exit too: a script that forgets `env.close()` leaves no
    SUMO output folder behind in the temp directory)."""
    for env in list(_ACTIVE):
        env.close()


atexit.register(close_all)


class TrafficSignalEnv(ParallelEnv):
    metadata = {"name": "tsc_goda_v0", "render_modes": ["human"], "is_parallelizable": True}

    def __init__(self, scenario: scenarios.Scenario, *, observation: str = "amp", reward: str = "pressure",
                 delta_time: int = 15, yellow_time: int = 5, num_seconds: int | None = None,
                 phases: int | str | None = None, seed: int = 0, backend: str = "libsumo", gui: bool = False,
                 tls_ids: list[str] | None = None, depart_offset: float = 10.0, time_to_teleport: int = 300,
                 partial_tls: str = "reject", sumo_args: tuple[str, ...] = (), warnings_log: str | None = None,
                 render_mode: str | None = None, travel_time_outputs: bool = True):
        """`scenario` is resolved already (`tsc_goda.scenarios.resolve`: its files, begin, end and whether it is a
        user's network); `parallel_env` resolves one from a name or files."""
        if not isinstance(scenario, scenarios.Scenario):
            raise TypeError(f"TrafficSignalEnv takes a resolved tsc_goda.scenarios.Scenario, got "
                            f"{type(scenario).__name__}; use tsc_goda.env.parallel_env for a name or files")
        if not 0 <= yellow_time < delta_time:
            raise UsageError(f"yellow_time must be in [0, delta_time); got {yellow_time} with delta_time {delta_time}")
        self.scenario = scenario
        self.begin = self.scenario.begin
        self.obs_fn = get_observation(observation)
        self._amp = AMPObservation()
        self.reward_fn = get_reward(reward)
        self.observation_name, self.reward_name = observation, reward
        self.delta_time, self.yellow_time = int(delta_time), int(yellow_time)
        # a user's network is controlled with its TLSs' own program phases unless a movement set is asked for
        self.phase_source = phases if phases is not None else PROGRAM if self.scenario.own_network else 8
        end = self.scenario.end
        self.num_seconds = int(num_seconds or self.scenario.num_seconds
                               or (end - self.begin if end is not None and end > self.begin else 3600))
        if self.num_seconds % self.delta_time:
            raise UsageError(f"num_seconds ({self.num_seconds}) must be a multiple of delta_time ({self.delta_time})")
        deps = self.scenario.departures  # read while resolving: a window without the files' traffic is refused
        if deps is not None and deps["first"] is not None:  # (none at all: vehicles may come through TraCI)
            self.scenario.check_horizon(self.num_seconds)
        self.seed_value = int(seed)
        # the module that will step the simulation, resolved now so that a log's metadata (written from an env
        # that never starts) names it: "traci" where libsumo was asked for but is not installed
        self.backend_name = load_backend("traci" if gui else backend).__name__
        self.gui = gui
        self.depart_offset, self.time_to_teleport = float(depart_offset), int(time_to_teleport)
        self.sumo_args = tuple(sumo_args)
        self.warnings_log = warnings_log
        self.travel_time_outputs = bool(travel_time_outputs)
        self.render_mode = render_mode
        self.maps = build_maps(self.scenario.net_file, self.phase_source, tls_ids, partial_tls,
                               self.scenario.additional_files)
        self.n_phases = len(self.maps[0].phases)
        for m in self.maps:
            if self.yellow_time + m.red_time >= self.delta_time:
                raise UsageError(f"TLS '{m.tls_id}': yellow ({self.yellow_time} s) + its all-red clearance "
                                 f"({m.red_time} s) leave no green in a {self.delta_time}-s step; raise --delta-time")
        self.map_of = {m.tls_id: m for m in self.maps}
        self.possible_agents = [m.tls_id for m in self.maps]
        self.agents: list[str] = []
        self.feature_specs = {m.tls_id: self.obs_fn.feature_spec(m, self.delta_time) for m in self.maps}
        self._spaces = {}
        for a, spec in self.feature_specs.items():
            low = np.array([f["low"] for f in spec], dtype=np.float32)
            high = np.array([f["high"] for f in spec], dtype=np.float32)
            self._spaces[a] = spaces.Box(low, high, dtype=np.float32)
        self._controlled_edges = {ln.rsplit("_", 1)[0] for m in self.maps for ln in m.incoming_lanes}
        # incoming road -> (its TLS, free-flow seconds on it: the longest of its lanes' length / speed limit), for the
        # delay per vehicle and intersection (metrics' per_intersection_delay)
        self._approaches = {}
        for m in self.maps:
            for ln in m.incoming_lanes:
                edge = ln.rsplit("_", 1)[0]
                free = m.lane_length[ln] / max(m.lane_speed.get(ln, m.speed_limit), 0.1)
                self._approaches[edge] = (m.tls_id, max(free, self._approaches.get(edge, ("", 0.0))[1]))
        self._index_lanes()
        self._sim = None
        self._outdir: Path | None = None
        self.last_episode_metrics: dict | None = None
        self.episode_count = 0

    # --- spaces -------------------------------------------------------------------------------------------------
    @functools.cache  # noqa: B019 - spaces must be the same object on every call
    def observation_space(self, agent: str) -> spaces.Box:
        return self._spaces[agent]

    @functools.cache  # noqa: B019
    def action_space(self, agent: str) -> spaces.Discrete:
        return spaces.Discrete(self.n_phases)

    @property
    def phase_names(self) -> list[str]:
        return list(self.maps[0].phases)

    def tls_phases(self) -> dict:
        """Per TLS, what each action shows: its signal state and the movements it serves (a program's phases differ
        between TLSs; a movement set's are the same everywhere), and the all-red clearance."""
        return {m.tls_id: {"states": list(m.green_states), "red_time": m.red_time,
                           "available": [bool(x) for x in m.available[:len(m.green_states)]],
                           "movements": [[MOVEMENTS[i] for i in mv] for mv in m.phase_movements[:len(m.green_states)]],
                           **({"program": m.program["id"]} if m.program else {})} for m in self.maps}

    def observation_spec(self) -> list[dict]:
        """Feature spec shared by all agents: bounds are the widest over the intersections."""
        specs = list(self.feature_specs.values())
        merged = []
        for i, f in enumerate(specs[0]):
            merged.append(dict(f, low=min(s[i]["low"] for s in specs), high=max(s[i]["high"] for s in specs)))
        return merged

    # --- simulation lifecycle ------------------------------------------------------------------------------------
    def _start(self, seed: int) -> None:
        for other in list(_ACTIVE):
            if other is not self and self.backend_name == "libsumo":
                other.close()
        # SUMO's outputs go in a folder named with this process's id; those of processes that no longer run (killed
        # outright, so their close() never ran) are removed first
        self._outdir = cli.owned_folder(Path(tempfile.gettempdir()), SUMO_PREFIX)
        _ACTIVE.append(self)  # from here on close() (close_all at exit or on a worker's SIGTERM) removes the folder
        sc = self.scenario
        cmd = [sumo_binary("sumo-gui" if self.gui else "sumo"), "-n", str(sc.net_file),
               "-r", ",".join(map(str, sc.route_files)), "--seed", str(seed), "--begin", str(self.begin),
               "--end", str(self.begin + self.num_seconds), "--step-length", "1", "--no-step-log", "true",
               "--time-to-teleport", str(self.time_to_teleport), "--duration-log.disable", "true"]
        if not sc.own_network:  # the generated grids are checked for collisions on junctions too; a user's network
            cmd += ["--collision.check-junctions", "true"]  # runs with SUMO's own default, as `sumo -c` runs it
        if self.travel_time_outputs:
            cmd += ["--vehroute-output", str(self._outdir / "vehroute.xml"), "--vehroute-output.exit-times", "true",
                    "--vehroute-output.write-unfinished", "true",
                    "--tripinfo-output", str(self._outdir / "tripinfo.xml"),
                    "--tripinfo-output.write-unfinished", "true", "--tripinfo-output.write-undeparted", "true",
                    "--statistic-output", str(self._outdir / "statistics.xml")]
        # warnings are off unless asked for: then they go to `warnings_log` (and stderr) so unsafe greens show
        cmd += ["--error-log", str(self.warnings_log)] if self.warnings_log else ["--no-warnings", "true"]
        if sc.additional_files:
            cmd += ["-a", ",".join(map(str, sc.additional_files))]
        if self.depart_offset > 0:
            cmd += ["--random-depart-offset", str(self.depart_offset)]
        if self.gui:
            cmd += ["--start", "true", "--quit-on-end", "true"]
        cmd += list(self.sumo_args)
        self._sim = load_backend(self.backend_name)
        try:
            self._sim.start(cmd)
        except Exception as exc:  # noqa: BLE001 - libsumo raises its own error types
            self._sim = None
            self.close()
            raise UsageError(f"SUMO could not load scenario '{sc.name}' "
                             f"({sc.net_file}, {', '.join(map(str, sc.route_files))}): {exc}") from exc
        self._trap_lanes = {m.tls_id: self._internal_chain(m.trap_vias) for m in self.maps if m.trap_vias}

    def _internal_chain(self, vias: list[str]) -> list[str]:
        """The via lanes and the internal lanes that follow them inside the junction (an internal junction splits a
        link's way across a junction into several lanes)."""
        seen, todo = [], list(vias)
        while todo:
            ln = todo.pop()
            if ln in seen:
                continue
            try:
                links = self._sim.lane.getLinks(ln)
            except Exception:  # noqa: BLE001 - no such lane (SUMO run with --no-internal-links): nothing to watch
                continue
            seen.append(ln)
            for link in links:
                todo += [x for x in (link[0], link[4]) if x and x.startswith(":")]
        return seen

    def _trapped(self, m) -> np.ndarray:
        """Per phase: vehicles halted inside the junction (on the way into a road between two nodes of this TLS)
        whose next signal is a link of this TLS showing red or yellow, counted for the phases that give that link
        green. Such a vehicle blocks the crossing it stands on until that link turns green."""
        out = np.zeros(len(m.available))
        lanes = self._trap_lanes.get(m.tls_id)
        if not lanes:
            return out
        veh = self._sim.vehicle
        links = []
        for ln in lanes:
            for vid in self._sim.lane.getLastStepVehicleIDs(ln):
                if veh.getSpeed(vid) < 0.1:
                    nxt = veh.getNextTLS(vid)
                    if nxt and nxt[0][0] == m.tls_id and nxt[0][3] not in "Gg":
                        links.append(nxt[0][1])
        for k, state in enumerate(m.green_states):
            out[k] = sum(state[i] in "Gg" for i in links)
        return out

    def close(self) -> None:
        try:
            if self._sim is not None:
                self._sim.close()
        finally:
            self._sim = None
            if self._outdir is not None:
                shutil.rmtree(self._outdir, ignore_errors=True)
                self._outdir = None
            if self in _ACTIVE:
                _ACTIVE.remove(self)

    def _finish_episode(self) -> dict:
        sim_time = float(self._sim.simulation.getTime())
        outdir = self._outdir
        self._sim.close()
        self._sim = None
        if self.travel_time_outputs:
            metrics = episode_metrics(outdir / "vehroute.xml", outdir / "tripinfo.xml", outdir / "statistics.xml",
                                      sim_time, self._controlled_edges, self._approaches)
        else:  # no outputs were written: the counts read every second (the same numbers SUMO's files would give)
            metrics = {"inserted": int(self.departed), "arrived": int(self.arrived),
                       "throughput": int(self.arrived), "teleports": int(self.teleports)}
        metrics["seed"] = self._episode_seed
        metrics["observations_out_of_bounds"] = self.out_of_bounds
        self.close()  # the output folder, and this env off the list of open ones
        self.last_episode_metrics = metrics
        return metrics

    # --- PettingZoo API ------------------------------------------------------------------------------------------
    def reset(self, seed: int | None = None, options: dict | None = None):
        self.close()
        self._episode_seed = self.seed_value if seed is None else int(seed)
        self._start(self._episode_seed)
        self.agents = list(self.possible_agents)
        self.t = 0
        self.step_count = 0
        self.phase = {a: 0 for a in self.agents}
        self.arrived = 0
        self.departed = 0
        self.teleports = 0
        self.out_of_bounds = 0
        self.following = {}  # agent -> True while its TLS runs its own program
        self._shown = {}  # agent -> seconds each green phase of its program was shown in the step
        self._clock = {}  # agent -> (program phase, seconds left in it, time) when the env took the TLS over
        tl = self._sim.trafficlight
        for m in self.maps:
            if m.program is not None:  # the TLS starts on its own program; the first action decides
                running = tl.getProgram(m.tls_id)
                if running != m.program["id"]:
                    self.close()
                    raise UsageError(f"TLS '{m.tls_id}' runs program '{running}', not '{m.program['id']}' whose "
                                     "phases the env took (the last one the net and additional files define); a "
                                     "program switch (WAUT) at the start is not supported")
                self.following[m.tls_id] = True
                green = m.program["green"][tl.getPhase(m.tls_id)]
                self.phase[m.tls_id] = max(green, 0)
                continue
            self.phase[m.tls_id] = m.available.index(True)
            tl.setRedYellowGreenState(m.tls_id, m.green_states[self.phase[m.tls_id]])
        self._measure()
        self.episode_count += 1
        return self._observations(), self._infos()

    def _advance(self, until: int) -> None:
        sim, tl = self._sim.simulation, self._sim.trafficlight
        following = [a for a in self.agents if self.following.get(a)]
        while self.t < until:
            self._sim.simulationStep()
            self.t += 1
            self.arrived += sim.getArrivedNumber()
            self.departed += sim.getDepartedNumber()
            self.teleports += sim.getStartingTeleportNumber()
            for a in following:  # seconds each green phase of a program is shown
                green = self.map_of[a].program["green"][tl.getPhase(a)]
                if green >= 0:
                    self._shown[a][green] += 1

    def _take_over(self, a: str) -> None:
        """The env drives TLS `a` from now on: note where its program's clock stands, to resume it there."""
        tl = self._sim.trafficlight
        now = self._sim.simulation.getTime()
        self._clock[a] = (tl.getPhase(a), tl.getNextSwitch(a) - now, now)
        self.following[a] = False

    def _program_clock(self, a: str, ahead: float = 0.0) -> tuple[int, float]:
        """(phase, seconds left in it) of TLS `a`'s program `ahead` seconds from now, had it run on since the env
        took the TLS over."""
        phases = self.map_of[a].program["phases"]
        idx, left, then = self._clock[a]
        elapsed = self._sim.simulation.getTime() + ahead - then
        while elapsed >= left:
            elapsed -= left
            idx = (idx + 1) % len(phases)
            left = phases[idx][1]
        return idx, left - elapsed

    def _program_phase_at(self, a: str, ahead: float) -> int:
        return self._program_clock(a, ahead)[0]

    def _resume_program(self, a: str) -> None:
        """Hand TLS `a` back to its program, at the phase and second its clock has reached since the take-over."""
        tl = self._sim.trafficlight
        idx, left = self._program_clock(a)
        tl.setProgram(a, self.map_of[a].program["id"])
        tl.setPhase(a, idx)
        tl.setPhaseDuration(a, left)
        self.following[a] = True

    def step(self, actions: dict):
        if not self.agents:
            raise RuntimeError("step() called after the episode ended; call reset()")
        tl = self._sim.trafficlight
        events: dict[int, list] = {}  # second of the step -> [(agent, state, or None to resume its program)]
        targets = {}
        for a in self.agents:
            m, act = self.map_of[a], int(actions[a])
            shown = tl.getRedYellowGreenState(a)
            if act == RUN_PROGRAM:
                if m.program is None:
                    raise ValueError(f"action {RUN_PROGRAM} (run the TLS's own program) for agent {a} needs "
                                     "program phases (phases='program')")
                if not self.following[a]:  # back to its plan: a yellow from what it shows, then the program
                    prog_state = m.program["phases"][self._program_phase_at(a, self.yellow_time)][0]
                    events.setdefault(0, []).append((a, transition_state(shown, prog_state)))
                    events.setdefault(self.yellow_time, []).append((a, None))
                continue
            if not 0 <= act < self.n_phases:
                raise ValueError(f"action {act} for agent {a} is outside the phase set 0..{self.n_phases - 1}")
            if not m.available[act]:
                act = self.phase[a]  # an unavailable phase of a partial TLS: hold the current one
            target = m.green_states[act]
            took_over = self.following.get(a, False)
            if took_over:
                self._take_over(a)
            targets[a] = act
            if shown == target:
                if took_over:  # the green it shows, held from now on: the state stops the program
                    events.setdefault(0, []).append((a, target))
                continue
            if self.yellow_time > 0 and transition_state(shown, target) != target:
                events.setdefault(0, []).append((a, transition_state(shown, target)))
                if m.red_time:
                    events.setdefault(self.yellow_time, []).append((a, transition_state(shown, target, red=True)))
                events.setdefault(self.yellow_time + m.red_time, []).append((a, target))
            else:
                events.setdefault(0, []).append((a, target))
        self._shown = {a: np.zeros(self.n_phases) for a in self.agents if self.map_of[a].program is not None}
        start = self.t
        for offset in sorted(events):
            self._advance(start + offset)
            for a, state in events[offset]:
                if state is None:
                    self._resume_program(a)
                else:
                    tl.setRedYellowGreenState(a, state)
        self._advance(start + self.delta_time)
        for a, act in targets.items():
            self.phase[a] = act
        for a, seconds in self._shown.items():  # the program's green shown longest (the later one on a tie)
            if self.following[a] and seconds.any():
                self.phase[a] = int(len(seconds) - 1 - np.argmax(seconds[::-1]))
        self.step_count += 1
        self._measure()
        obs, infos = self._observations(), self._infos()
        rewards = {a: float(self.reward_fn(self.states[a])) for a in self.agents}
        done = self.t >= self.num_seconds
        terminations = {a: False for a in self.agents}
        truncations = {a: done for a in self.agents}
        if done:
            metrics = self._finish_episode()
            for a in self.agents:
                infos[a]["episode"] = metrics
            self.agents = []
        return obs, rewards, terminations, truncations, infos

    # --- measurement ---------------------------------------------------------------------------------------------
    def _index_lanes(self) -> None:
        """Incidence matrices movement <- lane, so that each step queries every lane once and sums with numpy."""
        lanes: dict[str, int] = {}
        for m in self.maps:
            for mv in MOVEMENTS:
                for ln in m.movement_lanes[mv] + m.movement_out_lanes[mv]:
                    lanes.setdefault(ln, len(lanes))
        self._lanes = list(lanes)
        in_lanes: dict[str, int] = {}
        for m in self.maps:
            for ln in m.incoming_lanes:
                in_lanes.setdefault(ln, len(in_lanes))
        self._in_lanes = list(in_lanes)
        self._in_length = np.array([self.map_of_lane(ln).lane_length[ln] for ln in self._in_lanes])
        self._in_vmax = np.array([self.map_of_lane(ln).speed_limit for ln in self._in_lanes])
        self._mats = {}
        for m in self.maps:
            q_in = np.zeros((len(MOVEMENTS), len(lanes)))
            q_out = np.zeros((len(MOVEMENTS), len(lanes)))
            q_out_sum = np.zeros((len(MOVEMENTS), len(lanes)))
            veh = np.zeros((len(MOVEMENTS), len(in_lanes)))
            for i, mv in enumerate(MOVEMENTS):
                for ln in m.movement_lanes[mv]:
                    q_in[i, lanes[ln]] = 1.0
                    veh[i, in_lanes[ln]] = 1.0
                outs = m.movement_out_lanes[mv]
                for ln in outs:
                    q_out[i, lanes[ln]] = 1.0 / len(outs)
                    q_out_sum[i, lanes[ln]] = 1.0
            self._mats[m.tls_id] = (q_in, q_out, q_out_sum, veh)
        # each phase's movements as one index array (padded with index 12, a 0 appended to the 12 movements' values):
        # a row sum adds the same numbers in the same order as summing each phase's movements alone
        self._phase_mov = {}
        for m in self.maps:
            width = max((len(ix) for ix in m.phase_movements), default=0)
            self._phase_mov[m.tls_id] = np.array([list(ix) + [len(MOVEMENTS)] * (width - len(ix))
                                                  for ix in m.phase_movements], dtype=np.intp).reshape(
                len(m.phase_movements), width)
        # program phases: each phase's pressure over the lanes its green links connect (in, and downstream roads)
        self._phase_mats = {}
        for m in self.maps:
            if m.program is None:
                continue
            k_max = len(m.phases)
            p_in, p_out, p_out_sum = (np.zeros((k_max, len(lanes))) for _ in range(3))
            p_run = np.zeros((k_max, len(in_lanes)))
            for k, state in enumerate(m.green_states):
                # lanes with a protected green (G) in the phase; a phase with only permissive ones (g): those
                green = "G" if "G" in state else "Gg"
                served = [i for i, c in enumerate(state) if c in green and m.link_lane[i] is not None]
                for ln in {m.link_lane[i] for i in served}:
                    p_in[k, lanes[ln]] = 1.0
                    p_run[k, in_lanes[ln]] = 1.0
                for road in {tuple(m.link_out_road[i]) for i in served}:
                    for ln in road:
                        p_out[k, lanes[ln]] += 1.0 / len(road)
                        p_out_sum[k, lanes[ln]] = 1.0
            self._phase_mats[m.tls_id] = (p_in, p_out, p_out_sum, p_run)

    def map_of_lane(self, lane_id: str):
        return next(m for m in self.maps if lane_id in m.lane_length)

    def _measure(self) -> None:
        lane, veh = self._sim.lane, self._sim.vehicle
        halting = np.array([lane.getLastStepHaltingNumber(ln) for ln in self._lanes], dtype=float)
        lane_idx, pos, speed = [], [], []
        vehicles, position, velocity = lane.getLastStepVehicleIDs, veh.getLanePosition, veh.getSpeed
        for j, ln in enumerate(self._in_lanes):
            ids = vehicles(ln)
            lane_idx += [j] * len(ids)
            pos += [position(v) for v in ids]
            speed += [velocity(v) for v in ids]
        n_in = len(self._in_lanes)
        running = np.zeros(n_in)
        segs = np.zeros((n_in, N_SEGMENTS, 3))
        if lane_idx:
            j = np.array(lane_idx)
            dist = self._in_length[j] - np.array(pos)
            v = np.array(speed)
            moving = (v > 0.1) & (dist <= self._in_vmax[j] * self.delta_time)
            running = np.bincount(j[moving], minlength=n_in).astype(float)
            seg = np.floor(dist / SEGMENT_LENGTH).astype(int)
            ok = (seg >= 0) & (seg < N_SEGMENTS)
            ratio = np.minimum(v / self._in_vmax[j], 1.0)
            feats = np.stack([np.ones_like(ratio), 1.0 - ratio, ratio], axis=1)
            np.add.at(segs, (j[ok], seg[ok]), feats[ok])
        self._halting, self._running = halting, running
        self.states = {}
        for m in self.maps:
            q_in, q_out, q_out_sum, vm = self._mats[m.tls_id]
            self.states[m.tls_id] = IntersectionState(
                self.phase[m.tls_id], q_in @ halting, q_out @ halting, vm @ running,
                np.einsum("ml,lsf->msf", vm, segs), q_out_sum @ halting)

    def _observations(self) -> dict:
        """Observations as measured. A value outside the Box is a bug in its bounds: it is reported (a warning on
        its first occurrence in an episode, and `observations_out_of_bounds` in the episode metrics), never clipped
        away."""
        out = {}
        for m in self.maps:
            sp = self._spaces[m.tls_id]
            o = self.obs_fn.compute(self.states[m.tls_id], m)
            bad = (o < sp.low) | (o > sp.high)
            if bad.any():
                if not self.out_of_bounds:
                    i = int(np.flatnonzero(bad)[0])
                    name = self.feature_specs[m.tls_id][i]["name"]
                    warnings.warn(f"observation '{name}' of TLS '{m.tls_id}' at t={self.t} s is {o[i]:g}, outside its "
                                  f"bounds [{sp.low[i]:g}, {sp.high[i]:g}]; it is not clipped", RuntimeWarning,
                                  stacklevel=2)
                self.out_of_bounds += int(bad.sum())
            out[m.tls_id] = o
        return out

    def _infos(self) -> dict:
        """Per-agent measurements that controllers read whatever the observation is; `advanced_state` is the
        Advanced-MP / Advanced-CoLight state (the `amp` observation's vector: phase one-hot, efficient pressure and
        effective running vehicles per movement)."""
        infos = {}
        amp = self._amp
        for m in self.maps:
            st = self.states[m.tls_id]
            ep = st.efficient_pressure
            vp = st.pressure
            if m.tls_id in self._phase_mats:  # program phases: over the lanes each phase's green links connect
                p_in, p_out, p_out_sum, p_run = self._phase_mats[m.tls_id]
                h = self._halting
                phase_ep, phase_vp, demand = p_in @ h - p_out @ h, p_in @ h - p_out_sum @ h, p_run @ self._running
            else:  # a movement set: over the movements each phase names
                pad = self._phase_mov[m.tls_id]
                phase_ep, phase_vp, demand = (np.append(v, 0.0)[pad].sum(axis=1) for v in (ep, vp, st.running))
            infos[m.tls_id] = {
                "time": self.t,
                "phase": st.phase,
                "queue": float(st.queue_in.sum()),
                "pressure": float(ep.sum()),
                "phase_pressure": np.where(m.available, phase_ep, -np.inf),
                "phase_varaiya_pressure": np.where(m.available, phase_vp, -np.inf),
                "action_mask": np.array(m.available, dtype=np.int8),  # Gymnasium's mask convention: int8, 1 = allowed
                "phase_running_demand": demand,
                "phase_trapped": np.where(m.available, self._trapped(m), 0.0),
                "advanced_state": amp.compute(st, m),
                "throughput": self.arrived,
                "departed": self.departed,
                "teleports": self.teleports,
            }
        return infos

    def render(self):
        return None

    def state(self) -> np.ndarray:
        return np.concatenate([self._observations()[a] for a in self.possible_agents])


def parallel_env(scenario: str | scenarios.Scenario | None = "jinan_1", *, net_file: str | None = None,
                 route_file: str | None = None, scenario_dir: str | None = None, sumocfg: str | None = None,
                 begin: int | None = None, **kwargs) -> TrafficSignalEnv:
    """`tsc_goda.env.parallel_env(scenario="jinan_1", observation="amp", reward="pressure", delta_time=15,
    yellow_time=5, num_seconds=3600, phases=8, seed=0, ...)`: the scenario resolved once from an embedded name,
    `scenario_dir`, `sumocfg` or `net_file`/`route_file` (and `begin`), or given resolved; the other keywords are
    `TrafficSignalEnv`'s."""
    if not isinstance(scenario, scenarios.Scenario):
        scenario = scenarios.resolve(scenario, net_file, route_file, scenario_dir, sumocfg, begin)
    elif any(v is not None for v in (net_file, route_file, scenario_dir, sumocfg, begin)):
        raise UsageError("a resolved Scenario already names its files and begin; pass them to "
                         "tsc_goda.scenarios.resolve instead")
    return TrafficSignalEnv(scenario, **kwargs)
