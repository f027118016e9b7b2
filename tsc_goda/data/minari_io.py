"""Datasets in Minari format (Farama's offline-RL dataset standard; optional: `pip install "tsc_goda[minari]"`).

Export: one Minari episode per **intersection trajectory** (one intersection over one SUMO episode). Minari is
single-agent, and every learner and augmenter here treats an intersection as the agent (shared parameters over the
network), so this is the unit both sides already use; a per-network episode would need a Dict space per TLS that
generic Minari tools could not feed to a single-agent learner. Observations are the intersection's feature vector
(Box with the env's bounds, widened to any measured value outside them: observations are not clipped), actions
Discrete(phases).

What travels with it, so that Minari's own functions work on it:
- ids `tsc_goda/<scenario>/<controller>-v0` (the exploration rate and the controller in `algorithm_name` and the
  metadata);
- per step, `infos` with the SUMO episode, the intersection index, the decision step, the simulation time and the
  TLS id (bytes; all survive `minari.combine_datasets`); per episode, Minari's episode metadata (SUMO seed, TLS id,
  intersection, first step) and its `seed`;
- `eval_env_spec`: `tsc_goda/TrafficSignal-v0` (`tsc_goda.env.gym_env`) on the log's network and settings, one
  shared policy for every TLS, whose episode return is the mean per-intersection return, the scale of the dataset's
  episodes; on a network with one TLS it is also the `env_spec` (the env the data came from);
- `ref_min_score` / `ref_max_score`: the fixed-time controller's and the best reference controller's returns in
  that env on held-out SUMO seeds, so `minari.get_normalized_score` works;
- `requirements` (eclipse-sumo, libsumo, tsc_goda at the exporting versions), an author, a code permalink where the
  package names one, a description without local paths; the tsc_goda metadata (observation spec, reward spec,
  controller, ...) as JSON in the dataset's metadata, file paths reduced to file names.

Import: any Minari dataset with a 1-D Box observation space and a Discrete action space, under any id Minari
accepts. A tsc_goda export comes back exactly. A dataset combined from tsc_goda exports (`minari.combine_datasets`
keeps the steps' infos, drops the rest) gets its metadata restored from the datasets it combines where they are in
the same root and agree, else the import stops and names what is missing. A dataset from elsewhere gets one
trajectory per episode (intersection 0), observation features `obs_0..` of kind `signed` with the space's bounds (or
the data's range where the space is unbounded), and returns-to-go computed from its rewards, the goal GODA
conditions on.
"""

from __future__ import annotations

import json
import os
import re
import warnings
from contextlib import contextmanager
from importlib import metadata as importlib_metadata
from pathlib import Path

import numpy as np

import tsc_goda
from tsc_goda import data as tdata
from tsc_goda.errors import UsageError

META_KEY = "tsc_goda_metadata"
EPISODES_KEY = "tsc_goda_episodes"
"""exports before per-step infos held the (episode, intersection, first step) of each episode here"""
INFO_KEYS = ("episode", "intersection", "timestep", "sim_time", "tls_id")
"""per-step infos of an export: SUMO episode, intersection index, decision step, simulation time (s), TLS id (bytes;
where the log names its intersections)"""
REFERENCE_CONTROLLERS = ("fixed_time", "max_pressure", "advanced_max_pressure", "advanced_colight")
"""the controllers whose returns give ref_min_score (fixed time) and ref_max_score (the best of them)"""
REQUIREMENTS = ("eclipse-sumo", "libsumo", "tsc_goda")
PORTABLE_ENV_KEYS = ("scenario", "sumocfg", "net_file", "route_file", "begin", "observation", "reward", "delta_time",
                     "yellow_time", "num_seconds", "phases", "depart_offset", "time_to_teleport", "partial_tls",
                     "tls_ids")
"""the env settings an eval_env_spec carries (files by name only: a user's network is passed again as a keyword)"""


def _minari():
    try:
        import minari
    except ImportError as exc:
        raise UsageError('Minari is not installed: pip install "tsc_goda[minari]" (or minari[hdf5])') from exc
    return minari


