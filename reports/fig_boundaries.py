#!/usr/bin/env python3
"""Segment boundaries before and after they are placed on the input mesh
(issue 18): one row per model, the whole mesh with the close-up's square
marked, then the same close-up of every segmentation given.

  fig_boundaries.py --model MESH LABEL=SEG LABEL=SEG [LABEL=SEG ...] [--model ...] -o OUT

The close-up is centred on the largest connected set of visible faces
whose labels differ between the second and the last segmentation given (for
example before and after the band min cut), so it shows where they differ most.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rclib import figures, meshio, render  # noqa: E402


def face_adjacency(faces):
    """Pairs of faces that share an edge."""
    e = np.sort(np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1)
    owner = np.tile(np.arange(len(faces)), 3)
    key = e[:, 0].astype(np.int64) * (int(e.max()) + 1) + e[:, 1]
    order = np.argsort(key, kind="stable")
    key, owner = key[order], owner[order]
    i = np.nonzero(key[1:] == key[:-1])[0]
    return owner[i], owner[i + 1]


def largest_cluster(selected, faces, weight):
    """Face indices of the connected set of selected faces with the largest weight."""
    parent = np.arange(len(faces))

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    a, b = face_adjacency(faces)
    keep = selected[a] & selected[b]
    for u, v in zip(a[keep], b[keep]):
        ru, rv = find(u), find(v)
        if ru != rv:
            parent[ru] = rv
    ids = np.nonzero(selected)[0]
    roots = np.array([find(u) for u in ids])
    totals = {}
    for r, w in zip(roots, weight[ids]):
        totals[r] = totals.get(r, 0.0) + w
    best = max(totals, key=totals.get)
    return ids[roots == best]


def close_up_window(verts, faces, view, changed):
    """((x, y), half) around the largest changed visible cluster; None if no changed face is visible."""
    screen, _ = view.project(verts, 720, 600)
    face_buffer, _ = render.rasterize(screen, faces, 720, 600)
    visible = np.zeros(len(faces), dtype=bool)
    visible[face_buffer[face_buffer >= 0]] = True
    selected = changed & visible
    if not selected.any():
        return None
    tri = verts[faces]
    area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    cluster = largest_cluster(selected, faces, area)
    p = view.to_view(tri[cluster].mean(axis=1))[:, :2]
    w = area[cluster] / max(area[cluster].sum(), 1e-300)
    centre = (p * w[:, None]).sum(axis=0)
    extent = np.abs(p - centre).max() if len(p) else 0.0
    whole = view.to_view(verts)[:, :2]
    diagonal = np.linalg.norm(whole.max(axis=0) - whole.min(axis=0))
    return (centre[0], centre[1]), float(np.clip(1.3 * extent, 0.06 * diagonal, 0.25 * diagonal))


def mark_window(image, verts, view, window):
    """Draws the close-up's square (black, 2 px) on a whole-mesh image."""
    h, w = image.shape[:2]
    screen, span = view.project(verts, w, h)
    p = view.to_view(verts)
    lo, hi = p[:, :2].min(axis=0), p[:, :2].max(axis=0)
    mid = (lo + hi) / 2
    (cx, cy), half = window
    x0, x1 = [int(round((cx + s * half - mid[0]) / span + w / 2)) for s in (-1, 1)]
    y0, y1 = [int(round(h / 2 - (cy + s * half - mid[1]) / span)) for s in (1, -1)]
    x0, x1, y0, y1 = max(x0, 0), min(x1, w - 1), max(y0, 0), min(y1, h - 1)
    for t in range(2):
        image[max(y0 + t, 0), x0:x1 + 1] = 0
        image[min(y1 - t, h - 1), x0:x1 + 1] = 0
        image[y0:y1 + 1, max(x0 + t, 0)] = 0
        image[y0:y1 + 1, min(x1 - t, w - 1)] = 0
    return image


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--model", nargs="+", action="append", required=True, metavar="ARG", help="MESH LABEL=SEG ...")
    figures.add_panel_options(p)
    a = p.parse_args(argv)
    up, size = figures.panel_options(a)
    columns = max(len(m) for m in a.model)
    panels, titles = [], []
    for m in a.model:
        if len(m) < 3:
            raise SystemExit(f"--model {m[0]}: give at least two LABEL=SEG segmentations")
        verts, faces = figures.load_mesh(m[0])
        name = os.path.splitext(os.path.basename(m[0]))[0]
        segs = []
        for item in m[1:]:
            label, path = item.split("=", 1)
            labels = meshio.read_seg(path)
            if len(labels) != len(faces):
                raise SystemExit(f"{path}: {len(labels)} labels for {len(faces)} faces of {m[0]}")
            segs.append((label, labels))
        view = render.View(verts, faces, elevation=15.0, up=up)
        window = close_up_window(verts, faces, view, segs[1][1] != segs[-1][1])
        overview = figures.seg_panel(verts, faces, segs[-1][1], size=size, up=up)
        changed = int((segs[1][1] != segs[-1][1]).sum())
        if window is not None:
            overview = mark_window(overview, verts, view, window)
        panels.append(overview)
        titles.append(f"model {name}: {changed:,} of {len(faces):,} faces moved")
        close = render.View(verts, faces, elevation=15.0, up=up, window=window)
        for label, labels in segs:
            panels.append(figures.seg_panel(verts, faces, labels, size=size, up=up) if window is None else
                          figures.seg_panel(verts, faces, labels, size=size, view=close, boundary_strength=0.9,
                                            line_width=2))
            titles.append(f"{label}" + (" (close-up)" if window is not None else ""))
        for _ in range(columns - len(m)):
            panels.append(panels[-1] * 0 + 1)
            titles.append("")
    figures.grid(panels, titles, columns, a.output, footer=figures.provenance(*a.meta),
                 panel_inches=2.6 * size[0] / 360)


if __name__ == "__main__":
    main()
