#!/usr/bin/env bash
# Behaviour controllers on the five embedded scenarios, 3 evaluation episodes each (seeds 100, 101, 102: disjoint
# from the collection seeds 0.. and from Advanced-CoLight's training seeds 0-39 and validation seed 500), 2 runs in
# parallel (JOBS=N for another count). Usage: bash results/controllers/evaluate_controllers.sh OUTDIR [CONTROLLER ...]   (then python results/controllers/table.py OUTDIR)
set -euo pipefail
out=${1:-results/controllers/raw}
shift || true
controllers=${*:-fixed_time webster max_pressure efficient_max_pressure advanced_max_pressure advanced_colight}
mkdir -p "$out"
jobs=()
for s in jinan_1 jinan_2 jinan_3 hangzhou_1 hangzhou_2; do
  for c in $controllers; do
    jobs+=("$s $c")
  done
done
printf '%s\n' "${jobs[@]}" | xargs -P "${JOBS:-2}" -L 1 bash -c \
  'python -m tsc_goda.evaluate --scenario "$0" --controller "$1" --episodes 3 --seed 100 --quiet --json "'"$out"'/$0__$1.json" > /dev/null'
