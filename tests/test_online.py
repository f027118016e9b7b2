"""Advanced-CoLight: the neighbour graph, the attention network, weights files, online training and its CLI."""

import csv
import json

import numpy as np
import pytest
import torch

from behavior_policies.advanced_colight import (
    AdvancedCoLight,
    ColightConfig,
    build_network,
    neighbour_graph,
    road_distances,
    save_weights,
)
from tests.conftest import ROOT, interrupt_when, run_cli

JINAN = ROOT / "scenarios" / "jinan_1" / "jinan_1.net.xml"


def _jinan_ids():
    from tsc_goda.env.network import build_maps

    return [m.tls_id for m in build_maps(JINAN)]


def test_neighbours_by_road_distance_for_weights_trained_that_way():
    ids = _jinan_ids()  # intersection_C_R on a 4 x 3 grid
    dist = road_distances(JINAN, ids)
    assert np.allclose(dist, dist.T) and np.all(np.diag(dist) == 0)
    index, mask = neighbour_graph(JINAN, ids, k=5, metric="road")
    assert mask.all() and list(index[:, 0]) == list(range(len(ids)))
    corner = ids.index("intersection_1_1")
    # blocks are 400 m east-west and 800 m north-south: by road, two blocks east (736 m) come before one north (768)
    assert [ids[j] for j in index[corner]] == ["intersection_1_1", "intersection_2_1", "intersection_3_1",
                                               "intersection_1_2", "intersection_4_1"]
    assert dist[corner, ids.index("intersection_2_1")] == pytest.approx(368, abs=1)
    assert all(dist[corner, j] <= dist[corner, m] for j in index[corner] for m in range(len(ids))
               if m not in index[corner])


def test_neighbours_are_the_nearest_by_straight_line_itself_first_as_advanced_xlight():
    ids = _jinan_ids()
    index, mask = neighbour_graph(JINAN, ids, k=5)  # the default: Advanced-XLight's adjacency
    corner = ids.index("intersection_1_1")
    # 400 m east (2_1), then 800 m: east again (3_1) and north (1_2), tied, by id; then the diagonal 2_2 (894 m)
    assert [ids[j] for j in index[corner]] == ["intersection_1_1", "intersection_2_1", "intersection_1_2",
                                               "intersection_3_1", "intersection_2_2"]
    assert mask.all() and list(index[:, 0]) == list(range(len(ids)))


def test_the_attention_is_advanced_xlights_relu_unscaled_and_old_weights_keep_theirs():
    from behavior_policies.advanced_colight import LEGACY_CONFIG

    ids = _jinan_ids()
    index, mask = (torch.as_tensor(x) for x in neighbour_graph(JINAN, ids))
    obs = torch.as_tensor(np.random.default_rng(2).normal(0, 5, (len(ids), 32)).astype(np.float32))
    torch.manual_seed(0)
    ref = build_network(ColightConfig())
    torch.manual_seed(0)
    old = build_network(ColightConfig(attention="scaled"))  # the same parameters
    assert not torch.allclose(ref(obs, index, mask), old(obs, index, mask))
    # ReLU on query, key and value: a value layer whose outputs are all negative gives the Q head nothing but its bias
    with torch.no_grad():
        ref.value.weight.zero_()
        ref.value.bias.fill_(-1.0)
        bias_only = ref.q_head(ref.out(torch.zeros(ref.cfg.head_dim)))
    assert torch.allclose(ref(obs, index, mask), bias_only.expand(len(ids), -1))
    # and a weights file written before the option (its config lacks it) loads as it was trained
    payload = {"config": {k: v for k, v in vars(ColightConfig()).items() if k not in LEGACY_CONFIG},
               "state_dict": old.state_dict()}
    loaded = AdvancedCoLight.from_payload(payload)
    assert loaded.cfg.attention == "scaled" and loaded.cfg.neighbour_metric == "road"
    assert torch.allclose(loaded.net(obs, index, mask), old(obs, index, mask))


def test_td_target_is_the_scaled_reward_plus_gamma_times_the_best_available_next_q():
    from tsc_goda.online import td_target

    r = torch.tensor([[-40.0, -8.0]])  # one sample, two intersections
    next_q = torch.tensor([[[1.0, 5.0, 2.0], [-3.0, -1.0, -2.0]]])
    available = torch.tensor([[True, False, True], [True, True, True]])  # phase 1 does not exist at the first
    y = td_target(r, next_q, available, reward_scale=0.25 / 20, gamma=0.8)
    assert torch.allclose(y, torch.tensor([[-40 * 0.0125 + 0.8 * 2.0, -8 * 0.0125 + 0.8 * -1.0]]))


