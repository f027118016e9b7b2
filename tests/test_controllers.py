import numpy as np
import pytest

from behavior_policies import (
    AdvancedMaxPressure,
    EfficientMaxPressure,
    EpsilonGreedy,
    FixedTime,
    MaxPressure,
    RandomController,
    check_controller,
    make_controller,
)
from behavior_policies.webster import webster_plan
from tsc_goda.env import parallel_env
from tsc_goda.env.network import MOVEMENTS
from tsc_goda.errors import UsageError


def _infos(pressure, running, phase, varaiya=None, mask=None):
    info = {"phase_pressure": np.array(pressure, float), "phase_running_demand": np.array(running, float),
            "phase": phase, "phase_varaiya_pressure": np.array(varaiya if varaiya is not None else pressure, float)}
    if mask is not None:
        info["action_mask"] = np.array(mask, np.int8)  # as the env gives it
    return {"a": info}


def test_fixed_time_holds_each_phase_for_two_decisions_by_default():
    ft = FixedTime()
    ft.reset(["a"], 8)
    # each phase is held for two 15-s decisions: a 120-s cycle
    assert [ft.act({"a": None}, {})["a"] for _ in range(10)] == [0, 0, 1, 1, 2, 2, 3, 3, 0, 0]
    ft = FixedTime(order=(0, 1), steps=(2, 1), offset=1)
    ft.reset(["a"], 8)
    assert [ft.act({"a": None}, {})["a"] for _ in range(6)] == [0, 1, 0, 0, 1, 0]


def test_fixed_time_timing_as_sumo_shows_it(monkeypatch):
    """Read the state SUMO shows at the TLS every simulated second over one cycle: 25 s green + 5 s yellow each."""
    env = parallel_env("single_intersection", delta_time=15, yellow_time=5)
    ctrl = make_controller("fixed_time", env=env)
    obs, infos = env.reset(seed=0)
    ctrl.reset(env.agents, env.n_phases, 0)
    imap = env.maps[0]
    shown = []
    step = env._sim.simulationStep

    def record_step(*a):
        shown.append(env._sim.trafficlight.getRedYellowGreenState(imap.tls_id))  # the state of the coming second
        step(*a)

    monkeypatch.setattr(env._sim, "simulationStep", record_step)
    for _ in range(2 + 8):  # phase 0's first two steps, then one whole cycle
        obs, _, _, _, infos = env.step(ctrl.act(obs, infos))
    env.close()
    cycle = shown[30:150]
    assert len(cycle) == 120
    for p, nxt in ((1, 2), (2, 3), (3, 0)):
        assert cycle.count(imap.green_states[p]) == 25, p
        assert cycle.count(imap.yellow_state(p, nxt)) == 5, p
    assert cycle.count(imap.green_states[0]) == 25 and cycle.count(imap.yellow_state(0, 1)) == 5
    # and in order: yellow of the old phase first, then the new phase's green
    assert cycle[:5] == [imap.yellow_state(0, 1)] * 5 and cycle[5:30] == [imap.green_states[1]] * 25


def test_webster_plan_on_hand_computed_values():
    # four phases of two through movements each; one lane per movement; s = 1000 veh/h/lane
    flows = np.zeros(12)
    idx = {m: i for i, m in enumerate(MOVEMENTS)}
    flows[[idx["WT"], idx["ET"]]] = [300, 250]   # y = 0.30
    flows[[idx["NT"], idx["ST"]]] = [200, 150]   # y = 0.20
    flows[[idx["WL"], idx["EL"]]] = [50, 40]     # y = 0.05
    flows[[idx["NL"], idx["SL"]]] = [20, 50]     # y = 0.05
    flows[idx["WR"]] = 900                       # right turns are permitted all the time: not critical
    phases = [[idx["WT"], idx["ET"], idx["WR"]], [idx["NT"], idx["ST"]], [idx["WL"], idx["EL"]],
              [idx["NL"], idx["SL"]]]
    plan = webster_plan(flows, np.ones(12), phases, 1000.0, lost_per_phase=5.0, delta_time=15)
    # Y = 0.6, L = 20, C0 = (1.5 * 20 + 5) / 0.4 = 87.5, effective greens 67.5 * y / Y
    assert plan["Y"] == pytest.approx(0.6)
    assert plan["cycle"] == pytest.approx(87.5)
    assert plan["effective_green"] == pytest.approx([33.8, 22.5, 5.6, 5.6], abs=0.06)
    assert plan["steps"] == [3, 2, 1, 1]  # round((g + 5) / 15), at least one step
    over = webster_plan(flows * 2, np.ones(12), phases, 1000.0, 5.0, 15)
    assert over["cycle"] == 180.0  # Y >= 1: the longest cycle allowed
    light = webster_plan(flows / 10, np.ones(12), phases, 1000.0, 5.0, 15)
    assert light["cycle"] == 40.0  # clamped to the shortest


