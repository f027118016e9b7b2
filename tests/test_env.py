import subprocess

import numpy as np
import pytest
from pettingzoo.test import parallel_api_test

from tsc_goda._sumo import sumo_binary
from tsc_goda.env import parallel_env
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
        parallel_env(None, net_file=str(net), route_file=str(routes))


def test_user_network_by_files_runs():
    from tests.conftest import ROOT

    folder = ROOT / "scenarios" / "single_intersection"
    env = parallel_env(None, net_file=str(folder / "single_intersection.net.xml"),
                       route_file=str(folder / "single_intersection.rou.xml"), num_seconds=60)
    env.reset(seed=0)
    while env.agents:
        env.step({a: 0 for a in env.agents})
    assert env.last_episode_metrics["inserted"] > 0
