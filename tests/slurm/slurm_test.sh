#!/usr/bin/env bash
# The demo on a real one-node SLURM (Debian's slurm-wlm and munge, installed and started here as root,
# stopped again at the end): submitted with scripts/slurm/submit.sh as 3 array tasks plus the merge,
# its results must equal the one-process run's byte for byte; then a task is cancelled midway and
# the resubmission must complete with the same bytes, redoing only what was unfinished; a finished
# run submitted again redoes nothing.
#   tests/slurm/slurm_test.sh SOURCE_DIR REFERENCE_RUN
# REFERENCE_RUN: the demo run by one process (ctest's demo fixture). Exit status 77 (reported as
# skipped) with the reason when SLURM cannot be installed or started here.
set -uo pipefail
src=$(cd "$1" && pwd)
ref=$(cd "$2" && pwd)
skip() { echo "SKIPPED: $*"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }
[ "$(id -u)" -eq 0 ] || skip "installing and starting SLURM needs root"
# shellcheck source=../../scripts/lib/packages.sh
. "$src/scripts/lib/packages.sh"
install_missing slurm-wlm munge >/tmp/aff-slurm-install.log 2>&1 ||
  skip "cannot install slurm-wlm and munge: $(tail -3 /tmp/aff-slurm-install.log | tr '\n' ' ')"
work=$(mktemp -d /tmp/aff-slurm.XXXXXX)
started_munge=0
cleanup() {
  if [ -n "${SLURM_CONF:-}" ]; then
    scancel --user=root >/dev/null 2>&1
    for daemon in slurmd slurmctld; do
      [ -f "$work/$daemon.pid" ] && kill "$(cat "$work/$daemon.pid")" 2>/dev/null
    done
  fi
  if [ "$started_munge" -eq 1 ] && [ -f /run/munge/munged.pid ]; then kill "$(cat /run/munge/munged.pid)" 2>/dev/null; fi
  sleep 1
  rm -rf "$work"
}
trap cleanup EXIT

# munge: the authentication every SLURM message carries.
if ! pgrep -x munged >/dev/null; then
  [ -f /etc/munge/munge.key ] || { mungekey --create >/dev/null 2>&1 || skip "cannot create /etc/munge/munge.key"; }
  chown munge:munge /etc/munge/munge.key && chmod 400 /etc/munge/munge.key
  mkdir -p /run/munge /var/log/munge /var/lib/munge && chown munge:munge /run/munge /var/log/munge /var/lib/munge
  runuser -u munge -- /usr/sbin/munged >/dev/null 2>&1 || skip "munged does not start here"
  started_munge=1
fi

# A private cluster: its own config, ports, state and pid files, so it neither needs nor disturbs a
# SLURM the machine may already run.
node=$(slurmd -C 2>/dev/null | head -1)
cpus=$(sed -n 's/.*CPUs=\([0-9]*\).*/\1/p' <<<"$node")
memory=$(sed -n 's/.*RealMemory=\([0-9]*\).*/\1/p' <<<"$node")
[ -n "$cpus" ] && [ -n "$memory" ] || skip "slurmd -C does not describe this machine: $node"
mkdir -p "$work/state" "$work/spool"
cat >"$work/slurm.conf" <<CONF
ClusterName=afftest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
MinJobAge=3600
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$((memory * 9 / 10)) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf
slurmctld >/dev/null 2>&1 || skip "slurmctld does not start here (log: $work/slurmctld.log)"
slurmd -N localhost >/dev/null 2>&1 || skip "slurmd does not start here (log: $work/slurmd.log)"
for _ in $(seq 60); do
  sinfo -h -o %T 2>/dev/null | grep -qx idle && break
  sleep 1
done
sinfo -h -o %T 2>/dev/null | grep -qx idle || { tail -5 "$work/slurmctld.log" "$work/slurmd.log"; skip "the SLURM node did not come up"; }
echo "SLURM up: $(sinfo -h -o '%P %D %c %m %T')"

