"""Does the counterfactual model rank the phases at a state as SUMO does? (issue 50, item 4's bar for using it)

1. The log's last `--holdout` episodes are held out; `augment --method counterfactual` trains its dynamics model on
   the other episodes (`--profile`, seed 0).
2. Ground truth from the simulator. SUMO's saveState/loadState does not reproduce a simulation in libsumo 1.28
   (results/counterfactual/README.md), so each branch replays a held-out episode from its start with the log's own
   controller and seed (a replay is checked against the log's observations), up to a decision step t; there the
   intersections of one colour class (a greedy colouring of the road graph, so that no two intersections one road
   apart deviate at once) all take phase k, the others the controller's action, and each deviating
   intersection's reward over that one step is recorded. `--points` (episode, step) pairs x colours x phases
   branches, run in worker processes.
3. The model's prediction for each held-out (state, phase): the mean of `--draws` draws of r_hat(s') (projected).
4. Per state: Spearman's rank correlation across the phases between the true and the predicted rewards (states
   whose true rewards are all equal are counted apart); the mean over states with a bootstrap interval resampling the
   states; the same for the max-pressure heuristic (a phase's summed efficient pressure in s) as a reference.
The bar (issue 50): a mean Spearman >= 0.5 on >= 300 states.

Usage: python results/counterfactual/fidelity.py --log LOG/dataset.npz --work DIR [--holdout 2] [--points 30]
       [--profile cpu] [--draws 4] [--workers 2] [--out results/counterfactual]
       python results/counterfactual/fidelity.py --log LOG/dataset.npz --rescore OUT/fidelity.json ...
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
from tsc_goda import data  # noqa: E402
from tsc_goda.diffusion.dynamics import observed_switches  # noqa: E402


def road_adjacency(net_file, tls_ids: list[str]) -> list[set[int]]:
    """Per TLS, the TLSs one road away: a road into one of its junctions starts at a junction of the other's, or a
    road out of it ends at one."""
    import sumolib

    net = sumolib.net.readNet(str(net_file))
    nodes = {t: {c[0].getEdge().getToNode().getID() for c in net.getTLS(t).getConnections()} for t in tls_ids}
    owner = {n: i for i, t in enumerate(tls_ids) for n in nodes[t]}
    adj = [set() for _ in tls_ids]
    for i, t in enumerate(tls_ids):
        for c in net.getTLS(t).getConnections():
            for node in (c[0].getEdge().getFromNode().getID(), c[1].getEdge().getToNode().getID()):
                j = owner.get(node)
                if j is not None and j != i:
                    adj[i].add(j)
                    adj[j].add(i)
    return adj


def colouring(adj: list[set[int]]) -> np.ndarray:
    """Greedy colours (in index order) such that no intersection shares a colour with an adjacent one."""
    n = len(adj)
    colour = np.full(n, -1)
    for i in range(n):
        used = {colour[j] for j in adj[i]}
        colour[i] = next(c for c in range(n) if c not in used)
    return colour


def branch(env_kwargs: dict, controller: dict, seed: int, step: int, deviate: list[str], phase: int,
           expect: dict) -> dict:
    """Replay an episode to decision `step`, check its observations against `expect` (agent -> the log's
    observation at that step), then give the `deviate` agents `phase` for one step: {agent: reward}."""
    from tsc_goda.env import parallel_env
    from tsc_goda.rollout import build_controller

    env = parallel_env(**dict(env_kwargs, travel_time_outputs=False))
    try:
        ctrl = build_controller(controller, env, seed)
        obs, infos = env.reset(seed=seed)
        ctrl.reset(list(env.agents), env.n_phases, seed)
        for _ in range(step):
            obs, _, _, _, infos = env.step(ctrl.act(obs, infos))
        drift = max(float(np.abs(obs[a] - np.asarray(v, np.float32)).max()) for a, v in expect.items())
        actions = ctrl.act(obs, infos)
        actions.update({a: phase for a in deviate})
        _, rewards, _, _, _ = env.step(actions)
        return {"rewards": {a: float(rewards[a]) for a in deviate}, "drift": drift}
    finally:
        env.close()


def spearman(x: np.ndarray, y: np.ndarray) -> float:
    import pandas as pd

    rx, ry = pd.Series(x).rank().to_numpy(), pd.Series(y).rank().to_numpy()
    if np.ptp(rx) == 0 or np.ptp(ry) == 0:
        return float("nan")
    return float(np.corrcoef(rx, ry)[0, 1])


def cluster_bootstrap(values: np.ndarray, groups: np.ndarray, seed: int, n_boot: int = 10_000) -> np.ndarray:
    """[n_boot, ...]: the mean of `values` (rows) over resampled `groups`, each drawn group with all its rows."""
    rng = np.random.default_rng(seed)
    ids = np.unique(groups)
    members = [np.flatnonzero(groups == g) for g in ids]
    return np.stack([values[np.concatenate([members[i] for i in rng.integers(0, len(ids), len(ids))])].mean(0)
                     for _ in range(n_boot)])


def phase_bias(true_r: np.ndarray, pred: np.ndarray, phases: list[str], groups: np.ndarray,
               boot_seed: int = 0) -> dict:
    """Per phase, how much the model favours it against the truth at the same state: the mean over states of
    (predicted - the state's mean prediction) - (true - the state's mean true reward), with a bootstrap interval
    resampling `groups` (the (episode, step) points: a point's intersections share their traffic); and how often each
    phase is the best, by the truth and by the model, over the states whose true rewards differ (ties to the first)."""
    rel = (pred - pred.mean(1, keepdims=True)) - (true_r - true_r.mean(1, keepdims=True))
    lo, hi = np.quantile(cluster_bootstrap(rel, groups, boot_seed), [0.025, 0.975], axis=0)
    spread = np.ptp(true_r, axis=1) > 0
    best_t = np.bincount(true_r[spread].argmax(1), minlength=len(phases)) / spread.sum()
    best_p = np.bincount(pred[spread].argmax(1), minlength=len(phases)) / spread.sum()
    return {ph: {"relative_bias": round(float(rel[:, k].mean()), 3), "ci95": [round(float(lo[k]), 3),
                                                                             round(float(hi[k]), 3)],
                 "best_share_true": round(float(best_t[k]), 3), "best_share_model": round(float(best_p[k]), 3)}
            for k, ph in enumerate(phases)}


def supported_order(true_r: np.ndarray, score: np.ndarray, allowed: np.ndarray) -> dict:
    """Among the phases `allowed` at each state ([states, phases] bool: what `augment --support log` asks there), the
    share of phase pairs with different true rewards that `score` orders as the truth does (a tie in the score counts
    half)."""
    agree = pairs = 0.0
    for t, sc, ok in zip(true_r, score, allowed, strict=True):
        ks = np.flatnonzero(ok)
        for i, j in ((i, j) for n, i in enumerate(ks) for j in ks[n + 1:]):
            if t[i] == t[j]:
                continue
            pairs += 1
            d = np.sign(sc[i] - sc[j]) * np.sign(t[i] - t[j])
            agree += 1.0 if d > 0 else 0.5 if d == 0 else 0.0
    return {"pairs": int(pairs), "share_ordered_as_truth": round(agree / pairs, 4) if pairs else None}


def hold_bias(true_r: np.ndarray, pred: np.ndarray, shown: np.ndarray, allowed: np.ndarray, groups: np.ndarray,
              phases: list[str], boot_seed: int = 0) -> dict:
    """How much the model favours holding the shown phase over switching, against the truth, at the states where
    the asked phases hold both: per state, (pred - true) of holding minus the mean (pred - true) of the asked
    switches; the mean with a bootstrap interval resampling `groups`, the same per shown phase, and the share of
    states where holding beats every asked switch, by the truth and by the model."""
    idx = np.arange(len(true_r))
    switch = allowed.copy()
    switch[idx, shown] = False
    both = allowed[idx, shown] & switch.any(1)
    err = pred - true_r
    d = np.full(len(true_r), np.nan)
    d[both] = err[idx[both], shown[both]] - np.array([err[i, switch[i]].mean() for i in idx[both]])
    boots = cluster_bootstrap(d[both], groups[both], boot_seed)

    def hold_wins(r: np.ndarray) -> float:
        return float(np.mean([r[i, shown[i]] > r[i, switch[i]].max() for i in idx[both]]))

    return {"states": int(both.sum()), "hold_minus_switch_error": round(float(np.nanmean(d)), 3),
            "ci95": [round(float(q), 3) for q in np.quantile(boots, [0.025, 0.975])],
            "by_shown_phase": {ph: {"states": int((both & (shown == k)).sum()),
                                    "hold_minus_switch_error": round(float(np.nanmean(d[both & (shown == k)])), 3)}
                               for k, ph in enumerate(phases) if (both & (shown == k)).any()},
            "share_hold_best_true": round(hold_wins(true_r), 3), "share_hold_best_model": round(hold_wins(pred), 3)}


def support_scores(real: dict, meta: dict, held: list[int], rows: np.ndarray, true_r: np.ndarray,
                   scores: dict[str, np.ndarray], groups: np.ndarray) -> dict:
    """supported_order for each score, at the phases a `--support log` set asks at these states: the switches from
    the shown phase that the log's training episodes (all but `held`) hold; and the model's hold_bias there."""
    spec, n_actions = meta["observation_spec"], len(meta["action_phases"])
    train = ~np.isin(real["episode_ids"], held)
    seen = observed_switches({k: real[k][train] for k in ("observations", "actions")}, spec, n_actions)[1]
    shown = observed_switches(real, spec, n_actions)[0][rows]
    allowed = seen[shown]
    out = {name: supported_order(true_r, score, allowed) for name, score in scores.items()}
    out["model_hold_bias"] = hold_bias(true_r, scores["model"], shown, allowed, groups, meta["action_phases"])
    return out


def rescore(files: list[Path], log: str) -> None:
    """Add the per-phase bias, the supported pairs' order and the hold bias to earlier runs' fidelity*.json (each
    with its fidelity_rewards*.npz beside it) made on `log` (no SUMO, no model)."""
    real, meta = data.load(log)
    for f in files:
        z = np.load(f.with_name(f.name.replace("fidelity", "fidelity_rewards").replace(".json", ".npz")),
                    allow_pickle=False)
        out = json.loads(f.read_text())
        groups = np.arange(len(z["rows"])) // len(meta["intersections"])  # the points' intersections, in order
        out["phase_bias"] = phase_bias(z["true"], z["predicted"], meta["action_phases"], groups)
        out["support_log"] = support_scores(real, meta, out["held_out_episodes"], z["rows"], z["true"],
                                            {"model": z["predicted"], "max_pressure_heuristic": z["heuristic"]},
                                            groups)
        f.write_text(json.dumps(out, indent=2) + "\n")
        print(f, json.dumps({k: out[k] for k in ("phase_bias", "support_log")}))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--log", required=True)
    ap.add_argument("--work", help="the run's folder: its model, the simulated branches (truth.json); not with "
                    "--rescore")
    ap.add_argument("--holdout", type=int, default=2)
    ap.add_argument("--points", type=int, default=30)
    ap.add_argument("--profile", default="cpu")
    ap.add_argument("--steps", type=int, default=None, help="the model's training steps (default: the profile's)")
    ap.add_argument("--model-dir", default="model", help="the model's folder under --work (another model is checked "
                    "against the same simulated branches, which --work keeps)")
    ap.add_argument("--draws", type=int, default=4)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", default=str(Path(__file__).resolve().parent))
    ap.add_argument("--rescore", nargs="+", type=Path, metavar="FIDELITY_JSON", help="only add the per-phase "
                    "bias, the supported pairs' order and the hold bias to these earlier runs on --log, from the "
                    "rewards files beside them")
    args = ap.parse_args()
    if args.rescore:
        rescore(args.rescore, args.log)
        return
    if args.work is None:
        ap.error("--work is required")
    from tsc_goda.diffusion.dynamics import DynamicsDiffusion, draw_next_states, log_network
    from tsc_goda.env.observations import dataset_reward_spec
    from tsc_goda.rollout import worker_pool

    work = Path(args.work)
    real, meta = data.load(args.log)
    episodes = np.unique(real["episode_ids"])
    held = episodes[-args.holdout:]
    train_dir = work / "train_log"
    if not (train_dir / "dataset.npz").is_file():
        keep = ~np.isin(real["episode_ids"], held)
        data.save(train_dir, {k: v[keep] for k, v in real.items()}, dict(meta, held_out_episodes=held.tolist()))
    model_dir = work / args.model_dir
    if not (model_dir / "model.pt").is_file():
        cmd = [sys.executable, "-m", "tsc_goda.augment", "--dataset", str(train_dir / "dataset.npz"), "--method",
               "counterfactual", "--profile", args.profile, "--samples", "800", "--seed", "0", "--no-quality",
               "--threads", "1", "--quiet", "--overwrite", "--out", str(model_dir)]
        cmd += ["--steps", str(args.steps)] if args.steps else []
        subprocess.run(cmd, check=True, cwd=ROOT)
    model, _ = DynamicsDiffusion.load(model_dir / "model.pt")
    tls = list(meta["intersections"])
    colour = colouring(road_adjacency(log_network(meta), tls))
    n_actions = len(meta["action_phases"])
    rng = np.random.default_rng(0)
    n_steps = int(real["timesteps"].max()) + 1
    points = sorted({(int(rng.choice(held)), int(rng.integers(1, n_steps))) for _ in range(args.points * 2)})
    points = points[:args.points]
    env_kwargs = dict(meta["env_kwargs"])
    controller = meta["controller"]  # the spec the log was collected with: name, epsilon, params
    seeds = meta["episode_seeds"]
    row_of = {(int(e), int(t), int(i)): r for r, (e, t, i) in enumerate(zip(
        real["episode_ids"], real["timesteps"], real["intersection_ids"], strict=True))}
    truth_path = work / "truth.json"
    truth = json.loads(truth_path.read_text()) if truth_path.is_file() else {}
    jobs = []
    for e, t in points:
        expect = {a: real["observations"][row_of[(e, t, i)]].tolist() for i, a in enumerate(tls)}
        for c in range(int(colour.max()) + 1):
            deviate = [a for i, a in enumerate(tls) if colour[i] == c]
            for k in range(n_actions):
                key = f"{e}/{t}/{c}/{k}"
                if key not in truth:
                    jobs.append((key, (env_kwargs, controller, int(seeds[e]), t, deviate, k, expect)))
    print(f"{len(points)} points, {int(colour.max()) + 1} colours, {n_actions} phases: {len(jobs)} branches to run",
          flush=True)
    if jobs:
        with worker_pool(args.workers) as pool:
            futures = {pool.submit(branch, *a): key for key, a in jobs}
            for n_done, fut in enumerate(futures, 1):
                truth[futures[fut]] = fut.result()
                if n_done % 16 == 0 or n_done == len(jobs):
                    data.atomic_write_json(truth_path, truth)
                    print(f"{n_done}/{len(jobs)} branches", flush=True)
    drift = max(v["drift"] for v in truth.values())
    # per held-out state: the true reward of every phase, the model's mean prediction, the pressure heuristic
    rows, true_r = [], []
    for e, t in points:
        for i, a in enumerate(tls):
            r = [truth[f"{e}/{t}/{colour[i]}/{k}"]["rewards"][a] for k in range(n_actions)]
            rows.append(row_of[(e, t, i)])
            true_r.append(r)
    rows, true_r = np.array(rows), np.array(true_r)
    rspec = dataset_reward_spec(meta)
    spec = meta["observation_spec"]
    idx, acts = np.repeat(rows, n_actions), np.tile(np.arange(n_actions), len(rows))
    pred = np.mean([draw_next_states(model, real, idx, acts, spec, rspec, seed=1000 + d,
                                     num_steps=model.cfg.edm.num_steps)[0]["rewards"]
                    for d in range(args.draws)], axis=0).reshape(len(rows), n_actions)
    names = meta["observation_features"]
    pres = {n.split("_", 2)[-1]: real["observations"][rows, j] for j, n in enumerate(names)
            if n.startswith("efficient_pressure_")}
    heuristic = np.stack([sum(pres[m] for m in p.split("+")) for p in meta["action_phases"]], 1)
    out = {"log": args.log, "held_out_episodes": held.tolist(), "points": points, "states": int(len(rows)),
           "colours": int(colour.max()) + 1, "replay_max_observation_drift": drift, "draws": args.draws,
           "model_file": str(model_dir / "model.pt"), "profile": args.profile, "steps": args.steps}
    boot = np.random.default_rng(0)
    for name, score in (("model", pred), ("max_pressure_heuristic", heuristic)):
        rho = np.array([spearman(true_r[j], score[j]) for j in range(len(rows))])
        ok = ~np.isnan(rho)
        draws = [rho[ok][boot.integers(0, ok.sum(), ok.sum())].mean() for _ in range(10_000)]
        out[name] = {"mean_spearman": float(rho[ok].mean()),
                     "ci95": [float(q) for q in np.quantile(draws, [0.025, 0.975])],
                     "states_ranked": int(ok.sum()), "states_without_spread": int((~ok).sum()),
                     "share_positive": float((rho[ok] > 0).mean()),
                     "pooled_spearman": spearman(true_r[ok].ravel(), score[ok].ravel())}
    out["true_reward_spread_mean"] = float(np.ptp(true_r, axis=1).mean())
    out["mean_abs_error"] = float(np.abs(pred - true_r).mean())
    groups = np.arange(len(rows)) // len(tls)  # a state's (episode, step) point
    out["phase_bias"] = phase_bias(true_r, pred, meta["action_phases"], groups)
    out["support_log"] = support_scores(real, meta, held.tolist(), rows, true_r,
                                        {"model": pred, "max_pressure_heuristic": heuristic}, groups)
    dest = Path(args.out)
    dest.mkdir(parents=True, exist_ok=True)
    (dest / "fidelity.json").write_text(json.dumps(out, indent=2) + "\n")
    np.savez_compressed(dest / "fidelity_rewards.npz", rows=rows, true=true_r, predicted=pred, heuristic=heuristic)
    print(json.dumps({k: v for k, v in out.items() if k != "points"}, indent=2))


if __name__ == "__main__":
    main()
