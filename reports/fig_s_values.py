#!/usr/bin/env python3
"""Fig. 5 analogue: min-cut partition functions for several values of s.

  fig_s_values.py MESH --pf S PF.csv [--pf ...] -o OUT
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rclib import figures  # noqa: E402


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("mesh")
    p.add_argument("--pf", nargs=2, action="append", required=True, metavar=("S", "CSV"))
    p.add_argument("-o", "--output", required=True)
    p.add_argument("--up", default="0,1,0")
    p.add_argument("--meta", nargs="*", default=[])
    a = p.parse_args(argv)
    up = [float(x) for x in a.up.split(",")]
    verts, faces = figures.load_mesh(a.mesh)
    panels = [figures.pf_panel(verts, faces, csv, up=up) for _, csv in a.pf]
    figures.grid(panels, [f"s = {s}" for s, _ in a.pf], len(panels), a.output, footer=figures.provenance(*a.meta))


if __name__ == "__main__":
    main()
