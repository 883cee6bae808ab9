# Shared by the set-up scripts: package installation, build, data extraction.
# Sourced, not run. Works as root or as a user with sudo.
set -euo pipefail

RANDCUTS_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
RANDCUTS_BUILD="${RANDCUTS_BUILD:-$RANDCUTS_ROOT/build}"
# Debian's interpreter has numpy and matplotlib from the packages below
# (a pyenv or venv python3 earlier on PATH may not).
RANDCUTS_PYTHON="${RANDCUTS_PYTHON:-/usr/bin/python3}"

RANDCUTS_PACKAGES=(
  build-essential cmake pkg-config git xz-utils
  libeigen3-dev libboost-graph-dev libcgal-dev libgmp-dev libmpfr-dev libopenmesh-dev
  libspectra-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libbenchmark-dev
  python3 python3-numpy python3-matplotlib
  libnanoflann-dev
)

log() { printf '[randcuts] %s\n' "$*" >&2; }

as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"
  elif command -v sudo >/dev/null 2>&1; then sudo "$@"
  else log "need root (or sudo) to run: $*"; exit 1
  fi
}

install_packages() {
  local missing=()
  for p in "${RANDCUTS_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then return 0; fi
  log "installing Debian packages: ${missing[*]}"
  as_root env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

build_project() {
  local preset="${1:-release}"
  if [ ! -f "$RANDCUTS_BUILD/CMakeCache.txt" ] || [ "$preset" != release ]; then
    cmake --preset "$preset" -S "$RANDCUTS_ROOT" >/dev/null
  fi
  cmake --build --preset "$preset" -j "$(nproc)" | grep -v -E '^\[ *[0-9]+%\]' || true
  test -x "$RANDCUTS_BUILD/bin/randcuts" || { log "build failed"; exit 1; }
}

# Extracts the evaluation archives (read-only, not redistributable) into
# build/data. Source: $RANDCUTS_DATASETS, else ../shared/datasets beside the
# checkout. Does nothing (returns 1) when neither exists.
prepare_data() {
  local src="${RANDCUTS_DATASETS:-$RANDCUTS_ROOT/../shared/datasets}"
  local dest="$RANDCUTS_BUILD/data"
  [ -d "$src" ] || return 1
  mkdir -p "$dest"
  for archive in psb-dev.tar.xz poses.tar.xz; do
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
