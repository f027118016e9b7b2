"""Counterfactual one-step transitions: a conditional diffusion model p(s' | s, a, context) of the log's dynamics,
sampled at the logged states for every phase (`augment --method counterfactual`).

GODA and SynthER generate whole transitions [s, a, r, s'], actions included, so a synthetic action is whatever the
log's controller tended to do in states like that one: it carries no information about which action is good (issue
50, H1). This model does not generate the action. It learns what the next state is given the state, the action and
the intersection's context, with the same EDM machinery and AGC denoiser as GODA (the condition vector takes the
place of GODA's return goal, the decision step that of its timestep), and is asked, at states the log visited, what
each phase would have done:

- condition: the state s (z-scored per feature), the action's one-hot, the intersection's one-hot, and the upstream
  context: for each of the intersection's 4 nearest neighbours on the road graph (`neighbour_graph`, as
  Advanced-CoLight's), its summed efficient pressure and summed running vehicles at the same (episode, step),
  joined from the log by its episode / step / intersection ids (z-scored; a missing neighbour is 0);
- sampled: s' (z-scored per feature), then decoded and projected onto the observation spec (counts rounded and
  clipped, the phase block set to the action: the environment shows the phase it was told);
- the reward is r := r_hat(s'), the reward the next state implies (the log's reward is a function of s');
- each (state, phase) is drawn twice with independent noise; where the two draws' rewards differ by more than
  `agreement` (in reward units) the model is unsure and the row is dropped; the first draw is kept otherwise;
- `support="log"` (the default) asks only for the (current phase, next phase) pairs the log holds at least once:
  a fixed-time log without exploration shows 8 of the 64, so three quarters of its counterfactual rows would be
  switches the model never saw, and learners trained on them fail (results/counterfactual/). Two draws agree on an
  extrapolation as readily as on anything else, so the agreement filter does not catch it. `"all"`: every phase.
  The states are drawn at random, as many as `samples` pairs need at the TLSs' phase count; under `"log"`, where
  they hold fewer supported pairs than `"all"` would ask of them, more states are drawn (`fill_states`) until they
  hold as many or the log runs out (a log holding every switch keeps its states and its rows).

Whether the model ranks the phases at a state as the simulator does is measured, not assumed:
results/counterfactual/ restores held-out logged states in SUMO and applies each phase.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from tsc_goda.diffusion.model import TransitionDiffusion
from tsc_goda.diffusion.transitions import make_valid, phase_columns
from tsc_goda.errors import UsageError

NEIGHBOURS = 5
"""the intersection and its 4 nearest neighbours on the road graph (Advanced-CoLight's neighbourhood)"""


class NextStateCodec:
    """z-scores of the next observation's features (std floored), the diffusion model's data space."""

    def __init__(self, mean: np.ndarray, std: np.ndarray):
        self.mean, self.std = np.asarray(mean, np.float32), np.asarray(std, np.float32)
        self.obs_dim = len(self.mean)

    @property
    def dim(self) -> int:
        return self.obs_dim

    @classmethod
    def fit(cls, data: dict) -> NextStateCodec:
        x = data["next_observations"].astype(np.float64)
        return cls(x.mean(0), np.maximum(x.std(0), 1e-3))

    def encode(self, data: dict) -> np.ndarray:
        return ((data["next_observations"] - self.mean) / self.std).astype(np.float32)

    def decode(self, x: np.ndarray) -> np.ndarray:
        return (x * self.std + self.mean).astype(np.float32)

    def state(self) -> dict:
        return {"kind": "next_state", "mean": torch.from_numpy(self.mean), "std": torch.from_numpy(self.std)}

    @classmethod
    def from_state(cls, s: dict) -> NextStateCodec:
        return cls(np.asarray(s["mean"]), np.asarray(s["std"]))


class Context:
    """The condition vector of a (state, action, intersection, episode, step): see the module's docstring. Fitted on
    a log (its z-scores and its neighbour graph); `rows(data, idx, actions)` builds the vectors of rows `idx` of
    `data` with `actions` in place of the logged ones."""

    def __init__(self, n_actions: int, n_intersections: int, neighbours: np.ndarray, neighbour_mask: np.ndarray,
                 pressure_cols: list[int], running_cols: list[int], obs_mean: np.ndarray, obs_std: np.ndarray,
                 ctx_mean: np.ndarray, ctx_std: np.ndarray):
        self.n_actions, self.n_intersections = n_actions, n_intersections
        self.neighbours, self.neighbour_mask = np.asarray(neighbours, np.int64), np.asarray(neighbour_mask, bool)
        self.pressure_cols, self.running_cols = list(pressure_cols), list(running_cols)
        self.obs_mean, self.obs_std = np.asarray(obs_mean, np.float32), np.asarray(obs_std, np.float32)
        self.ctx_mean, self.ctx_std = np.asarray(ctx_mean, np.float32), np.asarray(ctx_std, np.float32)

    @property
    def dim(self) -> int:
        return len(self.obs_mean) + self.n_actions + self.n_intersections + len(self.ctx_mean)

    @staticmethod
    def feature_columns(meta: dict) -> tuple[list[int], list[int]]:
        names = meta.get("observation_features") or []
        pressure = [i for i, n in enumerate(names) if n.startswith("efficient_pressure_")]
        running = [i for i, n in enumerate(names) if n.startswith("running_")]
        if not pressure:
            raise UsageError("--method counterfactual needs an observation with per-movement efficient pressure "
                             f"('efficient_pressure_*' features, e.g. amp); this log's observation is "
                             f"'{meta.get('observation')}'")
        return pressure, running

    @classmethod
    def fit(cls, data: dict, meta: dict, n_actions: int, net_file: str | Path) -> Context:
        from behavior_policies.advanced_colight import neighbour_graph

        tls = list(meta.get("intersections") or [])
        n_int = int(data["intersection_ids"].max()) + 1
        if len(tls) != n_int:
            raise UsageError(f"the log names {len(tls)} intersections but its rows index {n_int}")
        index, mask = neighbour_graph(net_file, tls, NEIGHBOURS, metric="road")
        pressure, running = cls.feature_columns(meta)
        obs = data["observations"].astype(np.float64)
        ctx = cls(n_actions, n_int, index, mask, pressure, running, obs.mean(0), np.maximum(obs.std(0), 1e-3),
                  np.zeros(2 * (NEIGHBOURS - 1)), np.ones(2 * (NEIGHBOURS - 1)))
        raw = ctx._neighbour_features(data, np.arange(len(data["actions"])))
        ctx.ctx_mean, ctx.ctx_std = raw.mean(0).astype(np.float32), np.maximum(raw.std(0), 1e-3).astype(np.float32)
        return ctx

    def _neighbour_features(self, data: dict, idx: np.ndarray) -> np.ndarray:
        """[len(idx), 2 (k - 1)]: each neighbour's summed efficient pressure and running vehicles at the row's
        (episode, step), 0 where the neighbour slot is empty or the log has no row for it."""
        ep, ts, it = (data[k].astype(np.int64) for k in ("episode_ids", "timesteps", "intersection_ids"))
        e0, t0 = ep.min(), ts.min()
        table = np.full((ep.max() - e0 + 1, ts.max() - t0 + 1, self.n_intersections), -1, np.int64)
        table[ep - e0, ts - t0, it] = np.arange(len(ep))
        obs = data["observations"]
        summary = np.stack([obs[:, self.pressure_cols].sum(1),
                            obs[:, self.running_cols].sum(1) if self.running_cols else np.zeros(len(obs))], 1)
        out = np.zeros((len(idx), NEIGHBOURS - 1, 2), np.float32)
        for slot in range(1, NEIGHBOURS):
            if slot >= self.neighbours.shape[1]:
                break
            j = self.neighbours[it[idx], slot]
            rows = table[ep[idx] - e0, ts[idx] - t0, j]
            ok = self.neighbour_mask[it[idx], slot] & (rows >= 0)
            out[ok, slot - 1] = summary[rows[ok]]
        return out.reshape(len(idx), -1)

    def rows(self, data: dict, idx: np.ndarray, actions: np.ndarray) -> np.ndarray:
        s = (data["observations"][idx] - self.obs_mean) / self.obs_std
        a = np.eye(self.n_actions, dtype=np.float32)[actions]
        i = np.eye(self.n_intersections, dtype=np.float32)[data["intersection_ids"][idx]]
        c = (self._neighbour_features(data, idx) - self.ctx_mean) / self.ctx_std
        return np.concatenate([s, a, i, c], 1).astype(np.float32)

    def state(self) -> dict:
        return {"n_actions": self.n_actions, "n_intersections": self.n_intersections,
                "neighbours": torch.from_numpy(self.neighbours),
                "neighbour_mask": torch.from_numpy(self.neighbour_mask),
                "pressure_cols": torch.tensor(self.pressure_cols, dtype=torch.int64),
                "running_cols": torch.tensor(self.running_cols, dtype=torch.int64),
                **{k: torch.from_numpy(getattr(self, k)) for k in ("obs_mean", "obs_std", "ctx_mean", "ctx_std")}}

    @classmethod
    def from_state(cls, s: dict) -> Context:
        return cls(int(s["n_actions"]), int(s["n_intersections"]), np.asarray(s["neighbours"]),
                   np.asarray(s["neighbour_mask"]), np.asarray(s["pressure_cols"]).tolist(),
                   np.asarray(s["running_cols"]).tolist(),
                   *(np.asarray(s[k]) for k in ("obs_mean", "obs_std", "ctx_mean", "ctx_std")))


class DynamicsDiffusion(TransitionDiffusion):
    """TransitionDiffusion over s' alone, conditioned on `Context` vectors (as the goal) and the decision step."""

    codec_class = NextStateCodec

    def __init__(self, cfg, codec, device: str = "cpu", seed: int = 0, context: Context | None = None):
        super().__init__(cfg, codec, device, seed)
        self.context = context

    @property
    def conditional(self) -> bool:
        return True

    def goal(self, cond, timesteps, baseline=None) -> dict:
        return {"rtg": torch.as_tensor(np.asarray(cond, np.float32), device=self.device),
                "timestep": torch.as_tensor(np.asarray(timesteps, np.int64), device=self.device)}

    def goal_inputs(self, data: dict) -> tuple:
        return data["condition"], data["timesteps"], None

    def save(self, path: Path, extra: dict | None = None) -> None:
        super().save(path, dict(extra or {}, context=self.context.state()))

    @classmethod
    def load(cls, path: str | Path, device: str = "cpu") -> tuple[DynamicsDiffusion, dict]:
        model, extra = super().load(path, device)
        if model.cfg.method != "counterfactual":
            raise UsageError(f"model file '{path}' is a {model.cfg.method} model, not a counterfactual one")
        model.context = Context.from_state(extra.pop("context"))
        return model, extra


def training_data(data: dict, context: Context) -> dict:
    """The log's rows as (s' to generate, condition, step)."""
    idx = np.arange(len(data["actions"]))
    return {"next_observations": data["next_observations"], "condition": context.rows(data, idx, data["actions"]),
            "timesteps": data["timesteps"]}


def draw_next_states(model: DynamicsDiffusion, data: dict, idx: np.ndarray, actions: np.ndarray, spec: list[dict],
                     reward_spec: dict, seed: int, num_steps: int, batch_size: int = 4096,
                     quiet: bool = True) -> tuple[dict, dict]:
    """One draw of s' for each (row idx[j] of `data`, actions[j]), projected onto the spec with the phase set to the
    action and r := r_hat(s'). Returns (arrays: observations, actions, rewards, next_observations; make_valid's
    report)."""
    cond = model.context.rows(data, idx, actions)
    x = model.sample(len(idx), cond, np.clip(data["timesteps"][idx], 0, None), seed=seed, num_steps=num_steps,
                     batch_size=batch_size, quiet=quiet)
    n_actions = model.context.n_actions
    decoded = {"observations": data["observations"][idx], "actions": actions.astype(np.int64),
               "action_scores": np.eye(n_actions, dtype=np.float32)[actions],
               "rewards": np.zeros(len(idx), np.float32), "next_observations": model.codec.decode(x)}
    if len(phase_columns(spec)) != n_actions:
        raise UsageError("--method counterfactual needs the observation's phase one-hot (one column per action)")
    valid, report = make_valid(decoded, spec, "project", None, reward_spec)
    report.pop("keep_mask")
    return valid, report


SUPPORTS = ("log", "all")


def observed_switches(data: dict, spec: list[dict], n_actions: int) -> tuple[np.ndarray, np.ndarray] | None:
    """(the phase each row's observation shows, [phases, n_actions] bool: which (shown phase, action) pairs the log
    holds), from the observation's one-hot `phase` group; None where the observation has none."""
    cols = [i for i, f in enumerate(spec) if f.get("group") == "phase"]
    if not cols:
        return None
    shown = np.asarray(data["observations"])[:, cols].argmax(1)
    seen = np.zeros((len(cols), n_actions), bool)
    seen[shown, np.asarray(data["actions"])] = True
    return shown, seen


def supported_pairs(data: dict, spec: list[dict], available: np.ndarray, n_actions: int,
                    support: str) -> np.ndarray:
    """[rows]: how many (state, phase) pairs each row of `data` is asked for: its TLS's available phases, and under
    `support="log"` only the switches from its shown phase that the log holds."""
    ask = available[data["intersection_ids"]]
    switches = observed_switches(data, spec, n_actions) if support == "log" else None
    if switches is not None:
        shown, seen = switches
        ask = ask & seen[shown]
    return ask.sum(1)


def fill_states(idx: np.ndarray, pairs: np.ndarray, wanted: int, seed: int) -> np.ndarray:
    """`idx` (sorted state rows), with more rows drawn at random from the others, in order, until the rows' `pairs`
    sum to `wanted` or none is left; `idx` itself where it already holds enough."""
    have = int(pairs[idx].sum())
    if have >= wanted:
        return idx
    rest = np.setdiff1d(np.arange(len(pairs)), idx)
    rest = rest[np.random.default_rng([seed, 1]).permutation(len(rest))]
    more = int(np.searchsorted(np.cumsum(pairs[rest]), wanted - have)) + 1
    return np.sort(np.concatenate([idx, rest[:more]]))


def counterfactuals(model: DynamicsDiffusion, data: dict, idx: np.ndarray, available: np.ndarray, spec: list[dict],
                    reward_spec: dict, seed: int, num_steps: int, agreement: float, draws: int = 2,
                    batch_size: int = 4096, quiet: bool = True, support: str = "log") -> tuple[dict, np.ndarray, dict]:
    """Every available phase at each state row `idx` (`available`: [n_intersections, n_actions] bool; with
    `support="log"` only the switches from the shown phase the log holds), `draws` independent draws each; rows
    whose draws' rewards span more than `agreement` are dropped. Returns (the first draw's arrays for the kept rows
    with their source rows as `source_rows`, the keep mask over the asked (row, phase) pairs, a report)."""
    if support not in SUPPORTS:
        raise ValueError(f"unknown support '{support}'; valid: {', '.join(SUPPORTS)}")
    n_actions = model.context.n_actions
    rows = np.repeat(idx, n_actions)
    acts = np.tile(np.arange(n_actions), len(idx))
    ok = available[data["intersection_ids"][rows], acts]
    rows, acts = rows[ok], acts[ok]
    outside = 0
    switches = observed_switches(data, spec, n_actions) if support == "log" else None
    if switches is not None:
        shown, seen = switches
        inside = seen[shown[rows], acts]
        outside = int((~inside).sum())
        rows, acts = rows[inside], acts[inside]
    drawn = [draw_next_states(model, data, rows, acts, spec, reward_spec, seed + 7919 * d, num_steps, batch_size,
                              quiet) for d in range(draws)]
    r = np.stack([v[0]["rewards"] for v in drawn])
    spread = r.max(0) - r.min(0)
    keep = spread <= agreement
    first = drawn[0][0]
    out = {k: v[keep] for k, v in first.items()}
    out["source_rows"] = rows[keep]
    report = {"pairs": int(len(rows)), "kept": int(keep.sum()), "agreement": float(agreement), "draws": draws,
              "support": support, "pairs_outside_support": outside,
              "reward_spread_mean": float(spread.mean()), "reward_spread_quartiles":
                  [float(q) for q in np.quantile(spread, [0.25, 0.5, 0.75])],
              "projection": drawn[0][1]}
    return out, keep, report


def log_network(meta: dict) -> Path:
    """The log's network file: the path its metadata records, or the embedded scenario of that name."""
    sc = meta.get("scenario") or {}
    net = sc.get("net_file") if isinstance(sc, dict) else None
    if net and Path(net).is_file():
        return Path(net)
    from tsc_goda import scenarios

    name = sc.get("name") if isinstance(sc, dict) else sc
    try:
        return Path(scenarios.resolve(name).net_file)
    except UsageError:
        raise UsageError(f"--method counterfactual needs the log's network for its neighbour graph: '{net}' does not "
                         f"exist and '{name}' is not an embedded scenario") from None


def available_phases(meta: dict, n_actions: int) -> np.ndarray:
    """[intersections, n_actions]: the phases each TLS has, from the log's `tls_phases`: its `available` flags (a
    partial TLS's missing phases, which the env answers by holding the current one), else its states (a program with
    fewer green phases than the action space); all of them where the log does not say."""
    tls = list(meta.get("intersections") or [])
    phases = meta.get("tls_phases") or {}
    out = np.ones((len(tls), n_actions), bool)
    for i, t in enumerate(tls):
        info = phases.get(t) or {}
        if info.get("available") is not None:
            avail = list(info["available"])
            out[i] = [k < len(avail) and bool(avail[k]) for k in range(n_actions)]
        elif info.get("states") is not None:
            out[i] = [k < len(info["states"]) for k in range(n_actions)]
    return out


def run(args, real: dict, meta: dict, device: str) -> Path | None:
    """`augment --method counterfactual`: train the dynamics model on the log, then write the kept counterfactual
    (state, phase) transitions as OUT/dataset.npz (+ model.pt, metadata.json, sources.npz: each row's source row in
    the log and its action; quality.json unless --no-quality)."""
    import time
    from dataclasses import asdict, replace

    import tsc_goda
    from tsc_goda import augment as aug
    from tsc_goda import data
    from tsc_goda.diffusion.denoiser import DenoiserConfig, count_parameters
    from tsc_goda.diffusion.edm import EDMConfig
    from tsc_goda.diffusion.model import ModelConfig, TrainConfig
    from tsc_goda.env.observations import dataset_reward_spec

    n_actions = len(meta.get("action_phases") or []) or int(real["actions"].max()) + 1
    spec = meta.get("observation_spec")
    rspec = dataset_reward_spec(meta)
    if not spec or rspec is None:
        raise UsageError("--method counterfactual needs the log's observation_spec and a reward that is a function "
                         "of the next observation (r := r_hat(s'))")
    context = Context.fit(real, meta, n_actions, log_network(meta))
    codec = NextStateCodec.fit(real)
    prof = aug.override_profile(dict(aug.PROFILES[args.profile]), args)
    max_t = int(real["timesteps"].max())
    dcfg = DenoiserConfig(data_dim=codec.dim, width=prof["width"], n_blocks=prof["n_blocks"], emb_dim=prof["emb_dim"],
                          conditioning="agc", max_timestep=max(10 * max_t, 1000), goal_inputs=context.dim)
    mcfg = ModelConfig("counterfactual", dcfg, replace(EDMConfig(), num_steps=prof["heun_steps"]), 0.0, 1.0, max_t)
    tcfg = TrainConfig(steps=prof["steps"], batch_size=prof["batch_size"], lr=args.lr, ema_decay=prof["ema_decay"],
                       checkpoint_every=prof["checkpoint_every"], fused_adam=args.adam == "fused",
                       precision=args.precision, inject_nan_at_step=args.inject_nan_at_step)
    n_pairs = args.samples or prof["samples"]
    avail = available_phases(meta, n_actions)
    per_state = max(float(avail.sum(1).mean()), 1.0)
    n_states = min(len(real["actions"]), int(np.ceil(n_pairs / per_state)))
    idx = np.sort(np.random.default_rng(args.seed).choice(len(real["actions"]), n_states, replace=False))
    if args.support == "log":  # where the log lacks switches those states hold fewer pairs: draw more states
        wanted = int(supported_pairs(real, spec, avail, n_actions, "all")[idx].sum())  # what "all" asks of them
        idx = fill_states(idx, supported_pairs(real, spec, avail, n_actions, "log"), wanted, args.seed)
    settings = {"method": "counterfactual", "profile": args.profile, "profile_settings": prof, "samples": n_pairs,
                "states": int(len(idx)), "agreement": args.agreement, "support": args.support, "draws": 2,
                "neighbours": NEIGHBOURS,
                "reward_spec": rspec, "device": device, "seed": args.seed, "model": mcfg.to_dict(),
                "train": asdict(tcfg)}
    out = aug.start_out(args, settings, (*aug.OUT_FILES, "sources.npz"))
    if out is None:
        return None
    t0 = time.perf_counter()
    model = DynamicsDiffusion(mcfg, codec, device, seed=args.seed, context=context)
    result = model.train(training_data(real, context), tcfg, out, seed=args.seed, resume=args.resume,
                         quiet=args.quiet)
    timings = {"train_seconds": round(result["train_seconds"], 2)}
    model.save(out / "model.pt", {"source_sha256": aug._sha256(args.dataset)})
    ts0 = time.perf_counter()
    rows, keep, report = counterfactuals(model, real, idx, avail, spec, rspec, args.seed, prof["heun_steps"],
                                         args.agreement, batch_size=args.sample_batch_size, quiet=args.quiet,
                                         support=args.support)
    timings["sample_seconds"] = round(time.perf_counter() - ts0, 2)
    n = len(rows["actions"])
    if n == 0:
        raise UsageError(f"no counterfactual row kept: every pair's draws differ by more than --agreement "
                         f"{args.agreement} (median spread {report['reward_spread_quartiles'][1]:.2f})")
    syn = aug.synthetic_dataset(rows, None, None, np.ones(n, bool))
    syn_meta = {"package_version": tsc_goda.__version__, "source_dataset": str(Path(args.dataset).resolve()),
                "source_sha256": aug._sha256(args.dataset), "settings": settings, "counterfactual": report,
                "timings": timings, "parameters": count_parameters(model.net),
                "training_history": result["history"],
                **{k: meta[k] for k in aug.LOG_META_KEYS if k in meta}}
    data.save(out, syn, syn_meta)
    data.atomic_write_bytes(out / "sources.npz", lambda f: np.savez_compressed(
        f, source_rows=rows["source_rows"].astype(np.int64), actions=rows["actions"].astype(np.int64)))
    if not args.no_quality:
        from tsc_goda.quality import plot_quality, quality_report

        qrep, points = quality_report(real, meta, {"counterfactual": syn}, 0.1, args.profile, args.seed)
        data.atomic_write_json(out / "quality.json", qrep)
        plot_quality(points, out / "quality.png", f"counterfactual on {Path(args.dataset).parent.name}")
    (out / "checkpoint.pt").unlink(missing_ok=True)
    timings["total_seconds"] = round(time.perf_counter() - t0, 2)
    data.atomic_write_json(out / "metadata.json", dict(syn_meta, timings=timings, schema_version=data.SCHEMA_VERSION,
                                                        counts={"transitions": n}))
    print(f"wrote {out / 'dataset.npz'}: {n} counterfactual transitions of {report['pairs']} (state, phase) pairs at "
          f"{len(idx)} logged states ({report['kept'] / max(report['pairs'], 1):.1%} kept at agreement "
          f"{args.agreement}); mean reward {syn['rewards'].mean():.3f} vs real {real['rewards'].mean():.3f}; "
          f"{timings}")
    return out
