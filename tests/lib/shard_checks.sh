# Sourced by the shard tests (tests/app/shards_test.sh, tests/slurm/slurm_test.sh): checks of a sharded
# run folder against the one-process run. Needs `fail MESSAGE` and `$work` (a scratch folder).

shard_checks_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)

# field FILE EXPR: EXPR evaluated on the JSON file loaded as `r` (Debian's Python).
field() { /usr/bin/python3 -c "import json,sys; r=json.load(open(sys.argv[1])); print($2)" "$1"; }

# same_as_reference REFERENCE RUN WHAT: every result file of RUN is the reference's byte for byte.
same_as_reference() {
  local script=$shard_checks_root/scripts/demo-checksums.sh
  "$script" "$1" >"$work/ref.txt"
  "$script" "$2" >"$work/got.txt"
  diff -u "$work/ref.txt" "$work/got.txt" >"$work/diff.txt" || { head -40 "$work/diff.txt"; fail "$3: results differ from the one-process run"; }
  echo "ok: $3: $(wc -l <"$work/got.txt") output files identical to the one-process run"
}

# trained_once RUN N PAIRS: the N shards' records together trained each of the PAIRS pairs once.
trained_once() {
  local trained=0 i n
  for ((i = 0; i < $2; i++)); do
    n=$(field "$1/run-shard-$i-of-$2.json" "[s['items']['done'] for s in r['stages'] if s['tag'] == 'train'][0]")
    trained=$((trained + n))
  done
  [ "$trained" = "$3" ] || fail "the $3 pairs were trained $trained times in all (expected once each, by one shard)"
}
