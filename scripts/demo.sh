#!/usr/bin/env bash
# Quick start, command 1: install what is missing, build, and run the main job
# on the embedded default mesh (CGAL's elephant, CC0).
#   scripts/demo.sh [MESH] [OUTPUT_DIR]
source "$(dirname "$0")/common.sh"
mesh="${1:-$RANDCUTS_ROOT/datasets/meshes/elephant.off}"
out="${2:-$RANDCUTS_ROOT/out/$(basename "${mesh%.*}")}"
# RANDCUTS_SKIP_SETUP=1: use the build as it is (the test of this script).
if [ -z "${RANDCUTS_SKIP_SETUP:-}" ]; then
  install_packages
  build_project release
fi
# RANDCUTS_DEMO_ARGS: more options for `run`, e.g. "-n 100".
# shellcheck disable=SC2086
"$RANDCUTS_BUILD/bin/randcuts" run "$mesh" --out "$out" ${RANDCUTS_DEMO_ARGS:-}
"$RANDCUTS_PYTHON" "$RANDCUTS_ROOT/reports/render_mesh.py" "$mesh" --partition "$out/partition.csv" -o "$out/partition.png"
"$RANDCUTS_PYTHON" "$RANDCUTS_ROOT/reports/render_mesh.py" "$mesh" --seg "$out/segmentation.seg" -o "$out/segmentation.png"
if [ -f "$out/view.html" ]; then
  log "interactive viewer: $out/view.html (open it in a browser; no server needed)"
fi
log "done: results are in $out"
