#!/bin/bash
# Submit the sweep's job array and, depending on its success, the merge job, which Slurm cancels
# if a task fails (--kill-on-invalid-dep=yes) instead of leaving it pending forever.
set -euo pipefail
here=$(dirname "$0")
script="$here/sweep-array.sbatch"
# The shard count and the array are written once, in the array script; they must agree.
shards=$(sed -n 's/^SHARDS=\([0-9][0-9]*\)$/\1/p' "$script")
array=$(sed -n 's/^#SBATCH --array=\(.*\)$/\1/p' "$script")
if [ -z "$shards" ] || [ "$array" != "1-$shards" ]; then
    echo "submit.sh: $script has SHARDS=$shards but --array=$array; make them SHARDS=N and --array=1-N" >&2
    exit 2
fi
job=$(sbatch --parsable --array="1-$shards" "$script")
sbatch --dependency=afterok:"${job%%;*}" --kill-on-invalid-dep=yes "$here/merge.sbatch"
