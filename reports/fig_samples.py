#!/usr/bin/env python3
"""Figs. 2-4 analogue: sampled segmentations and the partition function, one
row per randomized method.

  fig_samples.py MESH --group LABEL PF.csv S1.seg [S2.seg ...] [--group ...] -o OUT
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rclib import figures, meshio  # noqa: E402


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("mesh")
    p.add_argument("--group", nargs="+", action="append", required=True, metavar="ARG",
                   help="LABEL PF.csv SAMPLE.seg ...")
    p.add_argument("-o", "--output", required=True, help="output path without extension")
    p.add_argument("--up", default="0,1,0")
    p.add_argument("--azimuth", type=float, default=0.0)
    p.add_argument("--meta", nargs="*", default=[], help="run metadata JSON for the footer")
    a = p.parse_args(argv)
    up = [float(x) for x in a.up.split(",")]
    verts, faces = figures.load_mesh(a.mesh)
    panels, titles, columns = [], [], max(len(g) - 1 for g in a.group)
    for g in a.group:
        label, pf, samples = g[0], g[1], g[2:]
        row = [figures.seg_panel(verts, faces, meshio.read_seg(s), up=up, azimuth=a.azimuth) for s in samples]
        row.append(figures.pf_panel(verts, faces, pf, up=up, azimuth=a.azimuth))
        row_titles = [f"{label}: sample {i + 1}" for i in range(len(samples))] + [f"{label}: partition function"]
        while len(row) < columns:
            row.insert(-1, row[-1] * 0 + 1)
            row_titles.insert(-1, "")
        panels += row
        titles += row_titles
    figures.grid(panels, titles, columns, a.output, footer=figures.provenance(*a.meta))


if __name__ == "__main__":
    main()
