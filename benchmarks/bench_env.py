"""Environment overhead on jinan_1, fixed-time control, one full hour, all measured side by side in one run.

(a) raw SUMO: the `sumo` binary with the same fixed-time program as a static TLS program, no queries, the same
    metric outputs as the env (vehroute/tripinfo/statistics), and plain (no outputs); `outputs_vs_plain_sumo=` is
    what the outputs cost SUMO;
(b) tsc_goda's env: the same plan, observations (amp) and rewards computed every 15 s, as a collection episode
    (no trip outputs: `collect --no-travel-time`, what the grid collects with) and as an evaluation episode (the
    outputs its travel-time metrics are read from): `env_vs_plain_sumo=` is the collection episode over plain SUMO
    (the issue's target, <= 1.10), `eval_env_vs_raw_sumo=` the evaluation episode over SUMO with the same outputs,
    `eval_env_vs_plain_sumo=` the evaluation episode over plain SUMO (what `env_vs_plain_sumo=` measured before
    collections dropped the outputs);
(c) sumo-rl's `SumoEnvironment` (plain multi-agent env, fixed_ts, libsumo) if installed.
Then collection throughput (as the grid collects: no trip outputs) with 1 and 2 worker processes. Each part runs
in its own process (libsumo: one simulation per process).
Usage: `python benchmarks/bench_env.py [--scenario jinan_1] [--repeats 2]`.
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


def static_program_file(scenario: str, out: Path, delta: int = 15, yellow: int = 5) -> Path:
    """The fixed-time plan (4 main phases, green delta-yellow then yellow) as SUMO tlLogic elements."""
    from tsc_goda.env import parallel_env

    env = parallel_env(scenario)
    lines = ["<additional>"]
    for m in env.maps:
        lines.append(f'  <tlLogic id="{m.tls_id}" type="static" programID="fixed" offset="0">')
        for p in range(4):
            nxt = (p + 1) % 4
            lines.append(f'    <phase duration="{delta - yellow}" state="{m.green_states[p]}"/>')
            lines.append(f'    <phase duration="{yellow}" state="{m.yellow_state(p, nxt)}"/>')
        lines.append("  </tlLogic>")
    lines.append("</additional>")
    out.write_text("\n".join(lines) + "\n")
    return out


def part_raw(scenario: str, add_file: str, outputs: bool) -> float:
    from tsc_goda._sumo import sumo_binary
    from tsc_goda.scenarios import resolve

    sc = resolve(scenario)
    tmp = Path(tempfile.mkdtemp())
    cmd = [sumo_binary("sumo"), "-n", str(sc.net_file), "-r", str(sc.route_file), "-a", add_file, "--seed", "0",
           "--end", "3600", "--no-step-log", "true", "--no-warnings", "true", "--duration-log.disable", "true",
           "--random-depart-offset", "10", "--step-length", "1", "--time-to-teleport", "300",
           "--collision.check-junctions", "true"]  # the env's own simulation settings
    if outputs:
        cmd += ["--vehroute-output", str(tmp / "v.xml"), "--vehroute-output.exit-times", "true",
                "--vehroute-output.write-unfinished", "true", "--tripinfo-output", str(tmp / "t.xml"),
                "--tripinfo-output.write-unfinished", "true", "--tripinfo-output.write-undeparted", "true",
                "--statistic-output", str(tmp / "s.xml")]
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, capture_output=True)
    wall = time.perf_counter() - t0
    shutil.rmtree(tmp, ignore_errors=True)
    return wall


def part_env(scenario: str, outputs: bool = True) -> float:
    from behavior_policies import FixedTime
    from tsc_goda.env import parallel_env

    t0 = time.perf_counter()
    env = parallel_env(scenario, seed=0, travel_time_outputs=outputs)
    ctrl = FixedTime()
    obs, infos = env.reset(seed=0)
    ctrl.reset(env.agents, env.n_phases)
    while env.agents:
        obs, *_ , infos = env.step(ctrl.act(obs, infos))
    return time.perf_counter() - t0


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


def _sub(*args) -> float | None:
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
        fn = {"raw": lambda s, a, o: part_raw(s, a, o == "1"), "env": lambda s, o: part_env(s, o == "1"),
              "sumo_rl": part_sumo_rl,
              "collect": lambda s, w, e: part_collect(s, int(w), int(e))}[kind]
        print(json.dumps(fn(*rest)))
        return
    with tempfile.TemporaryDirectory() as tmp:
        add = str(static_program_file(args.scenario, Path(tmp) / "fixed.add.xml"))
        best = {}
        for _ in range(args.repeats):
            parts = (("raw", ("raw", args.scenario, add, 1)), ("raw_no_outputs", ("raw", args.scenario, add, 0)),
                     ("env", ("env", args.scenario, 1)), ("env_collect", ("env", args.scenario, 0)),
                     ("sumo_rl", ("sumo_rl", args.scenario, add)))
            for key, call in parts:
                v = _sub(*call)
                if v is not None:
                    best[key] = min(best.get(key, v), v)
        sps1 = _sub("collect", args.scenario, 1, args.episodes)
        sps2 = _sub("collect", args.scenario, 2, args.episodes)
    print(f"scenario {args.scenario}, fixed-time, 3600 s, best of {args.repeats}")
    print(f"(a) raw sumo, same outputs      : {best['raw']:.2f} s   (no outputs: {best['raw_no_outputs']:.2f} s)")
    print(f"(b) tsc_goda env (amp, 15 s)    : {best['env_collect']:.2f} s collecting (no outputs), "
          f"{best['env']:.2f} s evaluating (outputs)")
    if "sumo_rl" in best:
        print(f"(c) sumo-rl SumoEnvironment     : {best['sumo_rl']:.2f} s")
    print(f"collection: {sps1:.0f} samples/s with 1 worker, {sps2:.0f} samples/s with 2 workers")
    print(f"env_vs_plain_sumo={best['env_collect'] / best['raw_no_outputs']:.3f}")
    print(f"eval_env_vs_raw_sumo={best['env'] / best['raw']:.3f}")
    print(f"eval_env_vs_plain_sumo={best['env'] / best['raw_no_outputs']:.3f}")
    print(f"outputs_vs_plain_sumo={best['raw'] / best['raw_no_outputs']:.3f}")
    print(f"env_vs_sumo_rl={best['env'] / best['sumo_rl']:.3f}" if "sumo_rl" in best else "env_vs_sumo_rl=unavailable")
    print(f"collect_samples_per_s_1w={sps1:.1f}")
    print(f"collect_samples_per_s_2w={sps2:.1f}")


if __name__ == "__main__":
    main()