@contextmanager
def _datasets_root(root: str | Path | None):
    """Point Minari at `root` (its MINARI_DATASETS_PATH) for the duration."""
    if root is None:
        yield
        return
    old = os.environ.get("MINARI_DATASETS_PATH")
    os.environ["MINARI_DATASETS_PATH"] = str(Path(root).resolve())
    try:
        yield
    finally:
        if old is None:
            os.environ.pop("MINARI_DATASETS_PATH", None)
        else:
            os.environ["MINARI_DATASETS_PATH"] = old


def _slug(text: str) -> str:
    return "".join(c if c.isalnum() or c == "_" else "_" for c in text)


def default_dataset_id(meta: dict) -> str:
    """`tsc_goda/<scenario>/<controller>-v0` (Minari's namespace/env/name-vN convention)."""
    scen = (meta.get("scenario") or {}).get("name", "dataset")
    ctrl = (meta.get("controller") or {}).get("controller", "log")
    return f"tsc_goda/{_slug(scen)}/{_slug(ctrl)}-v0"


def _check_id(dataset_id: str) -> None:
    """Minari's own id rule ((namespace/)name-vN, the namespace may hold '/')."""
    _minari()
    from minari.dataset.minari_dataset import parse_dataset_id

    try:
        parse_dataset_id(dataset_id)
    except ValueError as exc:
        raise UsageError(f"'{dataset_id}' is not a Minari dataset id: {exc}") from exc
    except TypeError as exc:  # minari 0.5's parser matches an id without -vN, then fails on the missing version
        raise UsageError(f"'{dataset_id}' is not a Minari dataset id: it needs a version, e.g. "
                         f"{dataset_id}-v0") from exc


def _exists(dataset_id: str) -> bool:
    """Is there a Minari dataset `dataset_id` under the current datasets root (without scanning the whole root,
    which fails on folders that are not Minari datasets)?"""
    from minari.storage import get_dataset_path

    return (get_dataset_path(dataset_id) / "data" / "metadata.json").is_file()


def _file_name(value: str) -> str:
    """An absolute path (or a comma-separated list of them) reduced to file names; anything else as it is."""
    parts = value.split(",")
    if all(os.path.isabs(x.strip()) for x in parts if x.strip()) and any(x.strip() for x in parts):
        return ",".join(Path(x.strip()).name for x in parts)
    return value


def portable_metadata(meta):
    """The log's metadata without local paths (every absolute path, anywhere in it, by its file name; the files'
    sha256 stay) or the host."""
    if isinstance(meta, dict):
        return {k: portable_metadata(v) for k, v in meta.items() if k != "host"}
    if isinstance(meta, list):
        return [portable_metadata(v) for v in meta]
    return _file_name(meta) if isinstance(meta, str) else meta


def eval_env_kwargs(meta: dict) -> dict:
    """Keyword arguments of `tsc_goda/TrafficSignal-v0` for the log's network and settings."""
    kw = meta.get("env_kwargs") or {}
    out = {k: portable_metadata(kw[k]) for k in PORTABLE_ENV_KEYS if kw.get(k) is not None}
    if not any(k in out for k in ("scenario", "sumocfg", "net_file")):
        out["scenario"] = (meta.get("scenario") or {}).get("name", "jinan_1")
    return out


def reference_scores(env_kwargs: dict, episodes: int = 3, seed: int = 100,
                     controllers=REFERENCE_CONTROLLERS, quiet: bool = True) -> dict:
    """Each reference controller's mean per-intersection episode return (the eval env's episode return) on SUMO
    seeds seed .. seed + episodes - 1; a controller that cannot run on the network (Advanced-CoLight without weights
    for it) is left out and said why."""
    from tsc_goda.evaluate import evaluate

    returns, skipped = {}, {}
    for c in controllers:
        try:
            returns[c] = float(evaluate(env_kwargs, {"controller": c}, episodes, seed, quiet=quiet)["episode_return"])
        except UsageError as exc:  # the reason, its file paths by name (a dataset carries no local paths)
            skipped[c] = re.sub(r"(?:/[^\s'\"]+)+", lambda m: Path(m.group()).name, str(exc))
    if "fixed_time" not in returns:
        raise UsageError(f"the fixed-time controller, ref_min_score's, did not run: {skipped.get('fixed_time')}")
    best = max(returns, key=returns.get)
    if returns[best] <= returns["fixed_time"]:
        raise UsageError(f"no reference controller beats fixed time on this network ({returns}): the scores "
                         "would not span a scale; export with --reference-episodes 0")
    return {"ref_min_score": returns["fixed_time"], "ref_max_score": returns[best], "best": best,
            "returns": returns, "skipped": skipped, "episodes": episodes, "seed": seed}


