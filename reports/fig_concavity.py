#!/usr/bin/env python3
"""Fig. 8 analogue: local concavity weights (1 - w) against the partition function.

  fig_concavity.py MESH CONCAVITY.csv PARTITION.csv -o OUT
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rclib import figures  # noqa: E402


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("mesh")
    p.add_argument("concavity")
    p.add_argument("partition")
    p.add_argument("-o", "--output", required=True)
    p.add_argument("--up", default="0,1,0")
    p.add_argument("--meta", nargs="*", default=[])
    a = p.parse_args(argv)
    up = [float(x) for x in a.up.split(",")]
    verts, faces = figures.load_mesh(a.mesh)
    panels, titles = [], []
    for az in (0, 180):
        panels += [figures.pf_panel(verts, faces, a.concavity, up=up, azimuth=az, threshold=0.05),
                   figures.pf_panel(verts, faces, a.partition, up=up, azimuth=az)]
        titles += ["(a) concavity 1 - w", "(b) partition function"]
    figures.grid(panels, titles, 2, a.output, footer=figures.provenance(*a.meta))


if __name__ == "__main__":
    main()
