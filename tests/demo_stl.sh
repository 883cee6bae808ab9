#!/usr/bin/env bash
# ctest demo.stl: the README's `scripts/demo.sh x.stl` end to end on an STL
# mesh (the embedded elephant, decimated and written as binary STL by
# `randcuts transform`), with the build as it is (no package step).
#   demo_stl.sh OUT_DIR
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="$1"
rm -rf "$out"
mkdir -p "$out"
"$RANDCUTS_CLI" transform "$root/datasets/meshes/elephant.off" --faces 1500 -o "$out/elephant.stl"
RANDCUTS_SKIP_SETUP=1 RANDCUTS_DEMO_ARGS="-n 100 --quiet" bash "$root/scripts/demo.sh" "$out/elephant.stl" "$out/result"
expected=(partition.csv partition.ply cuts.json segmentation.seg segmentation.ply run.json partition.png segmentation.png)
if [ "${RANDCUTS_EXPECT_VIEW:-0}" = 1 ]; then expected+=(view.html); fi
for f in "${expected[@]}"; do
  if [ ! -s "$out/result/$f" ]; then
    echo "FAIL: scripts/demo.sh on STL did not write $f" >&2
    exit 1
  fi
done
echo "scripts/demo.sh on $out/elephant.stl: ${#expected[@]} outputs in $out/result"
