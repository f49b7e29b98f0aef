#!/usr/bin/env bash
# Benchmark of prediction: test points per second on a 300K-point synthetic room for the agglomerated
# descriptor of all pairs at 0.5, 0.75 and 1 cm, each test-vector backend, the one-pair-at-a-time
# baseline, 1 to 85 pairs (paper Fig. 8) and 10K to 1M scene points, with peak memory. Trains the
# pairs first if out/train has no descriptors (configs/train.yaml, about 3 minutes). Not a test.
# Extra arguments go to the program: --tests N (test points per row, default 256), --threads N,
# --repeat N (timings per row, default 3: the median and the best are printed), --quick (the 1 cm
# delaunay rows only, the default agglomeration key and the paper's turn about).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
scripts/setup.sh
if ! ls out/train/train/*.desc >/dev/null 2>&1; then
  build/bin/run_pipeline configs/train.yaml --log-level warn
fi
build/bin/predict_bench out/train/train "$@"
