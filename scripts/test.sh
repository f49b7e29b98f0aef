#!/usr/bin/env bash
# Set-up (packages and build), then the whole test suite through ctest. Extra arguments go to ctest
# (for example -R Ply to run only the PLY tests).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cd build
ctest --output-on-failure -j "${JOBS:-$(nproc)}" "$@"
