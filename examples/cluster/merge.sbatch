#!/bin/bash
# Merge the shards of examples/cluster/sweep-array.sbatch into one file, byte for byte what the
# unsharded sweep writes. Submitted by submit.sh to start after every array task has succeeded:
#
#   sbatch --dependency=afterok:<array job id> --kill-on-invalid-dep=yes examples/cluster/merge.sbatch
#
# If a task fails, its dependency can never be met: --kill-on-invalid-dep=yes (also set below)
# cancels this job rather than leaving it pending forever. Rerun the failed tasks (see
# sweep-array.sbatch), then submit this job alone. `quadturn merge` refuses (exit 2) a missing,
# duplicated, truncated, edited or foreign shard, naming it.
#SBATCH --job-name=quadturn-merge
#SBATCH --cpus-per-task=1
#SBATCH --time=00:10:00
#SBATCH --kill-on-invalid-dep=yes
#SBATCH --output=quadturn-merge-%j.log
set -euo pipefail

QUADTURN=${QUADTURN:-quadturn}
SWEEP_DIR=${SWEEP_DIR:-sweep-shards}
"$QUADTURN" merge --out "$SWEEP_DIR/sweep.csv" "$SWEEP_DIR"/shard-*-of-*.csv
