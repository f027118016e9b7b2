"""Would libsumo subscriptions cut the env's own work? One fixed-time collection episode on jinan_1 (no trip
outputs), alternating, each variant in its own process (libsumo: one simulation per process):

  getters        the env as it is (per-lane and per-vehicle getters at each 15-s decision);
  lane_sub       plus a persistent subscription of every measured lane's halting number, read once per decision with
                 getAllSubscriptionResults (the getters left in place: the subscription's own cost is what is timed);
  context_sub    per decision, a lane context subscription (vehicles' lane, position and speed, range 0) on every
                 incoming lane, timed to fire at the next decision only (begin = end), against the per-lane
                 vehicle-id getters it would replace; also counts lanes whose subscribed vehicles differ from
                 getLastStepVehicleIDs.

Usage: python results/throughput/env_subscriptions/probe.py [--repeats 3]   (prints one line per run)
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import time

HALTING, VEH_DOMAIN, LANE_ID, POSITION, SPEED = 20, 164, 81, 86, 64  # traci.constants


def episode(variant: str) -> str:
    import libsumo

    from behavior_policies import FixedTime
    from tsc_goda._sumo import load_backend
    from tsc_goda.env import parallel_env

    load_backend("libsumo")
    env = parallel_env("jinan_1", seed=0, travel_time_outputs=False)
    ctrl = FixedTime()
    ctrl.bind(env)
    obs, infos = env.reset(seed=0)
    ctrl.reset(env.agents, env.n_phases)
    lane = libsumo.lane
    if variant == "lane_sub":
        for ln in env._lanes:
            lane.subscribe(ln, [HALTING])
    sub_s = get_s = 0.0
    differ = 0
    t0 = time.perf_counter()
    while env.agents:
        if variant == "context_sub":
            t1 = time.perf_counter()
            at = libsumo.simulation.getTime() + env.delta_time
            for ln in env._in_lanes:
                lane.subscribeContext(ln, VEH_DOMAIN, 0.0, [LANE_ID, POSITION, SPEED], at, at)
            sub_s += time.perf_counter() - t1
        obs, *_, infos = env.step(ctrl.act(obs, infos))
        if not env.agents:
            break
        if variant == "lane_sub":
            lane.getAllSubscriptionResults()
        if variant == "context_sub":
            t1 = time.perf_counter()
            res = lane.getAllContextSubscriptionResults()
            sub_s += time.perf_counter() - t1
            t1 = time.perf_counter()
            ref = {ln: set(lane.getLastStepVehicleIDs(ln)) for ln in env._in_lanes}
            get_s += time.perf_counter() - t1
            differ += sum({v for v, d in res.get(ln, {}).items() if d[LANE_ID] == ln} != ref[ln]
                          for ln in env._in_lanes)
    loop = time.perf_counter() - t0
    extra = f" subscribe_and_read_s={sub_s:.3f} id_getters_s={get_s:.3f} lanes_differing={differ}" \
        if variant == "context_sub" else ""
    return f"variant={variant} episode_steps_s={loop:.3f}{extra}"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--variant", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.variant:
        print(episode(args.variant), flush=True)
        return
    for _ in range(args.repeats):
        for v in ("getters", "lane_sub", "context_sub"):
            subprocess.run([sys.executable, __file__, "--variant", v], check=True)


if __name__ == "__main__":
    main()
