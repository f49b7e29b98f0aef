#!/usr/bin/env bash
# Benchmark of training at the authors' densities: retrains all 85 pairs (configs/train.yaml) and
# prints seconds per pair (mean, slowest) and the wall time of the stage. Not a test.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
scripts/setup.sh
build/bin/run_pipeline configs/train.yaml --force train --log-level warn "$@"
/usr/bin/python3 - <<'PY'
import json
t = json.load(open("out/train/train/timings.json"))["pairs"]
run = json.load(open("out/train/run.json"))
wall = next(s["seconds"] for s in run["stages"] if s["tag"] == "train")
v = sorted(t.values())
print(f"pairs trained: {len(v)}; seconds per pair: mean {sum(v)/len(v):.2f}, median {v[len(v)//2]:.2f}, "
      f"slowest {v[-1]:.2f} ({max(t, key=t.get)}); stage wall time {wall:.1f} s on {run['threads']} threads")
PY
