"""Training and sampling a (goal-conditioned) EDM over transition vectors; model files hold tensors + plain config.

`model.pt` / `checkpoint.pt` are loaded with `torch.load(..., weights_only=True)`: a file received from someone
else cannot run code.
"""

from __future__ import annotations

import copy
import math
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import torch

from tsc_goda.data import atomic_torch_save
from tsc_goda.diffusion.denoiser import DenoiserConfig, build_denoiser
from tsc_goda.diffusion.edm import EDMConfig, heun_sampler, per_sample_noise, training_loss
from tsc_goda.diffusion.transitions import TransitionCodec
from tsc_goda.errors import UsageError


@dataclass
class TrainConfig:
    steps: int = 100_000
    """gradient steps"""
    batch_size: int = 256
    lr: float = 3e-4
    """Adam learning rate, cosine-annealed to 0"""
    weight_decay: float = 0.0
    ema_decay: float = 0.999
    """EMA of the weights used for sampling"""
    checkpoint_every: int = 5_000
    """steps between atomic checkpoints (for --resume)"""
    log_every: int = 100
    fused_adam: bool = True
    """Adam's one fused kernel over all parameters (0.36 of the per-parameter loop's time on a CPU; the same update
    up to float rounding, benchmarks/bench_diffusion_stages.py); False: the loop"""
    precision: str = "fp32"
    """bf16: the loss's forward and backward under bfloat16 autocast (matrix products in bf16; the weights, Adam's
    state, the EDM preconditioning, the loss and the EMA stay float32, so no loss scaling is needed); sampling is
    always float32. Meant for a GPU with bf16 tensor cores; on a CPU without bf16 units it is slower."""
    inject_nan_at_step: int | None = None
    """testing aid: make the loss NaN at this step to exercise the divergence path"""


@dataclass
class ModelConfig:
    method: str
    """goda (goal-conditioned) or synther (unconditional)"""
    denoiser: DenoiserConfig
    edm: EDMConfig = field(default_factory=EDMConfig)
    rtg_mean: float = 0.0
    rtg_std: float = 1.0
    max_timestep: int = 240
    goal_ranking: str = "global"
    """global / within: the goal is the RTG; relative: the relative RTG plus its baseline b(i, t)"""
    baseline_mean: float = 0.0
    baseline_std: float = 1.0

    def to_dict(self) -> dict:
        return {"method": self.method, "denoiser": asdict(self.denoiser), "edm": asdict(self.edm),
                "rtg_mean": self.rtg_mean, "rtg_std": self.rtg_std, "max_timestep": self.max_timestep,
                "goal_ranking": self.goal_ranking, "baseline_mean": self.baseline_mean,
                "baseline_std": self.baseline_std}

    @classmethod
    def from_dict(cls, d: dict) -> ModelConfig:
        return cls(d["method"], DenoiserConfig(**d["denoiser"]), EDMConfig(**d["edm"]), d["rtg_mean"], d["rtg_std"],
                   d["max_timestep"], d.get("goal_ranking", "global"), d.get("baseline_mean", 0.0),
                   d.get("baseline_std", 1.0))


