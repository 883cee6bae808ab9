#!/usr/bin/env python3
"""Segmentations on the data sets beyond the PSB: for a few models of each
set, the ground truth (as eval scored against it: ground_truth/<name>_0.seg
of the eval folder, under its protocol) beside each method's segmentation
(seg/<method>/<name>.seg), one row per model.

  fig_datasets.py --set EVAL_DIR[:NAME,NAME,...] [--set ...] [--methods mincut,mincut-auto]
                  [--per-set N] [--models-per-row M] -o OUT [--size WxH] [--up X,Y,Z]

Without names, the first N models (default 2) of the set (eval's order) that
every method segmented. Each method's segments take the colour of the
ground-truth part they overlap most, so agreeing parts look alike. Meshes come from the data set eval.json names (MeshCNN sets:
train/ or test/NAME.obj; the PSB: data/off/NAME.off; manifests: their mesh
column). Titles give the segment count and 1 - Rand Index of each panel
(results/<method>/<name>.json). Reads eval's outputs only.
"""
import argparse
import csv
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rclib import figures, meshio  # noqa: E402


def short(name, width=18):
    return name if len(name) <= width else "…" + name[-(width - 1):]


def matched_to(truth, labels):
    """`labels` renumbered so each segment takes the ground-truth label it
    overlaps most (largest segments first, each label once), so matching
    parts get the same colour; the rest get labels above the truth's."""
    import numpy as np
    out = np.empty_like(labels)
    used, spare = set(), int(truth.max()) + 1
    for seg in sorted(set(labels.tolist()), key=lambda s: -int((labels == s).sum())):
        mask = labels == seg
        counts = np.bincount(truth[mask], minlength=spare)
        choice = next((int(t) for t in np.argsort(-counts, kind="stable") if counts[t] > 0 and int(t) not in used), None)
        if choice is None:
            choice, spare = spare, spare + 1
        used.add(choice)
        out[mask] = choice
    return out


def name_key(name):
    return (0, int(name), name) if name.isdigit() else (1, 0, name)


def mesh_path(meta, name):
    d = meta["dataset"]
    root, fmt = d["root"], d.get("format", "psb")
    if fmt == "meshcnn":
        for split in ("train", "test"):
            p = os.path.join(root, split, name + ".obj")
            if os.path.exists(p):
                return p
    elif fmt == "psb":
        return os.path.join(root, "data", "off", name + ".off")
    elif fmt == "manifest":
        with open(root, newline="") as f:
            rows = [r for r in csv.reader(line for line in f if line.strip() and not line.startswith("#"))]
        header = rows[0]
        for r in rows[1:]:
            if r[header.index("id")] == name:
                p = r[header.index("mesh")]
                return p if os.path.isabs(p) else os.path.join(os.path.dirname(root), p)
    raise SystemExit(f"{root}: no mesh for model {name}")


def result(eval_dir, method, name):
    p = os.path.join(eval_dir, "results", method, name + ".json")
    if not os.path.exists(p):
        return None
    with open(p) as f:
        return json.load(f)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--set", action="append", required=True, metavar="EVAL_DIR[:NAMES]")
    p.add_argument("--methods", default="mincut", help="comma-separated eval rows beside the ground truth")
    p.add_argument("--per-set", type=int, default=2, help="models per set when the set names none")
    p.add_argument("--pick", choices=["first", "spread"], default="first",
                   help="first: the first models in eval's order; spread: the models at evenly spaced quantiles "
                        "of the first method's 1 - RI (10th to 90th percentile: a good, a typical, a poor one)")
    p.add_argument("--models-per-row", type=int, default=1, help="models side by side in one row of the figure")
    figures.add_panel_options(p)
    a = p.parse_args(argv)
    up, size = figures.panel_options(a)
    methods = [m for m in a.methods.split(",") if m]
    panels, titles, metas = [], [], []
    for spec in a.set:
        eval_dir, _, names = spec.partition(":")
        meta_path = os.path.join(eval_dir, "eval.json")
        with open(meta_path) as f:
            meta = json.load(f)
        metas.append(meta_path)
        set_name = meta["dataset"].get("name") or os.path.basename(meta["dataset"]["root"].rstrip("/"))
        if names:
            chosen = names.split(",")
        else:
            gt_dir = os.path.join(eval_dir, "ground_truth")
            candidates = sorted({f.rsplit("_", 1)[0] for f in os.listdir(gt_dir) if f.endswith("_0.seg")}, key=name_key)
            candidates = [n for n in candidates
                          if all(os.path.exists(os.path.join(eval_dir, "seg", m, n + ".seg")) for m in methods)]
            if a.pick == "spread" and methods:
                scored = [(r["metrics"]["rand_index"], name_key(n), n) for n in candidates
                          for r in [result(eval_dir, methods[0], n)] if r and not r.get("failed")]
                scored.sort()
                qs = [0.1 + 0.8 * i / max(a.per_set - 1, 1) for i in range(a.per_set)] if a.per_set > 1 else [0.5]
                chosen = list(dict.fromkeys(scored[round(q * (len(scored) - 1))][2] for q in qs))
            else:
                chosen = candidates[:a.per_set]
        for name in chosen:
            verts, faces = figures.load_mesh(mesh_path(meta, name))
            truth = meshio.read_seg(os.path.join(eval_dir, "ground_truth", name + "_0.seg"))
            panels.append(figures.seg_panel(verts, faces, truth, size=size, up=up))
            protocol = meta["dataset"].get("protocol", "as given")
            titles.append(f"{set_name} {short(name)}\nground truth, {protocol} ({truth.max() + 1})")
            for m in methods:
                labels = meshio.read_seg(os.path.join(eval_dir, "seg", m, name + ".seg"))
                panels.append(figures.seg_panel(verts, faces, matched_to(truth, labels), size=size, up=up))
                r = result(eval_dir, m, name)
                score = f", 1-RI {r['metrics']['rand_index']:.3f}" if r and not r.get("failed") else ""
                titles.append(f"{m} ({labels.max() + 1}{score})")
    figures.grid(panels, titles, (1 + len(methods)) * a.models_per_row, a.output, footer=figures.provenance(*metas),
                 panel_inches=2.6 * size[0] / 360)


if __name__ == "__main__":
    main()
