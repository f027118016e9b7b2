import json
import re

import numpy as np
import pytest

from tests.conftest import ROOT, run_cli
from tsc_goda.scenarios import generator, resolve, scenario_names


def _strip_comments(text: str) -> str:
    return re.sub(r"<!--.*?-->", "", text, flags=re.S)


def test_build_is_reproducible(tmp_path):
    folder = generator.build_scenario("jinan_1", tmp_path)
    committed = ROOT / "scenarios" / "jinan_1"
    assert (folder / "jinan_1.rou.xml").read_text() == (committed / "jinan_1.rou.xml").read_text()
    assert _strip_comments((folder / "jinan_1.net.xml").read_text()) == _strip_comments(
        (committed / "jinan_1.net.xml").read_text())
    for f in ("jinan_1.sumocfg", "README.md", "scenario.json"):
        assert (folder / f).exists()


@pytest.mark.parametrize("name", ["jinan_1", "jinan_2", "jinan_3", "hangzhou_1", "hangzhou_2"])
def test_demand_matches_the_published_statistics(name):
    spec = generator.SPECS[name]
    vehicles = generator.generate_demand(spec)
    s = generator.demand_summary(spec, vehicles)
    assert s["vehicles_per_bin"] == spec.bins
    assert 0.58 <= s["turn_shares"]["through"] <= 0.61
    assert 0.28 <= s["turn_shares"]["right"] <= 0.30
    assert 0.10 <= s["turn_shares"]["left"] <= 0.14
    lo, hi, mode = s["route_edges_min_max_mode"]
    assert lo >= 2 and hi <= 17 and mode in (4, 5)
    assert 1.3 <= s["interarrival_cv_mean"] <= 2.0
    heads = s["entering_by_heading"]
    if name.startswith("jinan"):
        assert s["entries_used"] == 14
        assert all(heads[h] > 0.1 * s["vehicles"] for h in "EWNS")
    else:
        assert s["entries_used"] == 9
        assert 0.75 <= (heads["E"] + heads["W"]) / s["vehicles"] <= 0.85
    if name == "hangzhou_2":
        per_entry = {}
        for _, _, edges in vehicles:
            per_entry[edges[0]] = per_entry.get(edges[0], 0) + 1
        assert 2300 <= max(per_entry.values()) <= 2600


def test_geometry_of_the_grids():
    import sumolib

    for name, n_tls, ew, ns in (("jinan_1", 12, 400, 800), ("hangzhou_1", 16, 800, 600)):
        net = sumolib.net.readNet(str(ROOT / "scenarios" / name / f"{name}.net.xml"))
        assert len(net.getTrafficLights()) == n_tls
        a = net.getNode("intersection_1_1").getCoord()
        b = net.getNode("intersection_2_1").getCoord()
        c = net.getNode("intersection_1_2").getCoord()
        assert np.isclose(b[0] - a[0], ew) and np.isclose(c[1] - a[1], ns)
        entry = net.getEdge("road_0_1_0")  # west boundary -> first column, as long as the E-W spacing
        assert abs(net.getNode("intersection_0_1").getCoord()[0] - a[0]) == pytest.approx(ew)
        assert len(entry.getLanes()) == 3 and entry.getLanes()[0].getWidth() == pytest.approx(4.0)
        assert entry.getSpeed() == pytest.approx(11.111, abs=1e-3)
        # no U-turns: no connection back to the reverse edge
        for edge in net.getEdges():
            for target in edge.getOutgoing():
                assert target.getToNode() != edge.getFromNode(), f"U-turn {edge.getID()} -> {target.getID()}"


def test_list_command_lists_every_scenario():
    res = run_cli("tsc_goda.scenarios", "list", check=True)
    for name in scenario_names():
        assert name in res.stdout


def test_scenario_json_and_resolve():
    sc = resolve("single_intersection")
    meta = json.loads((sc.folder / "scenario.json").read_text())
    assert meta["tls_ids"] == ["intersection_1_1"] and sc.num_seconds == meta["num_seconds"]
