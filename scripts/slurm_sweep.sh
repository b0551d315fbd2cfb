#!/bin/sh
# Run a vinesim sweep as a Slurm job array (docs/batch.md).
#
#   scripts/slurm_sweep.sh SWEEP.yaml OUT_DIR N [VINESIM] [-- SBATCH_OPTION...]
#       Submits an N-task array; task I runs
#         vinesim sweep SWEEP.yaml --out OUT_DIR --shard I/N --jobs $SLURM_CPUS_PER_TASK
#       and a merge job, started after every task succeeded, runs the sweep
#       once more without --shard: every run is finished, so it only resumes
#       (runs nothing) and writes the complete OUT_DIR/results.{csv,json}.
#       OUT_DIR must be on a file system all nodes see. Prints the job ids.
#
#   scripts/slurm_sweep.sh --local-cluster WORK VINESIM SWEEP.yaml N
#       Test mode (tests/batch/slurm_sweep_test.sh, root only): wipes WORK,
#       starts munged, slurmctld and slurmd for this host (ports 16817/16818,
#       key, config, state, logs and pid files in WORK), waits for the node
#       to be idle, runs the array and the merge job, waits until every job
#       COMPLETED, checks the merged results.{csv,json} against a local
#       --jobs 1 run, and on any exit stops the daemons by the pids in their
#       pid files. Every wait is bounded; a failure prints the daemon logs.
set -eu

submit() {  # SWEEP OUT N VINESIM [sbatch options...]
  sweep=$1; out=$2; n=$3; vinesim=$4; shift 4
  mkdir -p "$out/slurm"
  array=$(sbatch --parsable --array=0-$((n - 1)) --job-name=vinesim-sweep \
    --output="$out/slurm/task_%a.out" "$@" --wrap \
    "\"$vinesim\" sweep \"$sweep\" --out \"$out\" --shard \$SLURM_ARRAY_TASK_ID/$n --jobs \${SLURM_CPUS_PER_TASK:-1} --quiet") || return 1
  merge=$(sbatch --parsable --dependency=afterok:"$array" --job-name=vinesim-merge \
    --output="$out/slurm/merge.out" "$@" --wrap "\"$vinesim\" sweep \"$sweep\" --out \"$out\" --jobs 1") || return 1
  echo "$array $merge"
}