def _requirements() -> list[str]:
    out = []
    for pkg in REQUIREMENTS:
        try:
            out.append(f"{pkg}=={importlib_metadata.version(pkg)}")
        except importlib_metadata.PackageNotFoundError:
            continue
    return out


def _package_field(field: str) -> str | None:
    try:
        md = importlib_metadata.metadata("tsc_goda")
    except importlib_metadata.PackageNotFoundError:
        return None
    if field == "Project-URL":
        urls = dict(u.split(", ", 1) for u in (md.get_all("Project-URL") or []) if ", " in u)
        return urls.get("Source") or urls.get("Repository") or urls.get("Homepage")
    return md.get(field)


def _description(meta: dict, n_rows: int, n_episodes: int) -> str:
    sc, ctl = meta.get("scenario") or {}, meta.get("controller") or {}
    n_tls = len(meta.get("intersections") or []) or "?"
    return (f"Offline traffic-signal log of SUMO network '{sc.get('name', '?')}' ({n_tls} signalised "
            f"intersections, {meta.get('num_seconds', '?')}-s episodes, {meta.get('delta_time', '?')}-s decisions), "
            f"behaviour controller {ctl.get('controller', '?')} with epsilon {ctl.get('epsilon', '?')}: "
            f"{n_rows} transitions in {n_episodes} Minari episodes, one per intersection over one SUMO episode. "
            f"Observation '{meta.get('observation', '?')}', reward '{meta.get('reward', '?')}' (per intersection). "
            "Evaluate a policy of one intersection's observation with dataset.recover_environment(eval_env=True): "
            "tsc_goda/TrafficSignal-v0, the policy driving every TLS, episode return = mean per-intersection "
            "return. Written by tsc_goda " + tsc_goda.__version__ + ".")


