import subprocess

import numpy as np
import pytest
from pettingzoo.test import parallel_api_test

from tests.conftest import ROOT
from tsc_goda._sumo import sumo_binary
from tsc_goda.env import parallel_env
from tsc_goda.env.network import MOVEMENTS
from tsc_goda.errors import UsageError


def _rollout(seed, steps=None, scenario="single_intersection", **kw):
    env = parallel_env(scenario, seed=seed, **kw)
    obs, infos = env.reset(seed=seed)
    rng = np.random.default_rng(0)
    trace = []
    while env.agents and (steps is None or len(trace) < steps):
        actions = {a: int(rng.integers(env.n_phases)) for a in env.agents}
        obs, rew, term, trunc, infos = env.step(actions)
        trace.append((np.concatenate(list(obs.values())), list(rew.values())))
    metrics = env.last_episode_metrics
    env.close()
    return trace, metrics


def test_parallel_api():
    env = parallel_env("single_intersection")
    _, infos = env.reset(seed=0)
    assert all(i["action_mask"].dtype == np.int8 for i in infos.values())  # what Discrete.sample(mask=) takes
    parallel_api_test(env, num_cycles=30)
    env.close()


@pytest.mark.parametrize("observation", ["amp", "datalight", "queue"])
def test_observations_fit_their_spaces_and_spec(observation):
    env = parallel_env("single_intersection", observation=observation)
    obs, _ = env.reset(seed=0)
    spec = env.observation_spec()
    for _ in range(10):
        obs, rew, term, trunc, infos = env.step({a: 1 for a in env.agents})
    for a, o in obs.items():
        space = env.observation_space(a)
        assert space.contains(o)
        assert len(spec) == o.shape[0] == space.shape[0]
        onehot = [i for i, f in enumerate(spec) if f["kind"] == "onehot"]
        assert o[onehot].sum() == 1.0 and o[onehot].argmax() == 1
        counts = [i for i, f in enumerate(spec) if f["kind"] == "count"]
        assert np.all(o[counts] >= 0) and np.allclose(o[counts], np.round(o[counts]))
        assert rew[a] <= 0
    env.close()


def test_seeded_rollouts_are_identical_and_seeds_differ():
    a, ma = _rollout(5)
    b, mb = _rollout(5)
    c, mc = _rollout(6)
    assert all(np.array_equal(x[0], y[0]) and x[1] == y[1] for x, y in zip(a, b, strict=True))
    assert ma == mb
    assert ma != mc or any(not np.array_equal(x[0], y[0]) for x, y in zip(a, c, strict=True))


def test_episode_ends_by_truncation_and_reports_metrics():
    env = parallel_env("single_intersection")
    obs, infos = env.reset(seed=0)
    n = 0
    while env.agents:
        obs, rew, term, trunc, infos = env.step({a: 0 for a in env.agents})
        n += 1
        assert not any(term.values())
    assert n == env.num_seconds // env.delta_time and all(trunc.values()) and env.agents == []
    m = infos["intersection_1_1"]["episode"]
    assert m["inserted"] + m["insertion_backlog"] == m["scheduled"] == 120
    assert 0 < m["average_travel_time"] <= m["full_trip_travel_time"] + 1e-9
    assert m["arrived"] > 50


def test_signal_states_yellow_and_permissive_right_turns():
    env = parallel_env("single_intersection", delta_time=15, yellow_time=5)
    env.reset(seed=0)
    imap = env.maps[0]
    tl = env._sim.trafficlight
    assert tl.getRedYellowGreenState(imap.tls_id) == imap.green_states[0]
    for i, mv in enumerate(imap.link_movement):
        if mv.endswith("R"):
            assert all(s[i] == "g" for s in imap.green_states)
    env.step({imap.tls_id: 1})  # WT+ET -> NT+ST: first yellow, then green
    assert tl.getRedYellowGreenState(imap.tls_id) == imap.green_states[1]
    assert env.t == 15
    y = imap.yellow_state(0, 1)
    assert y.count("y") == 2 and all(y[i] == "y" for i, m in enumerate(imap.link_movement) if m in ("WT", "ET"))
    env.close()


