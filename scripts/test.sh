#!/usr/bin/env bash
# Quick start, command 2: install what is missing, build, and run every test.
# Tests that need the benchmark data use ../shared/datasets (or
# $RANDCUTS_DATASETS) when present and skip with a message otherwise.
source "$(dirname "$0")/common.sh"
install_packages
build_project release
if prepare_data; then
  log "benchmark data: $RANDCUTS_DATA_DIR"
else
  log "no benchmark data found (set RANDCUTS_DATASETS); data tests will be skipped"
fi
ctest --preset release -j "$(nproc)" --timeout 1500