def export_minari(dataset: str | Path, out: str | Path, dataset_id: str | None = None, *,
                  author: str | None = None, author_email: str | None = None, code_permalink: str | None = None,
                  references: dict | None = None, reference_episodes: int = 3, reference_seed: int = 100,
                  quiet: bool = True) -> tuple[str, Path]:
    """Write the log `dataset` as a Minari dataset under the datasets root `out`; returns (id, its folder).
    `references`: reference_scores' dict, computed here (SUMO episodes of the reference controllers) if None;
    `reference_episodes=0` writes none."""
    minari = _minari()
    from gymnasium import spaces
    from gymnasium.envs.registration import EnvSpec
    from minari.data_collector import EpisodeBuffer

    from tsc_goda.env.gym_env import ENTRY_POINT, ENV_ID

    arrays, meta = tdata.load(dataset)
    if "is_synthetic" in arrays and arrays["is_synthetic"].any():
        raise UsageError(f"'{dataset}' holds {int(arrays['is_synthetic'].sum())} synthetic transitions, which are not "
                         "trajectories: export the real log (Minari episodes are sequences of steps)")
    dataset_id = dataset_id or default_dataset_id(meta)
    _check_id(dataset_id)
    traj = tdata.trajectory_keys(arrays)
    obs, nxt = arrays["observations"], arrays["next_observations"]
    tls_ids, sumo_seeds = meta.get("intersections") or [], meta.get("sumo_seeds") or []
    begin = int((meta.get("env_kwargs") or {}).get("begin") or 0)
    delta = int(meta.get("delta_time") or 1)
    buffers, episode_meta = [], []
    for k in range(int(traj.max()) + 1):
        rows = np.flatnonzero(traj == k)
        rows = rows[np.argsort(arrays["timesteps"][rows], kind="stable")]
        ts = arrays["timesteps"][rows]
        e, i = int(arrays["episode_ids"][rows[0]]), int(arrays["intersection_ids"][rows[0]])
        if np.any(np.diff(ts) != 1) or not np.array_equal(obs[rows[1:]], nxt[rows[:-1]]):
            raise UsageError(f"'{dataset}': trajectory (episode {e}, intersection {i}) is not contiguous (missing "
                             "steps or next_observations that are not the following observations): it cannot be a "
                             "Minari episode")
        steps = np.arange(int(ts[0]), int(ts[0]) + len(rows) + 1)
        seed = int(sumo_seeds[e]) if e < len(sumo_seeds) else None
        buffers.append(EpisodeBuffer(
            id=k, seed=seed, observations=list(np.concatenate([obs[rows], nxt[rows[-1:]]])),
            actions=list(arrays["actions"][rows]), rewards=list(arrays["rewards"][rows].astype(np.float64)),
            terminations=list(arrays["terminations"][rows]), truncations=list(arrays["truncations"][rows]),
            infos={"episode": np.full(len(steps), e, np.int64), "intersection": np.full(len(steps), i, np.int64),
                   "timestep": steps.astype(np.int64), "sim_time": (begin + delta * steps).astype(np.float64),
                   # bytes: Minari's HDF5 storage takes no str arrays (b"J1".decode() gives the id)
                   **({"tls_id": np.full(len(steps), str(tls_ids[i]).encode())}
                      if i < len(tls_ids) else {})}))
        episode_meta.append({"episode": e, "intersection": i, "first_step": int(ts[0]),
                             **({"sumo_seed": seed} if seed is not None else {}),
                             **({"tls_id": str(tls_ids[i])} if i < len(tls_ids) else {})})
    spec = meta.get("observation_spec")
    if spec and len(spec) == obs.shape[1]:
        low = np.array([f["low"] for f in spec], np.float32)
        high = np.array([f["high"] for f in spec], np.float32)
    else:
        low, high = np.full(obs.shape[1], -np.inf, np.float32), np.full(obs.shape[1], np.inf, np.float32)
    both = np.concatenate([obs, nxt])
    low, high = np.minimum(low, both.min(0)), np.maximum(high, both.max(0))
    n_actions = len(meta.get("action_phases") or []) or int(arrays["actions"].max() + 1)
    env_kwargs = eval_env_kwargs(meta)
    eval_spec = EnvSpec(id=ENV_ID, entry_point=ENTRY_POINT, kwargs=env_kwargs)
    if references is None and reference_episodes > 0 and meta.get("env_kwargs"):
        references = reference_scores(dict(meta["env_kwargs"]), reference_episodes, reference_seed, quiet=quiet)
    ctl = meta.get("controller") or {}
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    permalink = code_permalink or _package_field("Project-URL")
    with _datasets_root(out):
        if _exists(dataset_id):
            raise UsageError(f"Minari dataset '{dataset_id}' already exists under {out}; choose another --dataset-id "
                             "or --out")
        with warnings.catch_warnings():  # Minari's advice about e-mails and permalinks left unset
            warnings.simplefilter("ignore", UserWarning)
            # (the specs and scores are written after: given here, Minari would build the env, which a user's
            # network, named by its file only, cannot be outside its folder)
            ds = minari.create_dataset_from_buffers(
                dataset_id=dataset_id, buffer=buffers,
                algorithm_name=f"{ctl.get('controller') or 'unknown'} (epsilon {ctl.get('epsilon', 0.0)})",
                observation_space=spaces.Box(low, high, dtype=np.float32), action_space=spaces.Discrete(n_actions),
                author=author or _package_field("Author") or "the tsc_goda developers", author_email=author_email,
                code_permalink=permalink, requirements=_requirements(),
                description=_description(meta, len(arrays["actions"]), len(buffers)), data_format="hdf5")
        ds.storage.update_episode_metadata(episode_meta)
        extra = {META_KEY: json.dumps(portable_metadata(meta), default=tdata._json_default),
                 "eval_env_spec": eval_spec.to_json(),
                 **({"env_spec": eval_spec.to_json()} if len(tls_ids) == 1 else {})}
        if references is not None:
            extra.update(ref_min_score=float(references["ref_min_score"]),
                         ref_max_score=float(references["ref_max_score"]),
                         num_episodes_average_score=int(references["episodes"]),
                         tsc_goda_reference_scores=json.dumps(portable_metadata(references)))
        ds.storage.update_metadata(extra)
        path = Path(ds.storage.data_path).parent
    return dataset_id, path


