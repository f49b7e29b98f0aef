# Sourced by scripts/run-shards.sh and scripts/slurm/submit.sh: their first two arguments.
# shard_args PROGRAM USAGE ARGS...: sets `config` and `n` (a whole number >= 2) from ARGS, or says what
# is wrong and exits with status 1; the caller then shifts 2.
shard_args() {
  local program=$1 usage=$2
  shift 2
  [ $# -ge 2 ] || { echo "usage: $usage" >&2; exit 1; }
  config=$1
  n=$2
  [[ $n =~ ^[0-9]+$ ]] && [ "$n" -ge 2 ] ||
    { echo "$program: N: '$n' is not allowed (allowed: a whole number >= 2)" >&2; exit 1; }
}
