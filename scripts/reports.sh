#!/usr/bin/env bash
# Regenerates every figure and table under reports/out/ from a fresh checkout:
# installs and builds as needed, runs the experiments at their default size
# (--full: paper size, and the whole benchmark development half), then the
# figure and table scripts. --gallery also refreshes docs/gallery/.
#   scripts/reports.sh [--full] [--gallery]
source "$(dirname "$0")/common.sh"
args=()
for a in "$@"; do
  case "$a" in
    --full) args+=(--full) ;;
    --gallery) args+=(--gallery "$RANDCUTS_ROOT/docs/gallery") ;;
    *) log "unknown option $a (use --full, --gallery)"; exit 2 ;;
  esac
done
install_packages
build_project release
prepare_data || log "no benchmark data found (set RANDCUTS_DATASETS): figures that need it are skipped"
"$RANDCUTS_PYTHON" "$RANDCUTS_ROOT/reports/make_all.py" --randcuts "$RANDCUTS_BUILD/bin/randcuts" "${args[@]}"
