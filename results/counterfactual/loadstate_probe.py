"""Can a held-out logged state be restored in SUMO with saveState / loadState? jinan_1, fixed-time control, the env
stepped to decision 40 (600 s), then the simulation saved (`--save-state.rng true --save-state.precision 8`) and
loaded back: are the vehicles where they were, and do the saved run and branches loaded from the same file stay
equal for one simulated second?

Usage: python results/counterfactual/loadstate_probe.py   (prints what it finds)
"""

import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))


def main() -> None:
    import libsumo

    from behavior_policies import FixedTime
    from tsc_goda._sumo import load_backend
    from tsc_goda.env import parallel_env

    load_backend("libsumo")
    env = parallel_env("jinan_1", seed=0, travel_time_outputs=False,
                       sumo_args=["--save-state.rng", "true", "--save-state.precision", "8"])
    ctrl = FixedTime()
    ctrl.bind(env)
    obs, infos = env.reset(seed=0)
    ctrl.reset(env.agents, env.n_phases)
    for _ in range(40):
        obs, _, _, _, infos = env.step(ctrl.act(obs, infos))
    path = Path(tempfile.mkdtemp()) / "state.xml"
    tl, veh = libsumo.trafficlight, libsumo.vehicle

    def snapshot():
        return ({a: tl.getRedYellowGreenState(a) for a in env.possible_agents},
                {v: (veh.getLaneID(v), veh.getLanePosition(v), veh.getSpeed(v)) for v in veh.getIDList()})

    before = snapshot()
    libsumo.simulation.saveState(str(path))
    libsumo.simulation.loadState(str(path))
    after = snapshot()
    moved = [abs(before[1][v][1] - after[1][v][1]) for v in before[1] if v in after[1]]
    print(f"libsumo {libsumo.getVersion()[1]}: signals restored {before[0] == after[0]}; "
          f"{len(before[1])} vehicles before, {len(after[1])} after loading; largest position change "
          f"{max(moved):.2e} m")
    libsumo.simulation.step()
    branches = [snapshot()]  # the simulation that was saved, one second on
    for _ in range(2):
        libsumo.simulation.loadState(str(path))
        libsumo.simulation.step()
        branches.append(snapshot())
    for (i, j), what in (((0, 1), "the saved run and a loaded branch"), ((1, 2), "two loaded branches")):
        a, b = branches[i][1], branches[j][1]
        both = set(a) & set(b)
        gap = max(abs(a[v][1] - b[v][1]) for v in both if a[v][0] == b[v][0])
        print(f"{what}, one second on: {len(set(a) ^ set(b))} vehicles in one but not the other (an insertion at "
              f"the network's edge differs), largest position difference of the others {gap:.1e} m")
    env.close()


if __name__ == "__main__":
    main()
