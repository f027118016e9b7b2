"""Running whole SUMO episodes with a controller, in this process or in worker processes.

libsumo allows one simulation per process, so parallel episodes each get their own process (spawned, so that no
SUMO state is inherited). Controllers are described by plain dicts so that they can cross process boundaries:
`{"controller": NAME, "epsilon": E, "params": {...}}` or `{"policy": PATH}` (a learned policy file).
"""

from __future__ import annotations

import multiprocessing as mp
import os
import shutil
import signal
import tempfile
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor, as_completed
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from tsc_goda import cli


def build_controller(spec: dict, env, seed: int):
    if "policy" in spec:
        from tsc_goda.algos.policy import load_policy

        return load_policy(spec["policy"], env=env)
    from behavior_policies import make_controller

    return make_controller(spec["controller"], epsilon=spec.get("epsilon", 0.0), seed=seed, env=env,
                           **spec.get("params", {}))


def run_episode(env_kwargs: dict, controller: dict, seed: int, record: bool = True,
                on_step: Callable[[int, int], None] | None = None, threads: int | None = None,
                views: tuple[str, ...] = (), travel_time: bool = True) -> dict:
    """One full episode seeded `seed`. Returns {"metrics": ..., "transitions": {...} or None}; with `views`, the
    transitions also hold `observations@VIEW` / `next_observations@VIEW` for each other observation (computed from
    the same measurements, so one episode serves every learner's view). `travel_time=False`: SUMO writes no trip
    outputs and the metrics hold counts only (the same transitions; bench_env: 9 % less wall time on
    jinan_1)."""
    threads = threads or int(os.environ.get("TSC_GODA_TORCH_THREADS", "0"))
    if threads:
        try:
            import torch

            torch.set_num_threads(threads)
        except ImportError:
            pass
    from tsc_goda.env import parallel_env

    env = parallel_env(**(env_kwargs if travel_time else dict(env_kwargs, travel_time_outputs=False)))
    try:  # closed however the episode ends (an error, Ctrl-C, SIGTERM): SUMO's output folder goes with it
        return _play(env, controller, seed, record, on_step, views)
    finally:
        env.close()


def _play(env, controller: dict, seed: int, record: bool, on_step, views: tuple[str, ...]) -> dict:
    ctrl = build_controller(controller, env, seed)
    obs, infos = env.reset(seed=seed)
    ctrl.reset(list(env.agents), env.n_phases, seed)
    agents = list(env.possible_agents)
    from tsc_goda.env.observations import get_observation

    view_fns = {v: get_observation(v) for v in views}

    def view_obs(v):
        return np.stack([view_fns[v].compute(env.states[a], env.map_of[a]) for a in agents])

    rows = {k: [] for k in ("obs", "act", "rew", "next")}
    view_rows = {v: [view_obs(v)] for v in views if record}  # per view: step t's next observation is entry t + 1
    returns = dict.fromkeys(agents, 0.0)
    queues = dict.fromkeys(agents, 0.0)
    series = {"time": [], "queue": [], "arrived": []}  # the network over simulated time, per decision step
    step = 0
    while env.agents:
        actions = ctrl.act(obs, infos)
        next_obs, rewards, _, _, infos = env.step(actions)
        for v in view_rows:  # env.states are the last step's measurements until the env is reset
            view_rows[v].append(view_obs(v))
        for a in agents:
            returns[a] += rewards[a]
            queues[a] += infos[a]["queue"]
        series["time"].append(float(env.begin + env.t))
        series["queue"].append(float(sum(infos[a]["queue"] for a in agents)))
        series["arrived"].append(int(env.arrived))
        if record:
            rows["obs"].append(np.stack([obs[a] for a in agents]))
            # the phase the env executed (a partial TLS holds its phase when an unavailable one is asked for)
            rows["act"].append([int(infos[a]["phase"]) for a in agents])
            rows["rew"].append([rewards[a] for a in agents])
            rows["next"].append(np.stack([next_obs[a] for a in agents]))
        obs = next_obs
        step += 1
        if on_step is not None:
            on_step(step, env.t)
    metrics = dict(env.last_episode_metrics)
    # the reward the learners maximise, beside the travel time (does the one follow the other?), and where the
    # queues are: per intersection, for maps
    metrics["reward"] = env.reward_name
    metrics["episode_return"] = float(np.mean([returns[a] for a in agents]))
    metrics["mean_queue"] = float(np.mean([queues[a] for a in agents]) / max(step, 1))
    delay = metrics.pop("per_intersection_delay", {})
    metrics["per_intersection"] = {a: {"return": returns[a], "mean_queue": queues[a] / max(step, 1),
                                       **({"delay": delay[a]["delay"], "vehicles": delay[a]["vehicles"]}
                                          if a in delay else {})} for a in agents}
    metrics["series"] = series  # time (s), total halting vehicles, vehicles arrived so far
    out = {"metrics": metrics, "transitions": None, "steps": step}
    if record:
        n_steps, n_agents = len(rows["act"]), len(agents)
        # [T, A, ...] -> flat rows ordered by intersection, then time
        obs_arr = np.stack(rows["obs"]).transpose(1, 0, 2).reshape(n_agents * n_steps, -1)
        next_arr = np.stack(rows["next"]).transpose(1, 0, 2).reshape(n_agents * n_steps, -1)
        timesteps = np.tile(np.arange(n_steps, dtype=np.int32), n_agents)
        out["transitions"] = {
            "observations": obs_arr.astype(np.float32),
            "actions": np.array(rows["act"], dtype=np.int64).T.reshape(-1),
            "rewards": np.array(rows["rew"], dtype=np.float32).T.reshape(-1),
            "next_observations": next_arr.astype(np.float32),
            "terminations": np.zeros(n_agents * n_steps, dtype=bool),
            "truncations": timesteps == n_steps - 1,
            "timesteps": timesteps,
            "intersection_ids": np.repeat(np.arange(n_agents, dtype=np.int16), n_steps),
        }
        for v, seq in view_rows.items():
            seq = np.stack(seq)
            for key, part in (("observations", seq[:-1]), ("next_observations", seq[1:])):
                arr = part.transpose(1, 0, 2).reshape(n_agents * n_steps, -1)
                out["transitions"][f"{key}@{v}"] = arr.astype(np.float32)
    return out


