#!/bin/bash
# Submit the sweep's job array and, depending on its success, the merge job.
set -euo pipefail
here=$(dirname "$0")
array=$(sbatch --parsable "$here/sweep-array.sbatch")
sbatch --dependency=afterok:"${array%%;*}" "$here/merge.sbatch"
