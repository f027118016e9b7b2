import json

import numpy as np
import pytest
import torch

from tests.conftest import run_cli
from tsc_goda import data
from tsc_goda.algos.bcq import bcq_mask, masked_q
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
    """One-step-ahead best action known: reward 1 for the best phase, 0 otherwise; behaviour picks it 60 %."""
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
        names = [f"f{i}" for i in range(8)]
        obs = rng.standard_normal((n, 8)).astype(np.float32)
        best = obs.argmax(1)
    actions = np.where(rng.random(n) < 0.6, best, rng.integers(0, 8, n)).astype(np.int64)
    rewards = (actions == best).astype(np.float32) - 1.0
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
def test_learner_finds_the_known_best_action(algo, tmp_path):
    observation = "datalight" if algo == "datalight" else "amp"
    path, obs, best = _bandit(tmp_path / "d", observation)
    args = parse_args(["--algo", algo, "--dataset", str(path), "--steps", "1500" if algo == "datalight" else "800",
                       "--out", str(tmp_path / "run"), "--quiet", "--gamma", "0.5", "--lr", "1e-3", "--threads", "2"])
    _, learner = train(args)
    policy = load_policy(tmp_path / "run" / "policy.pt")
    greedy = policy.greedy(obs[:1000])
    assert (greedy == best[:1000]).mean() > 0.85
    # save -> load gives the greedy actions of the trained network
    with torch.no_grad():
        direct = learner.acting()(torch.from_numpy(obs[:1000])).argmax(1).numpy()
    np.testing.assert_array_equal(greedy, direct)
    state = torch.load(tmp_path / "run" / "policy.pt", weights_only=True)
    assert state["algo"] == algo and state["observation_features"]
    assert (tmp_path / "run" / "metrics.csv").read_text().startswith("step,")
    assert json.loads((tmp_path / "run" / "config.json").read_text())["algo"] == algo


def test_bcq_mask_on_hand_made_values():
    logits = torch.log(torch.tensor([[0.5, 0.2, 0.1, 0.2], [0.25, 0.25, 0.25, 0.25]]))
    mask = bcq_mask(logits, 0.3)  # ratios to max: [1, .4, .2, .4] and all 1
    assert mask.tolist() == [[True, True, False, True], [True, True, True, True]]
    q = torch.tensor([[1.0, 2.0, 9.0, 0.0], [1.0, 2.0, 9.0, 0.0]])
    mq = masked_q(q, mask)
    assert mq.argmax(1).tolist() == [1, 2] and mq[0, 2] == float("-inf")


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


def test_learned_policy_runs_in_sumo_and_spec_mismatch_is_refused(single_log, tmp_path):
    run_cli("tsc_goda.train", "--algo", "bcq", "--dataset", single_log / "dataset.npz", "--steps", "200",
            "--out", tmp_path / "run", "--quiet", check=True)
    pol = tmp_path / "run" / "policy.pt"
    res = run_cli("tsc_goda.evaluate", "--policy", pol, "--scenario", "single_intersection", "--json",
                  tmp_path / "m.json", "--quiet", check=True)
    m = json.loads((tmp_path / "m.json").read_text())
    assert m["inserted"] > 0 and m["average_travel_time"] > 0 and "policy" in m["controller"]
    res = run_cli("tsc_goda.evaluate", "--policy", pol, "--scenario", "single_intersection", "--observation", "queue")
    assert res.returncode == 2 and "trained on observation 'amp'" in res.stderr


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
