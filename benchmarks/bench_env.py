"""Environment overhead on jinan_1, fixed-time control, one episode (an hour), all measured side by side in one run.

(a) raw SUMO: the signal timeline the env's `fixed_time` shows (recorded second by second from an env episode and
    replayed as a static TLS program, so both runs carry the same traffic: `same_traffic=` checks the arrivals),
    through libsumo, the SUMO build the env steps, in one `simulationStep(end)` call; with the env's metric outputs
    (vehroute/tripinfo/statistics) and plain (no outputs); `outputs_vs_plain_sumo=` is what the outputs cost SUMO,
    `binary_vs_libsumo=` the `sumo` binary of eclipse-sumo on the same files (another build);
(b) tsc_goda's env: the same plan, observations (amp) and rewards computed every 15 s, as a collection episode
    (no trip outputs: `collect --no-travel-time`, what the grid collects with) and as an evaluation episode (the
    outputs its travel-time metrics are read from): `env_vs_plain_sumo=` is the collection episode over plain SUMO
    (the target, <= 1.05), `eval_env_vs_raw_sumo=` the evaluation episode over SUMO with the same outputs;
    `env_over_its_sumo_calls=` the collection episode's steps (from reset to the end) over the time inside their
    simulationStep calls (what the env adds around libsumo, whatever build);
(c) sumo-rl's `SumoEnvironment` (plain multi-agent env, fixed_ts, libsumo) if installed.
Then collection throughput (as the grid collects: no trip outputs) with 1 and 2 worker processes. Each part runs
in its own process (libsumo: one simulation per process).
Usage: `python benchmarks/bench_env.py [--scenario jinan_1] [--repeats 2]` (an embedded scenario's name).
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


class _Recorder:
    """The backend module, with simulationStep timed and (optionally) every TLS's state noted before each second."""

    def __init__(self, sim, tls_ids=(), record: bool = False):
        self._sim, self._tls, self._record = sim, list(tls_ids), record
        self.states: list[dict] = []
        self.step_seconds = 0.0

    def __getattr__(self, name):  # called once per name: the module's attribute is kept on the proxy
        value = getattr(self._sim, name)
        setattr(self, name, value)
        return value

    def simulationStep(self, *args):  # noqa: N802 - libsumo's name
        if self._record:
            self.states.append({t: self._sim.trafficlight.getRedYellowGreenState(t) for t in self._tls})
        t0 = time.perf_counter()
        out = self._sim.simulationStep(*args)
        self.step_seconds += time.perf_counter() - t0
        return out


def _fixed_time_episode(scenario: str, outputs: bool, record: bool = False):
    from behavior_policies import FixedTime
    from tsc_goda._sumo import load_backend
    from tsc_goda.env import parallel_env

    load_backend("libsumo")  # imported before the clock starts, as SUMO alone imports it before its clock
    t0 = time.perf_counter()
    env = parallel_env(scenario, seed=0, travel_time_outputs=outputs)
    ctrl = FixedTime()
    ctrl.bind(env)
    obs, infos = env.reset(seed=0)
    rec = _Recorder(env._sim, env.possible_agents, record)
    env._sim = rec
    ctrl.reset(env.agents, env.n_phases)
    t_loop = time.perf_counter()
    while env.agents:
        obs, *_, infos = env.step(ctrl.act(obs, infos))
    rec.loop_seconds = time.perf_counter() - t_loop  # the episode's steps, without building the env and SUMO's start
    return time.perf_counter() - t0, rec, env


def plan_program_file(scenario: str, out: Path) -> Path:
    """The env's fixed-time signal timeline over one episode as static tlLogic programs (one phase per run of equal
    states), so that SUMO alone shows exactly what the env showed."""
    _, rec, env = _fixed_time_episode(scenario, outputs=False, record=True)
    lines = ["<additional>"]
    for t in env.possible_agents:
        lines.append(f'  <tlLogic id="{t}" type="static" programID="env_plan" offset="0">')
        runs: list[list] = []
        for states in rec.states:
            if runs and runs[-1][0] == states[t]:
                runs[-1][1] += 1
            else:
                runs.append([states[t], 1])
        lines += [f'    <phase duration="{d}" state="{st}"/>' for st, d in runs]
        lines.append("  </tlLogic>")
    lines.append("</additional>")
    out.write_text("\n".join(lines) + "\n")
    return out


