#!/usr/bin/env bash
# held-out evaluation (SUMO seeds 200-202) of CQL policies: original, SynthER, GODA, GODA-paper and the best GODA
# ablation variants; 2 at a time
cd "$(dirname "$0")/../../.."; mkdir -p "${OUT:=/tmp/heldout}"; export OUT
PY=${PY:-.venv/bin/python}  # the policies in jobs.json are paths into the grids' caches on the machine that ran them
$PY - <<'PY'
import json, os, subprocess, sys
from concurrent.futures import ThreadPoolExecutor
jobs = json.load(open('results/ablations/heldout/jobs.json'))
def run(j):
    name, seed, pol = j
    out = f"{os.environ.get('OUT', '/tmp/heldout')}/{name.replace(' ', '_').replace('=', '')}_seed{seed}.json"
    if os.path.exists(out):
        return
    subprocess.run([sys.executable, "-m", "tsc_goda.evaluate", "--policy", pol, "--scenario", "jinan_1",
                    "--episodes", "3", "--seed", "200", "--quiet", "--json", out], check=True,
                   env=dict(os.environ, OMP_NUM_THREADS="1", TSC_GODA_TORCH_THREADS="1"))
with ThreadPoolExecutor(2) as ex:
    list(ex.map(run, jobs))
PY
