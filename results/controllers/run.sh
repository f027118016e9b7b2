#!/usr/bin/env bash
# Behaviour controllers on the five embedded scenarios, one evaluation seed (100) each, 2 episodes in parallel.
# Usage: bash results/controllers/run.sh OUTDIR   (then python results/controllers/table.py OUTDIR)
set -euo pipefail
out=${1:-results/controllers/raw}
mkdir -p "$out"
jobs=()
for s in jinan_1 jinan_2 jinan_3 hangzhou_1 hangzhou_2; do
  for c in fixed_time webster max_pressure efficient_max_pressure advanced_max_pressure; do
    jobs+=("$s $c")
  done
done
printf '%s\n' "${jobs[@]}" | xargs -P 2 -L 1 bash -c \
  'python -m tsc_goda.evaluate --scenario "$0" --controller "$1" --seed 100 --quiet --json "'"$out"'/$0__$1.json" > /dev/null'
