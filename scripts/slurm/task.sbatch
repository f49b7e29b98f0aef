#!/usr/bin/env bash
# One array task of scripts/slurm/submit.sh: shard SLURM_ARRAY_TASK_ID of SLURM_ARRAY_TASK_COUNT.
# The first task to reach the shared stages (assets, training, agglomeration) does them; the others
# wait for it and reuse them. A requeued or resubmitted task redoes only its unfinished scenes.
set -uo pipefail
: "${AFF_BIN:?set by submit.sh}" "${AFF_CONFIG:?set by submit.sh}" "${AFF_SHARDS:?set by submit.sh}"
: "${SLURM_ARRAY_TASK_ID:?not an array task}"
count=${SLURM_ARRAY_TASK_COUNT:-$AFF_SHARDS}
read -r -a extra <<<"${AFF_ARGS:-}"
echo "task $SLURM_ARRAY_TASK_ID/$count on $(hostname), ${SLURM_CPUS_PER_TASK:-1} threads"
"$AFF_BIN" "$AFF_CONFIG" --shard "$SLURM_ARRAY_TASK_ID/$count" --threads "${SLURM_CPUS_PER_TASK:-1}" "${extra[@]}"
rc=$?
# 2: some scenes failed. They are listed in this task's run record and by the merge, which must still
# run (its dependency is afterok), so the task itself succeeded.
[ "$rc" -eq 2 ] && rc=0
exit "$rc"