def test_eight_and_four_phase_sets():
    e8 = parallel_env("single_intersection", phases=8)
    e4 = parallel_env("single_intersection", phases=4)
    assert e8.phase_names == ["WT+ET", "NT+ST", "WL+EL", "NL+SL", "WL+WT", "EL+ET", "SL+ST", "NL+NT"]
    assert e4.phase_names == e8.phase_names[:4]
    assert e4.action_space("intersection_1_1").n == 4


def _three_leg_net(tmp_path):
    nod = tmp_path / "t.nod.xml"
    edg = tmp_path / "t.edg.xml"
    nod.write_text('<nodes><node id="c" x="0" y="0" type="traffic_light"/><node id="w" x="-200" y="0"/>'
                   '<node id="e" x="200" y="0"/><node id="s" x="0" y="-200"/></nodes>')
    edg.write_text('<edges>' + "".join(
        f'<edge id="{a}{b}" from="{a}" to="{b}" numLanes="2" speed="13.9"/>'
        for a, b in (("w", "c"), ("c", "w"), ("e", "c"), ("c", "e"), ("s", "c"), ("c", "s"))) + '</edges>')
    net = tmp_path / "t.net.xml"
    subprocess.run([sumo_binary("netconvert"), "-n", nod, "-e", edg, "-o", net, "--no-turnarounds"], check=True,
                   capture_output=True)
    routes = tmp_path / "t.rou.xml"
    routes.write_text('<routes><vehicle id="v" depart="0"><route edges="wc ce"/></vehicle></routes>')
    return net, routes


def test_uncontrollable_network_is_rejected_with_the_tls_named(tmp_path):
    net, routes = _three_leg_net(tmp_path)
    with pytest.raises(UsageError, match=r"TLS 'c'.*cannot be controlled.*N[LT]"):
        parallel_env(None, phases=8, net_file=str(net), route_file=str(routes))


def test_user_network_by_files_runs():
    from tests.conftest import ROOT

    folder = ROOT / "scenarios" / "single_intersection"
    env = parallel_env(None, phases=8, net_file=str(folder / "single_intersection.net.xml"),
                       route_file=str(folder / "single_intersection.rou.xml"), num_seconds=60)
    env.reset(seed=0)
    while env.agents:
        env.step({a: 0 for a in env.agents})
    assert env.last_episode_metrics["inserted"] > 0


def _placed_traffic_env(tmp_path):
    """single_intersection with an empty route file: the test places every vehicle itself."""
    from tests.conftest import ROOT

    folder = ROOT / "scenarios" / "single_intersection"
    net = folder / "single_intersection.net.xml"
    probe = parallel_env(None, phases=8, net_file=str(net), route_file=str(folder / "single_intersection.rou.xml"))
    imap = probe.maps[0]

    def edge(lane):
        return lane.rsplit("_", 1)[0]

    routes = {m: (edge(imap.movement_lanes[m][0]), edge(imap.movement_out_lanes[m][0])) for m in ("WT", "NT")}
    r = tmp_path / "placed.rou.xml"
    r.write_text("<routes>\n<vType id='car' length='5' minGap='2.5' tau='2' maxSpeed='11.111' sigma='0'/>\n"
                 + "".join(f"<route id='{m}' edges='{a} {b}'/>\n" for m, (a, b) in routes.items())
                 + f"<route id='down' edges='{routes['WT'][1]}'/>\n</routes>\n")
    return parallel_env(None, phases=8, net_file=str(net), route_file=str(r), depart_offset=0), imap


