"""Where a grid's training time goes (issue "Throughput"): one update step of each offline learner, side by side.

The evidence grid's cell is dominated by DataLight: ~535 s a training against CQL's ~45 s (results/tsc_cpu
provenance, stage seconds). This times `update()` of BCQ, CQL and DataLight at the grid's batch (256) and budget
settings on one thread (the grid's thread budget per task), in this one process on the same minibatch shapes — a
log of DataLight's 152-feature view for DataLight, of the 32-feature amp view for the others (the cost does not
depend on the values) — and then DataLight twice more:

- with PyTorch's scaled-dot-product attention forced to its plain "math" kernel instead of the CPU default (flash),
- under the profiler, to give the share of its step spent in attention (the SDPA kernels, softmax and batched
  matmuls of the three self-attentions over sequences of 4, 2 and 8 tokens);
- with its self-attentions run by `nn.MultiheadAttention`'s own forward (as before issue "Throughput"'s DataLight
  change) beside DataLight's `SelfAttention` (the same ops with the packed q, k, v split by unbind), alternating,
  the best of --repeats each, from the same initialisation on the same batches: both end with the same weights;
- compiled (`DataLight.compile`, what `train --compile auto` does from 2 000 steps: torch.compile with the
  attention as broadcasts and sums), timed after its warm-up steps, which hold the compilation.

Prints `datalight_vs_cql_step=`, `datalight_vs_bcq_step=`, `datalight_attention_share=`,
`datalight_math_vs_flash_step=` (< 1: the math kernel is faster), `datalight_stock_vs_ours_step=` (> 1: DataLight's
own split is faster) with `datalight_stock_equals_ours=` (every weight equal to the bit after the steps), and the
per-step milliseconds, and `datalight_new_vs_stock_step=` (compiled against stock; issue "Speed" asks <= 0.5) with
`datalight_compiled_vs_ours_step=`.
Usage: `python benchmarks/bench_learners.py [--steps 40] [--threads 1] [--device cpu|cuda]`.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import torch

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tsc_goda.algos import ALGOS  # noqa: E402
from tsc_goda.algos.common import LearnerConfig, ReplayData, to_device  # noqa: E402
from tsc_goda.algos.datalight import SelfAttention, datalight_structure  # noqa: E402
from tsc_goda.env.network import MOVEMENTS, PHASE_SETS  # noqa: E402
from tsc_goda.train import ALGO_DEFAULTS  # noqa: E402

PHASES = list(PHASE_SETS[8])
"""the eight-phase set of the generated and imported scenarios (jinan_1's datalight view)"""
ATTENTION_OPS = ("scaled_dot_product", "softmax", "bmm", "baddbmm")
"""profiler op names (substrings) that belong to the self-attentions"""


def datalight_features() -> list[str]:
    return [f"phase_{p}" for p in PHASES] + [f"{k}_{m}_seg{s}" for m in MOVEMENTS for s in range(4)
                                             for k in ("count", "saturation", "unsaturation")]


def fake_log(obs_dim: int, n: int = 25920, seed: int = 0) -> dict:
    g = torch.Generator().manual_seed(seed)
    return {"observations": torch.poisson(torch.full((n, obs_dim), 3.0), generator=g).numpy(),
            "actions": torch.randint(0, len(PHASES), (n,), generator=g).numpy(),
            "rewards": (-torch.rand(n, generator=g) * 10).numpy(),
            "next_observations": torch.poisson(torch.full((n, obs_dim), 3.0), generator=g).numpy(),
            "terminations": torch.zeros(n, dtype=torch.bool).numpy()}


def learner(algo: str, replay: ReplayData, structure=None):
    d = ALGO_DEFAULTS[algo]
    cfg = LearnerConfig(gamma=d["gamma"], alpha=d["alpha"], reward_scale=d["reward_scale"])
    torch.manual_seed(0)
    lrn = ALGOS[algo](replay.obs.shape[1], len(PHASES), cfg, replay.obs_mean, replay.obs_std, structure)
    to_device(lrn, replay.device)  # as train does
    return lrn


def _sync(replay: ReplayData) -> None:
    if replay.device.type == "cuda":
        torch.cuda.synchronize()


def step_ms(lrn, replay: ReplayData, batch: int, steps: int, warmup: int = 5) -> float:
    gen = torch.Generator().manual_seed(0)
    batches = [replay.sample(batch, gen) for _ in range(warmup + steps)]
    for b in batches[:warmup]:
        lrn.update(b)
    _sync(replay)
    t = time.perf_counter()
    for b in batches[warmup:]:
        lrn.update(b)
    _sync(replay)
    return (time.perf_counter() - t) / steps * 1e3


def stock_attention(lrn):
    """lrn with every DataLight SelfAttention run by nn.MultiheadAttention's own forward."""
    for net in (lrn.q, lrn.q_target):
        for m in net.modules():
            if isinstance(m, SelfAttention):
                m.self_attend = lambda x, m=m: torch.nn.MultiheadAttention.forward(m, x, x, x, need_weights=False)[0]
    return lrn


def attention_share(lrn, replay: ReplayData, batch: int, steps: int) -> float:
    from torch.profiler import ProfilerActivity, profile

    gen = torch.Generator().manual_seed(1)
    batches = [replay.sample(batch, gen) for _ in range(steps)]
    with profile(activities=[ProfilerActivity.CPU]) as prof:
        for b in batches:
            lrn.update(b)
    events = prof.key_averages()
    total = sum(e.self_cpu_time_total for e in events)
    attn = sum(e.self_cpu_time_total for e in events if any(k in e.key for k in ATTENTION_OPS))
    return attn / total if total else float("nan")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--steps", type=int, default=40)
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--batch", type=int, default=256)
    p.add_argument("--repeats", type=int, default=2, help="alternating runs of stock and DataLight's attention")
    p.add_argument("--device", default="cpu", choices=("auto", "cpu", "cuda"))
    args = p.parse_args(argv)
    torch.set_num_threads(args.threads)
    from torch.nn.attention import SDPBackend, sdpa_kernel

    from tsc_goda.cli import resolve_device

    device = resolve_device(args.device)
    amp = ReplayData([fake_log(32)], device=device)
    names = datalight_features()
    dl_replay = ReplayData([fake_log(len(names))], device=device)
    structure = datalight_structure(names, PHASES)
    ms = {}
    for algo in ("bcq", "cql"):
        ms[algo] = step_ms(learner(algo, amp), amp, args.batch, args.steps)
    ms["datalight"] = step_ms(learner("datalight", dl_replay, structure), dl_replay, args.batch, args.steps)
    with sdpa_kernel(SDPBackend.MATH):
        ms["datalight_math"] = step_ms(learner("datalight", dl_replay, structure), dl_replay, args.batch,
                                       args.steps)
    pair = {"ours": [], "stock": []}
    for _ in range(args.repeats):  # alternate them; each run from the same initialisation on the same batches
        for name in pair:
            lrn = learner("datalight", dl_replay, structure)
            pair[name].append((step_ms(lrn if name == "ours" else stock_attention(lrn), dl_replay, args.batch,
                                       args.steps), lrn.q.state_dict()))
    compiled = learner("datalight", dl_replay, structure)
    compiled.compile()
    ms["datalight_compiled"] = step_ms(compiled, dl_replay, args.batch, args.steps)
    ms["datalight_stock"] = min(t for t, _ in pair["stock"])
    ms["datalight_ours"] = min(t for t, _ in pair["ours"])
    ours, stock = pair["ours"][-1][1], pair["stock"][-1][1]
    same = list(ours) == list(stock) and all(torch.equal(ours[k], stock[k]) for k in ours)
    share = attention_share(learner("datalight", dl_replay, structure), dl_replay, args.batch,
                            max(5, args.steps // 4))
    for k, v in ms.items():
        print(f"{k}_step_ms={v:.2f}")
    print(f"datalight_vs_cql_step={ms['datalight'] / ms['cql']:.2f}")
    print(f"datalight_vs_bcq_step={ms['datalight'] / ms['bcq']:.2f}")
    print(f"datalight_attention_share={share:.3f}")
    print(f"datalight_math_vs_flash_step={ms['datalight_math'] / ms['datalight']:.3f}")
    print(f"datalight_stock_vs_ours_step={ms['datalight_stock'] / ms['datalight_ours']:.3f}")
    print(f"datalight_stock_equals_ours={same}")
    print(f"datalight_compiled_vs_ours_step={ms['datalight_compiled'] / ms['datalight_ours']:.3f}")
    print(f"datalight_new_vs_stock_step={ms['datalight_compiled'] / ms['datalight_stock']:.3f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