def _combined_parts(raw: dict) -> list[tuple[str, object | None]]:
    """The datasets a `combine_datasets` result names, each loaded once: (id, the dataset, or None where it is not
    in the current root)."""
    minari = _minari()
    return [(pid, minari.load_dataset(pid) if _exists(pid) else None) for pid in raw.get("combined_datasets") or []]


def _restored_metadata(dataset_id: str, combined: list[tuple[str, object | None]]) -> dict:
    """The tsc_goda metadata of a dataset that lost it (`minari.combine_datasets`; `combined`: its parts, from
    `_combined_parts`): from the datasets it combines, where every one is in this root, carries it and agrees on what
    a learner reads; else an error naming what is missing."""
    parts = [pid for pid, _ in combined]
    missing, metas = [], []
    for pid, part in combined:
        if part is None:
            missing.append(f"'{pid}' (not in this root)")
            continue
        pm = part.storage.metadata
        if META_KEY not in pm:
            missing.append(f"'{pid}' (no {META_KEY})")
            continue
        metas.append(json.loads(pm[META_KEY]))
    if not parts or missing:
        what = (f"it combines {', '.join(map(repr, parts))}; missing: {', '.join(missing)}" if parts
                else "it names no datasets it was made from")
        raise UsageError(f"Minari dataset '{dataset_id}' holds tsc_goda steps but not tsc_goda's metadata "
                         f"({META_KEY}: observation features and bounds, reward, phases, scenario), so its "
                         f"observations cannot be read: {what}. Put those datasets in the same root, or import them "
                         "one by one")
    for key in ("observation_features", "observation_spec", "reward_spec", "action_phases", "observation"):
        values = {json.dumps(m.get(key), sort_keys=True) for m in metas}
        if len(values) > 1:
            raise UsageError(f"Minari dataset '{dataset_id}' combines tsc_goda datasets that differ in {key} "
                             f"({', '.join(parts)}): one tsc_goda log cannot hold them")
    first = metas[0]
    controllers = [m.get("controller") for m in metas]
    scenarios = {(m.get("scenario") or {}).get("name") for m in metas}
    return dict(first, controller=controllers[0] if all(c == controllers[0] for c in controllers)
                else {"controller": "combined", "parts": controllers},
                scenario=first.get("scenario") if len(scenarios) == 1 else {"name": "combined",
                                                                              "parts": sorted(map(str, scenarios))},
                combined_from=parts)


def _part_starts(combined: list[tuple[str, object | None]]) -> set[int]:
    """The indices of the first episode of each dataset a `combine_datasets` result holds (`combined`: its parts,
    from `_combined_parts`), where every part is in the current root (their sizes say it); empty otherwise."""
    if not combined or any(part is None for _, part in combined):
        return set()
    sizes = [int(part.total_episodes) for _, part in combined]
    return {int(x) for x in np.cumsum([0] + sizes[:-1])}


