# Shared by the set-up scripts: package installation, build, data extraction.
# Sourced, not run. Works as root or as a user with sudo.
set -euo pipefail

RANDCUTS_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
RANDCUTS_BUILD="${RANDCUTS_BUILD:-$RANDCUTS_ROOT/build}"
# Debian's interpreter has numpy and matplotlib from the packages below
# (a pyenv or venv python3 earlier on PATH may not).
RANDCUTS_PYTHON="${RANDCUTS_PYTHON:-/usr/bin/python3}"

# What the main job needs (scripts/demo.sh): the compiler, the libraries the
# program links, numpy for the pictures, Node.js for the viewer page.
RANDCUTS_DEMO_PACKAGES=(
  build-essential cmake pkg-config
  libeigen3-dev libboost-graph-dev libcgal-dev libgmp-dev libmpfr-dev libopenmesh-dev libmeshoptimizer-dev
  libcli11-dev nlohmann-json3-dev libnanoflann-dev
  python3 python3-numpy
  nodejs npm
)
# Everything else the tests, benchmarks, reports and checks need (scripts/test.sh).
RANDCUTS_TEST_PACKAGES=(
  git xz-utils
  libspectra-dev
  libgtest-dev libbenchmark-dev
  python3-matplotlib
  clang-14 libclang-rt-14-dev
  slurm-wlm munge
  pybind11-dev python3-dev python3-pytest
  chromium
  python3-open3d
)

log() { printf '[randcuts] %s\n' "$*" >&2; }

as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"
  elif command -v sudo >/dev/null 2>&1; then sudo "$@"
  else log "need root (or sudo) to run: $*"; exit 1
  fi
}

# install_packages [demo|all]: the Debian packages of the main job, or of
# everything (default), that are not installed yet; then the viewer's npm packages.
install_packages() {
  local set=("${RANDCUTS_DEMO_PACKAGES[@]}")
  [ "${1:-all}" = demo ] || set+=("${RANDCUTS_TEST_PACKAGES[@]}")
  local missing=()
  for p in "${set[@]}"; do
    # A Node.js that brings its own npm (e.g. NodeSource's nodejs, which
    # conflicts with Debian's npm package) counts as npm.
    if [ "$p" = npm ] && command -v npm >/dev/null 2>&1; then continue; fi
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    log "installing ${#missing[@]} Debian packages: ${missing[*]}"
    as_root env DEBIAN_FRONTEND=noninteractive apt-get update -qq
    # One line per package fetched, unpacked and set up: progress, not silence.
    as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}" |
      grep --line-buffered -E '^(Get:|Unpacking|Setting up)' | cut -c1-100 || true
    for p in "${missing[@]}"; do
      if [ "$p" = npm ] && command -v npm >/dev/null 2>&1; then continue; fi
      dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" ||
        { log "apt-get could not install $p"; exit 1; }
    done
  fi
  install_viewer_packages
}

# The viewer's npm packages (three.js, esbuild, playwright-core; pinned by
# viewer/package-lock.json), once per lockfile change: this step uses the
# network, the build then bundles the page offline. Without npm the build
# goes on with the viewer disabled.
install_viewer_packages() {
  local dir="$RANDCUTS_ROOT/viewer"
  local stamp="$dir/node_modules/.package-lock.json"
  if [ -f "$stamp" ] && [ "$stamp" -nt "$dir/package-lock.json" ]; then return 0; fi
  if ! command -v npm >/dev/null 2>&1; then
    log "npm not found: the viewer page will not be built"
    return 0
  fi
  log "installing the viewer's npm packages (npm ci in viewer/)"
  (cd "$dir" && npm ci --no-audit --no-fund --loglevel=error >/dev/null) ||
    log "npm ci failed: the viewer page will not be built"
}

# build_project PRESET [demo]: configure and build, with cmake's own progress
# lines ("[ 42%] Building …"), so a long build never looks hung. `demo` builds
# only the core program (RANDCUTS_FULL_PROGRAM=OFF: no baselines, registration,
# deformation, experiments or study) and the viewer page, without tests,
# benchmarks or the Python module; a later full build reuses everything it compiled.
build_project() {
  local preset="${1:-release}" scope="${2:-all}"
  local options=(-DRANDCUTS_FULL_PROGRAM=ON -DRANDCUTS_BUILD_TESTS=ON -DRANDCUTS_BUILD_BENCHMARKS=ON)
  local targets=()
  if [ "$scope" = demo ]; then
    options=(-DRANDCUTS_FULL_PROGRAM=OFF -DRANDCUTS_BUILD_TESTS=OFF -DRANDCUTS_BUILD_BENCHMARKS=OFF
             -DRANDCUTS_BUILD_PYTHON=OFF)
    targets=(--target randcuts randcuts_viewer)
  else
    # Python is on when its packages are there (CMakeLists.txt decides).
    options+=(-URANDCUTS_BUILD_PYTHON)
  fi
  if [ "$preset" = asan ]; then options=(-DRANDCUTS_FULL_PROGRAM=ON -DRANDCUTS_BUILD_TESTS=ON); fi
  log "configuring ($preset${2:+, $2})"
  cmake --preset "$preset" -S "$RANDCUTS_ROOT" "${options[@]}" >/dev/null
  log "building ($preset${2:+, $2}) with $(nproc) jobs"
  # pipefail carries cmake's status: a failing build fails the script.
  if ! cmake --build --preset "$preset" -j "$(nproc)" "${targets[@]}"; then
    log "build failed"
    exit 1
  fi
}

# Extracts the evaluation archives (read-only, not redistributable) into
# build/data. Source: $RANDCUTS_DATASETS, else ../shared/datasets beside the
# checkout. Does nothing (returns 1) when neither exists.
prepare_data() {
  local src="${RANDCUTS_DATASETS:-$RANDCUTS_ROOT/../shared/datasets}"
  local dest="$RANDCUTS_BUILD/data"
  [ -d "$src" ] || return 1
  mkdir -p "$dest"
  for archive in psb-dev.tar.xz poses.tar.xz meshcnn-seg-dev.tar.xz; do
    [ -f "$src/$archive" ] || continue
    local stamp="$dest/.$archive.extracted"
    if [ ! -f "$stamp" ] || [ "$src/$archive" -nt "$stamp" ]; then
      log "extracting $archive into $dest"
      tar -xJf "$src/$archive" -C "$dest"
      touch "$stamp"
    fi
  done
  export RANDCUTS_DATA_DIR="$dest"
}
