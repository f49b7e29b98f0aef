#!/usr/bin/env bash
# Installs every Debian package the project needs (when missing; quiet when all are there), extracts
# the real CAD models (scripts/fetch-models.sh), then configures and builds Release into build/.
# Works from a bare Debian 12 as root (or with sudo).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build pkg-config git ccache ca-certificates
  libembree-dev libopenvdb-dev libboost-iostreams-dev libeigen3-dev libtbb-dev libcgal-dev
  libopenimageio-dev openimageio-tools libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev
  nlohmann-json3-dev libxxhash-dev libgtest-dev libgmock-dev libbenchmark-dev libnanoflann-dev python3-matplotlib fonts-dejavu-core chromium
)

# shellcheck source=lib/packages.sh
. scripts/lib/packages.sh
install_missing "${packages[@]}"
# The real CAD models (Sweet Home 3D's catalogue, the MuJoCo mug) that assets.objects prefers
# (source: auto), extracted into .cache/models; quiet and quick once done.
if [ ! -f .cache/models/.complete ] || [ -n "$(find configs/objects configs/furniture -newer .cache/models/.complete)" ]; then
  scripts/fetch-models.sh >/dev/null
  touch .cache/models/.complete
fi

jobs="${JOBS:-$(nproc)}"
if [ ! -f build/CMakeCache.txt ]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/tmp/affordance-configure.log 2>&1 || {
    cat /tmp/affordance-configure.log >&2
    exit 1
  }
fi
cmake --build build -j "$jobs" >/tmp/affordance-build.log 2>&1 || {
  grep -E "error|Error" -A3 /tmp/affordance-build.log | head -60 >&2
  echo "setup: build failed; full log in /tmp/affordance-build.log" >&2
  exit 1
}
