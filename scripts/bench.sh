#!/usr/bin/env bash
# Set-up, then every benchmark program; extra arguments go to Google Benchmark
# (for example --benchmark_filter=Ply).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
build/bin/io_bench "$@"
build/bin/spatial_bench "$@"
