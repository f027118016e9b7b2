import pytest

from tsc_goda.env.metrics import episode_metrics

VEHROUTE = """<routes>
  <vehicle id="a" depart="10.00" arrival="130.00">
    <route edges="in1 mid out" exitTimes="50.00 100.00 130.00"/>
  </vehicle>
  <vehicle id="b" depart="160.00" arrival="290.00">
    <route edges="in1 mid out" exitTimes="260.00 280.00 290.00"/>
  </vehicle>
</routes>"""
# a waited 4 s to enter (scheduled 6), b 10 s (scheduled 150); c never got in (scheduled 250: end - departDelay);
# d was loaded with a departure after the end (departDelay < 0): not scheduled in this episode
TRIPINFO = """<tripinfos>
  <tripinfo id="a" depart="10.00" departDelay="4.00" waitingTime="4.00"/>
  <tripinfo id="b" depart="160.00" departDelay="10.00" waitingTime="10.00"/>
  <tripinfo id="c" depart="-1" departDelay="50.00" waitingTime="0.00"/>
  <tripinfo id="d" depart="-1" departDelay="-3.00" waitingTime="0.00"/>
</tripinfos>"""
STATS = """<statistics><teleports total="1"/><safety collisions="0"/></statistics>"""


def _metrics(tmp_path, vehroute=VEHROUTE, tripinfo=TRIPINFO):
    for name, text in (("v.xml", vehroute), ("t.xml", tripinfo), ("s.xml", STATS)):
        (tmp_path / name).write_text(text)
    return episode_metrics(tmp_path / "v.xml", tmp_path / "t.xml", tmp_path / "s.xml", end_time=300.0,
                           controlled_edges={"in1", "mid"})


def test_travel_time_counts_incoming_roads_up_to_the_end(tmp_path):
    m = _metrics(tmp_path)
    # a: in1 40 s + mid 50 s = 90; b: in1 100 s + mid 20 s = 120
    assert m["average_travel_time"] == pytest.approx(105.0)
    assert m["full_trip_travel_time"] == pytest.approx((120 + 130) / 2)
    assert (m["inserted"], m["scheduled"], m["arrived"], m["insertion_backlog"], m["teleports"]) == (2, 3, 2, 1, 1)
    assert m["mean_waiting_time"] == pytest.approx(7.0)


def test_delay_inclusive_travel_time_counts_the_wait_to_enter_and_those_left_out(tmp_path):
    m = _metrics(tmp_path)
    # a: 90 + 4; b: 120 + 10; c: never inserted, 300 - 250 = 50
    assert m["delay_inclusive_travel_time"] == pytest.approx((94 + 130 + 50) / 3)


def test_jamming_the_entries_scores_worse_not_better(tmp_path):
    """A policy that keeps b out of the network looks better on the XLight average, worse on the delay-inclusive
    one."""
    jammed_routes = VEHROUTE.split('  <vehicle id="b"')[0] + "</routes>"
    jammed_trips = TRIPINFO.replace('<tripinfo id="b" depart="160.00" departDelay="10.00"',
                                    '<tripinfo id="b" depart="-1" departDelay="150.00"')
    open_m = _metrics(tmp_path)
    jam = _metrics(tmp_path, jammed_routes, jammed_trips)
    assert jam["insertion_backlog"] == 2 and jam["scheduled"] == open_m["scheduled"] == 3
    assert jam["average_travel_time"] < open_m["average_travel_time"]
    assert jam["delay_inclusive_travel_time"] > open_m["delay_inclusive_travel_time"]


def test_delay_per_intersection_is_the_time_on_its_roads_beyond_free_flow(tmp_path):
    for name, text in (("v.xml", VEHROUTE), ("t.xml", TRIPINFO), ("s.xml", STATS)):
        (tmp_path / name).write_text(text)
    m = episode_metrics(tmp_path / "v.xml", tmp_path / "t.xml", tmp_path / "s.xml", end_time=300.0,
                        controlled_edges={"in1", "mid"}, approaches={"in1": ("A", 30.0), "mid": ("B", 25.0)})
    # A (in1, 30 s free): a 40 s -> 10, b 100 s -> 70; B (mid, 25 s free): a 50 s -> 25, b 20 s -> 0 (not negative)
    assert m["per_intersection_delay"] == {"A": {"delay": pytest.approx(40.0), "vehicles": 2},
                                           "B": {"delay": pytest.approx(12.5), "vehicles": 2}}
    assert m["average_travel_time"] == pytest.approx(105.0)  # the other metrics as without approaches
    assert "per_intersection_delay" not in _metrics(tmp_path)


def test_a_vehicle_counts_once_per_intersection_and_an_unvisited_one_has_no_delay(tmp_path):
    for name, text in (("v.xml", VEHROUTE), ("t.xml", TRIPINFO), ("s.xml", STATS)):
        (tmp_path / name).write_text(text)
    m = episode_metrics(tmp_path / "v.xml", tmp_path / "t.xml", tmp_path / "s.xml", end_time=300.0,
                        controlled_edges={"in1", "mid"},
                        approaches={"in1": ("A", 30.0), "mid": ("A", 25.0), "nowhere": ("C", 10.0)})
    # A: a (10 + 25) = 35, b (70 + 0) = 70 -> two vehicles, 52.5 s each on average
    assert m["per_intersection_delay"]["A"] == {"delay": pytest.approx(52.5), "vehicles": 2}
    c = m["per_intersection_delay"]["C"]
    assert c["vehicles"] == 0 and c["delay"] != c["delay"]  # NaN: no vehicle, no delay measured
