#!/usr/bin/env bash
# The command line as a user calls it: --version, --list-stages, --help-stage, --dry-run, --set,
# config errors (message, file:line:col, exit status 1, nothing written), bad flags, and a small
# pipeline run twice (the second run skips everything).
#   tests/app/cli_test.sh BUILD/bin/run_pipeline SOURCE_DIR
set -uo pipefail
bin=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
failures=0
passes=0

check() {  # check NAME EXPECTED_STATUS EXPECTED_TEXT -- command...
  local name=$1 want=$2 text=$3
  shift 4
  "$@" >out.txt 2>&1
  local got=$?
  if [ "$got" -ne "$want" ]; then
    echo "FAIL $name: exit $got, expected $want"; cat out.txt; failures=$((failures + 1)); return
  fi
  if [ -n "$text" ] && ! grep -qF -- "$text" out.txt; then
    echo "FAIL $name: output lacks: $text"; cat out.txt; failures=$((failures + 1)); return
  fi
  passes=$((passes + 1))
}

check version 0 "openvdb 10.0.1" -- "$bin" --version
check list-stages 0 "readers.scannet  Reads ScanNet scene folders" -- "$bin" --list-stages
check help-stage 0 "  voxel_size (number, default 0.01)" -- "$bin" --help-stage readers.scannet
# The stage types as --list-stages gives them, so that adding a stage type changes no test here.
types=$("$bin" --list-stages | awk '{print $1}' | sort | paste -sd, - | sed 's/,/, /g')
[ -n "$types" ] || { echo "FAIL --list-stages listed no stage type"; failures=$((failures + 1)); }
for t in $("$bin" --list-stages | awk '{print $1}'); do
  check "help-stage-$t" 0 "$t: " -- "$bin" --help-stage "$t"
done
check help-stage-unknown 1 "error: --help-stage: 'readers.scannet2' is not a stage type (allowed: $types)" -- "$bin" --help-stage readers.scannet2
check no-config 1 "error: no config given" -- "$bin"
check missing-config 1 "nope.yaml: error: cannot read the config file" -- "$bin" nope.yaml
check bad-flag 1 "--frobnicate" -- "$bin" --frobnicate x.yaml
check bad-threads 1 "--threads" -- "$bin" --threads -3 x.yaml
check help 0 "Usage" -- "$bin" --help
mkdir -p a-folder
check config-folder 1 "a-folder: error: is a folder, not a config file" -- "$bin" a-folder
# Not regular files: a device never ends, a FIFO blocks a read until someone writes; a huge file is
# not a config. Each is named at once (timeout: a hang fails the check).
check config-device 1 "/dev/zero: error: cannot read the config file: is a device, not a regular file" -- timeout 20 "$bin" /dev/zero
mkfifo a-fifo.yaml
check config-fifo 1 "a-fifo.yaml: error: cannot read the config file: is a FIFO (named pipe), not a regular file" -- timeout 20 "$bin" a-fifo.yaml
head -c 20000000 /dev/zero >huge.yaml
check config-huge 1 "huge.yaml: error: cannot read the config file: is 20.0 MB, more than the 16.0 MB such a file may be" -- timeout 20 "$bin" huge.yaml
rm -f huge.yaml

cat >good.yaml <<'YAML'
version: 1
run: {output: run1, seed: 3}
stages:
  - tag: scenes
    type: synthesize.scenes
    options: {count: 2, room_size: [3, 3.5], resolution: 0.1}
  - tag: read
    type: readers.scannet
    options: {voxel_size: 0.05}
YAML
check dry-run 0 "  2. read (readers.scannet) <- scenes" -- "$bin" good.yaml --dry-run
check dry-run-set 0 "       voxel_size = 0.08" -- "$bin" good.yaml --dry-run --set stages.read.options.voxel_size=0.08
[ -e run1 ] && { echo "FAIL dry-run wrote run1/"; failures=$((failures + 1)); }
check set-error 1 "--set stages.read.options.voxel_size: error: stage 'read' (readers.scannet): options.voxel_size: 5 is out of range (allowed: a number >= 0.0001 and <= 1)" -- "$bin" good.yaml --set stages.read.options.voxel_size=5
check only-unknown 1 "--only: error: 'raed' is not a stage tag (allowed: scenes, read); did you mean 'read'?" -- "$bin" good.yaml --only raed
check shard-bad 1 "error: --shard: '3/2' is not allowed (allowed: I/N with N >= 1 and 0 <= I < N, e.g. 0/4)" -- "$bin" good.yaml --shard 3/2

