#!/usr/bin/env bash
# One share of a sharded `modjscc table`, as a task of a Slurm job array: task K of the array
# 1-N computes share K/N of the grid points and writes the part PARTS/part_K.
#   sbatch --array=1-N [--cpus-per-task=C] table.sbatch N PARTS TABLE-ARGUMENTS...
# submit.sh queues it together with the merge that waits for it.
#SBATCH --job-name=modjscc-table
#SBATCH --cpus-per-task=4
set -euo pipefail
shares=$1 parts=$2
shift 2
: "${SLURM_ARRAY_TASK_ID:?not an array task: sbatch --array=1-$shares}"
export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
part=$parts/part_$SLURM_ARRAY_TASK_ID
# Resubmitted after a failure, a share already written is kept (merge checks it) and a killed
# one resumes from its journal part_K.partial.
if [[ -s $part ]]; then echo "$part: already written"; exit 0; fi
exec "${MODJSCC:-modjscc}" table "$@" --shard "$SLURM_ARRAY_TASK_ID/$shares" --out "$part"
