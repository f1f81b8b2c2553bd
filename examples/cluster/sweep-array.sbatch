#!/bin/bash
# One shard of a quadturn sweep per task of a Slurm job array; examples/cluster/merge.sbatch
# puts the shards back together once every task has succeeded. Submit both with submit.sh:
#
#   bash examples/cluster/submit.sh
#
# The sweep is cut into SHARDS shards, a number fixed here and shared by the array (1-SHARDS)
# and every task: task K runs every SHARDS-th cell from the K-th (`--shard K/SHARDS`) on the
# CPUs of its allocation. Because SHARDS does not come from the array's size, any subset of
# tasks can be run again, e.g. tasks 3 and 7 after a node failed:
#
#   sbatch --array=3,7 examples/cluster/sweep-array.sbatch
#
# then the merge (sbatch examples/cluster/merge.sbatch). To cut the sweep into another number
# of shards, change SHARDS here and --array below together (submit.sh reads both from here and
# refuses a mismatch). The sweep below is Fig. 7B's lateral-force panel; set SWEEP_ARGS to run
# another.
#SBATCH --job-name=quadturn-sweep
#SBATCH --array=1-8
#SBATCH --cpus-per-task=4
#SBATCH --time=01:00:00
#SBATCH --output=quadturn-sweep-%A_%a.log
set -euo pipefail

SHARDS=8
QUADTURN=${QUADTURN:-quadturn}
SWEEP_DIR=${SWEEP_DIR:-sweep-shards}
SWEEP_ARGS=${SWEEP_ARGS:---strategy lateral-force --propulsion 34:1350:40 --intensity 0:500:40 --axial-shift 1}
K=${SLURM_ARRAY_TASK_ID:?run as a Slurm array task (sbatch --array=1-$SHARDS), or set SLURM_ARRAY_TASK_ID}
if ! [ "$K" -ge 1 ] 2>/dev/null || [ "$K" -gt "$SHARDS" ]; then
    echo "quadturn-sweep: task $K is not one of the $SHARDS shards (run the array 1-$SHARDS, or a subset of it)" >&2
    exit 2
fi
# One thread per allocated CPU; rayon would otherwise take every core of the node.
export RAYON_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}

mkdir -p "$SWEEP_DIR"
# shellcheck disable=SC2086 # SWEEP_ARGS is a list of options
"$QUADTURN" sweep $SWEEP_ARGS --shard "$K/$SHARDS" --out "$SWEEP_DIR/shard-$K-of-$SHARDS.csv"
