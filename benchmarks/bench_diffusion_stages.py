"""Where a diffusion run's time goes, stage by stage, at augment's cpu profile (issue "Speed", item 2).

Training: one optimiser step of `TransitionDiffusion.train_step` split into its parts, each timed over the same steps —
drawing the batch and its goal, the EDM loss's forward pass, backward, gradient clipping, Adam + the cosine schedule,
the EMA update — and the whole step timed alone beside them; then the Adam and EMA variants torch offers (the
per-parameter loop of `augment --adam loop`, `foreach`, `fused`, the trainer's; the EMA as a Python loop of `lerp_` or
one `torch._foreach_lerp_`, the trainer's). Sampling: drawing the per-sample noise, and the Heun sampler at 16 / 32 / 64
/ 128 steps (2 N - 1 denoiser evaluations each) for the same samples. GODA's AGC denoiser and SynthER's residual MLP at
the cpu profile's width 256 and 4 blocks, batch 256, on an amp transition of jinan_1 (73 numbers). Usage: `python
benchmarks/bench_diffusion_stages.py [--threads 1] [--steps 200] [--samples 4096] [--batch-sizes 128,256,512]`.

Prints a table per denoiser and `<denoiser>_<stage>_ms=` lines; shares are of the parts' sum.
"""

from __future__ import annotations

import argparse
import time

ADAM_LOOP, ADAM_FUSED = "Adam, per-parameter loop (--adam loop)", "Adam, fused (the trainer's)"
EMA_LOOP, EMA_FOREACH = "EMA, loop of lerp_", "EMA, one _foreach_lerp_ (the trainer's)"


def build(kind: str, width: int, blocks: int):
    import numpy as np

    from tsc_goda.diffusion.denoiser import DenoiserConfig
    from tsc_goda.diffusion.edm import EDMConfig
    from tsc_goda.diffusion.model import ModelConfig, TransitionDiffusion
    from tsc_goda.diffusion.transitions import TransitionCodec

    obs_dim, n_actions = 32, 8
    codec = TransitionCodec(obs_dim, n_actions, np.zeros(2 * obs_dim + n_actions + 1), np.ones(2 * obs_dim + 9))
    cfg = DenoiserConfig(data_dim=codec.dim, width=width, n_blocks=blocks, emb_dim=128,
                         conditioning="agc" if kind == "goda" else "none",
                         architecture="agc" if kind == "goda" else "residual_mlp")
    return TransitionDiffusion(ModelConfig(kind, cfg, EDMConfig(num_steps=32)), codec, "cpu")


def whole_step_ms(model, x, goal, opt, sched, tcfg, gen, steps: int) -> float:
    """Milliseconds of one `train_step` call, over `steps` steps after 10 warm-up ones."""
    for i in range(steps + 10):
        if i == 10:
            t0 = time.perf_counter()
        model.train_step(x, goal, opt, sched, tcfg, gen)
    return 1e3 * (time.perf_counter() - t0) / steps


def train_parts(kind: str, width: int, blocks: int, steps: int) -> dict:
    import numpy as np
    import torch

    from tsc_goda.diffusion.edm import training_loss
    from tsc_goda.diffusion.model import TrainConfig

    model = build(kind, width, blocks)
    tcfg = TrainConfig(steps=10 * steps, batch_size=256)
    opt, sched = model.optimiser(tcfg)
    gen = torch.Generator().manual_seed(0)
    n = 26_000  # a 24 K-sample log's rows
    x_all = torch.randn(n, model.codec.dim)
    rtg_all = np.random.default_rng(0).normal(size=n).astype(np.float32)
    t_all = np.random.default_rng(1).integers(0, 240, n)
    parts = dict.fromkeys(("batch and goal", "loss forward", "backward", "gradient clipping", "Adam + schedule",
                           "EMA"), 0.0)
    params = list(model.net.parameters())
    ema = list(model.ema.parameters())

    def tick(name: str, t0: float) -> float:
        t1 = time.perf_counter()
        parts[name] += t1 - t0
        return t1

    for i in range(steps + 10):
        if i == 10:
            parts = dict.fromkeys(parts, 0.0)
        t = time.perf_counter()
        idx = torch.randint(0, n, (256,), generator=gen)
        rows = idx.numpy()
        goal = model.goal(rtg_all[rows], t_all[rows], None)
        x = x_all[idx]
        t = tick("batch and goal", t)
        loss = training_loss(model.net, x, goal, model.cfg.edm, generator=gen)
        torch.isfinite(loss).item()
        t = tick("loss forward", t)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        t = tick("backward", t)
        torch.nn.utils.clip_grad_norm_(params, 1.0)
        t = tick("gradient clipping", t)
        opt.step()
        sched.step()
        t = tick("Adam + schedule", t)
        with torch.no_grad():
            torch._foreach_lerp_(ema, params, 1 - tcfg.ema_decay)
        tick("EMA", t)
    parts = {k: 1e3 * v / steps for k, v in parts.items()}

    # the whole step as the trainer runs it (one call), for a check that the parts add up
    idx = torch.randint(0, n, (256,), generator=gen)
    goal, x = model.goal(rtg_all[idx.numpy()], t_all[idx.numpy()], None), x_all[idx]
    whole = whole_step_ms(model, x, goal, opt, sched, tcfg, gen, steps)

    # Adam and EMA variants on the same gradients
    loss = training_loss(model.net, x, goal, model.cfg.edm, generator=gen)
    loss.backward()
    variants = {}
    for name, kw in ((ADAM_LOOP, {"foreach": False}), ("Adam, foreach", {"foreach": True}),
                     (ADAM_FUSED, {"fused": True})):
        o = torch.optim.Adam(params, lr=3e-4, **kw)
        for i in range(steps + 10):
            if i == 10:
                t0 = time.perf_counter()
            o.step()
        variants[name] = 1e3 * (time.perf_counter() - t0) / steps
    with torch.no_grad():
        for i in range(steps + 10):
            if i == 10:
                t0 = time.perf_counter()
            for pe, p in zip(ema, params, strict=True):
                pe.lerp_(p, 1e-3)
        variants[EMA_LOOP] = 1e3 * (time.perf_counter() - t0) / steps
        for i in range(steps + 10):
            if i == 10:
                t0 = time.perf_counter()
            torch._foreach_lerp_(ema, params, 1e-3)
        variants[EMA_FOREACH] = 1e3 * (time.perf_counter() - t0) / steps
    return {"parts_ms": parts, "whole_step_ms": whole, "variants_ms": variants,
            "params": sum(p.numel() for p in params)}


