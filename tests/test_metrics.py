import pytest

from tsc_goda.env.metrics import episode_metrics

VEHROUTE = """<routes>
  <vehicle id="a" depart="10.00" arrival="130.00">
    <route edges="in1 mid out" exitTimes="50.00 100.00 130.00"/>
  </vehicle>
  <vehicle id="b" depart="200.00">
    <route edges="in1 mid out" exitTimes="260.00 -1 -1"/>
  </vehicle>
</routes>"""
TRIPINFO = """<tripinfos><tripinfo id="a" waitingTime="4.00"/><tripinfo id="b" waitingTime="10.00"/></tripinfos>"""
STATS = """<statistics><teleports total="1"/><safety collisions="0"/></statistics>"""


def test_travel_time_counts_incoming_roads_up_to_the_end(tmp_path):
    for name, text in (("v.xml", VEHROUTE), ("t.xml", TRIPINFO), ("s.xml", STATS)):
        (tmp_path / name).write_text(text)
    m = episode_metrics(tmp_path / "v.xml", tmp_path / "t.xml", tmp_path / "s.xml", end_time=300.0,
                        controlled_edges={"in1", "mid"}, scheduled=3)
    # a: in1 40 s + mid 50 s = 90; b: in1 60 s + mid 260..300 = 40 -> 100
    assert m["average_travel_time"] == pytest.approx(95.0)
    assert m["full_trip_travel_time"] == pytest.approx((120 + 100) / 2)
    assert (m["inserted"], m["arrived"], m["insertion_backlog"], m["teleports"]) == (2, 1, 1, 1)
    assert m["mean_waiting_time"] == pytest.approx(7.0)
