#!/usr/bin/env bash
# Quick start, command 1: install what is missing, build, and run the main job
# on the embedded default mesh (CGAL's elephant, CC0).
#   scripts/demo.sh [MESH] [OUTPUT_DIR]
source "$(dirname "$0")/common.sh"
mesh="${1:-$RANDCUTS_ROOT/datasets/meshes/elephant.off}"
out="${2:-$RANDCUTS_ROOT/out/$(basename "${mesh%.*}")}"
install_packages
build_project release
"$RANDCUTS_BUILD/bin/randcuts" run "$mesh" --out "$out"
"$RANDCUTS_PYTHON" "$RANDCUTS_ROOT/reports/render_mesh.py" "$mesh" --partition "$out/partition.csv" -o "$out/partition.png"
"$RANDCUTS_PYTHON" "$RANDCUTS_ROOT/reports/render_mesh.py" "$mesh" --seg "$out/segmentation.seg" -o "$out/segmentation.png"
log "done: results are in $out"
