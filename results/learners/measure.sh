#!/usr/bin/env bash
# Learner travel times on the jinan_1 fixed-time + epsilon 0.1 logs (24 K transitions; amp log for CQL, datalight
# log for DataLight): 3 training seeds, 5 000 steps (the pipeline's quick budget), each policy evaluated on one
# episode with SUMO seed 100 (disjoint from the collection seeds 0..8).
# Usage: [ALGOS="cql datalight"] bash results/learners/measure.sh OUT AMP_LOG DL_LOG LABEL [extra train args...]
set -euo pipefail
out=$1; amp=$2; dl=$3; label=$4; shift 4
mkdir -p "$out"
for algo in ${ALGOS:-cql datalight}; do
  log=$amp; [ "$algo" = datalight ] && log=$dl
  for seed in 0 1 2; do
    run="$out/${label}__${algo}__seed$seed"
    [ -f "$run/metrics.json" ] && continue
    python -m tsc_goda.train --algo "$algo" --dataset "$log" --steps 5000 --seed "$seed" --threads 1 --quiet \
      --overwrite --out "$run" "$@" > /dev/null
    python -m tsc_goda.evaluate --policy "$run/policy.pt" --scenario jinan_1 --seed 100 --quiet \
      --json "$run/metrics.json" > /dev/null
    python -c "import json,sys; m=json.load(open('$run/metrics.json')); print('$label', '$algo', $seed, round(m['average_travel_time'],2), round(m['delay_inclusive_travel_time'],2))"
  done
done