def test_webster_reads_flows_and_flow_elements_from_the_route_file(tmp_path):
    from tests.conftest import ROOT
    from tsc_goda.env.demand import read_demand

    folder = ROOT / "scenarios" / "single_intersection"
    env = parallel_env(None, phases=8, net_file=str(folder / "single_intersection.net.xml"),
                       route_file=str(folder / "single_intersection.rou.xml"))
    imap = env.maps[0]
    win = {ln.rsplit("_", 1)[0] for ln in imap.movement_lanes["WT"]}.pop()
    wout = {ln.rsplit("_", 1)[0] for ln in imap.movement_out_lanes["WT"]}.pop()
    nin = {ln.rsplit("_", 1)[0] for ln in imap.movement_lanes["NT"]}.pop()
    nout = {ln.rsplit("_", 1)[0] for ln in imap.movement_out_lanes["NT"]}.pop()
    routes = tmp_path / "r.rou.xml"
    routes.write_text(f"""<routes>
  <vType id="car" length="5" minGap="2.5" tau="2" maxSpeed="11.111"/>
  <route id="we" edges="{win} {wout}"/>
  <flow id="f" type="car" route="we" begin="0" end="1800" number="300"/>
  <flow id="g" type="car" begin="0" end="3600" vehsPerHour="120"><route edges="{nin} {nout}"/></flow>
  <vehicle id="v" type="car" depart="10" route="we"/>
</routes>""")
    d = read_demand(routes, env.maps, 3600, peak_minutes=None)  # hourly means
    flows = d.flows[imap.tls_id]
    assert flows[MOVEMENTS.index("WT")] == pytest.approx(301.0)
    assert flows[MOVEMENTS.index("NT")] == pytest.approx(120.0)
    peak = read_demand(routes, env.maps, 3600).flows[imap.tls_id]  # the busiest 15 minutes (the first), as rates
    assert peak[MOVEMENTS.index("WT")] == pytest.approx((150 + 1) * 4)
    assert peak[MOVEMENTS.index("NT")] == pytest.approx(120.0)
    assert d.headway == pytest.approx(2 + 7.5 / 11.111, rel=1e-3)
    # times as SUMO also writes them ([[d:]h:]m:s), in a window from 07:00: the same counts
    clock = tmp_path / "clock.rou.xml"
    clock.write_text(routes.read_text().replace('begin="0" end="1800"', 'begin="7:00:00" end="7:30:00"')
                     .replace('begin="0" end="3600"', 'begin="7:00:00" end="8:00:00"')
                     .replace('depart="10"', 'depart="7:00:10"'))
    at7 = read_demand(clock, env.maps, 3600, peak_minutes=None, begin=25200).flows[imap.tls_id]
    assert at7.tolist() == pytest.approx(flows.tolist())
    env2 = parallel_env(None, phases=8, net_file=str(folder / "single_intersection.net.xml"), route_file=str(routes))
    w = make_controller("webster", env=env2)
    plan = w.plans[imap.tls_id]
    assert plan["steps"][0] > plan["steps"][1] >= 1  # the busier phase gets the longer green


def test_max_pressure_textbook_vs_efficient():
    mp, emp = MaxPressure(), EfficientMaxPressure()
    infos = _infos([1, 5, 2, -1], [0] * 4, 0, varaiya=[4, 0, 2, 1])
    assert mp.act({"a": None}, infos) == {"a": 0}  # Varaiya's pressure
    assert emp.act({"a": None}, infos) == {"a": 1}  # efficient pressure