cat >bad.yaml <<'YAML'
version: 1
run: {output: badrun}
stages:
  - tag: read
    type: readers.scannet
    options:
      root: scans
      voxel_size: -1
YAML
check config-error 1 "bad.yaml:8:19: error: stage 'read' (readers.scannet): options.voxel_size: -1 is out of range (allowed: a number >= 0.0001 and <= 1)" -- "$bin" bad.yaml
grep -q "terminate\|Aborted\|what()" out.txt && { echo "FAIL config-error printed a crash"; failures=$((failures + 1)); }
[ -e badrun ] && { echo "FAIL config error wrote badrun/"; failures=$((failures + 1)); }

check run-first 0 "[read] finished in" -- "$bin" good.yaml --threads 2
check run-second 0 "[read] scene9001_00: unchanged, skipped" -- "$bin" good.yaml
check run-force 0 "[read] finished in" -- "$bin" --force read good.yaml
grep -q "2 done, 0 unchanged" out.txt || { echo "FAIL --force read did not redo read"; cat out.txt; failures=$((failures + 1)); }
check force-config-first 0 "[scenes] finished in" -- "$bin" --force good.yaml
grep -q "\[scenes\] finished in .*2 done, 0 unchanged" out.txt || { echo "FAIL --force CONFIG did not redo everything"; cat out.txt; failures=$((failures + 1)); }
check force-last 0 "[read] finished in" -- "$bin" good.yaml --force
grep -q "\[read\] finished in .*2 done, 0 unchanged" out.txt || { echo "FAIL a trailing --force did not redo everything"; cat out.txt; failures=$((failures + 1)); }
for f in run1/manifest.json run1/run.json run1/read/scene9000_00.vdb run1/read/scene9000_00_mesh.ply \
         run1/scenes/scene9000_00/scene9000_00_vh_clean_2.ply run1/scenes/scene9000_00/scene9000_00.txt; do
  [ -s "$f" ] || { echo "FAIL missing output $f"; failures=$((failures + 1)); }
done
grep -q '"git_revision"' run1/run.json || { echo "FAIL run.json lacks git_revision"; failures=$((failures + 1)); }

