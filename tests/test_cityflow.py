import copy
import json
import subprocess

import pytest

from tests import cityflow_files as cf
from tests.conftest import run_cli
from tsc_goda._sumo import sumo_binary
from tsc_goda.errors import UsageError
from tsc_goda.scenarios.cityflow import departures, import_cityflow, polyline_length

ROUTES_1X1 = [["road_0_1_0", "road_1_1_0"], ["road_1_0_1", "road_1_1_2"], ["road_2_1_2", "road_1_1_3"],
              ["road_1_2_3", "road_1_1_3"]]
ROUTES_2X2 = [["road_0_1_0", "road_1_1_0", "road_2_1_0"], ["road_1_0_1", "road_1_1_1", "road_1_2_0", "road_2_2_0"],
              ["road_3_2_2", "road_2_2_3", "road_2_1_3"], ["road_2_3_3", "road_2_2_2", "road_1_2_1"]]


@pytest.fixture(scope="module")
def scen_1x1(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("cf1")
    rn, fl = cf.write(tmp / "src", cf.grid_roadnet(1, 1), cf.flows(ROUTES_1X1))
    folder, summary = import_cityflow(rn, fl, tmp / "scen", num_seconds=600)
    return folder, summary, json.loads(rn.read_text()), json.loads(fl.read_text())


@pytest.fixture(scope="module")
def scen_2x2(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("cf2")
    rn, fl = cf.write(tmp / "src", cf.grid_roadnet(2, 2), cf.flows(ROUTES_2X2, interval=10.0, end=200.0))
    res = run_cli("tsc_goda.scenarios", "import-cityflow", "--roadnet", rn, "--flow", fl, "--out", tmp / "scen",
                  "--num-seconds", "600", check=True)
    return tmp / "scen", res.stdout, json.loads(rn.read_text()), json.loads(fl.read_text())


def test_topology_lanes_and_lengths_are_identical(scen_2x2):
    import sumolib

    folder, stdout, roadnet, _ = scen_2x2
    assert "4 signalised, 8 virtual" in stdout and "vehicles" in stdout
    net = sumolib.net.readNet(str(next(folder.glob("*.net.xml"))))
    assert {e.getID() for e in net.getEdges()} == {r["id"] for r in roadnet["roads"]}
    for r in roadnet["roads"]:
        e = net.getEdge(r["id"])
        assert len(e.getLanes()) == len(r["lanes"])
        assert e.getLength() == pytest.approx(polyline_length(r["points"]), abs=0.01)
        assert e.getSpeed() == pytest.approx(11.111, abs=1e-3)
    assert {t.getID() for t in net.getTrafficLights()} == {f"intersection_{x}_{y}" for x in (1, 2) for y in (1, 2)}
    assert net.getNode("intersection_0_1").getType() == "dead_end"


def test_each_movement_is_served_by_the_right_lane(scen_2x2):
    import sumolib

    folder, _, roadnet, _ = scen_2x2
    net = sumolib.net.readNet(str(next(folder.glob("*.net.xml"))))
    expected = set()
    for it in roadnet["intersections"]:
        for rl in it["roadLinks"]:
            for ll in rl["laneLinks"]:
                expected.add((rl["startRoad"], 2 - ll["startLaneIndex"], rl["endRoad"], 2 - ll["endLaneIndex"],
                              rl["type"]))
    got = set()
    kind = {"l": "turn_left", "s": "go_straight", "r": "turn_right"}
    for e in net.getEdges():
        for lane in e.getLanes():
            for c in lane.getOutgoing():
                got.add((e.getID(), lane.getIndex(), c.getTo().getID(), c.getToLane().getIndex(),
                         kind[c.getDirection()]))
    assert got == expected  # every laneLink exactly once, no extra connection, turn kinds agree with geometry
    # CityFlow's innermost lane 0 (left turns) is SUMO's innermost lane 2
    assert ("road_0_1_0", 2, "road_1_1_1", 0, "turn_left") in got


def test_vehicles_depart_on_time_and_arrive(scen_1x1, tmp_path):
    folder, summary, _, flow = scen_1x1
    expected = sorted(t for rec in flow for t in departures(rec))
    assert summary["vehicles"] == len(expected) and summary["first_departure"] == expected[0]
    out = tmp_path / "trip.xml"
    subprocess.run([sumo_binary("sumo"), "-c", str(next(folder.glob("*.sumocfg"))), "--tripinfo-output", str(out),
                    "--no-step-log", "true"], check=True, capture_output=True)
    import xml.etree.ElementTree as ET

    trips = ET.parse(out).getroot().findall("tripinfo")
    assert sorted(float(t.get("depart")) - float(t.get("departDelay")) for t in trips) == pytest.approx(expected)
    assert len(trips) == len(expected)  # everyone arrived within the episode


def test_env_and_max_pressure_run_without_unsafe_green_or_collisions(scen_2x2, tmp_path):
    folder = scen_2x2[0]
    res = run_cli("tsc_goda.evaluate", "--controller", "max_pressure", "--scenario-dir", folder, "--json",
                  tmp_path / "m.json", "--quiet", check=True)
    m = json.loads((tmp_path / "m.json").read_text())
    assert m["collisions"] == 0 and m["teleports"] == 0 and m["arrived"] == m["scheduled"] > 0
    assert "unsafe" not in res.stderr.lower()
    log = tmp_path / "sumo.log"
    from tsc_goda.env import parallel_env

    env = parallel_env(None, scenario_dir=str(folder), sumo_args=("--log", str(log)))
    obs, infos = env.reset(seed=0)
    from behavior_policies import MaxPressure

    mp = MaxPressure()
    while env.agents:
        obs, *_, infos = env.step(mp.act(obs, infos))
    text = log.read_text().lower() if log.exists() else ""
    assert "unsafe" not in text and "collision" not in text


def test_pipeline_end_to_end_on_a_converted_network(scen_2x2, tmp_path):
    folder = scen_2x2[0]
    run_cli("tsc_goda.collect", "--scenario-dir", folder, "--controller", "max_pressure", "--epsilon", "0.2",
            "--samples", "100", "--num-seconds", "300", "--out", tmp_path / "log", "--quiet", check=True)
    run_cli("tsc_goda.augment", "--dataset", tmp_path / "log" / "dataset.npz", "--profile", "test", "--top-n", "0.5",
            "--out", tmp_path / "aug", "--quiet", "--no-quality", check=True)
    run_cli("tsc_goda.train", "--algo", "cql", "--dataset", tmp_path / "log" / "dataset.npz", "--dataset",
            tmp_path / "aug" / "dataset.npz", "--steps", "300", "--out", tmp_path / "run", "--quiet", check=True)
    run_cli("tsc_goda.evaluate", "--policy", tmp_path / "run" / "policy.pt", "--scenario-dir", folder,
            "--num-seconds", "300", "--episodes", "2", "--json", tmp_path / "m.json", "--quiet", check=True)
    run_cli("tsc_goda.evaluate", "--controller", "random", "--scenario-dir", folder,
            "--num-seconds", "300", "--episodes", "2", "--json", tmp_path / "r.json", "--quiet", check=True)
    m, r = (json.loads((tmp_path / f).read_text()) for f in ("m.json", "r.json"))
    assert m["inserted"] == r["inserted"] > 0
    # what a user cares about: the policy learned on the converted network controls it better than random phases
    assert m["average_travel_time"] < r["average_travel_time"], (m["average_travel_time"], r["average_travel_time"])


def _bad(mutate_roadnet=None, mutate_flow=None):
    rn, fl = cf.grid_roadnet(1, 1), cf.flows(ROUTES_1X1)
    rn, fl = copy.deepcopy(rn), copy.deepcopy(fl)
    if mutate_roadnet:
        mutate_roadnet(rn)
    if mutate_flow:
        mutate_flow(fl)
    return rn, fl


@pytest.mark.parametrize("mutate_roadnet, mutate_flow, message", [
    (lambda rn: rn.pop("roads"), None, "missing key"),
    (lambda rn: rn["roads"][0].pop("lanes"), None, "missing key"),
    (lambda rn: rn["roads"][0].__setitem__("endIntersection", "intersection_9_9"), None, "unknown intersection"),
    (lambda rn: next(i for i in rn["intersections"] if not i["virtual"])["roadLinks"].pop(0), None, "no lane link"),
    (None, lambda fl: fl[0].__setitem__("route", ["road_0_1_0", "road_1_1_2"]), "not connected"),
    (None, lambda fl: fl[0].pop("interval"), "missing key"),
    (None, lambda fl: fl[0].__setitem__("interval", "often"), "flow record #0: 'interval' must be a number"),
    (None, lambda fl: fl[1]["vehicle"].__setitem__("length", "long"),
     "flow record #1 vehicle: 'length' must be a number"),
    (None, lambda fl: [r.update(startTime=4000.0, endTime=5000.0) for r in fl], "no vehicle departing before"),
])
def test_bad_cityflow_input_is_named_and_writes_nothing(tmp_path, mutate_roadnet, mutate_flow, message):
    rn, fl = _bad(mutate_roadnet, mutate_flow)
    rn_path, fl_path = cf.write(tmp_path / "src", rn, fl)
    with pytest.raises(UsageError, match=message):
        import_cityflow(rn_path, fl_path, tmp_path / "out")
    assert not (tmp_path / "out").exists() and not list(tmp_path.glob(".out*"))
    res = run_cli("tsc_goda.scenarios", "import-cityflow", "--roadnet", rn_path, "--flow", fl_path, "--out",
                  tmp_path / "out2")
    assert res.returncode == 2 and message in res.stderr and not (tmp_path / "out2").exists()


def test_open_ended_flows_run_to_the_horizon(tmp_path):
    """endTime -1 (CityFlow's open-ended flow) gave 0 vehicles and exit 0; now it runs up to the horizon."""
    flow = cf.flows(ROUTES_1X1, interval=60.0)
    for rec in flow:
        rec["startTime"], rec["endTime"] = 0.0, -1
    rn, fl = cf.write(tmp_path / "src", cf.grid_roadnet(1, 1), flow)
    folder, summary = import_cityflow(rn, fl, tmp_path / "scen", num_seconds=600)
    assert summary["vehicles"] == 4 * 10 and summary["last_departure"] == 540.0  # 0, 60, ..., 540 < 600
    assert departures(flow[0], 600) == [60.0 * k for k in range(10)]
    _, default = import_cityflow(rn, fl, tmp_path / "scen3600")
    assert json.loads((tmp_path / "scen3600" / "scenario.json").read_text())["num_seconds"] == 3600
    assert default["vehicles"] == 4 * 60


def _three_leg(tmp_path):
    nod, edg = tmp_path / "t.nod.xml", tmp_path / "t.edg.xml"
    nod.write_text('<nodes><node id="c" x="0" y="0" type="traffic_light"/><node id="w" x="-300" y="0"/>'
                   '<node id="e" x="300" y="0"/><node id="s" x="0" y="-300"/></nodes>')
    edg.write_text("<edges>" + "".join(f'<edge id="{a}{b}" from="{a}" to="{b}" numLanes="2" speed="13.9"/>'
                                       for a, b in (("w", "c"), ("c", "w"), ("e", "c"), ("c", "e"), ("s", "c"),
                                                    ("c", "s"))) + "</edges>")
    net = tmp_path / "t.net.xml"
    subprocess.run([sumo_binary("netconvert"), "-n", nod, "-e", edg, "-o", net, "--no-turnarounds"], check=True,
                   capture_output=True)
    routes = tmp_path / "t.rou.xml"
    rows = []
    for k in range(60):
        rows.append(f'<vehicle id="v{k}" depart="{k * 4}" departLane="best">'
                    f'<route edges="{["wc ce", "ec cw", "sc cw", "wc cs", "sc ce"][k % 5]}"/></vehicle>')
    routes.write_text("<routes>" + "".join(rows) + "</routes>")
    return net, routes


def test_three_leg_junction_rejected_or_controlled_with_its_phases(tmp_path):
    net, routes = _three_leg(tmp_path)
    res = run_cli("tsc_goda.evaluate", "--net", net, "--routes", routes, "--controller", "max_pressure",
                  "--phases", "8")
    assert res.returncode == 2 and "TLS 'c'" in res.stderr and "--partial-tls subset" in res.stderr
    from tsc_goda.env import parallel_env

    env = parallel_env(None, phases=8, net_file=str(net), route_file=str(routes), partial_tls="subset", num_seconds=300)
    mask = env.maps[0].available
    # W/E/S approaches: WT+ET, WL+EL (EL exists), NL+SL (SL), WL+WT, EL+ET, SL+ST (SL) exist; NT+ST, NL+NT do not
    assert mask == [True, False, True, True, True, True, True, False]
    obs, infos = env.reset(seed=0)
    assert infos["c"]["action_mask"].tolist() == mask
    obs, *_, infos = env.step({"c": 1})  # unavailable: the current phase is held
    assert infos["c"]["phase"] == 0
    res = run_cli("tsc_goda.evaluate", "--net", net, "--routes", routes, "--controller", "max_pressure",
                  "--phases", "8", "--partial-tls", "subset", "--num-seconds", "300", "--json", tmp_path / "m.json",
                  check=True)
    m = json.loads((tmp_path / "m.json").read_text())
    assert m["inserted"] == 60 and m["collisions"] == 0


def test_partial_tls_log_records_the_executed_phase(tmp_path, monkeypatch):
    """A controller that asks for an unavailable phase: the env holds the current one, and the log says so."""
    from tsc_goda import rollout

    class AlwaysNorthSouth:
        name = "always_1"

        def reset(self, agents, n_phases, seed=None):
            pass

        def act(self, observations, infos):
            return {a: 1 for a in observations}  # NT+ST: does not exist at this T junction

    net, routes = _three_leg(tmp_path)
    monkeypatch.setattr(rollout, "build_controller", lambda spec, env, seed: AlwaysNorthSouth())
    kw = dict(scenario=None, net_file=str(net), route_file=str(routes), partial_tls="subset", num_seconds=150,
              phases=8)
    res = rollout.run_episode(kw, {"controller": "always_1"}, seed=0)
    assert res["transitions"]["actions"].tolist() == [0] * 10
    # and the shipped random controller only ever picks phases that exist
    monkeypatch.undo()
    res = rollout.run_episode(kw, {"controller": "random"}, seed=0)
    assert set(res["transitions"]["actions"].tolist()) <= {0, 2, 3, 4, 5, 6}


def test_tls_option_controls_only_some(tmp_path, scen_2x2):
    from tsc_goda.env import parallel_env

    env = parallel_env(None, scenario_dir=str(scen_2x2[0]), tls_ids=["intersection_1_1", "intersection_2_2"])
    assert env.possible_agents == ["intersection_1_1", "intersection_2_2"]
    with pytest.raises(UsageError, match="unknown TLS 'nope'"):
        parallel_env(None, scenario_dir=str(scen_2x2[0]), tls_ids=["nope"])
