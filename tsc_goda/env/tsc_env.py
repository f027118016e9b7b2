"""PettingZoo ParallelEnv over SUMO: one agent per signalised intersection (agent id = TLS id).

Each decision step lasts `delta_time` simulated seconds. When an agent changes phase, the links that lose their
green show yellow for the first `yellow_time` seconds of the step; right turns are always permitted (`g`).
The episode ends by time: all agents are truncated at `num_seconds`, terminations are always False.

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
from tsc_goda.env.network import MOVEMENTS, build_maps
from tsc_goda.env.observations import (
    N_SEGMENTS,
    SEGMENT_LENGTH,
    AMPObservation,
    IntersectionState,
    get_observation,
    get_reward,
)
from tsc_goda.errors import UsageError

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

    def __init__(self, scenario: str | None = "jinan_1", *, net_file: str | None = None, route_file: str | None = None,
                 scenario_dir: str | None = None, observation: str = "amp", reward: str = "pressure",
                 delta_time: int = 15, yellow_time: int = 5, num_seconds: int | None = None, phases: int = 8,
                 seed: int = 0, backend: str = "libsumo", gui: bool = False, tls_ids: list[str] | None = None,
                 depart_offset: float = 10.0, time_to_teleport: int = 300, partial_tls: str = "reject",
                 sumo_args: tuple[str, ...] = (), warnings_log: str | None = None,
                 render_mode: str | None = None, travel_time_outputs: bool = True):
        if not 0 <= yellow_time < delta_time:
            raise UsageError(f"yellow_time must be in [0, delta_time); got {yellow_time} with delta_time {delta_time}")
        self.scenario = scenarios.resolve(scenario, net_file, route_file, scenario_dir)
        self.obs_fn = get_observation(observation)
        self._amp = AMPObservation()
        self.reward_fn = get_reward(reward)
        self.observation_name, self.reward_name = observation, reward
        self.delta_time, self.yellow_time, self.n_phases = int(delta_time), int(yellow_time), int(phases)
        self.num_seconds = int(num_seconds or self.scenario.num_seconds or 3600)
        if self.num_seconds % self.delta_time:
            raise UsageError(f"num_seconds ({self.num_seconds}) must be a multiple of delta_time ({self.delta_time})")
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
        self.maps = build_maps(self.scenario.net_file, self.n_phases, tls_ids, partial_tls)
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
        cmd = [sumo_binary("sumo-gui" if self.gui else "sumo"), "-n", str(self.scenario.net_file),
               "-r", str(self.scenario.route_file), "--seed", str(seed), "--begin", "0",
               "--end", str(self.num_seconds), "--step-length", "1", "--no-step-log", "true",
               "--time-to-teleport", str(self.time_to_teleport), "--collision.check-junctions", "true",
               "--duration-log.disable", "true"]
        if self.travel_time_outputs:
            cmd += ["--vehroute-output", str(self._outdir / "vehroute.xml"), "--vehroute-output.exit-times", "true",
                    "--vehroute-output.write-unfinished", "true",
                    "--tripinfo-output", str(self._outdir / "tripinfo.xml"),
                    "--tripinfo-output.write-unfinished", "true", "--tripinfo-output.write-undeparted", "true",
                    "--statistic-output", str(self._outdir / "statistics.xml")]
        # warnings are off unless asked for: then they go to `warnings_log` (and stderr) so unsafe greens show
        cmd += ["--error-log", str(self.warnings_log)] if self.warnings_log else ["--no-warnings", "true"]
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
            raise UsageError(f"SUMO could not load scenario '{self.scenario.name}' "
                             f"({self.scenario.net_file}, {self.scenario.route_file}): {exc}") from exc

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
                                      sim_time, self._controlled_edges)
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
        for m in self.maps:
            self.phase[m.tls_id] = m.available.index(True)
            self._sim.trafficlight.setRedYellowGreenState(m.tls_id, m.green_states[self.phase[m.tls_id]])
        self._measure()
        self.episode_count += 1
        return self._observations(), self._infos()

    def _advance(self, until: int) -> None:
        sim = self._sim.simulation
        while self.t < until:
            self._sim.simulationStep()
            self.t += 1
            self.arrived += sim.getArrivedNumber()
            self.departed += sim.getDepartedNumber()
            self.teleports += sim.getStartingTeleportNumber()

    def step(self, actions: dict):
        if not self.agents:
            raise RuntimeError("step() called after the episode ended; call reset()")
        tl = self._sim.trafficlight
        changed = []
        for a in self.agents:
            act = int(actions[a])
            if not 0 <= act < self.n_phases:
                raise ValueError(f"action {act} for agent {a} is outside the phase set 0..{self.n_phases - 1}")
            if not self.map_of[a].available[act]:
                act = self.phase[a]  # an unavailable phase of a partial TLS: hold the current one
            if act != self.phase[a]:
                changed.append((a, act))
                if self.yellow_time > 0:
                    tl.setRedYellowGreenState(a, self.map_of[a].yellow_state(self.phase[a], act))
                else:
                    tl.setRedYellowGreenState(a, self.map_of[a].green_states[act])
        start = self.t
        if changed and self.yellow_time > 0:
            self._advance(start + self.yellow_time)
            for a, act in changed:
                tl.setRedYellowGreenState(a, self.map_of[a].green_states[act])
        for a, act in changed:
            self.phase[a] = act
        self._advance(start + self.delta_time)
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
        idx = {mv: i for i, mv in enumerate(MOVEMENTS)}
        self._phase_mov = {m.tls_id: [[idx[x] for x in p.split("+")] for p in m.phases] for m in self.maps}

    def map_of_lane(self, lane_id: str):
        return next(m for m in self.maps if lane_id in m.lane_length)

    def _measure(self) -> None:
        lane, veh = self._sim.lane, self._sim.vehicle
        halting = np.array([lane.getLastStepHaltingNumber(ln) for ln in self._lanes], dtype=float)
        lane_idx, pos, speed = [], [], []
        for j, ln in enumerate(self._in_lanes):
            for vid in lane.getLastStepVehicleIDs(ln):
                lane_idx.append(j)
                pos.append(veh.getLanePosition(vid))
                speed.append(veh.getSpeed(vid))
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
            phase_mov = self._phase_mov[m.tls_id]
            infos[m.tls_id] = {
                "time": self.t,
                "phase": st.phase,
                "queue": float(st.queue_in.sum()),
                "pressure": float(ep.sum()),
                "phase_pressure": np.where(m.available, [ep[ix].sum() for ix in phase_mov], -np.inf),
                "phase_varaiya_pressure": np.where(m.available, [vp[ix].sum() for ix in phase_mov], -np.inf),
                "action_mask": np.array(m.available, dtype=np.int8),  # Gymnasium's mask convention: int8, 1 = allowed
                "phase_running_demand": np.array([st.running[ix].sum() for ix in phase_mov]),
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


def parallel_env(scenario: str | None = "jinan_1", **kwargs) -> TrafficSignalEnv:
    """`tsc_goda.env.parallel_env(scenario="jinan_1", observation="amp", reward="pressure", delta_time=15,
    yellow_time=5, num_seconds=3600, phases=8, seed=0, ...)`: see `TrafficSignalEnv`."""
    return TrafficSignalEnv(scenario, **kwargs)
