#!/usr/bin/env python3
"""The top-M most consistent cuts highlighted one by one (paper §4 step 4,
§7.1): each panel draws one cut's edges dark on the grey mesh.

  fig_consistent_cuts.py MESH CUTS.json [--top 6] -o OUT
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rclib import figures, meshio  # noqa: E402


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("mesh")
    p.add_argument("cuts")
    p.add_argument("--top", type=int, default=6)
    p.add_argument("--columns", type=int, default=3)
    p.add_argument("-o", "--output", required=True)
    p.add_argument("--up", default="0,1,0")
    a = p.parse_args(argv)
    up = [float(x) for x in a.up.split(",")]
    doc = meshio.read_json(a.cuts)
    cuts = doc["cuts"][:a.top]
    if not cuts:
        raise SystemExit(f"{a.cuts}: no cuts")
    verts, faces = figures.load_mesh(a.mesh)
    panels, titles = [], []
    for c in cuts:
        edges = np.array(c["edges"], dtype=np.int64).reshape(-1, 2)
        panels.append(figures.pf_panel(verts, faces, None, up=up, highlight=(edges, np.ones(len(edges)))))
        titles.append(f"#{c['rank']}: consistency {c['consistency']:.2f}, x{c['multiplicity']}")
    figures.grid(panels, titles, min(a.columns, len(panels)), a.output,
                 footer=f"rev {doc.get('git_revision', '?')}, seed {doc.get('sampling', {}).get('seed', '?')}")


if __name__ == "__main__":
    main()
