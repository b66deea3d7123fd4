#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The Slurm job-array recipe of docs/experiments.md, run for real: starts a private single-node
# Slurm on localhost (munged, slurmctld, slurmd; config, state, spool and logs in a temporary
# directory, ports of its own), submits the recipe's job array and its merge job, waits for
# them, and checks that the merged runs CSV and trace CSV are the unsharded grid's, the
# `seconds` column aside (wall time: the only column that depends on timing). The daemons it
# started are stopped on every exit, failure included.
# Usage: tests/distributed/slurm_grid.sh SABPI_BINARY
# Needs the Debian packages slurm-wlm and munge (scripts/install-deps.sh). Works as root (the
# daemons and the jobs then run as root) or as any user (they run as that user).
set -euo pipefail

die() {
  echo "slurm_grid: FAIL: $*" >&2
  exit 1
}

(($# == 1)) || die "usage: $0 SABPI_BINARY"
sabpi=$(readlink -f "$1")
[[ -x "$sabpi" ]] || die "'$1' is not an executable (the sabpi tool)"
for tool in munged mungekey munge slurmctld slurmd sbatch squeue scontrol sinfo scancel; do
  command -v "$tool" >/dev/null || die "$tool not found: run scripts/install-deps.sh (slurm-wlm, munge)"
done
here=$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")
# shellcheck source=tests/distributed/grid_common.sh
source "$here/grid_common.sh"

# Nothing from a surrounding Slurm job or cluster (this may itself run inside one).
while read -r name; do unset "$name"; done < <(env | sed -n 's/^\(SLURM_[A-Za-z0-9_]*\)=.*/\1/p')

# A short path: munged's socket path must fit a sockaddr_un (108 bytes).
tmp=$(mktemp -d "${TMPDIR:-/tmp}/sabpi-slurm.XXXXXX")
chmod 755 "$tmp" # munged wants its socket's directory searchable by all
mkdir -m 755 "$tmp/munge"
mkdir "$tmp/state" "$tmp/spool" "$tmp/log" "$tmp/work"
export SLURM_CONF="$tmp/slurm.conf"
ok=0

daemon_logs() {
  local f
  for f in "$tmp/munge/munged.log" "$tmp/log/slurmctld.log" "$tmp/log/slurmd.log"; do
    [[ -f "$f" ]] || continue
    echo "----- $f (last 40 lines)" >&2
    tail -n 40 "$f" >&2
  done
}

# Stops a daemon by the pid in its pid file: TERM, then KILL after 10 s.
stop_pid_file() {
  local file=$1 pid i
  [[ -s "$file" ]] || return 0
  pid=$(<"$file")
  for ((i = 0; i < 100; ++i)); do
    kill -0 "$pid" 2>/dev/null || return 0
    ((i == 0)) && kill -TERM "$pid" 2>/dev/null
    sleep 0.1
  done
  echo "slurm_grid: $file: pid $pid ignored SIGTERM for 10 s, killing it" >&2
  kill -KILL "$pid" 2>/dev/null || true
}

cleanup() {
  local status=$?
  set +e
  if [[ -s "$tmp/slurmctld.pid" ]] && kill -0 "$(<"$tmp/slurmctld.pid")" 2>/dev/null; then
    scancel --full --quiet --user="$(id -un)" 2>/dev/null # this cluster's jobs only (SLURM_CONF)
    scontrol shutdown >/dev/null 2>&1
  fi
  stop_pid_file "$tmp/slurmd.pid"
  stop_pid_file "$tmp/slurmctld.pid"
  stop_pid_file "$tmp/munge/munged.pid"
  if ((ok)); then
    rm -rf "$tmp"
  else
    daemon_logs
    echo "slurm_grid: files kept in $tmp" >&2
  fi
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# --- the daemons --------------------------------------------------------------------------------
# Two ports nothing listens on (a refused connection), from a random start.
free_port() {
  local p
  for ((p = $1; p < $1 + 200; ++p)); do
    if ! (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null; then
      echo "$p"
      return
    fi
  done
  die "no free port in $1..$(($1 + 199))"
}
base=$((20000 + RANDOM % 30000))
ctld_port=$(free_port "$base")
slurmd_port=$(free_port $((ctld_port + 1)))

mungekey --create --keyfile="$tmp/munge/munge.key" >/dev/null 2>&1 ||
  die "mungekey could not create $tmp/munge/munge.key"
chmod 600 "$tmp/munge/munge.key"
munged --socket="$tmp/munge/munge.socket" --key-file="$tmp/munge/munge.key" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/munge/munged.log" \
  --seed-file="$tmp/munge/munged.seed" ||
  die "munged did not start (its log follows)"
munge -S "$tmp/munge/munge.socket" -n | unmunge -S "$tmp/munge/munge.socket" >/dev/null ||
  die "munged started but a credential did not round-trip through $tmp/munge/munge.socket"

# The node as slurmd sees this machine (CPUs, sockets, cores, memory), named localhost.
hardware=$(slurmd -C | sed -n 's/^NodeName=[^ ]* //p')
[[ -n "$hardware" ]] || die "slurmd -C printed no node line"
user=$(id -un)
cat >"$SLURM_CONF" <<EOF
ClusterName=sabpitest
SlurmctldHost=localhost
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
AuthInfo=socket=$tmp/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
# No cgroups, no systemd: processes tracked through /proc, tasks not bound.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
MailProg=/bin/true
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MinJobAge=600
SchedulerParameters=batch_sched_delay=0
NodeName=localhost NodeAddr=127.0.0.1 $hardware State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF

slurmctld || die "slurmctld did not start"
slurmd -N localhost || die "slurmd did not start"
deadline=$((SECONDS + 30))
until [[ "$(sinfo -h -n localhost -o %t 2>/dev/null)" == idle ]]; do
  ((SECONDS < deadline)) ||
    die "the node is not idle 30 s after the daemons started: sinfo says '$(sinfo -h -o '%t %E' 2>&1)'"
  sleep 0.5
done
echo "slurm_grid: single-node Slurm up (slurmctld port $ctld_port, slurmd port $slurmd_port)"

# --- the recipe, scaled down ----------------------------------------------------------------------
# docs/experiments.md, "On a Slurm cluster: a job array", with the grid of grid_common.sh.
cd "$tmp/work"
mkdir -p build/bin
ln -s "$sabpi" build/bin/sabpi
cat >bench.sbatch <<EOF
#!/bin/bash
#SBATCH --job-name=sabpi-bench
#SBATCH --array=1-$GRID_SHARDS
#SBATCH --cpus-per-task=1
#SBATCH --mem=500M
#SBATCH --time=00:05:00
#SBATCH --output=logs/bench.%a.log
N=$GRID_SHARDS
./build/bin/sabpi bench ${GRID_ARGS[*]} \\
    --shard "\$SLURM_ARRAY_TASK_ID/\$N" \\
    --csv "results/runs.\$SLURM_ARRAY_TASK_ID.csv" \\
    --trace "results/trace.\$SLURM_ARRAY_TASK_ID.csv"
EOF

# docs/experiments.md quotes this file: the quote must be what the test runs.
docs="$here/../../docs/experiments.md"
quoted=$(awk '/^\*\*Tested\.\*\* `tests\/distributed\/slurm_grid.sh`/ { found = 1 }
  found && /^```/ { if (inside) exit; inside = 1; next }
  inside { print }' "$docs")
[[ "$quoted" == "$(<bench.sbatch)" ]] ||
  die "the bench.sbatch quoted in $docs (after '**Tested.**') is not the one this test runs:
$(diff <(echo "$quoted") bench.sbatch)"

mkdir -p logs results
jobid=$(sbatch --parsable bench.sbatch) || die "sbatch of the job array failed"
mergeid=$(sbatch --parsable --dependency=afterok:$jobid --kill-on-invalid-dep=yes \
  --output=logs/merge.log --wrap \
  './build/bin/sabpi bench merge -o results/runs.csv results/runs.*.csv &&
   ./build/bin/sabpi bench merge -o results/trace.csv results/trace.*.csv &&
   ./build/bin/sabpi bench plot --csv results/runs.csv --trace results/trace.csv --out plots') ||
  die "sbatch of the merge job failed"
echo "slurm_grid: submitted array job $jobid ($GRID_SHARDS tasks) and merge job $mergeid"

job_report() {
  echo "----- squeue" >&2
  squeue -j "$jobid,$mergeid" >&2 2>&1
  echo "----- scontrol show job" >&2
  scontrol -o show job "$jobid" >&2 2>&1
  scontrol -o show job "$mergeid" >&2 2>&1
  local f
  for f in logs/*; do
    [[ -f "$f" ]] || continue
    echo "----- $f" >&2
    cat "$f" >&2
  done
}

wait_seconds=120
deadline=$((SECONDS + wait_seconds))
while [[ -n "$(squeue -h -j "$jobid,$mergeid" -o %i 2>/dev/null)" ]]; do
  if ((SECONDS >= deadline)); then
    job_report
    die "the jobs had not ended $wait_seconds s after submission (squeue above)"
  fi
  sleep 0.5
done

# Every array task and the merge job completed with status 0: one line each,
# "task K STATE EXIT" or "merge STATE EXIT".
states=$( (scontrol -o show job "$jobid" && scontrol -o show job "$mergeid") | sed -n \
  -e 's/^JobId=[0-9]* ArrayJobId=[0-9]* ArrayTaskId=\([0-9]*\) .*JobState=\([A-Z_]*\) .*ExitCode=\([0-9:]*\).*/task \1 \2 \3/p' \
  -e 's/^JobId='"$mergeid"' .*JobState=\([A-Z_]*\) .*ExitCode=\([0-9:]*\).*/merge \1 \2/p' | sort)
expected=$( (for i in $(seq 1 "$GRID_SHARDS"); do echo "task $i COMPLETED 0:0"; done
  echo "merge COMPLETED 0:0") | sort)
if [[ "$states" != "$expected" ]]; then
  job_report
  die "every array task and the merge job should have COMPLETED with exit code 0:0; got:
$states"
fi
echo "slurm_grid: all $GRID_SHARDS tasks and the merge job completed"

# --- the merged grid against the unsharded one ------------------------------------------------
for i in $(seq 1 "$GRID_SHARDS"); do
  [[ -s "results/runs.$i.csv" && -s "results/trace.$i.csv" ]] ||
    { job_report; die "shard $i wrote no results/runs.$i.csv or results/trace.$i.csv"; }
done
for f in plots/values.svg plots/ratio.svg plots/anytime.svg; do
  [[ -s "$f" ]] || { job_report; die "the merge job drew no $f"; }
done
"$sabpi" bench "${GRID_ARGS[@]}" -q --csv reference.runs.csv --trace reference.trace.csv ||
  die "the unsharded grid run failed"
check_same_grid results/runs.csv reference.runs.csv "$GRID_RUNS"
check_same_grid results/trace.csv reference.trace.csv
ok=1
echo "slurm_grid: PASS: the merged job-array grid ($GRID_RUNS runs over $GRID_SHARDS tasks) is the unsharded grid, seconds aside"
