#!/usr/bin/env python3
"""CI: runs every experiment at its default size into OUT and checks each
wrote a long-format CSV with rows and a provenance JSON with no missing units.
Experiments that need the benchmark or the pose sets are skipped (with a
message) when RANDCUTS_DATA_DIR / RANDCUTS_PSB_DIR / RANDCUTS_POSES_DIR do not
point at them; the stability tables are then rendered from the results.

  run_default_experiments.py OUT
"""
import csv
import json
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CLI = os.environ.get("RANDCUTS_CLI", os.path.join(ROOT, "build", "bin", "randcuts"))
NEEDS_PSB = {"intra-class", "deformation"}
NEEDS_POSES = {"registration"}


def have_psb():
    d = os.environ.get("RANDCUTS_PSB_DIR") or os.path.join(os.environ.get("RANDCUTS_DATA_DIR", ""), "MeshsegBenchmark-1.0")
    return os.path.isdir(os.path.join(d, "data", "off"))


def have_poses():
    d = os.environ.get("RANDCUTS_POSES_DIR") or os.path.join(os.environ.get("RANDCUTS_DATA_DIR", ""), "poses")
    return os.path.isdir(os.path.join(d, "horse"))


def main():
    out = sys.argv[1]
    failures = []
    for name in ("convergence", "timing", "noise", "tessellation", "pose", "intra-class", "randomization",
                 "registration", "deformation"):
        if name in NEEDS_PSB and not have_psb():
            print(f"SKIP {name}: benchmark data not found (set RANDCUTS_DATA_DIR)")
            continue
        if name in NEEDS_POSES and not have_poses():
            print(f"SKIP {name}: pose sets not found (set RANDCUTS_DATA_DIR)")
            continue
        if name == "pose" and not (have_psb() or have_poses()):
            print(f"SKIP {name}: pose sets and benchmark not found (set RANDCUTS_DATA_DIR)")
            continue
        t = time.time()
        r = subprocess.run([CLI, "experiment", name, "--out", out], capture_output=True, text=True)
        print(f"{name}: exit {r.returncode} in {time.time() - t:.0f} s")
        if r.returncode != 0:
            failures.append(name)
            print(r.stderr[-2000:])
            continue
        with open(os.path.join(out, name + ".csv")) as f:
            rows = list(csv.DictReader(f))
        with open(os.path.join(out, name + ".json")) as f:
            meta = json.load(f)
        if not rows or meta.get("units_missing") != 0 or "git_revision" not in meta:
            failures.append(name)
            print(f"{name}: {len(rows)} rows, units_missing={meta.get('units_missing')}")
        if set(rows[0].keys()) != {"experiment", "mesh", "method", "setting", "x", "seed", "metric", "value"}:
            failures.append(name)
    r = subprocess.run([sys.executable, os.path.join(ROOT, "reports", "tables", "stability.py"), out, "-o",
                        os.path.join(out, "stability.md")], capture_output=True, text=True)
    if r.returncode != 0:
        failures.append("stability table")
        print(r.stderr)
    if failures:
        sys.exit("failed: " + ", ".join(failures))


if __name__ == "__main__":
    main()
