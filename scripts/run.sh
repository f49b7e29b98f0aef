#!/usr/bin/env bash
# Set-up (packages and build, skipped when done), then run_pipeline with the given arguments:
#   scripts/run.sh configs/demo.yaml [--dry-run] [--set stages.TAG.options.KEY=VALUE] ...
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
exec build/bin/run_pipeline "$@"