def _close_and_die(signum, frame) -> None:
    """A worker's SIGTERM (the stage's whole process group stopped by `kill`, `timeout`): close the simulation, so
    that its output folder goes, then die of the signal as before."""
    from tsc_goda.env.tsc_env import close_all

    close_all()
    signal.signal(signum, signal.SIG_DFL)
    os.kill(os.getpid(), signum)


def _worker_init(scratch: str) -> None:
    # Ctrl-C reaches the whole process group: the main process handles it and stops the workers with SIGTERM
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, _close_and_die)
    # temporary files (SUMO's output folders) in the pool's scratch folder, which the main process removes
    tempfile.tempdir = scratch
    os.environ["TMPDIR"] = scratch


SCRATCH_PREFIX = "tsc_goda_workers"


def spawn_pool(workers: int) -> ProcessPoolExecutor:
    """Spawned processes for episodes (libsumo: one simulation per process; spawned, so no SUMO state is
    inherited); each ignores Ctrl-C (the main process handles it) and closes its simulation on SIGTERM. The workers'
    temporary files go into a scratch folder of this process's (`pool.scratch`, named with its process id) that
    `close_pool` removes once the workers are gone, so that a worker killed outright (SIGKILL, out of memory) leaves
    nothing behind either; scratch folders of main processes killed outright are removed here, before."""
    scratch = cli.owned_folder(Path(tempfile.gettempdir()), SCRATCH_PREFIX)
    try:
        pool = ProcessPoolExecutor(max_workers=workers, mp_context=mp.get_context("spawn"),
                                   initializer=_worker_init, initargs=(str(scratch),))
    except BaseException:
        shutil.rmtree(scratch, ignore_errors=True)
        raise
    pool.scratch = scratch
    return pool


def stop_pool(pool: ProcessPoolExecutor) -> None:
    """Start no more of the pool's episodes and stop the running ones (SIGTERM: each closes its simulation), instead
    of waiting for them: what a stage does when it is interrupted or an episode failed. `close_pool` follows."""
    pool.shutdown(wait=False, cancel_futures=True)
    for proc in mp.active_children():  # the stages start no other multiprocessing children
        proc.terminate()


def close_pool(pool: ProcessPoolExecutor) -> None:
    """Wait for the pool's workers to end (after `stop_pool` too: its shutdown no longer waits), then remove their
    scratch folder with whatever a worker could not remove itself."""
    try:
        pool.shutdown(wait=True)
        for proc in mp.active_children():  # its shutdown after stop_pool's returns at once
            proc.join(timeout=60)
    finally:
        shutil.rmtree(pool.scratch, ignore_errors=True)


@contextmanager
def worker_pool(workers: int):
    """`spawn_pool` that is stopped (`stop_pool`) when the block is left by an exception, Ctrl-C or SIGTERM, and
    closed (`close_pool`) however it is left."""
    pool = spawn_pool(workers)
    try:
        yield pool
    except BaseException:
        stop_pool(pool)
        raise
    finally:
        close_pool(pool)


def run_episodes(env_kwargs: dict, controller: dict, seeds: list[int], workers: int = 1, record: bool = True,
                 on_done: Callable[[int, dict], None] | None = None,
                 on_step: Callable[[int, int], None] | None = None, views: tuple[str, ...] = (),
                 travel_time: bool = True) -> list[dict]:
    """Episodes for `seeds`, in order; `workers` > 1 runs them in spawned processes."""
    results: list[dict | None] = [None] * len(seeds)
    if workers <= 1 or len(seeds) == 1:
        for i, s in enumerate(seeds):
            results[i] = run_episode(env_kwargs, controller, s, record, on_step, views=views, travel_time=travel_time)
            if on_done:
                on_done(i, results[i])
        return results
    threads = max(1, (os.cpu_count() or 1) // workers)
    with worker_pool(workers) as pool:
        futures = {pool.submit(run_episode, env_kwargs, controller, s, record, None, threads, views, travel_time): i
                   for i, s in enumerate(seeds)}
        for fut in as_completed(futures):
            i = futures[fut]
            results[i] = fut.result()
            if on_done:
                on_done(i, results[i])
    return results
