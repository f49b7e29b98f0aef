#!/usr/bin/env bash
# Submits CONFIG to SLURM as an array of N tasks (shard i of N each) and a merge job that starts
# once every task has succeeded, and prints the job ids.
#   scripts/slurm/submit.sh CONFIG N [sbatch options] [-- run_pipeline options]
# Run it from the folder the config's relative paths are relative to, on a filesystem every node
# sees (the run folder is shared by the tasks). sbatch options (--partition, --time, --cpus-per-task,
# --mem, --account, ...) go to both jobs and override the defaults below; run_pipeline options
# (--set KEY=VALUE, --log-level; no spaces inside one) go to every task and the merge. AFF_BIN: a
# run_pipeline other than build/bin/run_pipeline. Submitting a
# finished run again does nothing but check it; after a failed or cancelled task, submit again:
# only unfinished scenes are redone. Task logs: $AFF_SLURM_LOGS (default slurm-logs/).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
# shellcheck source=../lib/shard_args.sh
. "$root/scripts/lib/shard_args.sh"
shard_args submit "scripts/slurm/submit.sh CONFIG N [sbatch options] [-- run_pipeline options]" "$@"
shift 2
sbatch_args=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do sbatch_args+=("$1"); shift; done
[ $# -gt 0 ] && shift
pipeline_args=("$@")
for a in "${pipeline_args[@]}"; do
  case $a in
    --shard|--merge|--only|--force|--threads|--dry-run)
      echo "submit: $a is not allowed among the run_pipeline options (the jobs choose the shard, the merge and" \
           "the threads, from --cpus-per-task)" >&2
      exit 1 ;;
    *' '*) echo "submit: '$a': run_pipeline options must not contain spaces" >&2; exit 1 ;;
  esac
done
bin=${AFF_BIN:-$root/build/bin/run_pipeline}  # AFF_BIN: a run_pipeline built elsewhere
[ -x "$bin" ] || { echo "submit: $bin is not built: run scripts/setup.sh first (on a node like the compute nodes)" >&2; exit 1; }
command -v sbatch >/dev/null || { echo "submit: sbatch is not on PATH (no SLURM here?); without SLURM run scripts/run-shards.sh $config $n" >&2; exit 1; }
[ -f "$config" ] || { echo "submit: $config: no such config file" >&2; exit 1; }
# Config errors are found here, not in N tasks.
"$bin" "$config" --dry-run "${pipeline_args[@]}" >/dev/null

logs=${AFF_SLURM_LOGS:-slurm-logs}
mkdir -p "$logs"
name=aff-$(basename "$config" .yaml)
export AFF_BIN=$bin AFF_CONFIG=$(realpath "$config") AFF_SHARDS=$n AFF_ARGS="${pipeline_args[*]}"
# Defaults first: the user's options, later on the line, win.
defaults=(--cpus-per-task=2 --mem=4G --time=04:00:00 --export=ALL)
array=$(sbatch --parsable "${defaults[@]}" --job-name="$name" --array="0-$((n - 1))" --requeue \
  --output="$logs/%x-%A_%a.out" "${sbatch_args[@]}" "$root/scripts/slurm/task.sbatch")
array=${array%%;*}
merge=$(sbatch --parsable "${defaults[@]}" --job-name="$name-merge" --dependency="afterok:$array" \
  --kill-on-invalid-dep=yes --output="$logs/%x-%j.out" "${sbatch_args[@]}" "$root/scripts/slurm/merge.sbatch")
merge=${merge%%;*}
echo "array job $array ($n tasks: run_pipeline $config --shard i/$n)"
echo "merge job $merge (--merge $n, starts when every task has succeeded)"
echo "logs: $logs/$name-${array}_<i>.out, $logs/$name-merge-$merge.out"
cat <<TEXT
What the jobs need (measured on a 2-core machine; docs/cluster.md): a task about 5 min per
scene with 2 threads for configs/evaluate.yaml's 8 prediction stages (ScanNet-sized scenes, 85 pairs),
plus about 5 min in the first task for the shared stages; so --time >= 1.5 x 5 min x (scenes / $n) x
(2 / cores) + 5 min. The merge judges every scene: about 4 min per scene with 2 threads when every
score from 0.3 up is written (write_scores_from), far less without. Memory: under 1 GB per process
for scenes up to 1M points; the 4G default leaves room.
TEXT