def test_advanced_max_pressure_keeps_or_switches():
    amp = AdvancedMaxPressure()
    amp.reset(["a"], 4)
    # current phase 2 has running demand 6 >= max pressure 5: keep
    assert amp.act({"a": None}, _infos([1, 5, 2, 0], [0, 0, 6, 0], 2)) == {"a": 2}
    # demand 4 < 5: switch to the max-pressure phase
    assert amp.act({"a": None}, _infos([1, 5, 2, 0], [0, 0, 4, 0], 2)) == {"a": 1}


def test_epsilon_mixes_random_phases_reproducibly():
    def run(seed):
        c = make_controller("fixed_time", epsilon=0.5, seed=seed)
        assert isinstance(c, EpsilonGreedy)
        c.reset(["a"], 8, seed)
        return [c.act({"a": None}, {})["a"] for _ in range(200)]

    a, b = run(1), run(1)
    assert a == b
    pure = ([0, 0, 1, 1, 2, 2, 3, 3] * 25)
    changed = np.mean([x != y for x, y in zip(a, pure, strict=True)])
    assert 0.3 < changed < 0.55  # ~ epsilon * 7/8
    assert set(a) - {0, 1, 2, 3}  # random phases reach the 8-phase set


def test_a_learned_policy_respects_the_envs_action_mask(single_log, tmp_path):
    from tests.conftest import run_cli
    from tsc_goda.algos.policy import load_policy

    run_cli("tsc_goda.train", "--algo", "cql", "--dataset", single_log / "dataset.npz", "--steps", "20", "--out",
            tmp_path / "run", "--quiet", check=True)
    policy = load_policy(tmp_path / "run" / "policy.pt")
    rng = np.random.default_rng(0)
    mask = [True, False, True, False, False, False, False, True]
    chosen = set()
    for _ in range(50):
        obs = {"a": rng.normal(0, 5, policy.payload["obs_dim"]).astype(np.float32)}
        chosen.add(policy.act(obs, _infos([0] * 8, [0] * 8, 0, mask=mask))["a"])
    assert chosen <= {0, 2, 7}


@pytest.mark.parametrize("name", ["random", "fixed_time", "epsilon"])
def test_controllers_respect_the_action_mask(name):
    mask = [True, False, True, False, False, False, False, True]
    infos = _infos([0] * 8, [0] * 8, 0, mask=mask)
    ctrl = make_controller("fixed_time", epsilon=1.0, seed=0) if name == "epsilon" else \
        {"random": RandomController(seed=0), "fixed_time": FixedTime()}[name]
    ctrl.reset(["a"], 8, 0)
    chosen = {ctrl.act({"a": None}, infos)["a"] for _ in range(300)}
    assert chosen <= {0, 2, 7} and len(chosen) >= 2


@pytest.mark.parametrize("name, params, message", [
    ("fixed_time", {"cycle": 3}, "unknown parameter 'cycle' for controller fixed_time; valid: order, steps, offset"),
    ("fixed_time", {"order": [0, 9]}, "phase 9"),
    ("fixed_time", {"order": [0, 1], "steps": 2}, "lists of integers"),
    ("fixed_time", {"steps": ["a", 1, 1, 1]}, "must hold integers"),
    ("webster", {"saturation_flow": -5}, "positive number"),
    ("max_pressure", {"x": 1}, "valid: clearance"), ("random", {"x": 1}, "valid: none"),
    ("advanced_max_pressure", {"clearance": "no"}, "clearance must be true or false"),
])
def test_bad_controller_params_are_refused(name, params, message):
    with pytest.raises(UsageError, match=message.replace("(", r"\(")):
        check_controller(name, params, 8)


def test_bad_controller_params_exit_2_before_sumo_starts(tmp_path):
    from tests.conftest import run_cli

    res = run_cli("tsc_goda.collect", "--scenario", "single_intersection", "--controller-params",
                  '{"order": [0, 12]}', "--out", tmp_path / "o")
    assert res.returncode == 2 and len(res.stderr.strip().splitlines()) == 1 and "phase 12" in res.stderr
    assert "Traceback" not in res.stderr and not (tmp_path / "o").exists()
