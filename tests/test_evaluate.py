import json

from tests.conftest import run_cli
from tsc_goda.env.metrics import METRIC_NAMES


def test_evaluate_json_holds_every_metric(tmp_path):
    out = tmp_path / "m.json"
    run_cli("tsc_goda.evaluate", "--scenario", "single_intersection", "--controller", "advanced_max_pressure",
            "--episodes", "2", "--json", out, "--quiet", check=True)
    m = json.loads(out.read_text())
    for k in METRIC_NAMES:
        assert isinstance(m[k], float), k
    assert len(m["episodes"]) == 2 and m["episodes"][0]["seed"] == 0 and m["episodes"][1]["seed"] == 1
    assert m["scheduled"] == 120 and m["inserted"] <= m["scheduled"]


def test_max_pressure_beats_fixed_time_on_jinan_1(tmp_path):
    tt = {}
    for c in ("fixed_time", "max_pressure"):
        out = tmp_path / f"{c}.json"
        run_cli("tsc_goda.evaluate", "--scenario", "jinan_1", "--controller", c, "--json", out, "--quiet",
                check=True)
        tt[c] = json.loads(out.read_text())["average_travel_time"]
    assert 150 < tt["max_pressure"] < tt["fixed_time"] < 700
