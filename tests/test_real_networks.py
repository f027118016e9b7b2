"""Real-shaped SUMO networks (scenarios/real_shaped/): a network's own programs, junctions of any shape, routes that
start late in the day, and bad input. Real SUMO throughout."""

import json
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from tests.conftest import ROOT, run_cli
from tsc_goda._sumo import sumo_binary
from tsc_goda.env.metrics import tripinfo_summary

NETWORKS = ("corridor", "cluster", "star")


def sumocfg(name: str):
    return ROOT / "scenarios" / "real_shaped" / name / f"{name}.sumocfg"


def sumo_itself(cfg, seed: int, tmp_path) -> dict:
    """`sumo -c` on the configuration, as SUMO runs it on its own: what its tripinfo and statistics say."""
    ti, st = tmp_path / "sumo_tripinfo.xml", tmp_path / "sumo_stats.xml"
    subprocess.run([sumo_binary("sumo"), "-c", str(cfg), "--seed", str(seed), "--no-step-log", "true",
                    "--no-warnings", "true", "--tripinfo-output", str(ti), "--tripinfo-output.write-unfinished",
                    "true", "--tripinfo-output.write-undeparted", "true", "--statistic-output", str(st)],
                   check=True, capture_output=True)
    end = float(ET.parse(cfg).getroot().find(".//end").get("value"))
    tele = ET.parse(st).getroot().find("teleports")
    return dict(tripinfo_summary(ti, end), teleports=int(tele.get("total")) if tele is not None else 0)


@pytest.mark.parametrize("name", NETWORKS)
def test_the_env_running_a_networks_own_program_is_sumo_itself(name, tmp_path):
    """fixed_time on a user's network is its own program: through the env (every stage's path, `evaluate --sumocfg`)
    the same vehicles enter, with the same mean trip duration, time loss and waiting time as `sumo -c` (within 1 %),
    and no more teleports."""
    ref = sumo_itself(sumocfg(name), 3, tmp_path)
    run_cli("tsc_goda.evaluate", "--sumocfg", sumocfg(name), "--controller", "fixed_time", "--depart-offset", "0",
            "--seed", "3", "--quiet", "--json", tmp_path / "m.json", check=True)
    m = json.loads((tmp_path / "m.json").read_text())
    assert m["env"]["phases"] is None and m["inserted"] == ref["inserted"] > 500
    assert m["insertion_backlog"] == ref["not_inserted"] and m["teleports"] <= ref["teleports"]
    for ours, theirs in (("full_trip_travel_time", "duration"), ("time_loss", "time_loss"),
                         ("mean_waiting_time", "waiting")):
        assert m[ours] == pytest.approx(ref[theirs], rel=0.01), (ours, m[ours], ref[theirs])


CITY_PROGRAM = """<additional>
    <tlLogic id="X" type="static" programID="city" offset="10">
        <phase duration="30" state="GGGGgGrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyyyrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="30" state="rrrrrrrrrrGGGGggrrrrrGGGggg"/>
        <phase duration="3"  state="rrrrrrrrrryyyyyyrrrrryyyyyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="36" state="rrrrrGGGggrrrrrrGGgggrrrrrr"/>
        <phase duration="3"  state="rrrrryyyggrrrrrryygggrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
</additional>
"""


