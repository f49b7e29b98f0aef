#!/usr/bin/env bash
# Set-up (packages and build, skipped when done), then run_pipeline with the given arguments, from
# the directory it was called in (relative paths in the config are relative to it):
#   scripts/run.sh configs/demo.yaml [--dry-run] [--set stages.TAG.options.KEY=VALUE] ...
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
exec "$root/build/bin/run_pipeline" "$@"
