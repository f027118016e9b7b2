"""Cost of GODA's adaptive gated conditioning (AGC) denoiser vs SynthER's plain residual MLP, side by side.

Training steps/s at batch 256 (same width and depth) of the real trainer's step (`TransitionDiffusion.train_step`:
EDM loss, NaN check, gradient clipping, Adam, cosine schedule, EMA), sampling throughput of `TransitionDiffusion.
sample` at augment's batch size (4096) with per-sample noise and 128 Heun steps, peak memory. Each
measurement runs in its own process so that peak memory is its own. Usage:
`python benchmarks/bench_diffusion.py [--device cpu|cuda] [--width 512] [--blocks 4] [--threads N]
[--agc-emb-dim 32] [--bf16]`.
Ends with `agc_vs_plain_train_step=<ratio>`, `agc_train_steps_per_s=<x>`, `agc_samples_per_s=<x>`; with
`--agc-emb-dim E` also AGC with a conditioning embedding of E instead of 128 (the plain network keeps 128), timed in
the same alternation: `agc_emb<E>_vs_plain_train_step=`, `agc_emb<E>_vs_plain_linear_macs=`; with `--bf16` also
AGC trained under bf16 autocast (`augment --precision bf16`): `agc_bf16_vs_fp32_train_step=` (below 1: faster).
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def measure(kind: str, device: str, width: int, blocks: int, steps: int, samples: int, heun: int,
            threads: int | None, emb_dim: int = 128, precision: str = "fp32") -> dict:
    import torch

    if threads:
        torch.set_num_threads(threads)
    import numpy as np

    from tsc_goda.diffusion.denoiser import DenoiserConfig, count_parameters
    from tsc_goda.diffusion.edm import EDMConfig
    from tsc_goda.diffusion.model import ModelConfig, TrainConfig, TransitionDiffusion
    from tsc_goda.diffusion.transitions import TransitionCodec

    obs_dim, n_actions = 32, 8  # an amp transition on the 8-phase set: 2 x 32 + 8 + 1 = 73
    codec = TransitionCodec(obs_dim, n_actions, np.zeros(2 * obs_dim + n_actions + 1), np.ones(2 * obs_dim + 9))
    dim = codec.dim
    method = "goda" if kind == "agc" else "synther"
    cfg = DenoiserConfig(data_dim=dim, width=width, n_blocks=blocks, emb_dim=emb_dim if kind == "agc" else 128,
                         conditioning="agc" if kind == "agc" else "none",
                         architecture="agc" if kind == "agc" else "residual_mlp")
    model = TransitionDiffusion(ModelConfig(method, cfg, EDMConfig(num_steps=heun)), codec, device)
    net = model.net
    tcfg = TrainConfig(steps=steps + 10, batch_size=256, precision=precision)
    opt, sched = model.optimiser(tcfg)
    gen = torch.Generator().manual_seed(0)
    x = torch.randn(256, dim, device=device)
    goal = model.goal(np.random.default_rng(0).normal(size=256), np.random.default_rng(1).integers(0, 240, 256)) \
        if kind == "agc" else None

    # multiply-accumulates of the denoiser's Linear layers per sample of one forward pass (the FLOP floor of a step)
    macs = [0]
    hooks = [m.register_forward_hook(lambda mod, inp, out: macs.__setitem__(
        0, macs[0] + inp[0].numel() // mod.in_features * mod.in_features * mod.out_features))
        for m in net.modules() if isinstance(m, torch.nn.Linear)]
    with torch.no_grad():
        net(x, torch.zeros(256, device=device), goal)
    for h in hooks:
        h.remove()
    macs_per_sample = macs[0] / 256

    def sync():
        if device == "cuda":
            torch.cuda.synchronize()

    for i in range(steps + 10):
        if i == 10:
            sync()
            t0 = time.perf_counter()
        model.train_step(x, goal, opt, sched, tcfg, gen)
    sync()
    train_sps = steps / (time.perf_counter() - t0)
    rtg = np.random.default_rng(2).normal(size=samples).astype(np.float32)
    ts = np.random.default_rng(3).integers(0, 240, samples)
    sync()
    t0 = time.perf_counter()
    model.sample(samples, rtg, ts, seed=0, num_steps=heun, batch_size=4096, quiet=True)
    sync()
    sample_sps = samples / (time.perf_counter() - t0)
    peak = torch.cuda.max_memory_allocated() / 2**20 if device == "cuda" else \
        resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    return {"params": count_parameters(net), "linear_macs_per_sample": macs_per_sample,
            "train_steps_per_s": train_sps, "samples_per_s": sample_sps,
            "peak_memory_mib": peak}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--device", default="cpu", choices=("cpu", "cuda"))
    p.add_argument("--width", type=int, default=512)
    p.add_argument("--blocks", type=int, default=4)
    p.add_argument("--steps", type=int, default=None, help="timed training steps (default 100 cpu, 1000 cuda)")
    p.add_argument("--samples", type=int, default=None, help="samples for the sampler (default 1024 cpu, 20000 cuda)")
    p.add_argument("--heun-steps", type=int, default=128)
    p.add_argument("--threads", type=int, default=None)
    p.add_argument("--repeats", type=int, default=3, help="alternating runs of each; the best is kept")
    p.add_argument("--agc-emb-dim", type=int, default=None, help="also time AGC with this embedding size")
    p.add_argument("--bf16", action="store_true", help="also time AGC trained under bf16 autocast")
    p.add_argument("--emb-dim", type=int, default=128, help=argparse.SUPPRESS)  # of one --part
    p.add_argument("--precision", default="fp32", help=argparse.SUPPRESS)  # of one --part
    p.add_argument("--part", default=None, help=argparse.SUPPRESS)
    a = p.parse_args()
    steps = a.steps or (100 if a.device == "cpu" else 1000)
    samples = a.samples or (1024 if a.device == "cpu" else 20_000)
    if a.part:
        print(json.dumps(measure(a.part, a.device, a.width, a.blocks, steps, samples, a.heun_steps, a.threads,
                                 a.emb_dim, a.precision)))
        return
    if a.agc_emb_dim is not None:
        from tsc_goda.diffusion.denoiser import check_emb_dim
        try:
            check_emb_dim(a.agc_emb_dim)
        except ValueError as exc:
            p.error(f"--agc-emb-dim: {exc}")
    variants = {"plain": ("plain", 128, "fp32"), "agc": ("agc", 128, "fp32")}
    if a.agc_emb_dim is not None:
        variants[f"agc_emb{a.agc_emb_dim}"] = ("agc", a.agc_emb_dim, "fp32")
    if a.bf16:
        variants["agc_bf16"] = ("agc", 128, "bf16")
    res: dict[str, dict] = {}
    for _ in range(a.repeats):  # alternate them, keep each one's best run
        for name, (kind, emb, precision) in variants.items():
            cmd = [sys.executable, __file__, "--part", kind, "--device", a.device, "--width", str(a.width),
                   "--blocks", str(a.blocks), "--steps", str(steps), "--samples", str(samples), "--heun-steps",
                   str(a.heun_steps), "--emb-dim", str(emb), "--precision", precision]
            if a.threads:
                cmd += ["--threads", str(a.threads)]
            out = subprocess.run(cmd, capture_output=True, text=True, check=True, cwd=ROOT)
            r = json.loads(out.stdout.strip().splitlines()[-1])
            best = res.setdefault(name, r)
            for key in ("train_steps_per_s", "samples_per_s"):
                best[key] = max(best[key], r[key])
    agc, plain = res["agc"], res["plain"]
    print(f"device {a.device}, width {a.width}, {a.blocks} blocks, batch 256, {a.heun_steps} Heun steps, "
          f"best of {a.repeats}")
    for kind, r in res.items():
        print(f"{kind:>5}: {r['params'] / 1e6:.2f} M params, {r['train_steps_per_s']:.1f} train steps/s, "
              f"{r['samples_per_s']:.0f} samples/s, peak memory {r['peak_memory_mib']:.0f} MiB")
    print(f"agc_vs_plain_train_step={plain['train_steps_per_s'] / agc['train_steps_per_s']:.3f}")
    # the floor of that ratio: AGC's per-block condition projections (gamma, beta, nu; omega per skip) are
    # per-sample matmuls, so fusing them saves launches, not multiply-accumulates
    print(f"agc_vs_plain_linear_macs={agc['linear_macs_per_sample'] / plain['linear_macs_per_sample']:.3f} "
          f"({agc['linear_macs_per_sample'] / 1e3:.0f} K vs {plain['linear_macs_per_sample'] / 1e3:.0f} K per sample)")
    print(f"agc_vs_plain_sample={plain['samples_per_s'] / agc['samples_per_s']:.3f}")
    print(f"agc_train_steps_per_s={agc['train_steps_per_s']:.1f}")
    print(f"agc_samples_per_s={agc['samples_per_s']:.1f}")
    print(f"agc_peak_memory_mib={agc['peak_memory_mib']:.0f}")
    if a.agc_emb_dim is not None:
        name = f"agc_emb{a.agc_emb_dim}"
        r = res[name]
        print(f"{name}_vs_plain_train_step={plain['train_steps_per_s'] / r['train_steps_per_s']:.3f}")
        print(f"{name}_vs_plain_linear_macs={r['linear_macs_per_sample'] / plain['linear_macs_per_sample']:.3f} "
              f"({r['linear_macs_per_sample'] / 1e3:.0f} K per sample)")
        print(f"{name}_vs_plain_sample={plain['samples_per_s'] / r['samples_per_s']:.3f}")
    if a.bf16:
        print(f"agc_bf16_vs_fp32_train_step={agc['train_steps_per_s'] / res['agc_bf16']['train_steps_per_s']:.3f}")


if __name__ == "__main__":
    main()