def _raw_cmd(scenario: str, add_file: str, outputs: bool, tmp: Path, binary: bool) -> tuple[list[str], int]:
    from tsc_goda._sumo import sumo_binary
    from tsc_goda.scenarios import resolve

    sc = resolve(scenario)
    end = sc.begin + (sc.num_seconds or 3600)  # the env's episode
    cmd = [sumo_binary("sumo") if binary else "sumo", "-n", str(sc.net_file), "-r", str(sc.route_file),
           "-a", add_file, "--seed", "0", "--begin", str(sc.begin), "--end", str(end), "--no-step-log", "true",
           "--no-warnings", "true", "--duration-log.disable", "true", "--random-depart-offset", "10",
           "--step-length", "1", "--time-to-teleport", "300",
           "--collision.check-junctions", "true"]  # the env's own simulation settings
    if outputs:
        cmd += ["--vehroute-output", str(tmp / "v.xml"), "--vehroute-output.exit-times", "true",
                "--vehroute-output.write-unfinished", "true", "--tripinfo-output", str(tmp / "t.xml"),
                "--tripinfo-output.write-unfinished", "true", "--tripinfo-output.write-undeparted", "true",
                "--statistic-output", str(tmp / "s.xml")]
    return cmd, end


def part_raw(scenario: str, add_file: str, outputs: bool, binary: bool = False) -> dict:
    """SUMO alone on the env's plan: through libsumo (the env's build) in one simulationStep call, or the binary."""
    tmp = Path(tempfile.mkdtemp())
    cmd, end = _raw_cmd(scenario, add_file, outputs, tmp, binary)
    arrived = None
    if binary:
        t0 = time.perf_counter()
        subprocess.run(cmd, check=True, capture_output=True)
        wall = time.perf_counter() - t0
    else:
        import libsumo

        t0 = time.perf_counter()
        libsumo.start(cmd)
        libsumo.simulationStep(end)
        libsumo.close()
        wall = time.perf_counter() - t0
    if outputs:  # the arrivals, to check that SUMO alone carried the env's traffic
        import xml.etree.ElementTree as ET

        arrived = sum(float(t.get("arrival", -1)) >= 0 for t in ET.parse(tmp / "t.xml").getroot().iter("tripinfo"))
    shutil.rmtree(tmp, ignore_errors=True)
    return {"wall": wall, "arrived": arrived}


def part_env(scenario: str, outputs: bool = True) -> dict:
    wall, rec, env = _fixed_time_episode(scenario, outputs)
    return {"wall": wall, "arrived": int(env.arrived), "step_seconds": rec.step_seconds,
            "loop_seconds": rec.loop_seconds}


def part_sumo_rl(scenario: str, add_file: str) -> float | None:
    os.environ.setdefault("LIBSUMO_AS_TRACI", "1")
    from tsc_goda._sumo import sumo_home
    from tsc_goda.scenarios import resolve

    os.environ.setdefault("SUMO_HOME", str(sumo_home()))
    try:
        from sumo_rl import SumoEnvironment
    except Exception:  # noqa: BLE001 - not installed or broken install
        return None
    sc = resolve(scenario)
    t0 = time.perf_counter()
    env = SumoEnvironment(net_file=str(sc.net_file), route_file=str(sc.route_file), num_seconds=3600,
                          delta_time=15, yellow_time=5, min_green=5, single_agent=False, fixed_ts=True, sumo_seed=0,
                          additional_sumo_cmd=f"-a {add_file} --random-depart-offset 10", sumo_warnings=False)
    env.reset()
    done = {"__all__": False}
    while not done["__all__"]:
        _, _, done, _ = env.step({})
    env.close()
    return time.perf_counter() - t0


def part_collect(scenario: str, workers: int, episodes: int) -> float:
    from tsc_goda.rollout import run_episodes

    env_kwargs = {"scenario": scenario}
    t0 = time.perf_counter()
    res = run_episodes(env_kwargs, {"controller": "fixed_time"}, list(range(episodes)), workers=workers,
                       travel_time=False)
    wall = time.perf_counter() - t0
    return sum(len(r["transitions"]["actions"]) for r in res) / wall


