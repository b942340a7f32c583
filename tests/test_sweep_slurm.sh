#!/bin/sh
# `shearband sweep --slurm` against a real single-node Slurm (Debian's
# slurmctld, slurmd, slurm-client and munge), which this script starts in
# a temporary folder and stops on exit: its own munge key and socket, its
# own slurm.conf (SLURM_CONF) on ports of its own, no accounting (sacct
# then says so, and the sweep goes without it).
#   1. a sweep of 2 tiny runs submitted with --no-wait, the array waited
#      for here, then --collect: sweep.csv has both runs done, its
#      state_hash column that of each run's summary.json;
#   2. a third grid value added and --slurm again: only the new run is
#      submitted (--array=2), followed to its end and collected;
#   3. --slurm once more: nothing to submit.
# Skipped (77) where the packages are not installed. Runs as root or as
# any user (SlurmUser and SlurmdUser are the user running it: a slurmd not
# root can start only that user's jobs, which is all this needs).
# Usage: test_sweep_slurm.sh <shearband> <source dir>
set -eu
bin=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
PATH=$PATH:/usr/sbin:/sbin
for p in slurmctld slurmd munged munge sbatch squeue sinfo scancel; do
  command -v "$p" >/dev/null 2>&1 || {
    echo "skipped: $p is not installed (Debian packages slurmctld slurmd slurm-client munge)"
    exit 77
  }
done
export ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0"  # as tests/cli_test_env.sh

dir=$(mktemp -d /tmp/shearband_slurm.XXXXXX)
# munged wants every folder above its socket searchable by all, and its key
# readable by its user alone.
chmod 755 "$dir"
mkdir -p "$dir/munge" "$dir/state" "$dir/spool" "$dir/sweep"
munge_pid="" ctld_pid="" slurmd_pid=""
export SLURM_CONF="$dir/slurm.conf"
cleanup() {
  status=$?
  scancel --user="$(id -un)" >/dev/null 2>&1 || true
  for p in $slurmd_pid $ctld_pid $munge_pid; do kill "$p" 2>/dev/null || true; done
  for p in $slurmd_pid $ctld_pid $munge_pid; do wait "$p" 2>/dev/null || true; done
  if [ $status -ne 0 ] && [ $status -ne 77 ]; then
    for f in "$dir"/slurmctld.log "$dir"/slurmd.log "$dir"/sweep/*.log; do
      [ -f "$f" ] && { echo "== $f"; tail -n 20 "$f"; }
    done
  fi
  rm -rf "$dir"
  exit $status
}
trap cleanup EXIT
trap 'exit 1' INT TERM

dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 2>/dev/null
chmod 0400 "$dir/munge/munge.key"
socket="$dir/munge/munge.socket"
munged -F --socket="$socket" --key-file="$dir/munge/munge.key" --pid-file="$dir/munge/munged.pid" \
  --seed-file="$dir/munge/munged.seed" --log-file="$dir/munge/munged.log" 2>/dev/null &
munge_pid=$!
n=0
until munge -n -S "$socket" 2>/dev/null | unmunge -S "$socket" >/dev/null 2>&1; do
  n=$((n + 1))
  [ $n -lt 100 ] || { echo "munged did not come up:"; cat "$dir/munge/munged.log"; exit 1; }
  sleep 0.1
done

# Ports of our own (a machine may run a Slurm of its own on 6817/6818).
port=$((20000 + $$ % 20000))
cat >"$SLURM_CONF" <<EOF
ClusterName=shearbandtest
SlurmctldHost=localhost
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=$(id -un)
SlurmdUser=$(id -un)
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SlurmdParameters=config_overrides
ReturnToService=2
MpiDefault=none
NodeName=localhost CPUs=2 RealMemory=1024 State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -D >/dev/null 2>&1 &
ctld_pid=$!
slurmd -D -N localhost >/dev/null 2>&1 &
slurmd_pid=$!
# Up to 60 s of wall time (an sinfo can itself take seconds while the
# controller starts). A slurmd that exits at once cannot run on this
# machine (e.g. no cgroup file system at /sys/fs/cgroup, as in a bare
# chroot): skipped, with its reason.
start=$(date +%s)
until [ "$(sinfo -h -o %t 2>/dev/null)" = idle ]; do
  if ! kill -0 "$slurmd_pid" 2>/dev/null; then
    echo "skipped: slurmd could not start here:"
    grep -i error "$dir/slurmd.log" | tail -n 3
    exit 77
  fi
  [ $(($(date +%s) - start)) -lt 60 ] || { echo "the test Slurm's node did not become idle in 60 s"; sinfo 2>&1 || true; exit 1; }
  sleep 0.1
done

# A tiny case (120 discs to 1% axial strain, well under a second a run).
cd "$dir/sweep"
cat >tiny.toml <<'EOF'
[case]
name = "tiny_slurm"
kind = "biaxial"
seed = 1
[world]
local_damping = 0.5
[specimen]
kind = "random"
count = 120
width = 0.012
height = 0.024
diameter_min = 1.24e-3
diameter_max = 1.96e-3
[contact]
kn = 8e7
ks = 8e7
friction = 0.5
[contact.wall]
friction = 0.0
[contact.membrane]
kn = 8e6
ks = 8e6
friction = 0.0
[preparation]
expansion_steps = 500
friction = 0.1
[boundary]
lateral = "membrane"
pressure = 1e5
[shear]
axial_strain = 0.01
inertial_number = 1e-3
[output]
record_every = 100
energy = false
EOF
sweep_file() {
  cat >study.toml <<EOF
[sweep]
base = "tiny.toml"
name = "p{pressure}"
[grid]
boundary.pressure = [$1]
[csl]
form = "log"
[slurm]
time = "00:05:00"
cpus = 1
mem = "64M"
max_running = 2
EOF
}
# Each run's row: done, and its state_hash that of its own summary.json.
check_table() {
  rows=$(($(wc -l <out/sweep.csv) - 1))
  [ "$rows" -eq "$1" ] || { echo "sweep.csv has $rows rows, not $1:"; cat out/sweep.csv; exit 1; }
  hash_col=$(head -n 1 out/sweep.csv | tr ',' '\n' | grep -n '^state_hash$' | cut -d: -f1)
  tail -n +2 out/sweep.csv | while IFS=, read -r name status rest; do
    [ "$status" = done ] || { echo "run $name: $status"; cat "out/runs/$name/log.txt"; exit 1; }
    want=$(sed -n 's/^ *"state_hash": "\([0-9a-f]*\)".*/\1/p' "out/runs/$name/summary.json")
    have=$(grep "^$name," out/sweep.csv | cut -d, -f"$hash_col")
    [ -n "$want" ] && [ "$have" = "$want" ] || { echo "run $name: state_hash $have in sweep.csv, $want in summary.json"; exit 1; }
    grep -q "== sweep .* run $dir/sweep/tiny.toml --out $dir/sweep/out/runs/$name" "out/runs/$name/log.txt" ||
      { echo "run $name: its log does not show the run:"; cat "out/runs/$name/log.txt"; exit 1; }
  done
}