def test_a_program_from_an_additional_file_is_the_one_controlled_and_run(tmp_path):
    """A city's signal timings often come in an additional file: SUMO runs the last program it loads, so the env
    takes that program's green phases as the actions and its timings as `fixed_time`, which again is `sumo -c`."""
    import shutil

    from tsc_goda.env import parallel_env

    src = sumocfg("star").parent
    for f in ("star.net.xml", "star.rou.xml"):
        shutil.copy(src / f, tmp_path / f)
    (tmp_path / "city.add.xml").write_text(CITY_PROGRAM)
    cfg = tmp_path / "star.sumocfg"
    cfg.write_text(sumocfg("star").read_text().replace(
        '<route-files value="star.rou.xml"/>', '<route-files value="star.rou.xml"/>\n'
        '        <additional-files value="city.add.xml"/>'))
    env = parallel_env(None, sumocfg=str(cfg))
    x = env.map_of["X"]
    assert x.program["id"] == "city" and x.red_time == 2
    assert x.green_states == ["GGGGgGrrrrrrrrrrrrrrrrrrrrr", "rrrrrrrrrrGGGGggrrrrrGGGggg",
                              "rrrrrGGGggrrrrrrGGgggrrrrrr"]
    env.close()
    ref = sumo_itself(cfg, 3, tmp_path)
    run_cli("tsc_goda.evaluate", "--sumocfg", cfg, "--controller", "fixed_time", "--depart-offset", "0",
            "--seed", "3", "--quiet", "--json", tmp_path / "m.json", check=True)
    m = json.loads((tmp_path / "m.json").read_text())
    assert m["inserted"] == ref["inserted"] and m["teleports"] <= ref["teleports"]
    for ours, theirs in (("full_trip_travel_time", "duration"), ("time_loss", "time_loss")):
        assert m[ours] == pytest.approx(ref[theirs], rel=0.01), (ours, m[ours], ref[theirs])
    plain = sumo_itself(sumocfg("star"), 3, tmp_path)  # the city's timings differ from the net's: a real check
    assert abs(plain["time_loss"] - ref["time_loss"]) > 0.5
    # a later file's program replaces an earlier one's, gzipped files read as SUMO reads them
    import gzip

    later = CITY_PROGRAM.replace('programID="city"', 'programID="later"').replace('duration="36"', 'duration="20"')
    (tmp_path / "later.add.xml.gz").write_bytes(gzip.compress(later.encode()))
    cfg.write_text(cfg.read_text().replace('value="city.add.xml"', 'value="city.add.xml,later.add.xml.gz"'))
    env = parallel_env(None, sumocfg=str(cfg))
    assert env.map_of["X"].program["id"] == "later" and env.map_of["X"].program["phases"][6] == [
        "rrrrrGGGggrrrrrrGGgggrrrrrr", 20]
    assert env.map_of["T"].program["id"] == "0"  # a TLS no additional file names keeps the net's program
    env.reset(seed=0)  # SUMO runs the same program
    env.close()


def test_max_pressure_over_program_phases_beats_the_own_program_there(tmp_path):
    """On each network max pressure over the programs' green phases inserts every vehicle the own program inserts
    and loses less time on at least two of the three, teleporting no more (in the cluster only because it releases
    vehicles trapped between the cluster's two stop lines first; results/real_networks/)."""
    better = 0
    for name in NETWORKS:
        runs = {}
        for ctrl in ("fixed_time", "max_pressure"):
            out = tmp_path / f"{name}_{ctrl}.json"
            run_cli("tsc_goda.evaluate", "--sumocfg", sumocfg(name), "--controller", ctrl, "--quiet", "--json", out,
                    check=True)
            runs[ctrl] = json.loads(out.read_text())
        own, mp = runs["fixed_time"], runs["max_pressure"]
        assert mp["inserted"] >= own["inserted"], name
        assert mp["teleports"] <= own["teleports"], name
        better += mp["time_loss"] < own["time_loss"]
    assert better >= 2


def test_program_phases_of_junctions_of_any_shape():
    """3-leg and 5-leg junctions, a cluster of two nodes under one light, two roads on one approach: each TLS is
    controlled with its program's green phases (yellow and all-red transitions left out, duplicates merged), the
    network's action space is the largest count, the rest masked."""
    from tsc_goda.env import parallel_env

    env = parallel_env(None, sumocfg=str(sumocfg("star")))
    assert env.phase_source == "program" and env.begin == 43200 and env.num_seconds == 3600
    by_id = {m.tls_id: m for m in env.maps}
    assert [len(by_id[t].green_states) for t in ("T", "X")] == [3, 4] and env.n_phases == 4
    assert by_id["T"].available == [True, True, True, False] and by_id["X"].red_time == 1
    for m in env.maps:
        for g in m.green_states:
            assert "y" not in g and any(c in "Gg" for c in g)
    cluster = parallel_env(None, sumocfg=str(sumocfg("cluster")))
    joined = next(m for m in cluster.maps if m.tls_id.startswith("joined"))
    k = next(m for m in cluster.maps if m.tls_id == "K")
    assert len(joined.green_states) == 2 and len(k.movement_lanes["NT"]) == 2  # two northern roads, one approach
    obs, infos = env.reset(seed=0)
    assert infos["T"]["action_mask"].tolist() == [1, 1, 1, 0]
    assert np.isneginf(infos["T"]["phase_varaiya_pressure"][3])
    for _ in range(3):
        obs, _, _, _, infos = env.step({"T": 2, "X": 3})
    assert infos["T"]["phase"] == 2 and infos["X"]["phase"] == 3
    tl = env._sim.trafficlight
    assert tl.getRedYellowGreenState("X") == by_id["X"].green_states[3]
    env.close()