def _sub(*args):
    out = subprocess.run([sys.executable, __file__, "--part", *map(str, args)], capture_output=True, text=True,
                         check=True, cwd=ROOT)
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default="jinan_1")
    p.add_argument("--repeats", type=int, default=2, help="best of N for each wall time")
    p.add_argument("--episodes", type=int, default=2, help="episodes per collection measurement")
    p.add_argument("--part", nargs="*", help=argparse.SUPPRESS)
    args = p.parse_args()
    if args.part:
        kind, *rest = args.part
        fn = {"raw": lambda s, a, o, b: part_raw(s, a, o == "1", b == "1"), "env": lambda s, o: part_env(s, o == "1"),
              "plan": lambda s, out: str(plan_program_file(s, Path(out))), "sumo_rl": part_sumo_rl,
              "collect": lambda s, w, e: part_collect(s, int(w), int(e))}[kind]
        print(json.dumps(fn(*rest)))
        return
    with tempfile.TemporaryDirectory() as tmp:
        add = _sub("plan", args.scenario, Path(tmp) / "env_plan.add.xml")
        best, seen = {}, {}
        for _ in range(args.repeats):
            parts = (("raw", ("raw", args.scenario, add, 1, 0)), ("raw_no_outputs", ("raw", args.scenario, add, 0, 0)),
                     ("binary_no_outputs", ("raw", args.scenario, add, 0, 1)),
                     ("env", ("env", args.scenario, 1)), ("env_collect", ("env", args.scenario, 0)),
                     ("sumo_rl", ("sumo_rl", args.scenario, add)))
            for key, call in parts:
                v = _sub(*call)
                if v is None:
                    continue
                v = v if isinstance(v, dict) else {"wall": v}
                if key not in best or v["wall"] < best[key]["wall"]:
                    best[key] = v
                seen.setdefault(key, v)
        sps1 = _sub("collect", args.scenario, 1, args.episodes)
        sps2 = _sub("collect", args.scenario, 2, args.episodes)
    wall = {k: v["wall"] for k, v in best.items()}
    same = best["raw"]["arrived"] == best["env"]["arrived"]
    print(f"scenario {args.scenario}, fixed-time (the env's plan replayed as a static program), one episode, "
          f"best of {args.repeats}")
    print(f"(a) SUMO alone, libsumo         : {wall['raw']:.2f} s with the env's outputs, "
          f"{wall['raw_no_outputs']:.2f} s without (the sumo binary: {wall['binary_no_outputs']:.2f} s)")
    print(f"(b) tsc_goda env (amp, 15 s)    : {wall['env_collect']:.2f} s collecting (no outputs; "
          f"{best['env_collect']['step_seconds']:.2f} s of it in simulationStep), {wall['env']:.2f} s evaluating")
    print(f"arrived: SUMO alone {best['raw']['arrived']}, env {best['env']['arrived']}")
    if "sumo_rl" in best:
        print(f"(c) sumo-rl SumoEnvironment     : {wall['sumo_rl']:.2f} s")
    print(f"collection: {sps1:.0f} samples/s with 1 worker, {sps2:.0f} samples/s with 2 workers")
    print(f"same_traffic={same}")
    print(f"env_vs_plain_sumo={wall['env_collect'] / wall['raw_no_outputs']:.3f}")
    print(f"env_over_its_sumo_calls={best['env_collect']['loop_seconds'] / best['env_collect']['step_seconds']:.3f}")
    print(f"eval_env_vs_raw_sumo={wall['env'] / wall['raw']:.3f}")
    print(f"outputs_vs_plain_sumo={wall['raw'] / wall['raw_no_outputs']:.3f}")
    print(f"binary_vs_libsumo={wall['binary_no_outputs'] / wall['raw_no_outputs']:.3f}")
    print(f"env_vs_sumo_rl={wall['env'] / wall['sumo_rl']:.3f}" if "sumo_rl" in best else "env_vs_sumo_rl=unavailable")
    print(f"collect_samples_per_s_1w={sps1:.1f}")
    print(f"collect_samples_per_s_2w={sps2:.1f}")


if __name__ == "__main__":
    main()
