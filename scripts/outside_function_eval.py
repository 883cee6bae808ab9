#!/usr/bin/env python3
"""The outside-results workflow on the benchmark, end to end: for every model,
compute a per-edge function with one program (here our own partition
function, `randcuts partition`, at full resolution), segment that fixed
function with `randcuts segment --edge-function` (the greedy fixed-function
driver, K by model), then score the folder with `randcuts eval --seg-dir` -
exactly what a user does with an edge function from Python, MATLAB or a
learned model. Resumable: finished files are kept.

  outside_function_eval.py PSB OUT [--models 1,21-30] [--jobs 2] [--samples 400] [--seed 1]
"""
import argparse
import concurrent.futures
import csv
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))  # scripts/ is one level down
CLI = os.environ.get("RANDCUTS_CLI", os.path.join(ROOT, "build", "bin", "randcuts"))


def models_of(psb, selection):
    with open(os.path.join(psb, "manifest.csv")) as f:
        rows = list(csv.DictReader(f))
    ids = [int(r["id"]) for r in rows]
    if not selection:
        return ids, {int(r["id"]): int(r["nseg_by_model"]) for r in rows}
    chosen = []
    for item in selection.split(","):
        a, _, b = item.partition("-")
        chosen += list(range(int(a), int(b or a) + 1))
    return [i for i in chosen if i in ids], {int(r["id"]): int(r["nseg_by_model"]) for r in rows}


def one(psb, out, model, k, samples, seed):
    mesh = os.path.join(psb, "data", "off", f"{model}.off")
    pf = os.path.join(out, "functions", f"{model}.csv")
    seg = os.path.join(out, "segmentations", f"{model}.seg")
    if not os.path.exists(pf):
        subprocess.run([CLI, "partition", mesh, "-n", str(samples), "--seed", str(seed + model), "--threads", "1",
                        "-o", pf], check=True, capture_output=True)
    if not os.path.exists(seg):
        subprocess.run([CLI, "segment", mesh, "--edge-function", pf, "-k", str(k), "-o", seg], check=True,
                       capture_output=True)
    return model


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("psb")
    ap.add_argument("out")
    ap.add_argument("--models", default="")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--samples", type=int, default=400)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--label", default="mincut-pf-fixed-driver")
    a = ap.parse_args()
    psb = a.psb if os.path.isdir(os.path.join(a.psb, "data")) else os.path.join(a.psb, "MeshsegBenchmark-1.0")
    for d in ("functions", "segmentations"):
        os.makedirs(os.path.join(a.out, d), exist_ok=True)
    ids, counts = models_of(psb, a.models)
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        futures = [pool.submit(one, psb, a.out, m, counts[m], a.samples, a.seed) for m in ids]
        for i, f in enumerate(concurrent.futures.as_completed(futures), 1):
            print(f"[{i}/{len(ids)}] model {f.result()}", file=sys.stderr)
    models = ",".join(map(str, ids))
    r = subprocess.run([CLI, "eval", psb, "--seg-dir", os.path.join(a.out, "segmentations"), "--label", a.label,
                        "--models", models, "--out", os.path.join(a.out, "eval")])
    sys.exit(r.returncode)


if __name__ == "__main__":
    main()
