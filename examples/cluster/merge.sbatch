#!/bin/bash
# Merge the shards of examples/cluster/sweep-array.sbatch into one file, byte for byte what the
# unsharded sweep writes. Run after every array task has succeeded:
#
#   sbatch --dependency=afterok:<array job id> examples/cluster/merge.sbatch
#
# `quadturn merge` refuses (exit 2) a missing, duplicated, truncated or foreign shard.
#SBATCH --job-name=quadturn-merge
#SBATCH --cpus-per-task=1
#SBATCH --time=00:10:00
#SBATCH --output=quadturn-merge-%j.log
set -euo pipefail

QUADTURN=${QUADTURN:-quadturn}
SWEEP_DIR=${SWEEP_DIR:-sweep-shards}
"$QUADTURN" merge --out "$SWEEP_DIR/sweep.csv" "$SWEEP_DIR"/shard-*-of-*.csv