def test_validation_falls_every_eval_every_episodes_whatever_the_workers():
    from tsc_goda.online import episodes_of_iteration, validates_after

    for workers in (1, 2, 3, 4):
        done, validated = 0, []
        while done < 23:  # train()'s loop: an iteration's episodes, then validation if due
            done = episodes_of_iteration(done, 23, workers, 5)[-1] + 1
            if validates_after(done, 23, 5):
                validated.append(done)
        assert validated == [5, 10, 15, 20, 23], workers
    assert not validates_after(5, 23, 0)  # --eval-every 0: never


def test_the_target_network_is_the_online_network_after_each_update(tmp_path):
    from tsc_goda.online import Trainer, parse_args

    args = parse_args(["--scenario", "single_intersection", "--updates", "5", "--batch-size", "4", "--out",
                       str(tmp_path)])
    trainer = Trainer(args, [{"scenario": "single_intersection", "reward": "queue"}], tmp_path)
    rng = np.random.default_rng(0)
    n, d = len(trainer.agents), trainer.cfg.obs_dim
    for _ in range(8):
        trainer.replay.add(rng.normal(size=(1, n, d)).astype(np.float32), rng.integers(0, 8, (1, n)),
                           -rng.random((1, n)).astype(np.float32), rng.normal(size=(1, n, d)).astype(np.float32))
    before = {k: v.clone() for k, v in trainer.target.state_dict().items()}
    trainer.update(0)
    net, target = trainer.net.state_dict(), trainer.target.state_dict()
    assert all(torch.equal(net[k], target[k]) for k in net)  # refreshed
    assert any(not torch.equal(before[k], target[k]) for k in before)  # to the updated network, not the old one


def _net(seed=0):
    torch.manual_seed(seed)
    return build_network(ColightConfig())


def test_permuting_the_agents_gives_the_same_actions():
    ids = _jinan_ids()
    net = _net()
    rng = np.random.default_rng(0)
    obs = torch.as_tensor(rng.normal(0, 5, (len(ids), 32)).astype(np.float32))
    index, mask = (torch.as_tensor(x) for x in neighbour_graph(JINAN, ids))
    q = net(obs, index, mask)
    perm = rng.permutation(len(ids))
    p_index, p_mask = (torch.as_tensor(x) for x in neighbour_graph(JINAN, [ids[i] for i in perm]))
    q_perm = net(obs[perm], p_index, p_mask)
    assert torch.allclose(q_perm, q[perm], atol=1e-5)
    assert (q_perm.argmax(1) == q[perm].argmax(1)).all()


def test_attention_reads_neighbours_and_only_neighbours():
    ids = _jinan_ids()
    net = _net(1)
    index, mask = (torch.as_tensor(x) for x in neighbour_graph(JINAN, ids, k=3))
    obs = torch.zeros(len(ids), 32)
    obs[:, 0] = 1.0
    q = net(obs, index, mask)
    i = ids.index("intersection_1_1")
    neighbour = int(index[i, 1])
    far = next(j for j in range(len(ids)) if j not in index[i].tolist())
    for j, should_change in ((neighbour, True), (far, False)):
        changed = obs.clone()
        changed[j, 8:] = 20.0
        diff = (net(changed, index, mask)[i] - q[i]).abs().max().item()
        assert (diff > 1e-4) == should_change, (ids[j], diff)


def _infos_from_env(env):
    _, infos = env.reset(seed=5)
    for _ in range(4):  # some traffic on the roads
        _, _, _, _, infos = env.step({a: 1 for a in env.agents})
    return infos


def test_save_then_load_gives_identical_greedy_actions(tmp_path):
    from tsc_goda.env import parallel_env

    env = parallel_env("jinan_1", num_seconds=300)
    trained = AdvancedCoLight()
    trained.net, trained.cfg = _net(3), ColightConfig()
    trained.bind(env)
    infos = _infos_from_env(env)
    meta = {"scenario": "jinan_1", "tls_ids": list(env.possible_agents), "phases": env.phase_names,
            "feature_names": [f["name"] for f in env._amp.feature_spec(env.maps[0], 15)], "delta_time": 15,
            "yellow_time": 5}
    save_weights(tmp_path / "w.pt", trained.net, trained.cfg, meta)
    loaded = AdvancedCoLight(weights=str(tmp_path / "w.pt"))
    loaded.bind(env)
    obs = {a: None for a in env.agents}
    assert np.allclose(trained.q_values(infos), loaded.q_values(infos))
    assert trained.act(obs, infos) == loaded.act(obs, infos)
    env.close()
    # the file holds tensors and plain values only
    payload = torch.load(tmp_path / "w.pt", weights_only=True)
    assert payload["tls_ids"] == meta["tls_ids"]