class TransitionDiffusion:
    """Denoiser + its EMA + codec, with training, sampling, save and load."""

    codec_class = TransitionCodec
    """what `load` rebuilds the codec as (a subclass generating other vectors names its own)"""

    def __init__(self, cfg: ModelConfig, codec: TransitionCodec, device: str = "cpu", seed: int = 0):
        self.cfg, self.codec, self.device = cfg, codec, torch.device(device)
        torch.manual_seed(seed)
        self.net = build_denoiser(cfg.denoiser).to(self.device)
        self.ema = copy.deepcopy(self.net).requires_grad_(False)
        self.step = 0

    @property
    def conditional(self) -> bool:
        return self.cfg.method == "goda" and self.cfg.denoiser.conditioning != "none"

    def goal(self, rtg: np.ndarray | torch.Tensor, timesteps, baseline=None) -> dict | None:
        """The model's goal input: normalised RTG (or relative RTG and its normalised baseline) and timestep."""
        if not self.conditional:
            return None
        rtg = (torch.as_tensor(np.asarray(rtg, np.float32), device=self.device) - self.cfg.rtg_mean) / self.cfg.rtg_std
        t = torch.as_tensor(np.asarray(timesteps, np.int64), device=self.device)
        if self.cfg.denoiser.goal_inputs == 2:
            if baseline is None:
                raise ValueError("this model is conditioned on (relative RTG, baseline): pass the baseline")
            b = torch.as_tensor(np.asarray(baseline, np.float32), device=self.device)
            rtg = torch.stack([rtg, (b - self.cfg.baseline_mean) / self.cfg.baseline_std], dim=-1)
        return {"rtg": rtg, "timestep": t}

    def goal_inputs(self, data: dict) -> tuple:
        """The per-row arrays `goal` takes (indexed by the batch's rows): RTG, timestep, baseline (or None)."""
        return data["returns_to_go"], data["timesteps"], data.get("goal_baseline")

    # --- training ------------------------------------------------------------------------------------------------
    def train(self, data: dict, tcfg: TrainConfig, out_dir: Path, seed: int, resume: bool = False,
              quiet: bool = False) -> dict:
        from tsc_goda.cli import progress

        x_all = torch.from_numpy(self.codec.encode(data)).to(self.device)
        inputs = self.goal_inputs(data)
        opt, sched = self.optimiser(tcfg)
        gen = torch.Generator().manual_seed(seed)
        ckpt = out_dir / "checkpoint.pt"
        if resume:
            if not ckpt.exists():
                raise UsageError(f"--resume: no checkpoint at {ckpt}")
            state = torch.load(ckpt, map_location=self.device, weights_only=True)
            self.net.load_state_dict(state["net"])
            self.ema.load_state_dict(state["ema"])
            opt.load_state_dict(state["optimizer"])
            for g in opt.param_groups:  # the kernel asked for now, not the one the checkpoint was written with
                g["fused"], g["foreach"] = (True, None) if tcfg.fused_adam else (None, False)
            sched.load_state_dict(state["scheduler"])
            gen.set_state(state["generator"])
            self.step = int(state["step"])
        history, t0 = [], time.perf_counter()
        bar = progress(tcfg.steps, f"train {self.cfg.method}", quiet, unit="step")
        bar.update(self.step)
        losses = []
        self.net.train()
        while self.step < tcfg.steps:
            idx = torch.randint(0, len(x_all), (tcfg.batch_size,), generator=gen)
            rows = idx.numpy()
            goal = self.goal(*(None if a is None else a[rows] for a in inputs))
            try:
                loss = self.train_step(x_all[idx.to(self.device)], goal, opt, sched, tcfg, gen)
            except FloatingPointError:
                bar.close()
                last = torch.load(ckpt, weights_only=True)["step"] if ckpt.exists() else None
                where = f"the last good checkpoint (step {last}) is kept in {ckpt}" if last is not None else \
                    "no checkpoint had been written yet"
                raise UsageError(f"training diverged: loss is NaN at step {self.step}; {where}. "
                                 "Lower --lr and run again (or --resume)") from None
            losses.append(loss.item())
            if self.step % tcfg.log_every == 0 or self.step == tcfg.steps:
                mean_loss = float(np.mean(losses))
                history.append({"step": self.step, "loss": mean_loss, "lr": sched.get_last_lr()[0]})
                bar.set_postfix(loss=f"{mean_loss:.4f}")
                losses = []
            bar.update(1)
            if self.step % tcfg.checkpoint_every == 0 or self.step == tcfg.steps:
                atomic_torch_save(ckpt, {"net": self.net.state_dict(), "ema": self.ema.state_dict(),
                                  "optimizer": opt.state_dict(), "scheduler": sched.state_dict(),
                                  "generator": gen.get_state(), "step": self.step})
        bar.close()
        self.net.eval()
        return {"history": history, "train_seconds": time.perf_counter() - t0, "steps": self.step}

    def train_step(self, x: torch.Tensor, goal, opt, sched, tcfg: TrainConfig, gen=None) -> torch.Tensor:
        """One optimiser step exactly as training runs it: EDM loss, NaN check (FloatingPointError), backward,
        gradient clipping at 1, Adam, cosine schedule, EMA update. Also what the benchmark times."""
        with torch.autocast(self.device.type, dtype=torch.bfloat16, enabled=tcfg.precision == "bf16"):
            loss = training_loss(self.net, x, goal, self.cfg.edm,
                                 generator=gen if self.device.type == "cpu" else None).float()
        if tcfg.inject_nan_at_step is not None and self.step == tcfg.inject_nan_at_step:
            loss = loss * float("nan")
        if not torch.isfinite(loss):
            raise FloatingPointError("loss is not finite")
        opt.zero_grad(set_to_none=True)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(self.net.parameters(), 1.0)
        opt.step()
        sched.step()
        self.step += 1
        with torch.no_grad():  # one call over every parameter (a Python loop of lerp_ cost 1.4-1.8x)
            torch._foreach_lerp_(list(self.ema.parameters()), list(self.net.parameters()), 1 - tcfg.ema_decay)
        return loss

    def optimiser(self, tcfg: TrainConfig):
        opt = torch.optim.Adam(self.net.parameters(), lr=tcfg.lr, weight_decay=tcfg.weight_decay,
                               **({"fused": True} if tcfg.fused_adam else {"foreach": False}))
        sched = torch.optim.lr_scheduler.LambdaLR(
            opt, lambda s: 0.5 * (1 + math.cos(math.pi * min(s, tcfg.steps) / tcfg.steps)))
        return opt, sched

    # --- sampling ------------------------------------------------------------------------------------------------
    @torch.no_grad()
    def sample(self, n: int, rtg: np.ndarray | None, timesteps: np.ndarray | None, seed: int, num_steps: int,
               batch_size: int = 4096, quiet: bool = False, baseline: np.ndarray | None = None) -> np.ndarray:
        """`n` standardised transition vectors; sample j's noise depends only on (seed, j)."""
        from tsc_goda.cli import progress

        out = np.empty((n, self.codec.dim), dtype=np.float32)
        bar = progress(n, f"sample {self.cfg.method}", quiet, unit="sample")
        t0 = time.perf_counter()
        self.ema.eval()
        for start in range(0, n, batch_size):
            idx = range(start, min(start + batch_size, n))
            noise = per_sample_noise(seed, idx, (self.codec.dim,), num_steps, device=self.device)
            sl = slice(idx.start, idx.stop)
            goal = self.goal(rtg[sl], timesteps[sl], None if baseline is None else baseline[sl]) \
                if self.conditional else None
            out[idx.start:idx.stop] = heun_sampler(self.ema, noise, goal, self.cfg.edm, num_steps).cpu().numpy()
            bar.update(len(idx))
            bar.set_postfix(samples_per_s=f"{(idx.stop) / (time.perf_counter() - t0):.0f}")
        bar.close()
        return out

    # --- files ---------------------------------------------------------------------------------------------------
    def save(self, path: Path, extra: dict | None = None) -> None:
        atomic_torch_save(Path(path), {"config": self.cfg.to_dict(), "codec": self.codec.state(),
                                "net": self.net.state_dict(), "ema": self.ema.state_dict(), "step": self.step,
                                "extra": extra or {}})

    @classmethod
    def load(cls, path: str | Path, device: str = "cpu") -> tuple[TransitionDiffusion, dict]:
        path = Path(path)
        if not path.is_file():
            raise UsageError(f"model file '{path}' does not exist")
        try:
            state = torch.load(path, map_location=device, weights_only=True)
        except Exception as exc:  # noqa: BLE001 - unpickling refusal or corrupt zip
            raise UsageError(f"model file '{path}' cannot be loaded safely: {exc}") from exc
        model = cls(ModelConfig.from_dict(state["config"]), cls.codec_class.from_state(state["codec"]), device)
        model.net.load_state_dict(state["net"])
        model.ema.load_state_dict(state["ema"])
        model.step = int(state["step"])
        return model, state.get("extra", {})
