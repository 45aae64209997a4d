#!/usr/bin/env bash
# Starts a single-node Slurm cluster on this machine (munged, slurmctld and slurmd, each with its
# own files under a temporary folder and ports of its own), runs a small study through it with
# `armswing study --backend slurm`, and checks that its table and run directories are
# byte-identical to the local backend's, timed-out points included. Stops the daemons at the end.
# Exit 0 passed, 1 failed, 77 skipped (Slurm or munge not installed, or the daemons do not start).
set -uo pipefail
armswing=$1
source_dir=$2

# Ends the test as skipped, saying why.
skip() {
  echo "SKIPPED: $*"
  exit 77
}
# Ends the test as failed, saying why.
fail() {
  echo "FAILED: $*"
  exit 1
}

for cmd in munged slurmctld slurmd sbatch squeue sinfo scontrol scancel; do
  command -v "$cmd" > /dev/null || skip "$cmd is not installed (apt-get install slurm-wlm munge)"
done

work=$(mktemp -d /tmp/armswing-slurm.XXXXXX)
chmod 755 "$work"
mkdir -p "$work/munge" "$work/state" "$work/spool" "$work/log"
chmod 755 "$work/munge"
export SLURM_CONF=$work/slurm.conf

# Stops the daemons and removes the folder.
cleanup() {
  scontrol shutdown > /dev/null 2>&1
  for pid_file in "$work/slurmd.pid" "$work/slurmctld.pid" "$work/munge/munged.pid"; do
    [ -s "$pid_file" ] && kill "$(cat "$pid_file")" 2> /dev/null
  done
  sleep 1
  for pid_file in "$work/slurmd.pid" "$work/slurmctld.pid" "$work/munge/munged.pid"; do
    [ -s "$pid_file" ] && kill -9 "$(cat "$pid_file")" 2> /dev/null
  done
  rm -rf "$work"
}
trap cleanup EXIT

# The daemons' log tails, for a skip or failure message.
logs() {
  tail -n 5 "$work"/munge/munged.log "$work"/log/*.log 2> /dev/null
}

head -c 1024 /dev/urandom > "$work/munge/munge.key"
chmod 600 "$work/munge/munge.key"
munged --key-file="$work/munge/munge.key" --socket="$work/munge/munge.sock" --log-file="$work/munge/munged.log" \
  --pid-file="$work/munge/munged.pid" --seed-file="$work/munge/munged.seed" ||
  skip "munged did not start: $(logs)"

node=$(hostname -s)
user=$(id -un)
port=$((20000 + RANDOM % 20000))
cat > "$SLURM_CONF" << CONF
ClusterName=armswingtest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
AuthInfo=socket=$work/munge/munge.sock
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
ReturnToService=2
NodeName=$node NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=2000 State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -f "$SLURM_CONF" || skip "slurmctld did not start: $(logs)"
slurmd -f "$SLURM_CONF" -N "$node" || skip "slurmd did not start: $(logs)"
for _ in $(seq 60); do
  [ "$(sinfo -h -o %T 2> /dev/null)" = idle ] && break
  sleep 0.5
done
[ "$(sinfo -h -o %T 2> /dev/null)" = idle ] || skip "the node did not come up idle ($(sinfo -h -o %T 2>&1)): $(logs)"
echo "single-node cluster up: node $node, controller port $port"

cd "$work" || fail "cannot enter $work"
study=("$armswing" study --config "$source_dir/configs/dynamic.yaml" --set gait.steps=4
       --grid gait.step_length=0.25,0.3 --no-figures)

# The script of a dry run is printed, and nothing is submitted.
"${study[@]}" --backend slurm --dry-run --out dry > dry.out 2> dry.err || fail "--dry-run exited $?: $(cat dry.err)"
grep -q '^#SBATCH --array=0-1$' dry.out || fail "--dry-run printed no job array: $(cat dry.out)"
[ -f dry/slurm/array.sbatch ] || fail "--dry-run wrote no dry/slurm/array.sbatch"
[ -z "$(squeue -h)" ] || fail "--dry-run submitted a job: $(squeue -h)"

# Two points, two array tasks, against the same points walked locally.
"${study[@]}" --backend slurm --out on_slurm || fail "the study on Slurm exited $?: $(logs)"
"${study[@]}" --backend local --out on_local || fail "the local study exited $?"
cmp on_slurm/study.csv on_local/study.csv || fail "study.csv differs between the backends"
[ "$(grep -c ',finished,' on_slurm/study.csv)" = 2 ] || fail "not 2 finished rows: $(cat on_slurm/study.csv)"
for point in on_local/points/*/; do
  id=$(basename "$point")
  for file in timeseries.csv qpos.csv config.yaml; do
    cmp "$point/$file" "on_slurm/points/$id/$file" || fail "$id/$file differs between the backends"
  done
  [ "$(cat "on_slurm/slurm/status/$id")" = 0 ] || fail "$id: exit status $(cat "on_slurm/slurm/status/$id") on Slurm"
done

# Points past a time limit, two in one array task: recorded as timed out, alike on both backends.
# 0.05 s is far below a 4-step walk's planning alone (about 0.1 s; the whole walk about 0.4 s).
"${study[@]}" --timeout 0.05 --backend slurm --points-per-task 2 --out slurm_timeout || fail "timed-out study on Slurm exited $?"
"${study[@]}" --timeout 0.05 --backend local --out local_timeout || fail "timed-out local study exited $?"
cmp slurm_timeout/study.csv local_timeout/study.csv || fail "the timed-out study.csv differs between the backends"
[ "$(grep -c ',timed_out,' slurm_timeout/study.csv)" = 2 ] || fail "not 2 timed-out rows: $(cat slurm_timeout/study.csv)"

echo "PASSED: study.csv and run directories byte-identical on Slurm and locally; timed-out points recorded alike"
