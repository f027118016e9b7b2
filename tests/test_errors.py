import pytest

from tests.conftest import run_cli


@pytest.mark.parametrize("args, bad, valid", [
    (["--scenario", "paris"], "paris", "jinan_1"),
    (["--controller", "magic"], "magic", "max_pressure"),
    (["--observation", "pixels"], "pixels", "datalight"),
    (["--reward", "speed"], "speed", "queue"),
])
def test_unknown_names_get_one_line_and_exit_2(tmp_path, args, bad, valid):
    res = run_cli("tsc_goda.collect", *args, "--out", tmp_path / "o")
    assert res.returncode == 2
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and bad in lines[0] and valid in lines[0]
    assert not (tmp_path / "o").exists()


def test_missing_and_corrupt_network_files(tmp_path):
    res = run_cli("tsc_goda.evaluate", "--net", tmp_path / "none.net.xml", "--routes", tmp_path / "none.rou.xml")
    assert res.returncode == 2 and "does not exist" in res.stderr and "Traceback" not in res.stderr
    bad = tmp_path / "bad.net.xml"
    bad.write_text("<net><edge id=")
    routes = tmp_path / "r.rou.xml"
    routes.write_text("<routes/>")
    res = run_cli("tsc_goda.collect", "--net", bad, "--routes", routes, "--out", tmp_path / "o")
    assert res.returncode == 2 and "bad.net.xml" in res.stderr and "Traceback" not in res.stderr
    assert not (tmp_path / "o").exists()


def test_corrupt_route_file(tmp_path):
    from tests.conftest import ROOT

    net = ROOT / "scenarios" / "single_intersection" / "single_intersection.net.xml"
    routes = tmp_path / "r.rou.xml"
    routes.write_text('<routes><vehicle id="v" depart="0"><route edges="nowhere"/></vehicle></routes>')
    res = run_cli("tsc_goda.collect", "--net", net, "--routes", routes, "--out", tmp_path / "o")
    assert res.returncode == 2 and "vehicle 'v' uses edge 'nowhere'" in res.stderr and "Traceback" not in res.stderr
    assert not (tmp_path / "o").exists()


def test_existing_out_needs_overwrite(tmp_path):
    out = tmp_path / "o"
    out.mkdir()
    (out / "keep.txt").write_text("mine")
    res = run_cli("tsc_goda.collect", "--scenario", "single_intersection", "--samples", "10", "--out", out)
    assert res.returncode == 2 and "--overwrite" in res.stderr
    assert (out / "keep.txt").read_text() == "mine"


def test_unwritable_out(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    res = run_cli("tsc_goda.collect", "--scenario", "single_intersection", "--samples", "10",
                  "--out", blocker / "sub" / "o")
    assert res.returncode == 2 and "not writable" in res.stderr
