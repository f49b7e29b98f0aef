#!/usr/bin/env bash
# Prints the SHA-256 of every output file of a run folder (default out/demo), sorted by path, leaving
# out what records a run rather than its results: run.json, run.log, the manifests (their input keys
# change when a stage's keying does; their file hashes are the files listed here), timings (and the
# report's figures of them and its input list), and the report page and log (they carry the run's
# provenance and times).
# A refactoring that must not change results is checked by comparing this list before and after:
#   scripts/demo-checksums.sh out/demo > before.txt; ...; scripts/demo-checksums.sh out/demo | diff before.txt -
set -euo pipefail
run="${1:-out/demo}"
[ -d "$run" ] || { echo "demo-checksums: $run is not a run folder" >&2; exit 1; }
cd "$run"
find . -type f ! -name run.json ! -name run.log ! -name 'run-shard-*.log' ! -name 'manifest*.json' ! -name 'run-shard-*.json' \
  ! -name timings.json ! -path '*/timings/*' ! -name '*.partial*' ! -name report.html ! -name figures.log ! -name figures_input.json ! -name '.run*.lock' | LC_ALL=C sort | xargs -d '\n' sha256sum