# A second run on a folder in use (flock holds run1's lock while the second run starts) stops before
# writing anything (flock(1) writes no holder: "unknown"; a run names itself, see run_lock_test);
# a lock file left by a finished run is no obstacle.
cp run1/manifest.json manifest-before.json
check locked 1 "error run1 is in use by another run (unknown; lock file run1/.run.lock)" -- flock run1/.run.lock "$bin" good.yaml --force
cmp -s run1/manifest.json manifest-before.json || { echo "FAIL a locked-out run changed the manifest"; failures=$((failures + 1)); }
check lock-released 0 "[read] scene9001_00: unchanged, skipped" -- "$bin" good.yaml
# An output changed in place to the same size (one byte) is noticed by its content hash and redone.
printf 'X' | dd of=run1/read/scene9000_00_mesh.ply bs=1 seek=400 conv=notrunc status=none
check same-size-change 0 "[read] scene9000_00: read/scene9000_00_mesh.ply changed since it was written (content hash); redoing" -- "$bin" good.yaml
grep -q "\[read\] finished in .*1 done, 1 unchanged" out.txt || { echo "FAIL the changed scene was not redone alone"; cat out.txt; failures=$((failures + 1)); }
# --only builds on its inputs' recorded results only while they are the recorded bytes: an input
# edited in place (to the same size) is refused, named, before anything runs; a normal run heals it.
printf 'X' | dd of=run1/scenes/scene9000_00/scene9000_00_vh_clean_2.ply bs=1 seek=400 conv=notrunc status=none
check only-changed-input 1 "--only read: its input 'scenes' is not what was recorded: scenes/scene9000_00/scene9000_00_vh_clean_2.ply changed since it was written (content hash); run without --only (or with --only scenes) to redo it" -- "$bin" good.yaml --only read --force read
check only-changed-input-healed 0 "[scenes] scene9000_00: scenes/scene9000_00/scene9000_00_vh_clean_2.ply changed since it was written (content hash); redoing" -- "$bin" good.yaml
check only-after-heal 0 "[read] finished in" -- "$bin" good.yaml --only read
# A full disk (here a file-size limit, its signal ignored so writes fail as on a full disk) fails the
# scenes with a clear message and leaves no file under a final name that is cut short, and no temporary.
cp run1/read/scene9000_00.vdb vdb-before
( trap '' XFSZ; ulimit -f 40; "$bin" good.yaml --force --only read ) >out.txt 2>&1
status=$?
[ "$status" -eq 2 ] || { echo "FAIL disk-full: exit $status, expected 2"; cat out.txt; failures=$((failures + 1)); }
grep -q "disk full" out.txt || { echo "FAIL disk-full: no message says so"; cat out.txt; failures=$((failures + 1)); }
cmp -s run1/read/scene9000_00.vdb vdb-before || { echo "FAIL disk-full: the .vdb under its final name changed"; failures=$((failures + 1)); }
ls -a run1/read | grep -q partial && { echo "FAIL disk-full left temporaries"; ls -a run1/read; failures=$((failures + 1)); }
# The same limit with its signal not ignored: the program ignores SIGXFSZ itself (the shell's default
# action kills it with no message), and OpenVDB leaves no temporary copy in $TMPDIR.
export TMPDIR="$work/tmp"
mkdir -p "$TMPDIR"
( ulimit -f 40; "$bin" good.yaml --force --only read ) >out.txt 2>&1
status=$?
[ "$status" -eq 2 ] || { echo "FAIL file-size limit: exit $status, expected 2 (153: killed by SIGXFSZ)"; cat out.txt; failures=$((failures + 1)); }
grep -q "disk full" out.txt || { echo "FAIL file-size limit: no message says so"; cat out.txt; failures=$((failures + 1)); }
[ -z "$(ls -A "$TMPDIR")" ] || { echo "FAIL file-size limit: temporaries left in TMPDIR: $(ls "$TMPDIR")"; failures=$((failures + 1)); }
unset TMPDIR
check disk-full-resume 0 "[read] finished in" -- "$bin" good.yaml
grep -q "\[read\] finished in .*2 done" out.txt || { echo "FAIL the failed scenes were not redone"; cat out.txt; failures=$((failures + 1)); }
# Stale temporaries anywhere below a stage's folder (a killed run's) are removed on the next run.
echo partial > run1/scenes/scene9000_00/.scene9000_00_vh_clean_2.ply.partial-999999999-0
check stale-removed 0 "[scenes] removed 1 temporary file left by an interrupted run" -- "$bin" good.yaml
[ -e run1/scenes/scene9000_00/.scene9000_00_vh_clean_2.ply.partial-999999999-0 ] &&
  { echo "FAIL a stale temporary in a scene folder survived"; failures=$((failures + 1)); }
# ... and in the run folder itself (a manifest being written when a run was killed).
echo partial > run1/.manifest.json.partial-999999999-0
check stale-manifest-removed 0 "removed 1 temporary file left in run1 by an interrupted run" -- "$bin" good.yaml
[ -e run1/.manifest.json.partial-999999999-0 ] && { echo "FAIL a stale manifest temporary survived"; failures=$((failures + 1)); }

# Flags before the config path.
check only-before-config 0 "[read] finished in" -- "$bin" --only read good.yaml
check set-before-config 0 "       voxel_size = 0.07" -- "$bin" --set stages.read.options.voxel_size=0.07 --dry-run good.yaml
check crash-free 1 "error:" -- "$bin" --set novalue good.yaml
grep -q "terminate\|Aborted\|what()" out.txt && { echo "FAIL --set novalue printed a crash"; failures=$((failures + 1)); }

# The shipped demo config validates.
check demo-dry-run 0 "Plan for $src/configs/demo.yaml" -- "$bin" "$src/configs/demo.yaml" --dry-run

echo "cli: $passes passed, $failures failed"
[ "$failures" -eq 0 ]