if [ "${1:-}" != "--local-cluster" ]; then
  [ $# -ge 3 ] || { echo "usage: $0 SWEEP.yaml OUT_DIR N [VINESIM] [-- SBATCH_OPTION...]" >&2; exit 2; }
  sweep=$(realpath "$1"); out=$(realpath -m "$2"); n=$3; shift 3
  vinesim=$(realpath "$(dirname "$0")/../build/bin/vinesim")
  if [ $# -gt 0 ] && [ "$1" != "--" ]; then vinesim=$(realpath "$1"); shift; fi
  [ "${1:-}" = "--" ] && shift
  submit "$sweep" "$out" "$n" "$vinesim" "$@"
  exit 0
fi

# ---- --local-cluster: a one-node Slurm on this machine, for the test -----
# Everything (munge key and socket, slurm.conf, state, logs, pid files) lives
# in WORK, so the machine's own /etc/munge, /etc/slurm and any daemons
# already running are left alone. Works in a container without systemd or
# cgroups: proctrack/linuxproc and task/none need neither.
shift
[ $# -eq 4 ] || { echo "usage: $0 --local-cluster WORK VINESIM SWEEP.yaml N" >&2; exit 2; }
[ "$(id -u)" -eq 0 ] || { echo "FAIL: --local-cluster starts munged, slurmctld and slurmd: run it as root" >&2; exit 2; }
work=$(realpath -m "$1"); vinesim=$(realpath "$2"); sweep=$(realpath "$3"); n=$4
export SLURM_CONF="$work/slurm.conf"

# alive PIDFILE NAME: prints the pid when PIDFILE names a live process called
# NAME (a pid file left by a dead daemon may name a reused pid).
alive() {
  [ -s "$1" ] || return 1
  p=$(cat "$1" 2>/dev/null) || return 1
  [ "$(cat "/proc/$p/comm" 2>/dev/null)" = "$2" ] || return 1
  echo "$p"
}

# stop_daemon PIDFILE NAME: TERM, wait up to 10 s, then KILL.
stop_daemon() {
  p=$(alive "$1" "$2") || return 0
  kill "$p" 2>/dev/null || true
  k=0
  while [ "$(cat "/proc/$p/comm" 2>/dev/null)" = "$2" ]; do
    k=$((k + 1))
    if [ $k -gt 50 ]; then kill -9 "$p" 2>/dev/null || true; break; fi
    sleep 0.2
  done
}

# Cancel what is still queued or running (when the controller is up), give
# the job steps a moment to end, then stop the daemons: slurmd, slurmctld,
# munged. Runs on every exit, also on failure or a signal.
stop() {
  if alive "$work/slurmctld.pid" slurmctld >/dev/null; then
    scancel --quiet --user=root 2>/dev/null || true
    k=0
    while squeue -h 2>/dev/null | grep -q . && [ $k -lt 20 ]; do k=$((k + 1)); sleep 0.5; done
  fi
  stop_daemon "$work/slurmd.pid" slurmd
  stop_daemon "$work/slurmctld.pid" slurmctld
  stop_daemon "$work/munge/munged.pid" munged
}

# A previous run killed before its trap ran may have left daemons behind.
stop

# Our own ports, away from a system Slurm's 6817/6818; the lock keeps two
# test clusters on one machine (e.g. two build trees) from meeting on them.
ctld_port=16817
slurmd_port=16818
lock=/tmp/vinesim-slurm-local-cluster.lock
exec 9>"$lock"
if command -v flock >/dev/null 2>&1; then
  flock -w 30 9 || { echo "FAIL: another local test cluster held $lock for 30 s" >&2; exit 1; }
fi
rm -rf "$work"
mkdir -p "$work/spool" "$work/state" "$work/munge" "$work/out"
trap stop EXIT
trap 'exit 1' INT TERM HUP

host=$(hostname -s)
cpus=$(nproc)
mem=$(awk '/MemTotal/ {print int($2 / 1024 * 0.9)}' /proc/meminfo)   # MB, a little under the total

fail() {  # message, then the logs that usually say why
  echo "FAIL: $*"
  for f in "$work/munge/munged.log" "$work/slurmctld.log" "$work/slurmd.log"; do
    [ -f "$f" ] && { echo "---- $f (last 30 lines)"; tail -n 30 "$f"; }
  done
  exit 1
}

# wait_for SECONDS WHAT COMMAND...: polls COMMAND every 0.5 s until it
# succeeds; fails naming WHAT after SECONDS of wall-clock time.
wait_for() {
  limit=$1; what=$2; shift 2
  end=$(($(date +%s) + limit))
  until "$@"; do
    [ "$(date +%s)" -lt "$end" ] || fail "$what after $limit s"
    sleep 0.5
  done
}

# munge: a fresh key and its own socket in WORK. munged is root here, so the
# key belongs to root; -f forces past its warnings about the ownership of
# the directories above WORK.
chmod 0711 "$work/munge"
if command -v mungekey >/dev/null 2>&1; then
  mungekey --create --keyfile="$work/munge/munge.key"
else
  dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 2>/dev/null
fi
chmod 0600 "$work/munge/munge.key"
socket="$work/munge/munge.socket"
munged -f 9>&- --socket="$socket" --key-file="$work/munge/munge.key" --pid-file="$work/munge/munged.pid" \
  --log-file="$work/munge/munged.log" --seed-file="$work/munge/munged.seed" || fail "munged did not start"
munge_works() { munge -S "$socket" -n 2>/dev/null | unmunge -S "$socket" >/dev/null 2>&1; }
wait_for 10 "munge -n | unmunge still fails" munge_works

# MailProg: Slurm's default /usr/bin/mail is not installed (only a logged
# error). kill_invalid_depend: when an array task fails, the merge job is
# cancelled instead of pending forever on a dependency that can never hold.
cat > "$SLURM_CONF" <<CONF
ClusterName=vinesim-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
MailProg=/bin/true
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmdSpoolDir=$work/spool
StateSaveLocation=$work/state
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
DependencyParameters=kill_invalid_depend
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF

slurmctld -f "$SLURM_CONF" 9>&- || fail "slurmctld did not start"
slurmd -f "$SLURM_CONF" 9>&- || fail "slurmd did not start"
node_idle() { [ "$(sinfo -h -n "$host" -o %t 2>/dev/null)" = idle ]; }
wait_for 30 "node $host is not idle" node_idle

ids=$(submit "$sweep" "$work/out" "$n" "$vinesim" --cpus-per-task=1) || fail "sbatch failed"
array=${ids% *}; merge=${ids#* }

# Wait until the array's tasks and the merge job all reached a final state
# (finished jobs stay visible to scontrol for MinJobAge, 300 s by default).
states() {
  { scontrol -o show job "$array"; scontrol -o show job "$merge"; } 2>/dev/null |
    sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p'
}
# All final = one record per task and the merge job (a pending array is
# listed as one record until its tasks start), none of them still active. A
# failed scontrol call lists nothing, so polling goes on.
all_final() {
  [ "$(states | wc -l)" -eq $((n + 1)) ] &&
    ! states | grep -qE '^(PENDING|CONFIGURING|RUNNING|COMPLETING|REQUEUED|RESIZING|SUSPENDED|REQUEUE_HOLD|REQUEUE_FED)$'
}
wait_for 60 "the jobs have not finished" all_final
if states | grep -qv '^COMPLETED$'; then
  for f in "$work/out/slurm/"*.out; do echo "---- $f"; cat "$f"; done
  fail "not every job COMPLETED: $(states | tr '\n' ' ')"
fi

"$vinesim" sweep "$sweep" --out "$work/local" --jobs 1 --quiet || fail "local --jobs 1 sweep failed"
for t in results.csv results.json; do
  cmp "$work/local/$t" "$work/out/$t" || fail "the job array's merged $t differs from a local run"
done
grep -q "ran 0," "$work/out/slurm/merge.out" || { cat "$work/out/slurm/merge.out"; fail "the merge job re-ran runs"; }
echo "ok: $n-task Slurm job array + merge job reproduce the local sweep"