def import_minari(dataset_id: str, root: str | Path | None = None) -> tuple[dict, dict]:
    """(arrays, metadata) in tsc_goda's schema from the Minari dataset `dataset_id` (under `root`, else Minari's
    own datasets folder)."""
    minari = _minari()
    from gymnasium import spaces

    with _datasets_root(root):
        _check_id(dataset_id)
        if not _exists(dataset_id):
            where = root or "Minari's datasets folder"
            raise UsageError(f"no Minari dataset '{dataset_id}' under {where}")
        try:
            ds = minari.load_dataset(dataset_id)
        except Exception as exc:  # noqa: BLE001 - minari raises assorted errors on broken files
            raise UsageError(f"Minari dataset '{dataset_id}' cannot be read: "
                             f"{(str(exc).strip().splitlines() or [type(exc).__name__])[0]}") from exc
        if not isinstance(ds.observation_space, spaces.Box) or len(ds.observation_space.shape) != 1:
            raise UsageError(f"Minari dataset '{dataset_id}' has observation space {ds.observation_space}; tsc_goda "
                             "needs a 1-D Box")
        if not isinstance(ds.action_space, spaces.Discrete):
            raise UsageError(f"Minari dataset '{dataset_id}' has action space {ds.action_space}; tsc_goda needs "
                             "Discrete (one phase index per step)")
        raw = ds.storage.metadata
        ep_info = json.loads(raw[EPISODES_KEY]) if EPISODES_KEY in raw else None
        parts = {k: [] for k in ("observations", "actions", "rewards", "next_observations", "terminations",
                                 "truncations", "episode_ids", "timesteps", "intersection_ids")}
        tagged = False  # steps carry tsc_goda's infos
        combined = _combined_parts(raw)  # a combination's parts, each loaded once
        starts = _part_starts(combined)  # where each one's episodes begin
        seen, offset, top = set(), 0, -1
        for k, ep in enumerate(ds.iterate_episodes()):
            o = np.asarray(ep.observations, np.float32)
            n = len(ep.actions)
            info = ep.infos or {}
            if all(key in info for key in INFO_KEYS[:3]):
                tagged = True
                e_id, i_id, t0 = (int(np.asarray(info[key])[0]) for key in INFO_KEYS[:3])
                # the next dataset of a combination starts (known from its parts, else seen by a repeated
                # trajectory): its SUMO episodes are numbered after the previous ones'
                if (k in starts and k > 0) or (not starts and (e_id, i_id, t0) in seen):
                    offset, seen = top + 1, set()
                seen.add((e_id, i_id, t0))
                e_id += offset
                top = max(top, e_id)
            elif ep_info is not None:
                e_id, i_id, t0 = ep_info[k]
            else:
                e_id, i_id, t0 = k, 0, 0
            parts["observations"].append(o[:-1])
            parts["next_observations"].append(o[1:])
            parts["actions"].append(np.asarray(ep.actions, np.int64).reshape(n))
            parts["rewards"].append(np.asarray(ep.rewards, np.float32))
            parts["terminations"].append(np.asarray(ep.terminations, bool))
            parts["truncations"].append(np.asarray(ep.truncations, bool))
            parts["episode_ids"].append(np.full(n, e_id, np.int32))
            parts["timesteps"].append(np.arange(t0, t0 + n, dtype=np.int32))
            parts["intersection_ids"].append(np.full(n, i_id, np.int16))
        space, n_actions = ds.observation_space, int(ds.action_space.n)
        if META_KEY in raw:
            meta = json.loads(raw[META_KEY])
        elif tagged:
            meta = _restored_metadata(dataset_id, combined)
        else:  # from elsewhere, combined or not
            meta = {}
    if not parts["actions"]:
        raise UsageError(f"Minari dataset '{dataset_id}' has no episodes")
    arrays = {k: np.concatenate(v) for k, v in parts.items()}
    arrays["returns_to_go"] = tdata.returns_to_go(arrays["rewards"], arrays["episode_ids"],
                                                  arrays["intersection_ids"], arrays["timesteps"])
    if tagged or ep_info is not None:  # a tsc_goda export: restore the original row order (episode, intersection, time)
        order = np.lexsort((arrays["timesteps"], arrays["intersection_ids"], arrays["episode_ids"]))
        arrays = {k: v[order] for k, v in arrays.items()}
    arrays = {k: arrays[k] for k in tdata.SCHEMA}
    if not meta:
        both = np.concatenate([arrays["observations"], arrays["next_observations"]])
        low = np.where(np.isfinite(space.low), space.low, both.min(0))
        high = np.where(np.isfinite(space.high), space.high, both.max(0))
        spec = [dict(name=f"obs_{i}", kind="signed", low=float(lo), high=float(hi))
                for i, (lo, hi) in enumerate(zip(low, high, strict=True))]
        meta = {"source": {"format": "minari", "dataset_id": dataset_id}, "observation": "minari",
                "observation_features": [f["name"] for f in spec], "observation_spec": spec,
                "phases": n_actions, "action_phases": [str(a) for a in range(n_actions)], "reward": "minari"}
    else:
        meta = dict(meta, source={"format": "minari", "dataset_id": dataset_id})
    tdata.validate(arrays, f"Minari dataset '{dataset_id}'")
    return arrays, meta
