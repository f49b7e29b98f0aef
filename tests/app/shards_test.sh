#!/usr/bin/env bash
# The demo as 3 local shards and the merge (scripts/run-shards.sh) gives the one-process run's
# results byte for byte, with the shared stages done once; run again, nothing is redone; a merge
# before every shard has finished, and a shard of another split beside a running one, are refused.
#   tests/app/shards_test.sh BUILD/bin/run_pipeline SOURCE_DIR REFERENCE_RUN
set -uo pipefail
bin=$1
src=$2
ref=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# shellcheck source=../lib/shard_checks.sh
. "$(dirname "$0")/../lib/shard_checks.sh"
cd "$src"
export AFF_BIN=$bin

scripts/run-shards.sh configs/demo.yaml 3 --set "run.output=$work/run" --log-level warn \
  >"$work/log.txt" 2>&1 || { tail -30 "$work/log.txt"; fail "run-shards.sh exited $?"; }
same_as_reference "$ref" "$work/run" "3 shards + merge"
trained_once "$work/run" 3 5
[ "$(field "$work/run/run.json" "[s['exit_status'] for s in r['merged_shards']]")" = "[0, 0, 0]" ] ||
  fail "the merged run.json does not list 3 finished shards"
deferred=$(field "$work/run/run-shard-0-of-3.json" "sorted(s['tag'] for s in r['stages'] if s['status'] == 'deferred')")
[ "$deferred" = "['audit', 'evaluate', 'report']" ] || fail "shard 0 deferred $deferred (expected audit, evaluate and report)"
echo "ok: the pairs trained once in all; evaluate, audit and report deferred to the merge"

scripts/run-shards.sh configs/demo.yaml 3 --set "run.output=$work/run" --log-level warn >"$work/log2.txt" 2>&1 ||
  fail "run-shards.sh again exited $?"
redone=$(field "$work/run/run.json" "sum(s['items']['done'] for s in r['stages'])")
for i in 0 1 2; do
  redone=$((redone + $(field "$work/run/run-shard-$i-of-3.json" "sum(s['items']['done'] for s in r['stages'])")))
done
[ "$redone" = 0 ] || fail "running the shards again redid $redone items"
echo "ok: run again, nothing redone"

# A shard killed midway (its record without an exit status): the merge refuses to start.
/usr/bin/python3 - "$work/run/run-shard-1-of-3.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1])); r["exit_status"] = None; json.dump(r, open(sys.argv[1], "w"))
PY
"$bin" configs/demo.yaml --set "run.output=$work/run" --merge 3 >"$work/merge.txt" 2>&1
rc=$?
[ "$rc" = 1 ] || fail "a merge with an unfinished shard exited $rc (expected 1)"
grep -qF "shard 1/3 has not finished ($work/run/run-shard-1-of-3.json has no exit status" "$work/merge.txt" ||
  { cat "$work/merge.txt"; fail "the refused merge does not say which shard"; }
echo "ok: a merge before every shard finished is refused, naming the shard"

# A shard of another split beside a running one (its lock held, as flock(1) holds it here).
flock "$work/run/.run-shard-0-of-3.lock" "$bin" configs/demo.yaml --set "run.output=$work/run" --shard 0/2 \
  >"$work/split.txt" 2>&1
[ $? = 1 ] || fail "a shard of another split started beside a running shard"
grep -qF "is in use by shard 0/3" "$work/split.txt" || { cat "$work/split.txt"; fail "the refusal does not name the running shard"; }
echo "ok: a shard of another split is refused beside a running shard"
echo PASS
