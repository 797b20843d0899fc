#!/usr/bin/env bash
# A real Slurm run of a sweep on this machine: starts munge and a single-node Slurm cluster
# (slurmctld + slurmd on loopback, its configuration and state in a folder of its own), submits
# a job array of `ajar bench --shard` (the shard from SLURM_ARRAY_TASK_ID) with sbatch, waits for
# it, and compares `ajar summary` of the shards' files with the one of an unsharded run: they must
# be the same byte for byte. Stops the daemons it started. Needs root (munged's key, slurmd) and
# Debian's slurm-wlm and munge (scripts/install-deps.sh installs them).
#
#   scripts/slurm_single_node.sh AJAR SUITE.yaml WORKDIR [TASKS]
#
# Exit 0: the tables agree; 1: they differ or a step failed (the message says which); 77: this
# machine cannot run Slurm here (not root, no slurm-wlm, or slurmd did not come up), said why.
set -euo pipefail
ajar=$(realpath "$1"); suite=$(realpath "$2"); work=$(realpath -m "$3"); tasks=${4:-4}
skip() { echo "slurm_single_node: cannot run Slurm here: $*" >&2; exit 77; }
[[ $(id -u) == 0 ]] || skip "not root (munged's key and slurmd need it)"
for tool in munged slurmctld slurmd sbatch sinfo; do
  command -v "$tool" >/dev/null || skip "no $tool (apt-get install slurm-wlm munge)"
done

rm -rf "$work"; mkdir -p "$work"/{state,spool,log,run}
host=$(hostname -s)
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
}
trap cleanup EXIT

# munge: a key of its own, its socket in the work folder.
munge_dir=$work/munge; mkdir -p "$munge_dir"
dd if=/dev/urandom of="$munge_dir/munge.key" bs=1024 count=1 status=none
chmod 711 "$munge_dir"; chmod 400 "$munge_dir/munge.key"
socket=$munge_dir/munge.socket
munged --force --foreground --key-file="$munge_dir/munge.key" --socket="$socket" \
  --pid-file="$munge_dir/munged.pid" --log-file="$work/log/munged.log" --seed-file="$munge_dir/seed" \
  > "$work/log/munged.out" 2>&1 &
pids+=($!)

# Ports off the defaults (6817/6818), so that a real cluster's daemons are not disturbed.
cat > "$work/slurm.conf" <<CONF
ClusterName=ajar-single
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/run/slurmctld.pid
SlurmdPidFile=$work/run/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=all Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf
slurmctld -D -i -f "$SLURM_CONF" > "$work/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" > "$work/log/slurmd.out" 2>&1 &
pids+=($!)
up=""
for _ in $(seq 1 60); do
  if sinfo -h -o '%T' 2>/dev/null | grep -qE '^(idle|mixed|allocated)'; then up=yes; break; fi
  sleep 1
done
if [[ -z $up ]]; then
  tail -5 "$work/log/slurmd.log" "$work/log/slurmctld.log" "$work/log/slurmd.out" >&2 || true
  skip "slurmd did not come up within 60 s (logs above)"
fi
echo "slurm_single_node: cluster up: $(sinfo -h -o '%P %D nodes %T, %c CPUs')"

cd "$work"
"$ajar" bench "$suite" --out whole.jsonl --jobs "$(nproc)" --quiet > whole.txt
cat > job.sh <<JOB
#!/usr/bin/env bash
#SBATCH --array=0-$((tasks - 1))
#SBATCH --cpus-per-task=1
#SBATCH --output=$work/log/task-%a.out
set -euo pipefail
cd "$work"
"$ajar" bench "$suite" --jobs "\$SLURM_CPUS_PER_TASK" --resume --quiet > /dev/null
JOB
sbatch --wait --parsable job.sh > job.id || { echo "slurm_single_node: the job array failed (log/task-*.out)" >&2; exit 1; }
echo "slurm_single_node: job array $(cat job.id) of $tasks tasks done"
name=$(sed -n 's/^name: *//p' "$suite" | head -1)
shards=(bench-"$name".shard-*-of-"$tasks".jsonl)
[[ ${#shards[@]} == "$tasks" ]] || { echo "slurm_single_node: ${#shards[@]} shard files, expected $tasks" >&2; exit 1; }
"$ajar" summary "${shards[@]}" > sharded.txt
"$ajar" summary whole.jsonl > unsharded.txt
if ! diff -u unsharded.txt sharded.txt; then
  echo "slurm_single_node: the shards' summary differs from the unsharded run's" >&2; exit 1
fi
echo "slurm_single_node: ajar summary of the $tasks shards equals the unsharded run's ($(wc -l < whole.jsonl) episodes)"
