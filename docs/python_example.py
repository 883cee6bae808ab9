#!/usr/bin/env python3
"""randcuts from Python: a benchmark model's partition function and
segmentation, scored against its human segmentations, drawn with the
reports' renderer (reports/rclib).

    PYTHONPATH=build/python /usr/bin/python3 docs/python_example.py --out out/example
    PYTHONPATH=build/python /usr/bin/python3 docs/python_example.py --mesh datasets/meshes/elephant.off --k 6

The benchmark model comes from RANDCUTS_DATA_DIR (scripts/prepare-data.sh);
without the data and without --mesh the script exits 77 (ctest: skipped).
"""
import argparse
import os
import sys

import numpy as np

import randcuts

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "reports"))
from rclib import render  # noqa: E402  (the numpy renderer of the figures)

SKIPPED = 77


def load(args):
    """The mesh, its human segmentations (maybe none) and the number of segments."""
    if args.mesh:
        return randcuts.read_mesh(args.mesh), [], args.k or 6
    if not randcuts.psb_dir_from_environment():
        print("no benchmark data (set RANDCUTS_DATA_DIR, see scripts/prepare-data.sh): skipped")
        sys.exit(SKIPPED)
    psb = randcuts.load_psb()
    model = psb.find(args.model)
    mesh = randcuts.read_mesh(model.mesh_path)
    humans = [randcuts.read_seg(p, mesh.num_faces) for p in model.human_segmentations]
    k = args.k or psb.segment_counts["by-model"][model.id]
    print(f"PSB model {model.id} ({model.category}): {mesh.num_faces:,} faces, {len(humans)} human segmentations")
    return mesh, humans, k


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--model", type=int, default=1, help="benchmark model id")
    ap.add_argument("--mesh", help="any mesh file instead of a benchmark model")
    ap.add_argument("--k", type=int, help="segments (default: the benchmark's count for the model, else 6)")
    ap.add_argument("--samples", type=int, default=400)
    ap.add_argument("--out", default="out/python-example")
    args = ap.parse_args()
    mesh, humans, k = load(args)

    # Partition function (paper section 4): edges (E, 2) and values (E,), the CSV rows of `randcuts partition`.
    pf = randcuts.partition_function(mesh, samples=args.samples, seed=1)
    print(f"partition function: {pf.samples_completed} samples in {pf.seconds:.2f} s, max {pf.values.max():.3f}")
    best = pf.most_consistent_cuts(top=1)[0]
    print(f"most consistent cut: consistency {best.consistency:.3f}, {len(best.edges)} edges")

    # Segmentation (paper section 7.2) on a 4K-face working mesh, labels mapped back to every face.
    labels = randcuts.segment(mesh, k=k, samples=args.samples, seed=1)
    print(f"segmentation: {labels.max() + 1} segments")
    if humans:
        ours = randcuts.compare(mesh, labels, humans)
        people = randcuts.human_consistency(mesh, humans)
        print(f"1 - Rand Index against the humans: {ours.rand_index:.3f} (humans among themselves: "
              f"{people.rand_index:.3f}); cut discrepancy {ours.cut_discrepancy:.3f}")

    # Picture: partition function (darker edges = more often cut) beside the segmentation.
    v, f = mesh.vertices, mesh.faces
    view = render.View(v, f, elevation=15.0)
    keep = pf.values >= 0.02 * pf.values.max()
    left = render.render(v, f, 480, 400, view=view, edges=pf.edges[keep],
                         edge_strength=render.partition_strength(pf.values)[keep])
    boundaries = render.segment_boundaries(f, labels)
    right = render.render(v, f, 480, 400, view=view, face_colors=randcuts.labels_to_colors(labels) / 255.0,
                          edges=boundaries, edge_strength=np.full(len(boundaries), 0.85))
    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.out, "python_example.png")
    render.save_image(np.concatenate([left, right], axis=1), path)
    randcuts.write_seg(os.path.join(args.out, "segmentation.seg"), labels)
    print(f"picture: {path}")


if __name__ == "__main__":
    main()
