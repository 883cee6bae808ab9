#!/usr/bin/env python3
"""Render a mesh with its partition function and/or segmentation to PNG.

  render_mesh.py MESH [--partition PF.csv] [--seg LABELS.seg] -o OUT.png
                 [--views N] [--azimuth DEG] [--elevation DEG] [--size WxH]

With --views N > 1 the image holds N views side by side (azimuth steps of
360/N degrees). Reads only files the C++ side wrote; computes nothing else.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import numpy as np  # noqa: E402

from rclib import meshio, render  # noqa: E402


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("mesh")
    p.add_argument("--partition", help="partition function CSV (v0,v1,value)")
    p.add_argument("--seg", help="segmentation (.seg, one label per face)")
    p.add_argument("-o", "--output", required=True)
    p.add_argument("--views", type=int, default=2)
    p.add_argument("--azimuth", type=float, default=0.0)
    p.add_argument("--elevation", type=float, default=15.0)
    p.add_argument("--up", help="world up axis as x,y,z (default: principal axes)")
    p.add_argument("--size", default="640x480")
    p.add_argument("--threshold", type=float, default=0.02, help="hide edges below this value")
    args = p.parse_args(argv)

    verts, faces = meshio.read_mesh(args.mesh)
    width, height = (int(x) for x in args.size.lower().split("x"))
    face_colors = None
    edges, strength = None, None
    if args.seg:
        labels = meshio.read_seg(args.seg)
        if len(labels) != len(faces):
            sys.exit(f"render_mesh.py: {args.seg} has {len(labels)} labels but the mesh has {len(faces)} faces")
        face_colors = render.palette(labels.max() + 1)[labels]
        edges = render.segment_boundaries(faces, labels)
        strength = np.full(len(edges), 0.85)
    if args.partition:
        pe, pv = meshio.read_partition_csv(args.partition)
        keep = pv >= args.threshold * max(pv.max(), 1e-12) if len(pv) else np.zeros(0, bool)
        edges, strength = pe[keep], render.partition_strength(pv)[keep]
    up = [float(x) for x in args.up.split(",")] if args.up else None
    tiles = []
    for i in range(args.views):
        view = render.View(verts, faces, azimuth=args.azimuth + 360.0 * i / args.views, elevation=args.elevation, up=up)
        tiles.append(render.render(verts, faces, width, height, view=view, face_colors=face_colors,
                                   edges=edges, edge_strength=strength))
    render.save_image(np.concatenate(tiles, axis=1), args.output)
    print(f"picture: {args.output}")


if __name__ == "__main__":
    main()
