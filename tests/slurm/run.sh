#!/bin/bash
# The Slurm scripts of examples/slurm on a one-node Slurm started here: no
# systemd, no munge (auth/none), every file in a fresh folder, the daemons
# stopped at the end. examples/slurm/submit sends a job array of two tasks
# (asmplan-batch.sbatch, one product each) and the summary job after it;
# the records must be those of both products, and the summary of both.
#
#   tests/slurm/run.sh ASMPLAN_BINARY SOURCE_DIR
#
# Exit 77 (skipped) without Slurm's daemons or when not root.
set -u
bin=$(realpath "$1")
src=$(realpath "$2")
if ! command -v slurmctld > /dev/null || ! command -v slurmd > /dev/null || ! command -v sbatch > /dev/null; then
  echo "skipped: Slurm (Debian's slurm-wlm) is not installed"
  exit 77
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "skipped: a one-node Slurm starts only as root here"
  exit 77
fi

d=$(mktemp -d /tmp/asmplan-slurm-XXXXXX)
mkdir -p "$d"/{spool,state,log}
host=$(hostname -s)
memory=$(($(free -m | awk '/^Mem:/{print $2}') - 1024))
port=$((20000 + $$ % 20000))
cat > "$d/slurm.conf" << EOC
ClusterName=asmplantest
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/none
CredType=cred/none
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
DefMemPerCPU=1024
SchedulerParameters=batch_sched_delay=0
ReturnToService=2
MailProg=/bin/true
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/log/slurmctld.log
SlurmdLogFile=$d/log/slurmd.log
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
NodeName=$host CPUs=$(nproc) RealMemory=$memory State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOC
export SLURM_CONF=$d/slurm.conf

pids=()
stop() {
  [ ${#pids[@]} -gt 0 ] || return 0
  kill "${pids[@]}" 2> /dev/null
  for _ in $(seq 1 80); do
    kill -0 "${pids[@]}" 2> /dev/null || break
    sleep 0.25
  done
  kill -9 "${pids[@]}" 2> /dev/null
  pids=()
}
fail() {
  echo "FAILED: $1"
  for f in "$d"/log/*.log "$d"/*.out; do [ -f "$f" ] && { echo "--- $f"; tail -20 "$f"; }; done
  stop
  exit 1
}
trap stop EXIT

# Each daemon forks into the background and writes its pid file soon after.
daemon() {
  "$1" || fail "$1 did not start"
  for _ in $(seq 1 40); do
    [ -s "$d/$1.pid" ] && break
    sleep 0.25
  done
  [ -s "$d/$1.pid" ] || fail "$1 wrote no pid file"
  pids+=("$(cat "$d/$1.pid")")
}
daemon slurmctld
daemon slurmd
state=
for _ in $(seq 1 120); do
  state=$(sinfo -h -o %T 2> /dev/null)
  [ "$state" = idle ] && break
  sleep 0.25
done
[ "$state" = idle ] || fail "the node is $state, not idle, after 30 s"

printf '%s\n' "$src/assets/products/simple" "$src/assets/products/bolted" > "$d/list.txt"
cd "$d" || exit 1
ASMPLAN=$bin "$src/examples/slurm/submit" "$d/list.txt" "$d/runs" 2 --cpus-per-task=1 --mem=1G \
  || fail "examples/slurm/submit failed"
for _ in $(seq 1 480); do
  [ -z "$(squeue -h)" ] && break
  sleep 0.25
done
[ -z "$(squeue -h)" ] || fail "the jobs did not finish in 2 minutes"
[ -f "$d/runs/summary.md" ] || fail "the summary job wrote no summary"

lines=$(wc -l < "$d/runs/results.jsonl")
[ "$lines" -eq 2 ] || fail "results.jsonl has $lines lines, not 2"
grep -q '"product":"simple",.*"status":"ok",.*"best_cost":11,' "$d/runs/results.jsonl" || fail "no ok record of simple"
grep -q '"product":"bolted",.*"status":"ok"' "$d/runs/results.jsonl" || fail "no ok record of bolted"
grep -q '2 products: 2 ok' "$d/runs/summary.md" || fail "the summary is not of both products"
[ -f "$d/runs/summary.png" ] || fail "no summary plot"
# Each task took its own product, with its own core.
grep -q '\[1/1\] simple: ok' asmplan-batch-*_1.out || fail "task 1 did not run simple alone"
grep -q '\[1/1\] bolted: ok' asmplan-batch-*_2.out || fail "task 2 did not run bolted alone"
stop
trap - EXIT
rm -rf "$d"
echo "passed: a job array of 2 tasks and the summary job on a one-node Slurm"
