#!/usr/bin/env python3
"""Figs. 13/14 analogue: segmentations of several meshes, ours beside CGAL's
Shape Diameter segmentation and a human one (one row per mesh).

  fig_segmentations.py --row MESH LABEL=SEG [LABEL=SEG ...] [--row ...] -o OUT [--size WxH]
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rclib import figures, meshio  # noqa: E402


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--row", nargs="+", action="append", required=True, metavar="ARG", help="MESH LABEL=SEG ...")
    figures.add_panel_options(p)
    a = p.parse_args(argv)
    up, size = figures.panel_options(a)
    columns = max(len(r) - 1 for r in a.row)
    panels, titles = [], []
    for r in a.row:
        verts, faces = figures.load_mesh(r[0])
        name = os.path.splitext(os.path.basename(r[0]))[0]
        for item in r[1:]:
            label, seg = item.split("=", 1)
            labels = meshio.read_seg(seg)
            panels.append(figures.seg_panel(verts, faces, labels, size=size, up=up))
            titles.append(f"{name}: {label} ({labels.max() + 1})")
        for _ in range(columns - (len(r) - 1)):
            panels.append(panels[-1] * 0 + 1)
            titles.append("")
    figures.grid(panels, titles, columns, a.output, footer=figures.provenance(*a.meta),
                 panel_inches=2.6 * size[0] / 360)


if __name__ == "__main__":
    main()