# 1. --no-wait, then the array's end waited for here, then --collect.
sweep_file "1e5, 2e5"
job=$("$bin" sweep study.toml --out out --slurm --no-wait 2>no_wait.log)
[ "$job" = "$(cat out/slurm/job_id)" ] || { echo "sbatch's job id $job is not out/slurm/job_id"; exit 1; }
grep -q '^#SBATCH --array=0-1%2$' out/slurm/array.sh || { echo "array.sh:"; cat out/slurm/array.sh; exit 1; }
grep -q '^#SBATCH --mem=64M$' out/slurm/array.sh
n=0
while [ -n "$(squeue -h -j "$job" 2>/dev/null)" ]; do
  n=$((n + 1))
  [ $n -lt 1200 ] || { echo "array $job did not end in 120 s"; squeue; exit 1; }
  sleep 0.1
done
[ -f out/slurm/task_0.out ] && [ -f out/slurm/task_1.out ] || { echo "no task output: did Slurm run them?"; exit 1; }
"$bin" sweep study.toml --out out --collect 2>collect.log || { cat collect.log; exit 1; }
check_table 2

# 2. One more grid value: only that run is submitted, followed and collected.
sweep_file "1e5, 2e5, 3e5"
"$bin" sweep study.toml --out out --slurm --poll 0.5 >follow.out 2>follow.log || { cat follow.log; exit 1; }
grep -q '^#SBATCH --array=2%2$' out/slurm/array.sh || { echo "array.sh:"; cat out/slurm/array.sh; exit 1; }
grep -q "sweep: slurm array $(cat out/slurm/job_id): 1/1 done" follow.log || { cat follow.log; exit 1; }
check_table 3
[ -f out/csl.json ] && [ -f out/report/report.md ] || { echo "no csl.json or report"; cat follow.log; exit 1; }

# 3. Nothing left to submit.
"$bin" sweep study.toml --out out --slurm 2>again.log || { cat again.log; exit 1; }
grep -q "nothing to submit" again.log || { cat again.log; exit 1; }
echo "the sweep ran as Slurm arrays, resubmitted only the new run and collected every run"
