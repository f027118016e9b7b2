import json

import numpy as np
import pytest
import torch

from tests.conftest import interrupt_when, run_cli
from tsc_goda import data
from tsc_goda.algos.bcq import bcq_mask, bcq_target, masked_q
from tsc_goda.algos.common import conservative_penalty, td_target
from tsc_goda.algos.datalight import datalight_structure
from tsc_goda.algos.policy import load_policy
from tsc_goda.env.network import MOVEMENTS, PHASE_SETS
from tsc_goda.train import parse_args, train

PHASES = list(PHASE_SETS[8])


def _datalight_names():
    names = [f"phase_{p}" for p in PHASES]
    for m in MOVEMENTS:
        for s in range(4):
            names += [f"count_{m}_seg{s}", f"saturation_{m}_seg{s}", f"unsaturation_{m}_seg{s}"]
    return names


def _bandit(folder, observation="amp", n=4000, seed=0):
    """One-step problem with a known best action: reward 0 for the best phase, -4 otherwise. The behaviour prefers a
    *wrong* phase: 50 % a fixed wrong one, 25 % the best, 25 % uniform (so pi_b(best) = 0.28, pi_b(wrong) = 0.53):
    imitation alone learns the wrong phase. The amp variant has one feature that is constant in the data."""
    rng = np.random.default_rng(seed)
    if observation == "datalight":
        names = _datalight_names()
        obs = np.zeros((n, len(names)), np.float32)
        obs[np.arange(n), rng.integers(0, 8, n)] = 1
        obs[:, 8:] = rng.integers(0, 4, (n, len(names) - 8))
        st = datalight_structure(names, PHASES)
        counts = np.stack([obs[:, [st["seg_idx"][m][s][0] for s in range(4)]].sum(1) for m in range(12)], 1)
        best = np.stack([counts[:, ms].sum(1) for ms in st["phase_movements"]], 1).argmax(1)
    else:
        names = [f"f{i}" for i in range(9)]
        obs = rng.standard_normal((n, 9)).astype(np.float32)
        obs[:, 8] = 0.0  # constant in training
        best = obs[:, :8].argmax(1)
    wrong = (best + 1) % 8
    u = rng.random(n)
    actions = np.where(u < 0.5, wrong, np.where(u < 0.75, best, rng.integers(0, 8, n))).astype(np.int64)
    rewards = 4.0 * ((actions == best).astype(np.float32) - 1.0)
    t = np.tile(np.arange(40), n // 40).astype(np.int32)
    d = {"observations": obs, "actions": actions, "rewards": rewards, "next_observations": obs[rng.permutation(n)],
         "terminations": np.zeros(n, bool), "truncations": t == 39,
         "episode_ids": (np.arange(n) // 40).astype(np.int32),
         "timesteps": t, "intersection_ids": np.zeros(n, np.int16)}
    d["returns_to_go"] = data.returns_to_go(rewards, d["episode_ids"], d["intersection_ids"], t)
    data.save(folder, d, {"observation": observation, "observation_features": names, "action_phases": PHASES,
                          "reward": "pressure"})
    return folder / "dataset.npz", obs, best


@pytest.mark.parametrize("algo", ["bc", "bcq", "cql", "datalight"])
def test_learner_finds_the_best_action_that_imitation_misses(algo, tmp_path):
    observation = "datalight" if algo == "datalight" else "amp"
    path, obs, best = _bandit(tmp_path / "d", observation)
    # BCQ's threshold must admit the best phase where its imitation head is still imprecise: 0.1 (at the default
    # 0.3, which the true ratio 0.28 / 0.53 passes, the 800-step imitation head cuts it off in ~30 % of states)
    args = parse_args(["--algo", algo, "--dataset", str(path), "--steps", "1500" if algo == "datalight" else "800",
                       "--out", str(tmp_path / "run"), "--quiet", "--gamma", "0.5", "--lr", "1e-3", "--threads", "2",
                       "--bcq-threshold", "0.1", "--device", "cpu"])
    _, learner = train(args)
    policy = load_policy(tmp_path / "run" / "policy.pt")
    greedy = policy.greedy(obs[:1000])
    agreement = (greedy == best[:1000]).mean()
    if algo == "bc":
        assert agreement < 0.3, agreement  # imitation follows the behaviour's favourite, the wrong phase
    else:
        assert agreement > 0.75, agreement  # measured 0.85-0.90, against BC's 0.20
    # save -> load gives the greedy actions of the trained network
    with torch.no_grad():
        direct = learner.acting()(torch.from_numpy(obs[:1000])).argmax(1).numpy()
    np.testing.assert_array_equal(greedy, direct)
    state = torch.load(tmp_path / "run" / "policy.pt", weights_only=True)
    assert state["algo"] == algo and state["observation_features"]
    metrics = np.genfromtxt(tmp_path / "run" / "metrics.csv", delimiter=",", names=True)
    if algo in ("cql", "datalight"):
        assert metrics["cql_penalty"].mean() > 0  # the conservative term is really there
    assert json.loads((tmp_path / "run" / "config.json").read_text())["algo"] == algo
    if observation == "amp":
        # a feature constant in training (std 0) moving by one unit at evaluation must not take over the policy
        moved = obs[:1000].copy()
        moved[:, 8] = 1.0
        assert (policy.greedy(moved) == greedy).mean() > 0.7


def test_datalight_tells_apart_what_one_program_phase_serves_at_each_tls(tmp_path):
    """Program phases: p0 serves the north-east half of the movements at one TLS and the other half at the other
    (p1 the reverse), and the best phase serves the lanes with the most vehicles. DataLight reads which lanes each
    phase serves from the observation (`serves_*`): it finds the best phase at both TLSs, where the fallback without
    those features (one lane set per phase for all TLSs) cannot tell the two TLSs apart (measured 0.97 and 0.49)."""
    rng = np.random.default_rng(0)
    phases, n = ["p0", "p1"], 4000
    halves = [list(range(6)), list(range(6, 12))]
    names = [f"phase_{p}" for p in phases] + _datalight_names()[len(PHASES):]
    serve_names = [f"serves_{p}_{m}" for p in phases for m in MOVEMENTS]
    tls = rng.integers(0, 2, n)
    serves = np.zeros((n, 2, 12), np.float32)
    for k in range(2):
        for t in range(2):
            serves[np.ix_(tls == t, [k], halves[(k + t) % 2])] = 1.0
    obs = np.zeros((n, len(names)), np.float32)
    obs[np.arange(n), rng.integers(0, 2, n)] = 1
    obs[:, 2:] = rng.integers(0, 4, (n, len(names) - 2))
    st = datalight_structure(names + serve_names, phases)
    counts = np.stack([obs[:, [st["seg_idx"][m][s][0] for s in range(4)]].sum(1) for m in range(12)], 1)
    best = np.einsum("nkm,nm->nk", serves, counts).argmax(1)
    u = rng.random(n)
    actions = np.where(u < 0.5, rng.integers(0, 2, n), best).astype(np.int64)
    rewards = 4.0 * ((actions == best).astype(np.float32) - 1.0)
    t = np.tile(np.arange(40), n // 40).astype(np.int32)
    agreement = {}
    for with_serves in (True, False):
        o = np.concatenate([obs, serves.reshape(n, -1)], 1) if with_serves else obs
        d = {"observations": o, "actions": actions, "rewards": rewards, "next_observations": o[rng.permutation(n)],
             "terminations": np.zeros(n, bool), "truncations": t == 39, "episode_ids": (np.arange(n) // 40).astype(
                 np.int32), "timesteps": t, "intersection_ids": tls.astype(np.int16)}
        d["returns_to_go"] = data.returns_to_go(rewards, d["episode_ids"], d["intersection_ids"], t)
        tls_phases = {str(i): {"movements": [[MOVEMENTS[m] for m in halves[(k + i) % 2]] for k in range(2)]}
                      for i in range(2)}
        folder = tmp_path / str(with_serves)
        data.save(folder, d, {"observation": "datalight", "observation_features": names + serve_names * with_serves,
                              "action_phases": phases, "reward": "pressure", "tls_phases": tls_phases})
        args = parse_args(["--algo", "datalight", "--dataset", str(folder / "dataset.npz"), "--steps", "300",
                           "--out", str(folder / "run"), "--quiet", "--gamma", "0.5", "--lr", "1e-3",
                           "--threads", "2"])
        train(args)
        agreement[with_serves] = (load_policy(folder / "run" / "policy.pt").greedy(o[:1000]) == best[:1000]).mean()
    assert agreement[True] > 0.8 and agreement[False] < 0.7, agreement


def _program_learners(compiled: bool):
    """Two DataLight learners from one initialisation on program phases (3 phases, the lanes masked per sample)."""
    from tsc_goda.algos.common import LearnerConfig, ReplayData
    from tsc_goda.algos.datalight import DataLight

    phases = ["p0", "p1", "p2"]
    names = [f"phase_{p}" for p in phases] + _datalight_names()[len(PHASES):] + \
        [f"serves_{p}_{m}" for p in phases for m in MOVEMENTS]
    rng = np.random.default_rng(0)
    obs = rng.poisson(2.0, (600, len(names))).astype(np.float32)
    obs[:, -36:] = rng.random((600, 36)) < 0.4
    obs[:6, -36:] = 0.0  # a sample whose TLS lacks every phase: all lanes
    log = {"observations": obs, "actions": rng.integers(0, 3, 600), "rewards": -rng.random(600).astype(np.float32),
           "next_observations": obs[rng.permutation(600)], "terminations": np.zeros(600, bool)}
    replay = ReplayData([log])
    out = []
    for _ in range(2):
        torch.manual_seed(0)
        out.append(DataLight(len(names), 3, LearnerConfig(batch_size=32), replay.obs_mean, replay.obs_std,
                             datalight_structure(names, phases)))
    if compiled:
        out[1].compile()
    return replay, out


def test_compiled_datalight_trains_what_the_eager_one_trains(capsys):
    """`--compile`: DataLight's training forwards through torch.compile (the attention as broadcasts and sums) give
    the eager network's Q values, with and without gradients, and its gradients, to float rounding, on program
    phases with masked lanes; 8 updates from one initialisation on the same batches keep the same losses; and it
    really ran compiled (no fallback warning)."""
    replay, (eager, compiled) = _program_learners(compiled=True)
    gen = torch.Generator().manual_seed(0)
    b = replay.sample(32, gen)
    for net_e, net_c in ((eager.q_step, compiled.q_step), (eager.q_target_step, compiled.q_target_step)):
        with torch.no_grad():
            torch.testing.assert_close(net_c(b.next_obs), net_e(b.next_obs), atol=1e-5, rtol=1e-4)
    (eager.q_step(b.obs) ** 2).mean().backward()
    (compiled.q_step(b.obs) ** 2).mean().backward()
    for (k, p), q in zip(eager.q.named_parameters(), compiled.q.parameters(), strict=True):
        torch.testing.assert_close(q.grad, p.grad, atol=1e-6, rtol=1e-3, msg=k)
    for b in [replay.sample(32, gen) for _ in range(8)]:
        a, c = eager.update(b), compiled.update(b)
        assert abs(a["loss"] - c["loss"]) < 1e-3 * max(1.0, abs(a["loss"])), (a, c)
    assert "warning" not in capsys.readouterr().err and compiled.q_step is not compiled.q


def test_a_failed_compilation_trains_eagerly_with_one_warning(monkeypatch, capsys):
    def broken(module, **kw):
        def call(*a):
            raise RuntimeError("no C++ compiler found\nmore")
        return call

    monkeypatch.setattr(torch, "compile", broken)
    replay, (eager, compiled) = _program_learners(compiled=True)
    gen = torch.Generator().manual_seed(0)
    for b in [replay.sample(32, gen) for _ in range(3)]:
        assert eager.update(b) == compiled.update(b)
    err = capsys.readouterr().err
    assert err.count("warning: torch.compile failed (RuntimeError: no C++ compiler found)") == 1, err
    assert compiled.q_step is compiled.q


def test_compile_auto_only_where_it_pays():
    from tsc_goda.algos.datalight import COMPILE_MIN_STEPS
    from tsc_goda.train import compiles

    def args(*extra):
        return parse_args(["--algo", "datalight", "--dataset", "d.npz", *extra])

    assert compiles(args("--steps", str(COMPILE_MIN_STEPS)))
    assert not compiles(args("--steps", str(COMPILE_MIN_STEPS - 1)))
    assert compiles(args("--steps", "10", "--compile", "on"))
    assert not compiles(args("--compile", "off"))
    assert not compiles(parse_args(["--algo", "cql", "--dataset", "d.npz", "--compile", "on"]))


def test_bcq_mask_on_hand_made_values():
    logits = torch.log(torch.tensor([[0.5, 0.2, 0.1, 0.2], [0.25, 0.25, 0.25, 0.25]]))
    mask = bcq_mask(logits, 0.3)  # ratios to max: [1, .4, .2, .4] and all 1
    assert mask.tolist() == [[True, True, False, True], [True, True, True, True]]
    q = torch.tensor([[1.0, 2.0, 9.0, 0.0], [1.0, 2.0, 9.0, 0.0]])
    mq = masked_q(q, mask)
    assert mq.argmax(1).tolist() == [1, 2] and mq[0, 2] == float("-inf")


def test_bcq_target_bootstraps_through_the_mask():
    """Q(s') is largest for phase 2, but the imitation head rules phase 2 out: a* must be phase 1."""
    next_q = torch.tensor([[1.0, 2.0, 9.0, 0.0]])
    next_logits = torch.log(torch.tensor([[0.5, 0.2, 0.1, 0.2]]))  # ratios 1, .4, .2, .4: phase 2 below 0.3
    target_q = torch.tensor([[10.0, 20.0, 90.0, 0.0]])
    y = bcq_target(torch.tensor([1.0]), next_q, next_logits, target_q, torch.tensor([0.0]), 0.5, 0.3)
    assert y.item() == pytest.approx(1.0 + 0.5 * 20.0)
    y_all = bcq_target(torch.tensor([1.0]), next_q, next_logits, target_q, torch.tensor([0.0]), 0.5, 0.1)
    assert y_all.item() == pytest.approx(1.0 + 0.5 * 90.0)  # a looser threshold admits phase 2


def test_cql_term_and_double_q_target_on_hand_made_values():
    q = torch.tensor([[1.0, 2.0, 3.0], [0.0, 0.0, 0.0]])
    a = torch.tensor([2, 0])
    expect = ((torch.logsumexp(q[0], 0) - 3.0) + (np.log(3.0) - 0.0)) / 2
    assert conservative_penalty(q, a).item() == pytest.approx(float(expect), rel=1e-6)
    online = torch.tensor([[0.0, 5.0], [7.0, 1.0]])
    target = torch.tensor([[10.0, 20.0], [30.0, 40.0]])
    y = td_target(torch.tensor([1.0, 1.0]), online, target, torch.tensor([0.0, 1.0]), 0.5)
    assert y.tolist() == [1.0 + 0.5 * 20.0, 1.0]  # bootstraps unless terminated (truncation never stops it)


def test_train_resume_equals_uninterrupted(tmp_path):
    path, _, _ = _bandit(tmp_path / "d")
    common = ["--algo", "cql", "--dataset", str(path), "--steps", "300", "--checkpoint-every", "100", "--quiet",
              "--threads", "1"]
    run_cli("tsc_goda.train", *common, "--out", tmp_path / "a", check=True)
    res = run_cli("tsc_goda.train", *common, "--out", tmp_path / "b", "--inject-nan-at-step", "250")
    assert res.returncode == 2 and "checkpoint" in res.stderr
    run_cli("tsc_goda.train", *common, "--out", tmp_path / "b", "--resume", check=True)
    a = torch.load(tmp_path / "a" / "policy.pt", weights_only=True)["state_dict"]
    b = torch.load(tmp_path / "b" / "policy.pt", weights_only=True)["state_dict"]
    for k in a:
        torch.testing.assert_close(a[k], b[k])


def test_ctrl_c_keeps_the_checkpoint_it_names_and_resume_continues_from_it(tmp_path):
    """The line printed on Ctrl-C tells the user to --resume: the checkpoint must be there and resumable."""
    path, _, _ = _bandit(tmp_path / "d")
    common = ["--algo", "cql", "--dataset", str(path), "--checkpoint-every", "50", "--quiet", "--threads", "1",
              "--out", str(tmp_path / "run")]
    rc, err = interrupt_when("tsc_goda.train", *common, "--steps", "10000000", what="a checkpoint",
                             ready=(tmp_path / "run" / "checkpoint.pt").exists)
    assert rc == 130 and "--resume" in err and "Traceback" not in err, err
    step = int(torch.load(tmp_path / "run" / "checkpoint.pt", weights_only=True)["step"])
    assert step > 0 and not (tmp_path / "run" / "policy.pt").exists()
    run_cli("tsc_goda.train", *common, "--steps", str(step + 50), "--resume", check=True)
    assert (tmp_path / "run" / "policy.pt").is_file()


def test_learned_policy_beats_random_control_in_sumo_and_mismatches_are_refused(tmp_path):
    log = tmp_path / "log"
    run_cli("tsc_goda.collect", "--scenario", "single_intersection", "--controller", "efficient_max_pressure",
            "--epsilon", "0.1", "--samples", "240", "--seed", "3", "--out", log, "--quiet", check=True)
    run_cli("tsc_goda.train", "--algo", "cql", "--dataset", log / "dataset.npz", "--steps", "300",
            "--out", tmp_path / "run", "--quiet", check=True)
    pol = tmp_path / "run" / "policy.pt"
    run_cli("tsc_goda.evaluate", "--policy", pol, "--scenario", "single_intersection", "--episodes", "3",
            "--json", tmp_path / "m.json", "--quiet", check=True)
    run_cli("tsc_goda.evaluate", "--controller", "random", "--scenario", "single_intersection", "--episodes", "3",
            "--json", tmp_path / "r.json", "--quiet", check=True)
    m, r = (json.loads((tmp_path / f).read_text()) for f in ("m.json", "r.json"))
    assert "policy" in m["controller"] and m["inserted"] == r["inserted"] > 0
    # the same three seeds: measured 37 s for the learned policy, 68 s for random phases
    assert m["average_travel_time"] < 0.8 * r["average_travel_time"]
    for args, msg in ((["--observation", "queue"], "trained with --observation amp"),
                      (["--delta-time", "10"], "trained with --delta-time 15"),
                      (["--yellow-time", "3"], "trained with --yellow-time 5"),
                      (["--phases", "4"], "trained with --phases 8"),
                      (["--controller-params", "{}"], "--controller-params applies to behaviour controllers"),
                      (["--epsilon", "0.1"], "--epsilon applies to behaviour controllers")):
        res = run_cli("tsc_goda.evaluate", "--policy", pol, "--scenario", "single_intersection", *args)
        assert res.returncode == 2 and msg in res.stderr and "Traceback" not in res.stderr, (args, res.stderr)


def test_union_with_synthetic_weight(tmp_path):
    from tsc_goda.algos.common import ReplayData

    real = {"observations": np.zeros((90, 2), np.float32), "actions": np.zeros(90, np.int64),
            "rewards": np.zeros(90, np.float32), "next_observations": np.zeros((90, 2), np.float32),
            "terminations": np.zeros(90, bool)}
    syn = {k: v[:10].copy() for k, v in real.items()}
    syn["observations"] += 1
    syn["is_synthetic"] = np.ones(10, bool)
    rd = ReplayData([real, syn], synthetic_weight=0.5)
    b = rd.sample(4000, torch.Generator().manual_seed(0))
    assert b.obs[:, 0].mean().item() == pytest.approx(0.5, abs=0.05)


def test_batched_seeds_train_what_separate_runs_train():
    """benchmarks/bench_seeds.py (issue "Throughput", lever 3): K CQL seeds as one vmapped model end with each
    separate run's weights (its own initialisation, batch order, clipping, Adam and target)."""
    from benchmarks.bench_seeds import BatchedCQL, fake_log, separate
    from tsc_goda.algos.common import LearnerConfig, ReplayData

    cfg = LearnerConfig(batch_size=32, hidden=32)
    replay = ReplayData([fake_log(n=500, obs_dim=6, n_actions=4)])
    batched = BatchedCQL(replay, [0, 1], cfg, 4)
    for _ in range(20):
        batched.update()
    for i, seed in enumerate((0, 1)):
        ref = separate(replay, seed, 20, cfg, 4).q.state_dict()
        for k, v in batched.params.items():
            assert torch.allclose(v[i].detach(), ref[k], atol=1e-5), (seed, k)
    assert not torch.allclose(batched.params[k][0], batched.params[k][1])  # the seeds differ


def test_learner_step_benchmark_times_datalight_on_its_own_view(capsys):
    """benchmarks/bench_learners.py times DataLight on the datalight view's real layout (the env's own feature
    names, so the attention runs over the 12 lanes x 4 segments and the 8 phases a real log has) and measures the
    share of its step spent in attention."""
    from benchmarks.bench_learners import PHASES, datalight_features, main
    from tsc_goda.env.observations import DataLightObservation

    class Imap:  # every movement with one lane, as datalight_features assumes; only the names are compared
        movement_lanes = {m: ["lane"] for m in MOVEMENTS}
        phases = PHASES
        program = None  # a movement set

    env_names = [f["name"] for f in DataLightObservation().feature_spec(Imap(), 10)]
    assert datalight_features() == env_names
    assert main(["--steps", "2", "--batch", "32"]) == 0
    out = dict(line.split("=") for line in capsys.readouterr().out.split())
    assert float(out["datalight_vs_cql_step"]) > 1
    assert 0.1 < float(out["datalight_attention_share"]) < 1
    assert out["datalight_stock_equals_ours"] == "True" and float(out["datalight_stock_vs_ours_step"]) > 0
    assert float(out["datalight_new_vs_stock_step"]) > 0 and float(out["datalight_compiled_vs_ours_step"]) > 0


@pytest.mark.parametrize("tokens, batch", [(4, 3072), (2, 2048), (8, 256), (3, 5)])
def test_datalights_self_attention_is_torchs_float_for_float(tokens, batch):
    """DataLight's SelfAttention trains with its own cut of the packed projection (strided views split by unbind,
    not a contiguous copy and three selections): its output, with autograd and without, and every parameter's and
    the input's gradient must be nn.MultiheadAttention's to the bit, so training results do not move; in evaluation
    mode it is nn.MultiheadAttention's own forward."""
    from tsc_goda.algos.datalight import SelfAttention

    torch.manual_seed(0)
    ours = SelfAttention(32, num_heads=4, batch_first=True)
    torch.manual_seed(0)
    stock = torch.nn.MultiheadAttention(32, num_heads=4, batch_first=True)
    assert all(torch.equal(a, b) for a, b in zip(ours.state_dict().values(), stock.state_dict().values(), strict=True))
    assert list(ours.state_dict()) == list(stock.state_dict())  # saved policies load unchanged
    x = torch.randn(batch, tokens, 32)
    xa, xb = x.clone().requires_grad_(), x.clone().requires_grad_()
    g = torch.randn(batch, tokens, 32)
    out_ours, out_stock = ours.self_attend(xa), stock(xb, xb, xb, need_weights=False)[0]
    assert torch.equal(out_ours, out_stock)
    (out_ours * g).sum().backward()
    (out_stock * g).sum().backward()
    assert torch.equal(xa.grad, xb.grad)
    for (name, p), q in zip(ours.named_parameters(), stock.parameters(), strict=True):
        assert torch.equal(p.grad, q.grad), name
    with torch.no_grad():  # the TD target's forwards: training mode, no autograd
        assert torch.equal(ours.self_attend(x), stock(x, x, x, need_weights=False)[0])
    ours.eval(), stock.eval()
    with torch.no_grad():  # evaluation: torch's fused fast path, the same one for both
        assert torch.equal(ours.self_attend(x), stock(x, x, x, need_weights=False)[0])


def test_the_device_is_the_gpu_where_one_is_visible_and_the_cpu_here(tmp_path, monkeypatch):
    """`--device auto` (train's and augment's default) picks CUDA only where torch sees a GPU; `--device cuda`
    without one is a one-line error (exit 2) before anything is written; a CPU training records its device and
    writes a policy of CPU tensors."""
    from tsc_goda import cli

    assert cli.resolve_device("auto") == ("cuda" if torch.cuda.is_available() else "cpu")
    monkeypatch.setattr(torch.cuda, "is_available", lambda: True)
    assert cli.resolve_device("auto") == "cuda"
    monkeypatch.setattr(torch.cuda, "is_available", lambda: False)
    assert cli.resolve_device("auto") == "cpu"
    with pytest.raises(cli.UsageError, match="no CUDA device"):
        cli.resolve_device("cuda")
    path, _, _ = _bandit(tmp_path / "d")
    if torch.cuda.is_available():
        return
    res = run_cli("tsc_goda.train", "--algo", "cql", "--dataset", path, "--steps", "5", "--device", "cuda",
                  "--out", tmp_path / "gpu", "--quiet")
    assert res.returncode == 2 and res.stderr.strip().splitlines() == [
        "error: --device cuda: no CUDA device is available (use --device cpu or auto)"], res.stderr
    assert not (tmp_path / "gpu").exists()
    config, _ = train(parse_args(["--algo", "cql", "--dataset", str(path), "--steps", "5", "--out",
                                  str(tmp_path / "cpu"), "--quiet"]))
    assert config["device"] == "cpu"
    state = torch.load(tmp_path / "cpu" / "policy.pt", weights_only=True)
    assert all(v.device.type == "cpu" for v in state["state_dict"].values())