def test_observations_match_traffic_placed_by_hand(tmp_path):
    """Queues, efficient and Varaiya pressure, running vehicles and DataLight segments on vehicles inserted at known
    positions and held at known speeds."""
    env, imap = _placed_traffic_env(tmp_path)
    env.reset(seed=0)
    sim = env._sim
    wt, nt = imap.movement_lanes["WT"][0], imap.movement_lanes["NT"][0]
    down = imap.movement_out_lanes["WT"]
    lw, ln_ = imap.lane_length[wt], imap.lane_length[nt]

    def add(vid, route, lane, pos, speed):
        sim.vehicle.add(vid, route, typeID="car", departLane=lane.rsplit("_", 1)[1], departPos=str(pos),
                        departSpeed=str(speed))

    for i, d in enumerate((3, 13, 23)):  # three halting vehicles on WT's lane, 3..23 m from the stop line
        add(f"q{i}", "WT", wt, lw - d, 0)
    for i, lane in enumerate(down[:2]):  # two halting vehicles on WT's downstream road
        add(f"d{i}", "down", lane, 100, 0)
    add("near", "NT", nt, ln_ - 100, 5)  # moving at 5 m/s: 95 m from the stop line after one step
    add("far", "NT", nt, ln_ - 189, 5)   # 184 m: beyond v_max * delta_time = 166.7 m, so not "running"
    sim.simulationStep()
    for v in sim.vehicle.getIDList():
        sim.vehicle.setSpeedMode(v, 0)
        sim.vehicle.setLaneChangeMode(v, 0)
        sim.vehicle.setSpeed(v, 5 if v in ("near", "far") else 0)
    sim.simulationStep()
    env._measure()
    st = env.states[imap.tls_id]
    i = {m: k for k, m in enumerate(MOVEMENTS)}
    assert st.queue_in[i["WT"]] == 3 and st.queue_in.sum() == 3
    assert st.queue_out[i["WT"]] == 2 and st.queue_out_mean[i["WT"]] == pytest.approx(2 / len(down))
    assert st.efficient_pressure[i["WT"]] == pytest.approx(3 - 2 / len(down))
    assert st.pressure[i["WT"]] == pytest.approx(1.0)
    assert st.running[i["NT"]] == 1 and st.running.sum() == 1
    # the reward: -|sum over movements of (incoming queue - mean downstream queue per lane)|
    into_down = [m for m in MOVEMENTS if set(imap.movement_out_lanes[m]) == set(down)]
    assert env.reward_fn(st) == pytest.approx(-abs(3 - 2 / len(down) * len(into_down)))
    amp = dict(zip([f["name"] for f in env.obs_fn.feature_spec(imap, 15)], env.obs_fn.compute(st, imap),
                   strict=True))
    assert amp["efficient_pressure_WT"] == pytest.approx(3 - 2 / len(down)) and amp["running_NT"] == 1
    dl = parallel_env(None, phases=8, net_file=str(env.scenario.net_file), route_file=str(env.scenario.route_file),
                      observation="datalight").obs_fn
    dlv = dict(zip([f["name"] for f in dl.feature_spec(imap, 15)], dl.compute(st, imap), strict=True))
    assert dlv["count_WT_seg0"] == 3 and dlv["saturation_WT_seg0"] == pytest.approx(3.0)
    assert dlv["count_NT_seg1"] == 1 and dlv["unsaturation_NT_seg1"] == pytest.approx(5 / 11.111, rel=1e-3)
    assert dlv["saturation_NT_seg1"] == pytest.approx(1 - 5 / 11.111, rel=1e-3)
    assert dlv["count_NT_seg3"] == 1 and dlv["count_NT_seg0"] == dlv["count_NT_seg2"] == 0
    info = env._infos()[imap.tls_id]
    assert info["phase_varaiya_pressure"][0] == pytest.approx(1.0)  # WT+ET
    env.close()


def test_observations_outside_their_bounds_are_reported_not_clipped(tmp_path):
    env, imap = _placed_traffic_env(tmp_path)
    env.reset(seed=0)
    spec = env.feature_specs[imap.tls_id]
    k = next(j for j, f in enumerate(spec) if f["name"] == "running_NT")
    env._spaces[imap.tls_id].high[k] = -1.0  # a bound that the measured 0 violates
    with pytest.warns(RuntimeWarning, match="running_NT.*not clipped"):
        obs = env._observations()
    assert obs[imap.tls_id][k] == 0.0 and env.out_of_bounds >= 1
    env.close()


