#!/usr/bin/env bash
# Diffusion quality vs training steps on the grid's jinan_1 fixed-time + epsilon log: GODA (cpu profile, the grid's
# settings) trained for 2 500 / 5 000 steps (20 000 not run: 2-core budget), each a separate run (the cosine
# schedule depends on the total);
# the 10 000-step run is the grid's own. quality.json of each: r_hat, min-L2, dynamics error.
# Usage: bash results/tsc_cpu/budgets/diffusion.sh LOG_DIR OUT_DIR
set -euo pipefail
LOG=$1; OUT=$2; mkdir -p "$OUT"
for steps in 2500 5000; do
  run="$OUT/goda_steps$steps"
  [ -f "$run/quality.json" ] && continue
  python -m tsc_goda.augment --dataset "$LOG/dataset.npz" --method goda --profile cpu --samples 20000 --seed 0 \
    --steps "$steps" --threads 1 --quiet --overwrite --out "$run"
done