def test_short_training_run_improves_on_the_untrained_network(tmp_path):
    out = tmp_path / "acl"
    run_cli("tsc_goda.online", "--scenario", "single_intersection", "--episodes", "8", "--eval-every", "4",
            "--updates", "100", "--seed", "1", "--out", out, "--quiet", check=True)
    rows = list(csv.DictReader(open(out / "learning_curve.csv")))
    val = [float(r["validation_travel_time"]) for r in rows if r["validation_travel_time"]]
    assert len(rows) == 9 and len(val) == 3  # episode 0 (untrained) + episodes 4 and 8
    assert min(val[1:]) < 0.8 * val[0], val
    summary = json.loads((out / "summary.json").read_text())
    assert summary["best_validation_travel_time"] == min(val[1:])
    # the shipped-weights format: collect runs the trained controller through --controller-params
    res = run_cli("tsc_goda.evaluate", "--scenario", "single_intersection", "--controller", "advanced_colight",
                  "--controller-params", json.dumps({"weights": str(out / "advanced_colight.pt")}), "--seed", "500",
                  "--json", tmp_path / "m.json", "--quiet", check=True)
    got = json.loads((tmp_path / "m.json").read_text())
    assert got["average_travel_time"] == pytest.approx(min(val[1:]), abs=0.01), res.stdout


def test_validation_is_flat_when_the_last_quarter_does_not_beat_the_best_before():
    from tsc_goda.online import flat_over_last_quarter

    falling = [(0, 900.0), (5, 400.0), (10, 350.0), (15, 330.0), (20, 310.0), (25, 300.0), (30, 290.0), (35, 280.0),
               (40, 270.0)]
    assert not flat_over_last_quarter(falling, 0.01)  # 270 is 7 % below the best up to episode 30
    level = falling[:7] + [(35, 289.0), (40, 291.0)]
    assert flat_over_last_quarter(level, 0.01) and not flat_over_last_quarter(level, 0.0)
    assert not flat_over_last_quarter(level[:5], 1.0)  # one validation after three quarters: not enough to say
    assert not flat_over_last_quarter([], 0.01)
    # the untrained network's score is not a point of the curve: with it, (0, 5) would be two points before 7.5
    assert not flat_over_last_quarter([(0, 900.0), (5, 400.0), (10, 390.0), (10, 390.0)], 1.0)


def test_until_flat_stops_training_once_validation_levels_off(tmp_path):
    """With a tolerance that any curve meets, the run stops at the first validation with two points each side of
    three quarters of its episodes and at least --min-episodes (episode 10 of a cap of 30 at --eval-every 2; episode
    12 with --min-episodes 12), says why, and a resume without --until-flat trains on to --episodes; a run that uses
    its whole budget did not stop early."""
    common = ["--scenario", "single_intersection", "--eval-every", "2", "--updates", "5", "--quiet"]
    out = tmp_path / "acl"
    run_cli("tsc_goda.online", *common, "--episodes", "30", "--until-flat", "1.0", "--min-episodes", "0",
            "--out", out, check=True)
    summary = json.loads((out / "summary.json").read_text())
    rows = list(csv.DictReader(open(out / "learning_curve.csv")))
    assert summary["episodes"] == 10 and len(rows) == 11 and summary["stopped_early"].startswith("validation flat")
    assert summary["flat_over_last_quarter"]["1"] is True
    run_cli("tsc_goda.online", *common, "--episodes", "14", "--resume", "--out", out, check=True)
    summary = json.loads((out / "summary.json").read_text())
    assert summary["episodes"] == 14 and summary["stopped_early"] is None
    late = tmp_path / "late"
    run_cli("tsc_goda.online", *common, "--episodes", "12", "--until-flat", "1.0", "--min-episodes", "12",
            "--out", late, check=True)
    summary = json.loads((late / "summary.json").read_text())
    assert summary["episodes"] == 12 and summary["stopped_early"] is None  # the budget's end, not an early stop