def test_backlog_counts_from_sumo_with_the_depart_offset_and_flows(tmp_path):
    """No phantom backlog from vehicles the random depart offset pushes past the end, and <flow> elements counted
    as SUMO expands them (the route-file count gave a negative backlog)."""
    env = parallel_env("single_intersection", depart_offset=10)
    env.reset(seed=3)
    while env.agents:
        env.step({a: 0 for a in env.agents})
    m = env.last_episode_metrics
    # light traffic: everything due before the end gets in
    assert m["insertion_backlog"] == 0 and m["scheduled"] == m["inserted"] > 100
    from tests.conftest import ROOT

    folder = ROOT / "scenarios" / "single_intersection"
    probe = parallel_env("single_intersection")
    imap = probe.maps[0]
    a, b = (lane.rsplit("_", 1)[0] for lane in (imap.movement_lanes["WT"][0], imap.movement_out_lanes["WT"][0]))
    routes = tmp_path / "flow.rou.xml"
    routes.write_text(f'<routes><route id="r" edges="{a} {b}"/>'
                      f'<flow id="f" route="r" begin="0" end="100" number="20"/></routes>')
    env = parallel_env(None, phases=8, net_file=str(folder / "single_intersection.net.xml"), route_file=str(routes),
                       num_seconds=300)
    env.reset(seed=0)
    while env.agents:
        env.step({x: 0 for x in env.agents})
    m = env.last_episode_metrics
    assert (m["scheduled"], m["inserted"], m["insertion_backlog"]) == (20, 20, 0)


def test_saturated_hour_has_no_unsafe_greens(tmp_path):
    """SUMO with warnings on and junction collisions checked, random phases on the over-saturated hangzhou_2: the
    signal states the env builds never let conflicting streams in together."""
    log = tmp_path / "warnings.log"
    env = parallel_env("hangzhou_2", num_seconds=900, warnings_log=str(log))
    env.reset(seed=1)
    rng = np.random.default_rng(1)
    while env.agents:
        env.step({a: int(rng.integers(env.n_phases)) for a in env.agents})
    m = env.last_episode_metrics
    text = log.read_text().lower()
    assert m["collisions"] == 0, text[:2000]
    # conflicting priority greens show up as emergency braking inside the junction (checked by breaking a phase)
    for word in ("collision", "unsafe", "emergency braking"):
        assert word not in text, text[:2000]
    assert m["inserted"] > 500


def test_the_env_takes_a_resolved_scenario_and_never_resolves_one_itself(monkeypatch):
    """The stage layer resolves a scenario once (files, begin, end, own network); the env class only takes that
    object: with the registry and generator made to fail, an env still builds from a resolved Scenario."""
    from tsc_goda import scenarios
    from tsc_goda.env import TrafficSignalEnv

    sc = scenarios.resolve(None, sumocfg=str(ROOT / "scenarios" / "real_shaped" / "star" / "star.sumocfg"))

    def no_resolving(*a, **k):
        raise AssertionError("the env resolved a scenario itself")

    monkeypatch.setattr(scenarios, "resolve", no_resolving)
    monkeypatch.setattr(scenarios, "from_folder", no_resolving)
    env = parallel_env(sc)
    assert env.scenario is sc and env.begin == 43200 and env.phase_source == "program"
    with pytest.raises(TypeError, match="resolved"):
        TrafficSignalEnv("jinan_1")
    with pytest.raises(UsageError, match="resolved Scenario"):
        parallel_env(sc, begin=0)


def test_the_env_benchmarks_sumo_alone_on_the_envs_own_plan(tmp_path):
    """benchmarks/bench_env.py compares the env with SUMO alone on the same traffic: the env's fixed-time signal
    timeline, replayed as a static program through libsumo, arrives exactly the vehicles the env's episode does."""
    import json
    import sys

    from benchmarks.bench_env import plan_program_file

    add = plan_program_file("single_intersection", tmp_path / "plan.add.xml")
    runs = {}
    for kind, args in (("raw", [str(add), "1", "0"]), ("env", ["1"])):
        out = subprocess.run([sys.executable, str(ROOT / "benchmarks" / "bench_env.py"), "--part", kind,
                              "single_intersection", *args], capture_output=True, text=True, check=True, cwd=ROOT)
        runs[kind] = json.loads(out.stdout.strip().splitlines()[-1])
    assert runs["raw"]["arrived"] == runs["env"]["arrived"] > 100
    assert 0 < runs["env"]["step_seconds"] < runs["env"]["wall"]
