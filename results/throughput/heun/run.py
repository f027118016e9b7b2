"""Heun steps 16 / 32 / 64, Adam's fused kernel and batch 512 against sample quality and CQL's travel time:
`python results/throughput/heun/run.py LOG RAW [--set heun|fused|batch512]`.

LOG: the grid's jinan_1 fixed-time log folder (`python -m tsc_goda.collect --scenario jinan_1 --controller fixed_time
--observation amp --samples 24000 --epsilon 0.1 --seed 0 --workers 2 --out LOG`). For model seed S = 0 1 2: GODA at the
cpu profile with the grid's goals (20 000 samples; the profile samples with 32 Heun steps) into RAW/aug/h32_sS, then the
same model sampled again with `--from-model --heun-steps 16` and `64` (same --seed) into RAW/aug/h16_sS and
RAW/aug/h64_sS; CQL (10 000 steps, training seed S) on the log + each sample set, evaluated on 3 SUMO episodes (seeds
100-102) into RAW/down/h<H>_sS/m.json; every diffusion model trained with Adam's per-parameter loop (`--adam loop`).
`--set fused`: the same three models trained with Adam's fused kernel (`--adam fused`, the default since), sampled with
32 Heun steps into RAW/aug/fused_h32_sS, CQL as above into RAW/down/fused_h32_sS. `--set batch512`: fused-Adam models
trained at batch 512 for 5 000 steps (the same rows seen as 256 x 10 000) into RAW/aug/b512_h32_sS, CQL into
RAW/down/b512_h32_sS. Two jobs at a time, one torch thread each (2 cores); a finished job is skipped when re-run.
`table.py` summarises.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import threading
import time
from pathlib import Path

SEEDS = (0, 1, 2)
PY = sys.executable


SLOTS = threading.Semaphore(2)  # two jobs at a time on 2 cores


def sh(cmd: list[str], done: Path, log: Path) -> None:
    if done.exists():
        return
    log.parent.mkdir(parents=True, exist_ok=True)
    with SLOTS, open(log, "w") as f:
        subprocess.run(["/usr/bin/time", "-v", *cmd], stdout=f, stderr=subprocess.STDOUT, check=True)


def main(log: Path, raw: Path, which: str = "heun") -> None:
    aug, down = raw / "aug", raw / "down"
    pre = {"fused": "fused_", "batch512": "b512_"}.get(which, "")
    data = str(log / "dataset.npz")

    def augment(s: int, h: int) -> None:
        out = aug / f"{pre}h{h}_s{s}"
        cmd = [PY, "-m", "tsc_goda.augment", "--dataset", data, "--method", "goda", "--profile", "cpu",
               "--samples", "20000", "--seed", str(s), "--goal-scale", "1.2", "--top-n", "0.1",
               "--goal-selection", "return", "--threads", "1", "--quiet", "--overwrite", "--out", str(out),
               "--adam", "loop" if which == "heun" else "fused"]
        if which == "batch512":  # the same rows seen: twice the batch, half the steps
            cmd += ["--batch-size", "512", "--steps", "5000"]
        if h != 32:
            cmd += ["--from-model", str(aug / f"h32_s{s}" / "model.pt"), "--heun-steps", str(h)]
        sh(cmd, out / "quality.json", raw / "logs" / f"aug_{pre}h{h}_s{s}.txt")

    def downstream(s: int, h: int) -> None:
        run = down / f"{pre}h{h}_s{s}"
        sh([PY, "-m", "tsc_goda.train", "--algo", "cql", "--steps", "10000", "--seed", str(s), "--threads", "1",
            "--quiet", "--overwrite", "--out", str(run / "run"), "--dataset", data,
            "--dataset", str(aug / f"{pre}h{h}_s{s}" / "dataset.npz")], run / "run" / "policy.pt",
           raw / "logs" / f"train_{pre}h{h}_s{s}.txt")
        sh([PY, "-m", "tsc_goda.evaluate", "--policy", str(run / "run" / "policy.pt"), "--scenario", "jinan_1",
            "--episodes", "3", "--seed", "100", "--quiet", "--json", str(run / "m.json")], run / "m.json",
           raw / "logs" / f"eval_{pre}h{h}_s{s}.txt")

    def chain(s: int) -> None:
        augment(s, 32)
        jobs = [threading.Thread(target=downstream, args=(s, 32))]
        jobs += [threading.Thread(target=lambda h=h: (augment(s, h), downstream(s, h)))
                 for h in ((16, 64) if which == "heun" else ())]
        for t in jobs:
            t.start()
        for t in jobs:
            t.join()

    chains = [threading.Thread(target=chain, args=(s,)) for s in SEEDS]
    for t in chains:
        t.start()
        time.sleep(1)  # seeds 0 and 1 take the two slots first
    for t in chains:
        t.join()


if __name__ == "__main__":
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("log", type=Path)
    p.add_argument("raw", type=Path)
    p.add_argument("--set", default="heun", choices=("heun", "fused", "batch512"))
    a = p.parse_args()
    main(a.log, a.raw, a.set)
