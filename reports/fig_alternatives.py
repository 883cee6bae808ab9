#!/usr/bin/env python3
"""Figs. 7/12 analogue: edge functions of several methods side by side on one
mesh (partition function vs Typical Cuts vs spectral embedding), or a gallery
of partition functions on several meshes.

  fig_alternatives.py --panel LABEL MESH CSV [--panel ...] [--columns N] -o OUT
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rclib import figures  # noqa: E402


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--panel", nargs=3, action="append", required=True, metavar=("LABEL", "MESH", "CSV"))
    p.add_argument("--columns", type=int, default=0)
    p.add_argument("-o", "--output", required=True)
    p.add_argument("--up", default="0,1,0")
    p.add_argument("--threshold", type=float, default=0.02)
    p.add_argument("--meta", nargs="*", default=[])
    a = p.parse_args(argv)
    up = [float(x) for x in a.up.split(",")]
    cache, panels = {}, []
    for label, mesh, csv in a.panel:
        if mesh not in cache:
            cache[mesh] = figures.load_mesh(mesh)
        verts, faces = cache[mesh]
        panels.append(figures.pf_panel(verts, faces, csv, up=up, threshold=a.threshold))
    figures.grid(panels, [l for l, _, _ in a.panel], a.columns or len(panels), a.output,
                 footer=figures.provenance(*a.meta))


if __name__ == "__main__":
    main()
