#!/usr/bin/env bash
# The last step of a sharded job: merges PARTS/part_1..part_N into OUT (byte for byte the file
# one unsharded run writes). submit.sh queues it with --dependency=afterok on the array.
#   sbatch merge.sbatch N PARTS OUT
#SBATCH --job-name=modjscc-merge
#SBATCH --cpus-per-task=1
set -euo pipefail
shares=$1 parts=$2 out=$3
given=()
for ((k = 1; k <= shares; ++k)); do given+=("$parts/part_$k"); done
"${MODJSCC:-modjscc}" merge "${given[@]}" --out "$out"
echo "merged $shares parts into $out"
