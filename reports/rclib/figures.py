"""Figure assembly shared by the figure scripts: mesh panels in a grid,
saved as PNG and PDF, with a provenance footer."""
import json
import os

import numpy as np

from . import meshio, render
from .atomic import atomic_path


def mpl():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def load_mesh(path):
    verts, faces = meshio.read_mesh(path)
    return verts, faces


def pf_panel(verts, faces, pf_csv, size=(360, 300), azimuth=0.0, elevation=15.0, up=None, threshold=0.02,
             highlight=None):
    """A grey mesh with partition-function edges (or `highlight` = (edges, strength))."""
    if highlight is not None:
        edges, strength = highlight
    else:
        e, v = meshio.read_partition_csv(pf_csv)
        keep = v >= threshold * max(v.max(), 1e-12) if len(v) else np.zeros(0, bool)
        edges, strength = e[keep], render.partition_strength(v)[keep]
    view = render.View(verts, faces, azimuth=azimuth, elevation=elevation, up=up)
    return render.render(verts, faces, size[0], size[1], view=view, edges=edges, edge_strength=strength)


def seg_panel(verts, faces, labels, size=(360, 300), azimuth=0.0, elevation=15.0, up=None, view=None,
              boundary_strength=0.85, line_width=1):
    """Faces in segment colours with dark boundaries; `view` (e.g. a close-up) overrides the angles."""
    labels = np.asarray(labels)
    if len(labels) != len(faces):
        raise ValueError(f"segmentation has {len(labels)} labels for {len(faces)} faces")
    colors = render.palette(int(labels.max()) + 1)[labels]
    edges = render.segment_boundaries(faces, labels)
    view = view or render.View(verts, faces, azimuth=azimuth, elevation=elevation, up=up)
    return render.render(verts, faces, size[0], size[1], view=view, face_colors=colors, edges=edges,
                         edge_strength=np.full(len(edges), boundary_strength), line_width=line_width)


def add_panel_options(parser):
    """-o, --up, --size and --meta, shared by the mesh-panel figure scripts."""
    parser.add_argument("-o", "--output", required=True)
    parser.add_argument("--up", default="0,1,0")
    parser.add_argument("--size", default="360x300", help="panel size in pixels, WxH")
    parser.add_argument("--meta", nargs="*", default=[])


def panel_options(args):
    """(up vector, (width, height)) from the options add_panel_options added."""
    return [float(x) for x in args.up.split(",")], tuple(int(x) for x in args.size.lower().split("x"))


def grid(panels, titles, columns, out_base, suptitle=None, footer=None, panel_inches=2.6):
    """Save a grid of images as <out_base>.png and <out_base>.pdf."""
    plt = mpl()
    rows = (len(panels) + columns - 1) // columns
    fig, axes = plt.subplots(rows, columns, figsize=(panel_inches * columns, panel_inches * 0.9 * rows + 0.4),
                             squeeze=False)
    for ax in axes.ravel():
        ax.axis("off")
    for i, (img, title) in enumerate(zip(panels, titles)):
        ax = axes[i // columns][i % columns]
        ax.imshow(np.clip(img, 0, 1))
        if title:
            ax.set_title(title, fontsize=8)
    if suptitle:
        fig.suptitle(suptitle, fontsize=10)
    finish(fig, out_base, footer, top=0.97 if suptitle else 1)


def finish(fig, out_base, footer=None, bottom=0.02, top=1.0):
    """Add the provenance footer, lay out between `bottom` and `top`, save."""
    if footer:
        fig.text(0.01, 0.005, footer, fontsize=5, color="0.4")
    fig.tight_layout(rect=(0, bottom, 1, top))
    save(fig, out_base)


def save(fig, out_base):
    plt = mpl()
    os.makedirs(os.path.dirname(os.path.abspath(out_base)), exist_ok=True)
    for ext, kwargs in ((".png", {"dpi": 150}), (".pdf", {})):
        with atomic_path(out_base + ext) as tmp:
            fig.savefig(tmp, **kwargs)
    plt.close(fig)
    print(f"figure: {out_base}.png, {out_base}.pdf")


def provenance(*json_paths):
    """One line naming revision, seeds and data set from run metadata files."""
    parts = []
    for p in json_paths:
        if not p or not os.path.exists(p):
            continue
        with open(p) as f:
            j = json.load(f)
        rev = j.get("git_revision", "?")
        seed = (j.get("sampling") or {}).get("seed", (j.get("options") or {}).get("seed", j.get("config", {}).get("seed")))
        data = (j.get("dataset") or {}).get("root") or (j.get("input") or {}).get("path") or ""
        parts.append(f"rev {rev}" + (f", seed {seed}" if seed is not None else "") +
                     (f", data {os.path.basename(str(data).rstrip('/'))}" if data else ""))
    return "; ".join(dict.fromkeys(parts)) if parts else ""


def parse_group(spec, n):
    """'a:b:c' -> list of n strings (the last may contain ':' in paths? no: use '|' for lists)."""
    parts = spec.split(":", n - 1)
    if len(parts) != n:
        raise SystemExit(f"expected {n} ':'-separated fields in '{spec}'")
    return parts
