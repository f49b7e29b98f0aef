#!/usr/bin/env bash
# Installs every Debian package the project needs (when missing; quiet when all are there), then
# configures and builds Release into build/. Works from a bare Debian 12 as root (or with sudo).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build pkg-config git ccache ca-certificates
  libembree-dev libopenvdb-dev libboost-iostreams-dev libeigen3-dev libtbb-dev libcgal-dev
  libopenimageio-dev openimageio-tools libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev
  nlohmann-json3-dev libxxhash-dev libgtest-dev libgmock-dev libbenchmark-dev python3-matplotlib
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}"
  sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "setup: need root or sudo to install packages" >&2; exit 1; }
    sudo=(sudo)
  fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update -q >/dev/null
  "${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}" >/tmp/affordance-setup-apt.log 2>&1 || {
    tail -20 /tmp/affordance-setup-apt.log >&2
    exit 1
  }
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
