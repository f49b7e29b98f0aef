#!/usr/bin/env bash
# The merge job of scripts/slurm/submit.sh, started once every array task succeeded: it checks that
# every shard finished with this config, takes their records into the one manifest and runs the stages
# that need every scene (evaluation, figures, report). Exit status 2 when some scenes failed.
set -uo pipefail
: "${AFF_BIN:?set by submit.sh}" "${AFF_CONFIG:?set by submit.sh}" "${AFF_SHARDS:?set by submit.sh}"
read -r -a extra <<<"${AFF_ARGS:-}"
echo "merge of $AFF_SHARDS shards on $(hostname), ${SLURM_CPUS_PER_TASK:-1} threads"
exec "$AFF_BIN" "$AFF_CONFIG" --merge "$AFF_SHARDS" --threads "${SLURM_CPUS_PER_TASK:-1}" "${extra[@]}"
