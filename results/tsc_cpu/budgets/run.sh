#!/usr/bin/env bash
# Budget checks for the evidence grid (issue "Evidence"), on the grid's own jinan_1 fixed-time + epsilon log:
#  1. learning curves in travel time: each learner on the original data, 20 000 steps (DataLight 10 000: it costs
#     ~4x CQL per step; its run was stopped at the 10 000-step snapshot), a snapshot every 2 500, each snapshot
#     evaluated on 2 SUMO episodes (seeds 200-201: held out from the table's 100-102);
#  2. BCQ's threshold tau in {0.3, 0.1, 0.03, 0.01} (5 000 steps, 2 training seeds, the same held-out seeds).
# Usage: bash results/tsc_cpu/budgets/run.sh LOG_DIR OUT_DIR   (LOG_DIR: the collect's log/ folder)
set -euo pipefail
LOG=$1; OUT=$2; mkdir -p "$OUT"
for algo in cql datalight bcq; do
  data="$LOG/dataset.npz"; [ "$algo" = datalight ] && data="$LOG/views/datalight/dataset.npz"
  run="$OUT/curve_$algo"
  [ -f "$run/travel_time_curve.csv" ] && continue
  steps=20000; [ "$algo" = datalight ] && steps=10000
  python -m tsc_goda.train --algo "$algo" --dataset "$data" --steps "$steps" --snapshot-every 2500 --seed 0 \
    --threads 1 --quiet --overwrite --out "$run"
  python -m tsc_goda.curve "$run" --episodes 2 --seed 200 --quiet
done
for tau in 0.3 0.1 0.03 0.01; do
  for seed in 0 1; do
    run="$OUT/bcq_tau${tau}_seed$seed"
    [ -f "$run/eval.json" ] && continue
    python -m tsc_goda.train --algo bcq --dataset "$LOG/dataset.npz" --bcq-threshold "$tau" --steps 5000 \
      --seed "$seed" --threads 1 --quiet --overwrite --out "$run"
    python -m tsc_goda.evaluate --policy "$run/policy.pt" --scenario jinan_1 --episodes 2 --seed 200 --quiet \
      --json "$run/eval.json"
  done
done
