#!/usr/bin/env python3
"""Fig. 9 analogue: partition functions across poses (top) and across
instances of one benchmark class (bottom), with the pose experiment's
correlations in the title.

  fig_pose.py --pose MESH PF.csv [--pose ...] [--instance MESH PF.csv ...] [--csv pose.csv] -o OUT
"""
import argparse
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rclib import figures, meshio  # noqa: E402


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--pose", nargs=2, action="append", default=[], metavar=("MESH", "CSV"))
    p.add_argument("--instance", nargs=2, action="append", default=[], metavar=("MESH", "CSV"))
    p.add_argument("--csv", help="pose experiment CSV (for the mean correlations)")
    p.add_argument("-o", "--output", required=True)
    p.add_argument("--up", default="0,1,0")
    p.add_argument("--meta", nargs="*", default=[])
    a = p.parse_args(argv)
    if not a.pose and not a.instance:
        raise SystemExit("give --pose and/or --instance panels")
    up = [float(x) for x in a.up.split(",")]
    columns = max(len(a.pose), len(a.instance))
    panels, titles = [], []
    for group, kind in ((a.pose, "pose"), (a.instance, "instance")):
        if not group:
            continue
        row = []
        for mesh, csv in group:
            verts, faces = figures.load_mesh(mesh)
            row.append(figures.pf_panel(verts, faces, csv, up=up))
            titles.append(os.path.splitext(os.path.basename(mesh))[0])
        while len(row) < columns:
            row.append(row[-1] * 0 + 1)
            titles.append("")
        panels += row
    suptitle = None
    if a.csv and os.path.exists(a.csv):
        rows = meshio.read_csv_rows(a.csv)
        parts = []
        for animal in ("cat", "lion", "horse"):
            v = [float(r["value"]) for r in rows if r["mesh"] == animal and r["metric"] == "pf_correlation" and r["value"]]
            if v:
                parts.append(f"{animal} {statistics.mean(v):.2f}")
        if parts:
            suptitle = "mean pairwise partition-function correlation across poses: " + ", ".join(parts)
    figures.grid(panels, titles, columns, a.output, suptitle=suptitle, footer=figures.provenance(*a.meta))


if __name__ == "__main__":
    main()
