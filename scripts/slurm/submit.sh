#!/usr/bin/env bash
# Queues a sharded modjscc job on Slurm from a login node, in one command: a job array of N
# shares (table.sbatch or simulate.sbatch) and a merge job that starts when every share has
# succeeded (--dependency=afterok) and is cancelled if one fails (--kill-on-invalid-dep=yes).
# The result is byte for byte the file one unsharded run writes.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

usage() {
  cat <<'TEXT'
usage: submit.sh [--shards N] [--cpus-per-task C] [--sbatch OPTION]... --out FILE
                 table|simulate ARGUMENTS...

  --shards N          array tasks, one share each (default 8); simulate: at most one per
                      1024 runs
  --cpus-per-task C   threads per share (default 4; the share sets OMP_NUM_THREADS to it)
  --sbatch OPTION     passed to both sbatch calls (repeat it), e.g. --sbatch --partition=long
                      --sbatch --time=02:00:00 --sbatch --account=ACCOUNT
  --out FILE          the merged result; the parts and the Slurm logs go in FILE.parts/
  ARGUMENTS           the command's own flags, without --out and --shard

Prints "ARRAY_JOB_ID MERGE_JOB_ID" on stdout. Submitted again with the same arguments after a
failure, it reruns only the shares whose part is missing (a killed share resumes from its
journal). Set MODJSCC to the tool's path if `modjscc` is not on the PATH of the compute nodes.
TEXT
}

refuse() {
  echo "submit.sh: error: $*" >&2
  exit 2
}

shares=8 cpus=4 out="" extra=()
while (($#)); do
  case $1 in
    --shards) shares=${2-}; shift 2 || refuse "--shards needs a value" ;;
    --cpus-per-task) cpus=${2-}; shift 2 || refuse "--cpus-per-task needs a value" ;;
    --sbatch) extra+=("${2-}"); shift 2 || refuse "--sbatch needs a value" ;;
    --out) out=${2-}; shift 2 || refuse "--out needs a value" ;;
    -h | --help) usage; exit 0 ;;
    table | simulate) break ;;
    *) refuse "unknown option '$1' (see --help)" ;;
  esac
done
(($#)) || refuse "give the command, table or simulate (see --help)"
command=$1
shift
[[ $shares =~ ^[1-9][0-9]*$ ]] || refuse "--shards is '$shares', expected a whole number >= 1"
[[ $cpus =~ ^[1-9][0-9]*$ ]] || refuse "--cpus-per-task is '$cpus', expected a whole number >= 1"
[[ -n $out ]] || refuse "--out is required: the merged result goes there"
for argument in "$@"; do
  case $argument in
    --out | --out=* | --shard | --shard=*) refuse "'$argument' is submit.sh's to set: give --out FILE before the command" ;;
  esac
done
command -v sbatch >/dev/null || refuse "sbatch not found: run this on a Slurm login node"
MODJSCC=${MODJSCC:-$(command -v modjscc || true)}
[[ -x $MODJSCC ]] || refuse "modjscc not found: put it on the PATH or set MODJSCC"
export MODJSCC=$(realpath "$MODJSCC")

out=$(realpath -m "$out")
parts=$out.parts
mkdir -p "$parts"
array=$(sbatch --parsable --array="1-$shares" --cpus-per-task="$cpus" "${extra[@]}" \
  --output="$parts/slurm-%A_%a.log" "$here/$command.sbatch" "$shares" "$parts" "$@")
array=${array%%;*}  # "ID;CLUSTER" on a federation
merge=$(sbatch --parsable --dependency="afterok:$array" --kill-on-invalid-dep=yes "${extra[@]}" \
  --output="$parts/slurm-%j-merge.log" "$here/merge.sbatch" "$shares" "$parts" "$out")
merge=${merge%%;*}
echo "submit.sh: queued $command as array $array ($shares shares x $cpus CPUs) and merge $merge;" \
  "logs in $parts, result $out" >&2
echo "$array $merge"
