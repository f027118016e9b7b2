#!/usr/bin/env bash
# Travel-time learning curves of DataLight, the quick pipeline's costliest learner (5 000 steps), with three
# training seeds (the budget table in results/tsc_cpu/budgets has one): each on the grid's jinan_1 fixed-time
# + epsilon log alone, a snapshot every 1 000 steps, each snapshot on 2 SUMO episodes (seeds 200-201, held out from
# the tables' 100-102). Two runs at a time, one torch thread each (2 cores); a finished run is skipped.
# Usage: bash results/throughput/quick_budgets/run.sh LOG_DIR OUT_DIR   (LOG_DIR: the collect's log/ folder)
set -euo pipefail
LOG=$1; OUT=$2; mkdir -p "$OUT"
one() {  # algo seed
  local algo=$1 seed=$2 data="$LOG/dataset.npz" run="$OUT/$1_seed$2"
  [ "$algo" = datalight ] && data="$LOG/views/datalight/dataset.npz"
  [ -f "$run/travel_time_curve.csv" ] && return 0
  python -m tsc_goda.train --algo "$algo" --dataset "$data" --steps 5000 --snapshot-every 1000 --seed "$seed" \
    --threads 1 --quiet --overwrite --out "$run"
  python -m tsc_goda.curve "$run" --episodes 2 --seed 200 --quiet
}
export -f one; export LOG OUT
printf '%s\n' "datalight 0" "datalight 1" "datalight 2" | xargs -P 2 -L 1 bash -c 'one $0 $1'
