#!/bin/bash
# One shard of a quadturn sweep per task of a Slurm job array; examples/cluster/merge.sbatch
# puts the shards back together once every task has succeeded. Submit both with submit.sh:
#
#   bash examples/cluster/submit.sh
#
# Task K of an array of N runs every N-th cell from the K-th (`--shard K/N`) on the CPUs of its
# allocation. The sweep below is Fig. 7B's lateral-force panel; set SWEEP_ARGS to run another.
#SBATCH --job-name=quadturn-sweep
#SBATCH --array=1-8
#SBATCH --cpus-per-task=4
#SBATCH --time=01:00:00
#SBATCH --output=quadturn-sweep-%A_%a.log
set -euo pipefail

QUADTURN=${QUADTURN:-quadturn}
SWEEP_DIR=${SWEEP_DIR:-sweep-shards}
SWEEP_ARGS=${SWEEP_ARGS:---strategy lateral-force --propulsion 34:1350:40 --intensity 0:500:40 --axial-shift 1}
K=${SLURM_ARRAY_TASK_ID:?run as a Slurm array task (sbatch --array=1-N), or set SLURM_ARRAY_TASK_ID}
N=${SLURM_ARRAY_TASK_COUNT:?the number of array tasks (Slurm sets SLURM_ARRAY_TASK_COUNT)}
# One thread per allocated CPU; rayon would otherwise take every core of the node.
export RAYON_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}

mkdir -p "$SWEEP_DIR"
# shellcheck disable=SC2086 # SWEEP_ARGS is a list of options
"$QUADTURN" sweep $SWEEP_ARGS --shard "$K/$N" --out "$SWEEP_DIR/shard-$K-of-$N.csv"
