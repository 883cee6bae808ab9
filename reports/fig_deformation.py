#!/usr/bin/env python3
"""Fig. 16 analogue: a limb rotated at its joint by `randcuts deform` with
uniform weights, partition-function weights (and variants) and CGAL's ARAP.
The first panel of each row shows the region of influence (pink) and the
handle (yellow); the others colour every human segment in the region by its
non-rigidity (RMS distance from the best rigid motion / segment size, as
`randcuts deform --segments` reports it), on one colour scale per row.

  fig_deformation.py --model NAME MESH SEG HANDLES.json --deformed NAME LABEL MESH RESULT.json [...] -o OUT

Reads only files the C++ side wrote.
"""
import argparse
import os
import sys
from collections import OrderedDict

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np  # noqa: E402

from rclib import figures, meshio, render  # noqa: E402

PINK = np.array((0.95, 0.6, 0.75))
YELLOW = np.array((0.98, 0.85, 0.25))


def region_colors(faces, handles):
    colors = np.full((len(faces), 3), render.GREY)
    roi = handles["region_of_influence"].get("faces", [])
    colors[np.asarray(roi, dtype=np.int64)] = PINK
    handle = set()
    for h in handles["handles"]:
        handle.update(h.get("vertices", []))
    inside = np.array([all(v in handle for v in f) for f in faces])
    colors[inside] = YELLOW
    return colors


def rigidity_colors(labels, result, vmax, cmap):
    colors = np.full((len(labels), 3), render.GREY)
    values = {s["segment"]: s["non_rigidity"] for s in result["segments"]["non_rigidity"]}
    for label, value in values.items():
        colors[labels == label] = cmap(min(value / vmax, 1.0))[:3]
    return colors, (np.mean(list(values.values())) if values else 0.0)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--model", nargs=4, action="append", default=[], metavar=("NAME", "MESH", "SEG", "HANDLES"))
    p.add_argument("--deformed", nargs=4, action="append", default=[], metavar=("NAME", "LABEL", "MESH", "JSON"))
    p.add_argument("--size", default="320x280")
    p.add_argument("--meta", nargs="*", default=[])
    p.add_argument("-o", "--output", required=True)
    a = p.parse_args(argv)
    if not a.model:
        raise SystemExit("give at least one --model")
    size = tuple(int(x) for x in a.size.split("x"))
    plt = figures.mpl()
    cmap = plt.get_cmap("inferno_r")
    deformed = OrderedDict()
    for name, label, mesh, result in a.deformed:
        deformed.setdefault(name, []).append((label, mesh, meshio.read_json(result)))
    columns = 1 + max((len(v) for v in deformed.values()), default=0)
    fig, axes = plt.subplots(len(a.model), columns, figsize=(2.6 * columns + 0.6, 2.4 * len(a.model) + 0.3), squeeze=False)
    for ax in axes.ravel():
        ax.axis("off")
    for row, (name, mesh, seg, handles_path) in enumerate(a.model):
        verts, faces = figures.load_mesh(mesh)
        labels = meshio.read_seg(seg)
        view = render.View(verts, faces)
        boundaries = render.segment_boundaries(faces, labels)
        strength = np.full(len(boundaries), 0.6)
        img = render.render(verts, faces, size[0], size[1], view=view, face_colors=region_colors(faces, meshio.read_json(handles_path)),
                            edges=boundaries, edge_strength=strength)
        axes[row][0].imshow(np.clip(img, 0, 1))
        axes[row][0].set_title(f"{name}: region (pink), handle (yellow)", fontsize=7)
        items = deformed.get(name, [])
        vmax = max([s["non_rigidity"] for _, _, r in items for s in r["segments"]["non_rigidity"]] + [1e-9])
        for col, (label, dmesh, result) in enumerate(items, start=1):
            dverts, dfaces = figures.load_mesh(dmesh)
            colors, mean = rigidity_colors(labels, result, vmax, cmap)
            img = render.render(dverts, dfaces, size[0], size[1], view=view, face_colors=colors, edges=boundaries,
                                edge_strength=strength)
            axes[row][col].imshow(np.clip(img, 0, 1))
            axes[row][col].set_title(f"{label}\nmean non-rigidity {mean:.4f}", fontsize=7)
        sm = plt.cm.ScalarMappable(cmap=cmap, norm=plt.Normalize(0, vmax))
        bar = fig.colorbar(sm, ax=list(axes[row]), fraction=0.02, pad=0.01)
        bar.ax.tick_params(labelsize=6)
        bar.set_label("non-rigidity", fontsize=6)
    if a.meta:
        fig.text(0.01, 0.005, figures.provenance(*a.meta), fontsize=5, color="0.4")
    figures.save(fig, a.output)


if __name__ == "__main__":
    main()
