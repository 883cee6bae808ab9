#!/usr/bin/env python3
"""Figs. 10 and 11 analogues: partition functions along a ladder of meshes
(noise levels or resolutions) above the experiment's stability curves
(independent sampling seeds; dashed: the re-run baseline of each mesh).

  fig_ladder.py --panel LABEL MESH PF.csv [--panel ...] --csv EXPERIMENT.csv
                --xlabel TEXT [--logx] -o OUT
"""
import argparse
import os
import statistics
import sys
from collections import defaultdict

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rclib import figures, meshio  # noqa: E402


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--panel", nargs=3, action="append", required=True, metavar=("LABEL", "MESH", "CSV"))
    p.add_argument("--csv", required=True, help="noise.csv or tessellation.csv")
    p.add_argument("--xlabel", required=True)
    p.add_argument("--logx", action="store_true")
    p.add_argument("-o", "--output", required=True)
    p.add_argument("--up", default="0,1,0")
    p.add_argument("--meta", nargs="*", default=[])
    a = p.parse_args(argv)
    up = [float(x) for x in a.up.split(",")]
    images = []
    for label, mesh, csv in a.panel:
        verts, faces = figures.load_mesh(mesh)
        images.append((label, figures.pf_panel(verts, faces, csv, up=up, size=(300, 260))))
    # Main rows: the perturbed mesh sampled with an independent seed; the
    # re-run baseline (same mesh, independent seed) is drawn as a dashed line.
    curves = defaultdict(lambda: defaultdict(list))
    rerun = defaultdict(list)
    for r in meshio.read_csv_rows(a.csv):
        if not r["value"] or r["metric"] not in ("pf_correlation", "rand_index"):
            continue
        if r["condition"] == "rerun":
            rerun[(r["metric"], r["mesh"], r["setting"])].append(float(r["value"]))
        elif r["x"] and not r["condition"].startswith("same-seed"):
            curves[(r["metric"], r["mesh"], r["setting"])][float(r["x"])].append(float(r["value"]))
    plt = figures.mpl()
    n = len(images)
    fig = plt.figure(figsize=(max(2.0 * n, 8), 5.2))
    for i, (label, img) in enumerate(images):
        ax = fig.add_subplot(2, n, i + 1)
        ax.imshow(img)
        ax.set_title(label, fontsize=8)
        ax.axis("off")
    for j, metric in enumerate(("pf_correlation", "rand_index")):
        ax = fig.add_subplot(2, 2, 3 + j)
        for (m, mesh, method), pts in sorted(curves.items()):
            if m != metric:
                continue
            xs = sorted(pts)
            line, = ax.plot(xs, [statistics.mean(pts[x]) for x in xs], "o-", ms=3, lw=1, label=f"{mesh} ({method})")
            base = rerun.get((m, mesh, method))
            if base:
                ax.axhline(statistics.mean(base), ls="--", lw=0.8, color=line.get_color())
        ax.set_xlabel(a.xlabel)
        ax.set_ylabel("partition-function correlation" if metric == "pf_correlation" else "1 - Rand Index vs reference")
        if a.logx:
            ax.set_xscale("log")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6)
    figures.finish(fig, a.output, figures.provenance(*a.meta))


if __name__ == "__main__":
    main()