cd "$src"
submit() {  # submit RUN_FOLDER: the demo as 3 tasks + merge; sets $array and $merge
  local out
  out=$(AFF_SLURM_LOGS="$work/logs" scripts/slurm/submit.sh configs/demo.yaml 3 --cpus-per-task=1 --mem=3G \
    --time=30:00 -- "--set" "run.output=$1" --log-level warn) || fail "submit.sh failed: $out"
  echo "$out" | head -3
  array=$(sed -n 's/^array job \([0-9]*\) .*/\1/p' <<<"$out")
  merge=$(sed -n 's/^merge job \([0-9]*\) .*/\1/p' <<<"$out")
  [ -n "$array" ] && [ -n "$merge" ] || fail "submit.sh printed no job ids: $out"
}
wait_jobs() {  # until none of the given jobs is pending or running (at most 20 minutes)
  for _ in $(seq 1200); do
    [ -z "$(squeue -h -j "$1" -o %i 2>/dev/null)" ] && return 0
    sleep 1
  done
  squeue; fail "jobs $1 did not finish in 20 minutes"
}
state_of() { scontrol show job "$1" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | head -1; }
# shellcheck source=../lib/shard_checks.sh
. "$src/tests/lib/shard_checks.sh"

# 1. The demo as 3 tasks and the merge.
submit "$work/run"
wait_jobs "$array,$merge"
[ "$(state_of "$merge")" = COMPLETED ] || { cat "$work"/logs/*merge*.out; fail "merge job $merge ended $(state_of "$merge")"; }
same_as_reference "$ref" "$work/run" "3 array tasks + merge"
[ "$(field "$work/run/run.json" "len(r['merged_shards'])")" = 3 ] || fail "run.json does not list the 3 shards"
trained_once "$work/run" 3 5
echo "ok: the shared stages ran once (5 pairs trained by one task, reused by the others)"

# 2. A task cancelled midway; the resubmission completes it. The shared stages are copied from the
# first run, so that the tasks go straight to the scenes.
mkdir -p "$work/run2"
for d in objects pairs train agglomerate agglomerate_1 agglomerate_3 manifest.json; do cp -a "$work/run/$d" "$work/run2/"; done
submit "$work/run2"
for _ in $(seq 600); do
  [ -f "$work/run2/manifest-shard-1-of-3.json" ] &&
    [ "$(field "$work/run2/manifest-shard-1-of-3.json" "'read' in r['stages']" 2>/dev/null)" = True ] && break
  sleep 0.5
done
scancel "${array}_1"
wait_jobs "$array,$merge"
[ "$(state_of "$merge")" != COMPLETED ] || fail "the merge ran although task 1 was cancelled"
[ "$(field "$work/run2/run-shard-1-of-3.json" "r['exit_status']")" = None ] || fail "task 1 finished before it was cancelled; the test did not kill it midway"
echo "ok: task 1 cancelled midway, the merge did not run"
submit "$work/run2"
wait_jobs "$array,$merge"
[ "$(state_of "$merge")" = COMPLETED ] || { cat "$work"/logs/*merge*.out; fail "resubmitted merge job $merge ended $(state_of "$merge")"; }
same_as_reference "$ref" "$work/run2" "resubmission after a cancelled task"
redone=$(field "$work/run2/run-shard-0-of-3.json" "sum(s['items']['done'] for s in r['stages'])")
[ "$redone" = 0 ] || fail "the resubmitted task 0 redid $redone items (it had finished)"
reread=$(field "$work/run2/run-shard-1-of-3.json" "[s['items']['unchanged'] for s in r['stages'] if s['tag'] == 'read'][0]")
[ "$reread" = 1 ] || fail "the resubmitted task 1 read its scene again (it had been read before the cancel)"
echo "ok: the resubmitted task 0 redid nothing; task 1 kept its scene as read and finished the rest"

# 3. A finished run submitted again redoes nothing.
submit "$work/run"
wait_jobs "$array,$merge"
[ "$(state_of "$merge")" = COMPLETED ] || fail "the third merge job ended $(state_of "$merge")"
redone=$(field "$work/run/run.json" "sum(s['items']['done'] for s in r['stages'])")
[ "$redone" = 0 ] || fail "submitting a finished run again redid $redone items"
same_as_reference "$ref" "$work/run" "a finished run submitted again"
echo "PASS"
