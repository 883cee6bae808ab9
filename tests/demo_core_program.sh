#!/usr/bin/env bash
# ctest demo.core_program: the quick start's build (RANDCUTS_FULL_PROGRAM=OFF,
# scripts/demo.sh) configured and built on its own, then checked: the main
# job gives the full program's results byte for byte, and what it leaves out
# (baselines, register, deform, study, experiment) fails with exit 2 and a
# line saying how to build it.
#   demo_core_program.sh SOURCE_DIR BUILD_DIR FULL_RANDCUTS
set -euo pipefail
src="$1" build="$2" full="$3"
cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release -DRANDCUTS_FULL_PROGRAM=OFF -DRANDCUTS_BUILD_TESTS=OFF \
  -DRANDCUTS_BUILD_BENCHMARKS=OFF -DRANDCUTS_BUILD_PYTHON=OFF -DRANDCUTS_BUILD_VIEWER=OFF >"$build.configure.log"
cmake --build "$build" -j 2 --target randcuts >"$build.build.log"
core="$build/bin/randcuts"
fail() { echo "FAIL: $*" >&2; exit 1; }
mesh="$src/datasets/meshes/elephant.off"
out="$build/check"
rm -rf "$out"
"$core" run "$mesh" -n 40 -k 5 --seed 3 --out "$out/core" --quiet
"$full" run "$mesh" -n 40 -k 5 --seed 3 --out "$out/full" --quiet
for f in partition.csv convergence.csv segmentation.seg partition.ply segmentation.ply; do
  cmp "$out/core/$f" "$out/full/$f" || fail "core and full program differ in $f"
done
expect_not_built() {  # expect_not_built PATTERN COMMAND...
  local pattern="$1"; shift
  local status=0
  "$core" "$@" >"$out/stdout" 2>"$out/stderr" || status=$?
  [ "$status" = 2 ] || fail "'randcuts $*' exited $status, expected 2"
  grep -q "$pattern" "$out/stderr" || fail "'randcuts $*' said: $(head -c 300 "$out/stderr")"
  [ "$(wc -l <"$out/stderr")" = 1 ] || fail "'randcuts $*' printed more than one line"
}
for command in register deform study experiment; do
  expect_not_built "randcuts $command\` is not in this build.*RANDCUTS_FULL_PROGRAM=ON" "$command" a b
done
expect_not_built "method 'sdf' is a baseline.*scripts/test.sh" segment "$mesh" -m sdf -k 4 -o "$out/x.seg"
"$core" list >"$out/list.txt"
for method in mincut kmeans hierarchical mixture sdf normcuts core-extraction; do
  grep -q "^$method " "$out/list.txt" || fail "randcuts list does not name $method"
done
grep -A1 "^sdf " "$out/list.txt" | grep -q "not in this build" || fail "randcuts list does not say sdf is not built"
echo "core program in $build: same results as the full program; baselines and 4 commands say how to build them"