def test_vehicles_trapped_inside_a_joined_cluster_are_counted_and_released_first():
    """The cluster's two nodes are one TLS joined by roads of 0.2 m: a vehicle that crossed one node waits inside that
    junction, at the other node's stop line, blocking the crossing it stands on. The env counts it for the phases
    that give its link green (`phase_trapped`), and max pressure chooses such a phase before any other; pressure alone
    (the argmax) keeps the blocked main road's phase instead."""
    from behavior_policies import MaxPressure
    from tsc_goda.env import parallel_env

    env = parallel_env(None, sumocfg=str(sumocfg("cluster")))
    joined = next(m for m in env.maps if m.tls_id.startswith("joined"))
    assert joined.trap_vias and all(not m.trap_vias for m in env.maps if m is not joined)
    obs, infos = env.reset(seed=100)
    seen = 0
    while env.agents:
        info = infos[joined.tls_id]
        trapped = info["phase_trapped"]
        # what SUMO says: vehicles halted on the cluster's internal lanes whose next signal is this TLS's, not green
        veh = env._sim.vehicle
        links = [veh.getNextTLS(v)[0][1] for ln in env._trap_lanes[joined.tls_id]
                 for v in env._sim.lane.getLastStepVehicleIDs(ln)
                 if veh.getSpeed(v) < 0.1 and veh.getNextTLS(v) and veh.getNextTLS(v)[0][0] == joined.tls_id
                 and veh.getNextTLS(v)[0][3] not in "Gg"]
        expected = [sum(g[i] in "Gg" for i in links) for g in joined.green_states]
        assert trapped.tolist() == expected + [0] * (env.n_phases - len(expected))
        if trapped.any():
            choice = MaxPressure().act(obs, infos)[joined.tls_id]
            assert trapped[choice] == trapped.max()  # the phase releasing the most of them
            assert sum(joined.green_states[choice][i] in "Gg" for i in links) == trapped.max()
            seen += int(np.argmax(info["phase_varaiya_pressure"]) != choice)
        actions = {a: int(np.argmax(infos[a]["phase_varaiya_pressure"])) for a in env.agents}  # pressure alone
        obs, _, _, _, infos = env.step(actions)
    assert seen > 0  # pressure alone would have kept the trapped vehicles waiting at least once
    assert infos[joined.tls_id]["phase_trapped"].shape == (env.n_phases,)


def test_a_link_without_a_turn_direction_is_refused_under_a_movement_set(tmp_path):
    """A movement set cannot place a link whose direction SUMO leaves 'invalid': rather than keep it red for good,
    the TLS is refused with its id and the link; its own program's phases still control it."""
    from tsc_goda.env.network import build_maps
    from tsc_goda.errors import UsageError

    net = (ROOT / "scenarios" / "single_intersection" / "single_intersection.net.xml").read_text()
    odd = tmp_path / "odd.net.xml"
    odd.write_text(net.replace('linkIndex="10" dir="s"', 'linkIndex="10" dir="invalid"', 1))
    with pytest.raises(UsageError, match=r"TLS 'intersection_1_1' .* link\(s\) 10 have no turn direction"):
        build_maps(odd, 8)
    assert build_maps(odd, "program")[0].link_movement[10] is None
    assert build_maps(ROOT / "scenarios" / "single_intersection" / "single_intersection.net.xml", 8)


