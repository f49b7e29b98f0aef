#!/usr/bin/env bash
# Killed and resumed under load: the demo, killed with SIGKILL five times at growing intervals (in
# whatever stage each kill finds it, the machine busy with the other tests), then run to the end,
# gives the uninterrupted run's results byte for byte, leaves no temporary behind, and after every
# kill no file that the run's records list is cut short under its final name.
#   tests/app/kill_resume_test.sh BUILD/bin/run_pipeline SOURCE_DIR REFERENCE_RUN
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
run=$work/run

# Every file the manifest lists is whole: its size as recorded (the next run checks the hashes).
records_whole() {
  /usr/bin/python3 - "$run" <<'PY'
import json, os, sys
run = sys.argv[1]
path = os.path.join(run, "manifest.json")
bad = 0
if os.path.exists(path):
    for stage in json.load(open(path))["stages"].values():
        for item in stage["items"].values():
            for f in item.get("files", []):
                p = os.path.join(run, f["path"])
                if os.path.exists(p) and os.path.getsize(p) != f["bytes"]:
                    print("cut short:", p, os.path.getsize(p), "of", f["bytes"])
                    bad += 1
sys.exit(1 if bad else 0)
PY
}

kills=0
for wait in 3 7 12 18 26; do
  "$bin" configs/demo.yaml --set "run.output=$run" --log-level warn >>"$work/log.txt" 2>&1 &
  pid=$!
  sleep "$wait"
  if kill -0 "$pid" 2>/dev/null; then
    kill -KILL "$pid"
    kills=$((kills + 1))
  fi
  wait "$pid" 2>/dev/null
  records_whole || fail "after a kill at ${wait} s a recorded file is cut short"
done
[ "$kills" -ge 3 ] || fail "only $kills of the runs were still going when killed: the test did not interrupt them"
echo "ok: killed $kills times; every recorded file whole after each kill"

"$bin" configs/demo.yaml --set "run.output=$run" --log-level warn >"$work/last.txt" 2>&1 ||
  { tail -30 "$work/last.txt"; fail "the resumed run exited $?"; }
leftover=$(find "$run" -name '*.partial*' | head -5)
[ -z "$leftover" ] || fail "temporaries left after the resumed run finished: $leftover"
same_as_reference "$ref" "$run" "killed $kills times and resumed"
echo PASS
