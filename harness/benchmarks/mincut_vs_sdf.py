#!/usr/bin/python3
"""400 min-cut samples vs CGAL's Shape Diameter segmentation, side by side.

For every development model of 3,000-5,000 faces (from the benchmark's
manifest.csv) this runs Google Benchmark's BM_MinCutPartition400Psb (400
samples on all cores, per max-flow back end) and BM_ShapeDiameterPsb (the SDF
segmentation alone) in one process, repetitions randomly interleaved so that
both see the same machine load, and prints the median wall times and their
ratio (the issue's target: <= 0.25 on every model), and the median CPU times
(all threads) and their ratio, which a loaded machine distorts less: on an
idle 2-core machine the wall ratio is about half the CPU ratio.

  RANDCUTS_DATA_DIR=/work/data harness/benchmarks/mincut_vs_sdf.py [--repetitions 5] [--json out.json]
      [--summary ratios.json]

--summary writes the medians and ratios per model and back end (the results
ledger's entry maxflow-vs-sdf reads it).
"""
import argparse
import csv
import json
import os
import re
import statistics
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "reports"))
from rclib.atomic import write_text  # noqa: E402

BACK_ENDS = {0: "boykov-kolmogorov", 4: "hpf", 5: "eibfs"}


def development_models(data_dir, low=3000, high=5000):
    with open(os.path.join(data_dir, "MeshsegBenchmark-1.0", "manifest.csv")) as f:
        return [int(r["id"]) for r in csv.DictReader(f) if low <= int(r["faces"]) <= high]


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--benchmarks", default=os.path.join(here, "..", "..", "build", "bin", "randcuts_benchmarks"),
                   help="the randcuts_benchmarks program (default: this checkout's build)")
    p.add_argument("--repetitions", type=int, default=5)
    p.add_argument("--back-ends", default="0",
                   help="MaxFlowAlgorithm values, comma-separated (0 boykov-kolmogorov, 4 hpf, 5 eibfs)")
    p.add_argument("--json", help="also keep Google Benchmark's JSON output here")
    p.add_argument("--from-json", help="summarize an earlier --json output instead of running")
    p.add_argument("--summary", help="write the medians and ratios (JSON) here")
    args = p.parse_args()
    data_dir = os.environ.get("RANDCUTS_DATA_DIR")
    if not data_dir:
        sys.exit("mincut_vs_sdf.py: set RANDCUTS_DATA_DIR to the benchmark data")
    models = development_models(data_dir)
    back_ends = [int(b) for b in args.back_ends.split(",")]
    ids = "|".join(str(m) for m in models)
    algs = "|".join(str(b) for b in back_ends)
    pattern = f"^BM_(MinCutPartition400Psb/({ids})/({algs})/|ShapeDiameterPsb/({ids})/)"
    cmd = [args.benchmarks, f"--benchmark_filter={pattern}", f"--benchmark_repetitions={args.repetitions}",
           "--benchmark_enable_random_interleaving=true", "--benchmark_format=json"]
    if args.from_json:
        with open(args.from_json) as f:
            out = f.read()
        load_before = load_after = ["?"]
    else:
        with open("/proc/loadavg") as f:
            load_before = f.read().split()[:3]
        out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
        with open("/proc/loadavg") as f:
            load_after = f.read().split()[:3]
    if args.json:
        write_text(args.json, out)
    runs, faces = {}, {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("run_type") != "iteration" or b.get("error_occurred"):
            continue
        m = re.match(r"BM_(MinCutPartition400Psb|ShapeDiameterPsb)/(\d+)/(?:(\d+)/)?", b["name"])
        key = (int(m.group(2)), "sdf" if m.group(1) == "ShapeDiameterPsb" else BACK_ENDS[int(m.group(3))])
        runs.setdefault(key, []).append((b["real_time"], b["cpu_time"]))  # milliseconds; CPU of the process
        faces[key[0]] = int(b["faces"])
    print(f"# {' '.join(cmd)}")
    print(f"# load average before {' '.join(load_before)}, after {' '.join(load_after)}")
    # Medians of wall time (the target) and, for a loaded machine, of CPU time.
    print("model  faces  sdf_ms  " + "  ".join(f"{BACK_ENDS[b]}_ms ratio" for b in back_ends) + "   | CPU ms: sdf  " +
          "  ".join(f"{BACK_ENDS[b]} ratio" for b in back_ends))
    worst = {b: 0.0 for b in back_ends}
    summary = {"load_before": " ".join(load_before), "load_after": " ".join(load_after),
               "repetitions": args.repetitions, "models": {}, "largest_ratio": {}}
    for model in models:
        if (model, "sdf") not in runs:
            print(f"{model}: no result (data missing?)")
            continue
        sdf = statistics.median(t for t, _ in runs[(model, "sdf")])
        sdf_cpu = statistics.median(c for _, c in runs[(model, "sdf")])
        cells, cpu_cells = [], []
        row = {"model": str(model), "faces": faces[model], "sdf_wall_ms": sdf, "sdf_cpu_ms": sdf_cpu}
        for b in back_ends:
            t = statistics.median(t for t, _ in runs[(model, BACK_ENDS[b])])
            c = statistics.median(c for _, c in runs[(model, BACK_ENDS[b])])
            name = BACK_ENDS[b].replace("-", "_")
            row.update({f"{name}_wall_ms": t, f"{name}_cpu_ms": c, f"{name}_wall_ratio": t / sdf,
                        f"{name}_cpu_ratio": c / sdf_cpu})
            worst[b] = max(worst[b], t / sdf)
            cells.append(f"{t:9.1f} {t / sdf:5.3f}")
            cpu_cells.append(f"{c:7.1f} {c / sdf_cpu:5.3f}")
        print(f"{model:5d}  {faces[model]:5d}  {sdf:7.1f}  " + "  ".join(cells) + f"   | {sdf_cpu:7.1f}  " +
              "  ".join(cpu_cells))
        summary["models"][str(model)] = row
    for b in back_ends:
        verdict = "met" if worst[b] <= 0.25 else "NOT met"
        print(f"# {BACK_ENDS[b]}: largest ratio {worst[b]:.3f} (target <= 0.25: {verdict})")
        summary["largest_ratio"][BACK_ENDS[b].replace("-", "_")] = worst[b]
    if args.summary:
        write_text(args.summary, json.dumps(summary, indent=1) + "\n")


if __name__ == "__main__":
    main()