def test_a_change_shows_yellow_then_the_programs_all_red_then_green():
    from tsc_goda.env import parallel_env

    env = parallel_env(None, sumocfg=str(sumocfg("star")), tls_ids=["X"], delta_time=15, yellow_time=3)
    env.reset(seed=0)
    env.step({"X": 0})
    x = env.maps[0]
    seen = []
    real_advance = env._advance

    def watch(until):
        while env.t < until:
            real_advance(env.t + 1)
            seen.append(env._sim.trafficlight.getRedYellowGreenState("X"))
    env._advance = watch
    env.step({"X": 3})
    from tsc_goda.env.network import transition_state

    yellow, red = transition_state(x.green_states[0], x.green_states[3]), \
        transition_state(x.green_states[0], x.green_states[3], red=True)
    assert seen[:3] == [yellow] * 3 and seen[3] == red and seen[4:] == [x.green_states[3]] * 11
    assert "y" in yellow and "y" not in red
    env.close()


def test_back_to_the_program_resumes_its_clock():
    """After the env drove a TLS, RUN_PROGRAM hands it back at the phase its program's clock has reached."""
    from tsc_goda.env import parallel_env
    from tsc_goda.env.tsc_env import RUN_PROGRAM

    env = parallel_env(None, sumocfg=str(sumocfg("corridor")), tls_ids=["A"])
    env.reset(seed=0)
    tl = env._sim.trafficlight
    start_phase, start_next = tl.getPhase("A"), tl.getNextSwitch("A")
    env.step({"A": 1})
    env.step({"A": 1})
    env.step({"A": RUN_PROGRAM})  # after a 5-s yellow the program again, where its clock is at 45 s
    program = env.maps[0].program["phases"]
    t, idx, switch = env._sim.simulation.getTime(), start_phase, start_next
    while switch < t:  # at its switch second SUMO still shows the phase ending
        idx = (idx + 1) % len(program)
        switch += program[idx][1]
    assert tl.getProgram("A") == env.maps[0].program["id"] and tl.getPhase("A") == idx
    assert tl.getNextSwitch("A") == pytest.approx(switch)
    env.close()


def test_movement_phase_sets_give_every_link_green_in_a_cycle():
    """A U-turn link goes green with its approach's left, and a left on a lane shared with the through is
    permitted (g) while the through is green: no link stays red for a whole cycle of the 8 phases."""
    from tsc_goda.env import parallel_env

    env = parallel_env(None, sumocfg=str(sumocfg("corridor")), phases=8, tls_ids=["A"])
    m = env.maps[0]
    assert m.phases[0] == "WT+ET"
    never = [i for i in range(m.n_links) if all(s[i] == "r" for s in m.green_states)]
    assert not never, f"links {never} of TLS A never get green"
    shared = [i for i, mv in enumerate(m.link_movement) if mv == "WL"]
    assert any(m.green_states[0][i] == "g" for i in shared)  # WT+ET: the shared lane's left yields


def test_routes_starting_late_in_the_day(tmp_path):
    """--net/--routes start at the first departure rounded down to the minute (printed); a window without any
    departure is refused naming the departures; --begin sets the start."""
    folder = ROOT / "scenarios" / "real_shaped" / "corridor"
    net, routes = folder / "corridor.net.xml", folder / "corridor.rou.xml"
    res = run_cli("tsc_goda.evaluate", "--net", net, "--routes", routes, "--controller", "max_pressure",
                  "--num-seconds", "600", "--quiet", "--json", tmp_path / "m.json")
    assert res.returncode == 0, res.stderr
    assert "starting at 25200 s (7:00:00)" in res.stdout
    m = json.loads((tmp_path / "m.json").read_text())
    assert m["inserted"] > 100 and m["env"]["begin"] == 25200
    res = run_cli("tsc_goda.evaluate", "--net", net, "--routes", routes, "--controller", "max_pressure",
                  "--begin", "0", "--json", tmp_path / "none.json")
    lines = res.stderr.strip().splitlines()
    assert res.returncode == 2 and len(lines) == 1 and "no vehicle departs between 0:00:00 and 1:00:00" in lines[0]
    assert "7:00:0" in lines[0] and not (tmp_path / "none.json").exists()


