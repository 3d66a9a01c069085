#!/usr/bin/env bash
# A real one-node Slurm cluster on this machine, without systemd: munged (as user munge, its key,
# socket and seed in a temporary folder), slurmctld -D and slurmd -D, all state in that folder.
# It submits scripts/slurm/submit.sh for a small table and a small simulation, waits with a
# deadline, checks that each merged file equals a single-process run byte for byte, and tears
# everything down by PID, also on failure, then checks that no process is left behind.
#   run_slurm_test.sh MODJSCC REPOSITORY
# Exit 77 (CTest: skipped) when not root: munged must be started as user munge.
set -euo pipefail
modjscc=$(realpath "$1")
repository=$(realpath "$2")
started=$SECONDS
if ((EUID != 0)); then
  echo "skipped: starting munged as user munge needs root"
  exit 77
fi
for program in munged slurmctld slurmd sbatch squeue sinfo scancel setpriv; do
  command -v "$program" >/dev/null || { echo "missing $program (Debian: slurm-wlm munge)"; exit 1; }
done

work=$(mktemp -d /tmp/modjscc-slurm.XXXXXX)
chmod 0755 "$work"
pids=()
note() { echo "[$((SECONDS - started))s] $*"; }

# Waits up to $1 seconds for the command after it to succeed.
wait_for() {
  local deadline=$((SECONDS + $1))
  shift
  until "$@"; do
    ((SECONDS < deadline)) || return 1
    sleep 0.2
  done
}

# Live job step daemons (zombies excluded: PID 1 reaps those).
step_daemons() { ps -eo pid=,stat=,comm= | awk '$3 == "slurmstepd" && $2 !~ /^Z/ {print $1}'; }
steps_before=$(step_daemons)
no_new_step_daemons() { [[ $(step_daemons) == "$steps_before" ]]; }
queue_empty() { [[ -z $(timeout 5 squeue -h -o %i 2>/dev/null || echo unknown) ]]; }
processes_gone() { ! kill -0 "${pids[@]}" 2>/dev/null; }

teardown() {
  local status=$?
  set +e
  if ((status != 0)); then
    note "failed: daemon logs follow"
    tail -n 20 "$work"/*.log "$work"/munge/*.log 2>/dev/null
  fi
  # Jobs first: slurmd killed under a running job leaves slurmstepd behind.
  if [[ -n ${SLURM_CONF-} ]] && ((${#pids[@]} > 0)); then
    timeout 5 scancel --full --quiet --user="$(id -un)" 2>/dev/null
    wait_for 20 queue_empty || note "the queue did not empty"
  fi
  ((${#pids[@]} > 0)) && kill "${pids[@]}" 2>/dev/null
  wait_for 10 processes_gone || { kill -9 "${pids[@]}" 2>/dev/null; sleep 0.5; }
  # Anything still running from the cluster's folder (a share) or a job step daemon is a leak.
  wait_for 10 no_new_step_daemons
  local left
  left=$( (pgrep -f "$work"; comm -13 <(echo "$steps_before") <(step_daemons)) | sort -u | sed '/^$/d')
  if [[ -n $left ]]; then
    note "left behind: $(ps -o pid=,args= -p ${left//$'\n'/,})"
    kill -9 $left 2>/dev/null
    status=1
  fi
  rm -rf "$work"
  note "torn down"
  exit $status
}
trap teardown EXIT
trap 'exit 1' INT TERM

# munge: its own key, socket and seed; munged refuses root and root-owned keys.
mkdir -m 0755 "$work/munge"
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 0400 "$work/munge/munge.key"
chown -R munge: "$work/munge"
socket=$work/munge/munge.socket
# setpriv execs munged itself, so that $! is its PID.
setpriv --reuid=munge --regid=munge --init-groups munged --foreground --force \
  --key-file="$work/munge/munge.key" --socket="$socket" --pid-file="$work/munge/munged.pid" \
  --seed-file="$work/munge/munged.seed" --log-file="$work/munge/munged.log" \
  >"$work/munged.out" 2>&1 &
pids+=($!)
wait_for 10 test -S "$socket" || { note "munged did not start"; exit 1; }

# Slurm: one node, every core, a little less memory than the machine has.
node=modjscc-test-node
cpus=$(nproc)
memory=$(($(awk '/MemTotal/ {print int($2 / 1024)}' /proc/meminfo) / 2))
port=$((20000 + RANDOM % 20000))
mkdir -p "$work/state" "$work/spool"
export SLURM_CONF=$work/slurm.conf
cat >"$SLURM_CONF" <<CONF
ClusterName=modjscc-test
SlurmctldHost=$(hostname -s)(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerParameters=batch_sched_delay=0
ReturnToService=2
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -D -f "$SLURM_CONF" >"$work/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -N "$node" -f "$SLURM_CONF" >"$work/slurmd.out" 2>&1 &
pids+=($!)
node_idle() { [[ $(timeout 5 sinfo -h -n "$node" -o %T 2>/dev/null) == idle ]]; }
wait_for 30 node_idle || { note "the node did not come up"; exit 1; }
note "cluster up: $cpus CPUs, $memory MB"

# The jobs, with the provenance time fixed so that the files can be compared.
export SOURCE_DATE_EPOCH=1700000000 MODJSCC=$modjscc
table=(--snr-db 0:20:5 --px-over-pz-db 0:20:10)
simulation=(--scheme modulo --runs 4096 --horizon 20 --seed 5)
submit=$repository/scripts/slurm/submit.sh
read -r table_array table_merge < <(bash "$submit" --shards 4 --cpus-per-task 1 \
  --out "$work/table.csv" table "${table[@]}")
read -r simulation_array simulation_merge < <(bash "$submit" --shards 4 --cpus-per-task 1 \
  --out "$work/simulation.csv" simulate "${simulation[@]}")
note "submitted arrays $table_array, $simulation_array and merges $table_merge, $simulation_merge"

# Meanwhile the same jobs in one process each.
OMP_NUM_THREADS=1 "$modjscc" table "${table[@]}" --quiet --out "$work/table-whole.csv"
OMP_NUM_THREADS=1 "$modjscc" simulate "${simulation[@]}" --quiet --out "$work/simulation-whole.csv"

both_merged() { [[ -s $work/table.csv && -s $work/simulation.csv ]] && queue_empty; }
if ! wait_for 180 both_merged; then
  note "the jobs did not finish in 180 s; queue:"
  timeout 5 squeue
  tail -n 5 "$work"/*.parts/*.log
  exit 1
fi
note "all jobs done"
for result in table simulation; do
  if ! cmp "$work/$result.csv" "$work/$result-whole.csv"; then
    note "$result: the merged file differs from one process's"
    diff "$work/$result.csv" "$work/$result-whole.csv" | head -n 10
    exit 1
  fi
  note "$result: merged from 4 shares, equal to one process byte for byte"
done
grep -h "merged 4 parts" "$work"/*.parts/*merge.log
