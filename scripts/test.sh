#!/usr/bin/env bash
# Quick start, command 2: install what is missing, build, and run every test,
# twice: the release build, then the whole suite again under AddressSanitizer
# + UndefinedBehaviorSanitizer (preset asan, build-asan/; UBSan halts on the
# first report). The fuzz targets (ctest fuzz.all, ASan + UBSan themselves)
# run in the release pass only. Tests that need the benchmark data use
# ../shared/datasets (or $RANDCUTS_DATASETS) when present and are reported
# SKIPPED, never passed, otherwise.
#   RANDCUTS_SKIP_ASAN=1 scripts/test.sh    # the release pass only
source "$(dirname "$0")/common.sh"
install_packages
build_project release
if prepare_data; then
  log "benchmark data: $RANDCUTS_DATA_DIR"
else
  log "no benchmark data found (set RANDCUTS_DATASETS); data tests will be skipped"
fi
status=0
start=$SECONDS
ctest --preset release -j "$(nproc)" --timeout 1800 || status=1
log "release tests: $((SECONDS - start)) s"
if [ "${RANDCUTS_SKIP_ASAN:-0}" != 1 ]; then
  start=$SECONDS
  build_project asan
  log "sanitizer build: $((SECONDS - start)) s"
  start=$SECONDS
  ctest --preset asan -j "$(nproc)" --timeout 3600 || status=1
  log "sanitizer tests (ASan + UBSan): $((SECONDS - start)) s"
fi
exit $status