def bad_input(tmp_path, *args) -> str:
    res = run_cli("tsc_goda.collect", *args, "--samples", "100", "--out", tmp_path / "out")
    lines = res.stderr.strip().splitlines()
    assert res.returncode == 2 and len(lines) == 1 and "Traceback" not in res.stderr, res.stderr
    assert not (tmp_path / "out").exists()
    return lines[0]


def test_bad_real_network_input_is_one_line_and_writes_nothing(tmp_path):
    folder = ROOT / "scenarios" / "real_shaped" / "corridor"
    cfg = tmp_path / "broken.sumocfg"
    cfg.write_text(sumocfg("corridor").read_text().replace("corridor.rou.xml", "missing.rou.xml"))
    (tmp_path / "corridor.net.xml").write_text((folder / "corridor.net.xml").read_text())
    assert "names route-files" in bad_input(tmp_path, "--sumocfg", cfg) and "missing.rou.xml" in bad_input(
        tmp_path, "--sumocfg", cfg)
    assert "no vehicle departs" in bad_input(tmp_path, "--sumocfg", sumocfg("corridor"), "--begin", "40000")
    plain = tmp_path / "plain.net.xml"  # the corridor with its signals taken out: priority junctions
    text = re.sub(r' (tl|linkIndex)="[^"]*"', "", (folder / "corridor.net.xml").read_text())
    text = text.replace('type="traffic_light"', 'type="priority"')
    plain.write_text(text[:text.index("<tlLogic")] + text[text.rindex("</tlLogic>") + len("</tlLogic>"):])
    assert "has no traffic lights" in bad_input(tmp_path, "--net", plain, "--routes", folder / "corridor.rou.xml")
    routes = tmp_path / "r.rou.xml"
    routes.write_text('<routes><trip id="t0" depart="25210" from="W_A" to="nowhere"/></routes>')
    assert "trip 't0' uses edge 'nowhere'" in bad_input(tmp_path, "--net", folder / "corridor.net.xml",
                                                        "--routes", routes)


def test_the_own_program_is_recorded_as_the_green_it_shows_and_an_action_takes_the_tls_over():
    """Following its program, TLS A (42 s per green, 3 s yellow) is logged as the green shown longest in each 15-s
    step; an action for the green it shows already holds that green from then on (the program is stopped)."""
    from tsc_goda import rollout
    from tsc_goda.env import parallel_env

    kw = dict(scenario=None, sumocfg=str(sumocfg("corridor")), num_seconds=180)
    tr = rollout.run_episode(kw, {"controller": "fixed_time"}, seed=0)["transitions"]
    assert tr["actions"][tr["intersection_ids"] == 0].tolist() == [0, 0, 0, 1, 1, 1] * 2
    env = parallel_env(None, sumocfg=str(sumocfg("corridor")), tls_ids=["A"])
    env.reset(seed=0)
    for _ in range(3):  # 45 s: the program itself would show yellow from 42 s and its next green from 45 s
        env.step({"A": 0})
    tl = env._sim.trafficlight
    assert tl.getProgram("A") == "online" and tl.getRedYellowGreenState("A") == env.maps[0].green_states[0]
    env.close()


def test_a_log_of_the_own_program_with_exploration(tmp_path):
    """A fixed-time log on a real network: the program's greens as actions (+ epsilon random ones), the per-TLS
    phases in the metadata; it loads as any dataset."""
    from tsc_goda import load_dataset

    run_cli("tsc_goda.collect", "--sumocfg", sumocfg("corridor"), "--controller", "fixed_time", "--epsilon", "0.2",
            "--samples", "500", "--quiet", "--out", tmp_path / "log", check=True)
    d = load_dataset(tmp_path / "log")
    assert d.metadata["phases"] == "program" and d.metadata["action_phases"] == ["p0", "p1", "p2", "p3"]
    assert d.metadata["tls_phases"]["C"]["movements"][0] and len(d.metadata["tls_phases"]["A"]["states"]) == 2
    a = d.arrays["actions"][d.arrays["intersection_ids"] == 0]  # TLS A: 2 green phases
    assert set(a.tolist()) == {0, 1}
    c = d.arrays["actions"][d.arrays["intersection_ids"] == 2]
    assert set(c.tolist()) == {0, 1, 2, 3}