def test_resume_continues_exactly(tmp_path):
    common = ["--scenario", "single_intersection", "--eval-every", "0", "--updates", "20", "--quiet"]
    run_cli("tsc_goda.online", *common, "--episodes", "3", "--out", tmp_path / "full", check=True)
    run_cli("tsc_goda.online", *common, "--episodes", "2", "--out", tmp_path / "part", check=True)
    run_cli("tsc_goda.online", *common, "--episodes", "3", "--out", tmp_path / "part", "--resume", check=True)

    def curve(d):
        return [(r["episode"], r["average_travel_time"], r["loss"]) for r in
                csv.DictReader(open(tmp_path / d / "learning_curve.csv"))]

    assert curve("full") == curve("part") and len(curve("full")) == 3
    a = torch.load(tmp_path / "full" / "advanced_colight.pt", weights_only=True)["state_dict"]
    b = torch.load(tmp_path / "part" / "advanced_colight.pt", weights_only=True)["state_dict"]
    assert all(torch.equal(a[k], b[k]) for k in a)


@pytest.mark.parametrize("args, message", [
    (["tsc_goda.online", "--episodes", "0"], "--episodes must be at least 1"),
    (["tsc_goda.online", "--algo", "colight"], "unknown online algorithm 'colight'"),
    (["tsc_goda.online", "--epsilon-start", "1.5"], "--epsilon-start"),
    (["tsc_goda.online", "--resume", "--out", "/nonexistent/x"], "no checkpoint"),
    (["tsc_goda.collect", "--scenario", "single_intersection", "--controller", "advanced_colight"],
     "no trained Advanced-CoLight weights for scenario 'single_intersection'"),
    (["tsc_goda.evaluate", "--scenario", "single_intersection", "--controller", "advanced_colight",
      "--controller-params", '{"weights": "pyproject.toml"}'], "cannot be loaded safely"),
])
def test_bad_input_exits_2_with_one_line(args, message):
    res = run_cli(*args)
    assert res.returncode == 2, res.stderr
    assert message in res.stderr and len(res.stderr.strip().splitlines()) == 1 and "Traceback" not in res.stderr


def test_weights_for_another_network_are_refused(tmp_path):
    from behavior_policies import check_controller_scenario

    cfg = ColightConfig()
    save_weights(tmp_path / "w.pt", _net(), cfg, {"scenario": "single_intersection",
                                                  "tls_ids": ["intersection_1_1"], "phases": [], "feature_names": []})
    res = run_cli("tsc_goda.evaluate", "--scenario", "jinan_1", "--controller", "advanced_colight",
                  "--controller-params", json.dumps({"weights": str(tmp_path / "w.pt")}), "--num-seconds", "60")
    assert res.returncode == 2 and "do not fit scenario 'jinan_1'" in res.stderr and "tsc_goda.online" in res.stderr
    check_controller_scenario("advanced_colight", {"weights": str(tmp_path / "w.pt")}, "jinan_1")  # file is valid


def test_shipped_weights_run_on_a_fresh_install(tmp_path):
    from behavior_policies.advanced_colight import shipped_weights

    assert shipped_weights("jinan_1") is not None and shipped_weights("jinan_1").is_file()
    res = run_cli("tsc_goda.collect", "--scenario", "jinan_1", "--controller", "advanced_colight", "--epsilon", "0.1",
                  "--num-seconds", "150", "--samples", "10", "--out", tmp_path / "log", "--quiet")
    assert res.returncode == 0, res.stderr
    meta = json.loads((tmp_path / "log" / "metadata.json").read_text())
    assert "advanced_colight_jinan_1.pt" in json.dumps(meta)


def test_training_with_workers_stopped_by_sigterm_stops_at_once_leaving_no_temp_files(tmp_path):
    """Online training with two worker processes, stopped (`kill -- -PGID`) while both run a SUMO episode: it exits
    143 without waiting for the episodes, and the workers' scratch folder (their SUMO outputs in it) is gone. (PyTorch's
    optimiser step makes its own per-user cache folder, `torchinductor_USER`, in the temp directory and keeps it, as
    every PyTorch program does: not this stage's to remove.)"""
    import signal

    tmp = tmp_path / "tmp"
    tmp.mkdir()
    rc, err = interrupt_when("tsc_goda.online", "--scenario", "single_intersection", "--episodes", "200",
                             "--eval-every", "0", "--updates", "5", "--workers", "2", "--out", tmp_path / "acl",
                             "--quiet", sig=signal.SIGTERM, group=True, env={"TMPDIR": str(tmp)}, timeout=30,
                             what="both workers running SUMO",
                             ready=lambda: len(list(tmp.glob("tsc_goda_workers-*/tsc_goda_sumo-*"))) >= 2)
    assert rc == 143, err
    assert [p.name for p in tmp.iterdir() if not p.name.startswith("torchinductor_")] == []
