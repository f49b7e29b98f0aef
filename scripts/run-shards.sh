#!/usr/bin/env bash
# Runs CONFIG as N shards at once on this machine (background processes sharing the cores), then the
# merge: the run folder ends as one process leaves it (same predictions and evaluation, byte for
# byte). The same split that scripts/slurm/submit.sh runs on a cluster.
#   scripts/run-shards.sh CONFIG N [--threads T] [--set ...] [--log-level ...]
# T: threads per shard (default: all cores). Exit status: the merge's (0, 2 when some
# scenes failed, listed by the merge), or the first failing shard's.
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
usage="scripts/run-shards.sh CONFIG N [--threads T] [run_pipeline options]"
# shellcheck source=lib/shard_args.sh
. "$root/scripts/lib/shard_args.sh"
shard_args run-shards "$usage" "$@"
shift 2
# Every shard may use every core: the shared stages run in one shard while the others wait, and
# on the demo here 2 shards of 2 threads took 82 s against 107 s with 1 thread each.
threads=$(nproc)
pass=()
while [ $# -gt 0 ]; do
  case $1 in
    --threads) [ $# -ge 2 ] || { echo "usage: $usage" >&2; exit 1; }; threads=$2; shift 2 ;;
    --shard|--merge|--only|--force|--dry-run)
      echo "run-shards: $1 is not allowed here (the shards and the merge choose what runs; to redo a stage, run" \
           "run_pipeline CONFIG --force TAG once without shards, or give the run another run.output)" >&2
      exit 1 ;;
    *) pass+=("$1"); shift ;;
  esac
done
# AFF_BIN: a run_pipeline built elsewhere (the tests' build); otherwise set up and build here.
if [ -n "${AFF_BIN:-}" ]; then
  bin=$AFF_BIN
else
  "$root/scripts/setup.sh"
  bin=$root/build/bin/run_pipeline
fi
# Config errors are found once, before any shard starts.
"$bin" "$config" --dry-run "${pass[@]}" >/dev/null || exit 1

logs=$(mktemp -d)
trap 'rm -rf "$logs"' EXIT
pids=()
for ((i = 0; i < n; i++)); do
  "$bin" "$config" --shard "$i/$n" --threads "$threads" "${pass[@]}" >"$logs/shard-$i.log" 2>&1 &
  pids+=($!)
done
failed=0
for ((i = 0; i < n; i++)); do
  wait "${pids[$i]}"
  rc=$?
  # 2: some scenes failed; the merge lists them and covers the rest.
  if [ "$rc" -ne 0 ] && [ "$rc" -ne 2 ]; then
    echo "run-shards: shard $i/$n failed (exit status $rc); the end of its log:" >&2
    tail -n 20 "$logs/shard-$i.log" >&2
    [ "$failed" -ne 0 ] || failed=$rc
  fi
done
[ "$failed" -eq 0 ] || exit "$failed"
"$bin" "$config" --merge "$n" --threads "$(nproc)" "${pass[@]}"
exit $?