def test_the_study_readme_shows_the_committed_tables():
    folder = ROOT / "results" / "real_networks"
    readme = (folder / "README.md").read_text()
    assert (folder / "table.md").read_text() in readme
    pipeline = [line for line in (folder / "pipeline" / "table.md").read_text().splitlines() if line.startswith("|")]
    assert "\n".join(pipeline) in readme


def test_the_whole_pipeline_runs_on_a_real_shaped_network(tmp_path):
    """experiments/smoke_real.toml: collect the own program's log with exploration, GODA and SynthER, BCQ, CQL and
    DataLight on each training set, every policy evaluated in SUMO, the report — on a user's .sumocfg."""
    import pandas as pd

    run_cli("tsc_goda.experiment", ROOT / "experiments" / "smoke_real.toml", "--workers", "2", "--quiet", "--out",
            tmp_path / "grid", check=True, timeout=1200)
    run_cli("tsc_goda.report", tmp_path / "grid", "--out", tmp_path / "report", check=True)
    df = pd.read_csv(tmp_path / "grid" / "results.csv")
    assert len(df) == 9 and df["average_travel_time"].notna().all() and (df["inserted"] > 800).all()
    assert df["time_loss"].notna().all()
    table = (tmp_path / "report" / "travel_time.md").read_text()
    assert "| corridor | fixed_time |" in table and (tmp_path / "report" / "headline.md").is_file()
    delay = (tmp_path / "report" / "delay.md").read_text()
    assert "| corridor | fixed_time | CQL | GODA |" in delay and "| corridor | fixed_time | behaviour |" in delay
    assert any(p.name.startswith("delay_map_corridor") for p in (tmp_path / "report").iterdir())


def test_the_real_shaped_networks_rebuild_identically(tmp_path):
    """scenarios/real_shaped/build.py is their recipe: netconvert and the seeded demand give the committed files."""
    subprocess.run([sys.executable, str(ROOT / "scenarios" / "real_shaped" / "build.py"), "--out", str(tmp_path)],
                   check=True, capture_output=True)
    for name in NETWORKS:
        for suffix in (".net.xml", ".rou.xml", ".sumocfg"):
            ours = (ROOT / "scenarios" / "real_shaped" / name / f"{name}{suffix}").read_text()
            again = (tmp_path / name / f"{name}{suffix}").read_text()
            assert re.sub(r"<!--.*?-->", "", ours, flags=re.S) == re.sub(r"<!--.*?-->", "", again, flags=re.S)


def test_the_datalight_observation_says_which_movements_each_program_phase_serves():
    """Under program phases phase k serves other movements at each TLS: the datalight observation carries, per TLS,
    `serves_{phase}_{movement}` = 1 exactly for the movements its phase has a green link of (none for a phase it
    lacks), the same in every step."""
    from tsc_goda.env import parallel_env
    from tsc_goda.env.network import MOVEMENTS

    env = parallel_env(None, sumocfg=str(sumocfg("corridor")), observation="datalight", num_seconds=60)
    obs, _ = env.reset(seed=0)
    names = [f["name"] for f in env.observation_spec()]
    tls = env.tls_phases()
    assert len({tuple(t["movements"][1]) for t in tls.values()}) == 3  # slot p1 serves other movements at A, B, C
    for _ in range(2):
        for agent, o in obs.items():
            got = {(p, m) for p in env.phase_names for m in MOVEMENTS if o[names.index(f"serves_{p}_{m}")] == 1}
            want = {(f"p{k}", m) for k, mv in enumerate(tls[agent]["movements"]) for m in mv}
            assert got == want, agent
        obs, *_ = env.step({a: 0 for a in obs})
    env.close()
