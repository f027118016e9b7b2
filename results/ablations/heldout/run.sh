#!/usr/bin/env bash
# held-out evaluation (SUMO seeds 200-202) of CQL policies: original, SynthER, GODA, GODA-paper and the best GODA
# ablation variants; 2 at a time. JOBS=DIR/jobs.json (default: this folder's) and SCENARIO (default jinan_1)
# choose another set, e.g. JOBS=results/ablations/heldout_amp25/jobs.json
cd "$(dirname "$0")/../../.."; mkdir -p "${OUT:=/tmp/heldout}"; export OUT
PY=${PY:-.venv/bin/python}
# the policies in jobs.json are paths into the grids' caches on the machine that ran them
export JOBS=${JOBS:-results/ablations/heldout/jobs.json} SCENARIO=${SCENARIO:-jinan_1}
$PY - <<'PY'
import json, os, subprocess, sys
from concurrent.futures import ThreadPoolExecutor
jobs = json.load(open(os.environ['JOBS']))
def run(j):
    name, seed, pol = j
    out = f"{os.environ.get('OUT', '/tmp/heldout')}/{name.replace(' ', '_').replace('=', '')}_seed{seed}.json"
    if os.path.exists(out):
        return
    subprocess.run([sys.executable, "-m", "tsc_goda.evaluate", "--policy", pol, "--scenario", os.environ["SCENARIO"],
                    "--episodes", "3", "--seed", "200", "--quiet", "--json", out], check=True,
                   env=dict(os.environ, OMP_NUM_THREADS="1", TSC_GODA_TORCH_THREADS="1"))
with ThreadPoolExecutor(2) as ex:
    list(ex.map(run, jobs))
PY