def step_at_batch(kind: str, width: int, blocks: int, steps: int, batch: int) -> float:
    """Milliseconds of one whole `train_step` at this batch size (the same network and data as above)."""
    import numpy as np
    import torch

    from tsc_goda.diffusion.model import TrainConfig

    model = build(kind, width, blocks)
    tcfg = TrainConfig(steps=10 * steps, batch_size=batch)
    opt, sched = model.optimiser(tcfg)
    gen = torch.Generator().manual_seed(0)
    x = torch.randn(batch, model.codec.dim, generator=gen)
    goal = model.goal(np.random.default_rng(0).normal(size=batch).astype(np.float32),
                      np.random.default_rng(1).integers(0, 240, batch), None)
    return whole_step_ms(model, x, goal, opt, sched, tcfg, gen, steps)


def sample_parts(kind: str, width: int, blocks: int, samples: int, heun: tuple[int, ...]) -> dict:
    import numpy as np

    from tsc_goda.diffusion.edm import per_sample_noise

    model = build(kind, width, blocks)
    rtg = np.random.default_rng(2).normal(size=samples).astype(np.float32)
    ts = np.random.default_rng(3).integers(0, 240, samples)
    t0 = time.perf_counter()
    per_sample_noise(0, range(samples), (model.codec.dim,), 32)
    noise_s = time.perf_counter() - t0
    out = {"noise_32_steps_s_per_1k": 1e3 * noise_s / samples, "heun_s_per_1k": {}}
    model.sample(min(samples, 512), rtg, ts, seed=0, num_steps=4, quiet=True)  # warm-up
    for n in heun:
        t0 = time.perf_counter()
        model.sample(samples, rtg, ts, seed=0, num_steps=n, batch_size=4096, quiet=True)
        out["heun_s_per_1k"][n] = 1e3 * (time.perf_counter() - t0) / samples
    return out


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--width", type=int, default=256)
    p.add_argument("--blocks", type=int, default=4)
    p.add_argument("--steps", type=int, default=200, help="timed training steps per measurement")
    p.add_argument("--samples", type=int, default=4096, help="samples per sampler measurement")
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--batch-sizes", default="", help="also time GODA's whole step at these batch sizes, e.g. "
                   "128,256,512 (a row's cost at each: is a larger batch cheaper per transition seen?)")
    a = p.parse_args()
    import torch

    torch.set_num_threads(a.threads)
    heun = (16, 32, 64, 128)
    print(f"cpu, {a.threads} thread(s), width {a.width}, {a.blocks} blocks, batch 256, {a.steps} steps, "
          f"{a.samples} samples")
    for kind in ("goda", "synther"):
        tr = train_parts(kind, a.width, a.blocks, a.steps)
        sa = sample_parts(kind, a.width, a.blocks, a.samples, heun)
        total = sum(tr["parts_ms"].values())
        print(f"\n{kind} ({tr['params'] / 1e6:.2f} M parameters): a training step {tr['whole_step_ms']:.2f} ms "
              f"(its parts timed one by one: {total:.2f} ms)")
        print("| part of a training step | ms | share |\n|---|---|---|")
        for k, v in tr["parts_ms"].items():
            print(f"| {k} | {v:.2f} | {v / total:.0%} |")
        print("| variant | ms a step |\n|---|---|")
        for k, v in tr["variants_ms"].items():
            print(f"| {k} | {v:.3f} |")
        v = tr["variants_ms"]
        print(f"{kind}_train_step_ms={tr['whole_step_ms']:.3f}")
        for k, ms in tr["parts_ms"].items():
            print(f"{kind}_{k.split()[0].lower()}_ms={ms:.3f}")
        print(f"{kind}_adam_fused_vs_loop={v[ADAM_FUSED] / v[ADAM_LOOP]:.3f}")
        print(f"{kind}_ema_foreach_vs_loop={v[EMA_FOREACH] / v[EMA_LOOP]:.3f}")
        print(f"per 1 000 samples: noise {sa['noise_32_steps_s_per_1k']:.3f} s (32 steps); Heun " +
              ", ".join(f"{n} steps {s:.2f} s" for n, s in sa["heun_s_per_1k"].items()))
        for n, s in sa["heun_s_per_1k"].items():
            print(f"{kind}_heun{n}_s_per_1k={s:.3f}")
    for batch in [int(b) for b in a.batch_sizes.split(",") if b.strip()]:
        ms = step_at_batch("goda", a.width, a.blocks, a.steps, batch)
        print(f"goda_batch{batch}_step_ms={ms:.3f}")
        print(f"goda_batch{batch}_us_per_row={1e3 * ms / batch:.2f}")


if __name__ == "__main__":
    main()
