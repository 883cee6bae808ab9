#!/usr/bin/python3
"""Viewer pages of the elephant at 5,558 and 200,000 faces in headless Chromium.

Each size: `randcuts run MESH -n 100 -k 8` writes the page, then
viewer/test/fps.mjs opens it (load time, frames per second while orbiting in
each view, CPU milliseconds per frame). The 1M-face pages are in
large_meshes.py.

  harness/benchmarks/viewer_pages.py --work DIR [--randcuts build/bin/randcuts] [--json OUT.json]
"""
import argparse
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from large_meshes import ROOT, run, viewer_fps, write_text  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--work", required=True)
    p.add_argument("--randcuts", default=os.path.join(ROOT, "build", "bin", "randcuts"))
    p.add_argument("--json")
    a = p.parse_args()
    os.makedirs(a.work, exist_ok=True)
    elephant = os.path.join(ROOT, "datasets", "meshes", "elephant.off")
    rows = {}
    with open(os.path.join(a.work, "viewer_pages.log"), "a") as log:
        big = os.path.join(a.work, "elephant-200000.off")
        if not os.path.exists(big):
            run([a.randcuts, "transform", elephant, "--faces", "200000", "--decimator", "openmesh", "-q", "-o", big], log)
        for label, mesh in (("5558", elephant), ("200000", big)):
            out = os.path.join(a.work, label)
            run([a.randcuts, "run", mesh, "-n", "100", "-k", "8", "-q", "--no-checkpoint", "--out", out], log)
            row = viewer_fps(os.path.join(out, "view.html"))
            row.update({f"fps_{view}": v for view, v in row["fps"].items()})  # flat, for the README table
            row.update({f"cpu_ms_per_frame_{view}": v for view, v in row["cpu_ms_per_frame"].items()})
            rows[label] = row
            print(f"{label} faces: {rows[label]['page_mb']:.1f} MB, ready {rows[label]['ready_seconds']:.1f} s", flush=True)
    if a.json:
        write_text(a.json, json.dumps({"rows": rows}, indent=1) + "\n")


if __name__ == "__main__":
    main()
