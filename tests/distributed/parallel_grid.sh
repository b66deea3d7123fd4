#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The GNU parallel recipe of docs/experiments.md, run for real on this machine:
#   1. `parallel -j 2` over the shards (one machine, 2 cores);
#   2. the --sshloginfile form with `:` (the local machine) as the one host, --workdir,
#      --return, --cleanup and --joblog, one shard failing on the first pass and rerun alone
#      by --resume-failed;
# each merged with `sabpi bench merge` and checked against the unsharded grid, the `seconds`
# column aside (wall time: the only column that depends on timing). Then `bench merge` must
# refuse shards of other experiments (another base seed, a time limit instead of the
# iteration limit, another version) and a shard given twice, with status 2 and a message.
# Usage: tests/distributed/parallel_grid.sh SABPI_BINARY
# Needs the Debian package parallel (scripts/install-deps.sh).
set -euo pipefail

die() {
  echo "parallel_grid: FAIL: $*" >&2
  exit 1
}

(($# == 1)) || die "usage: $0 SABPI_BINARY"
sabpi=$(readlink -f "$1")
[[ -x "$sabpi" ]] || die "'$1' is not an executable (the sabpi tool)"
command -v parallel >/dev/null || die "parallel not found: run scripts/install-deps.sh (GNU parallel)"
parallel --version 2>/dev/null | grep -q '^GNU parallel' ||
  die "'$(command -v parallel)' is not GNU parallel (moreutils has another parallel)"
here=$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")
# shellcheck source=tests/distributed/grid_common.sh
source "$here/grid_common.sh"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/sabpi-parallel.XXXXXX")
ok=0
cleanup() {
  local status=$?
  if ((ok)); then rm -rf "$tmp"; else echo "parallel_grid: files kept in $tmp" >&2; fi
  exit "$status"
}
trap cleanup EXIT
export PARALLEL_HOME="$tmp/parallel-home" # parallel's own files, not in ~/.parallel
N=$GRID_SHARDS

# The sabpi directory of the recipe: the tool at ./build/bin/sabpi.
sabpi_dir() {
  mkdir -p "$1/build/bin"
  ln -s "$sabpi" "$1/build/bin/sabpi"
}

check_plots() {
  local f
  for f in plots/values.svg plots/ratio.svg plots/anytime.svg; do
    [[ -s "$f" ]] || die "bench plot drew no $PWD/$f"
  done
}

cd "$tmp"
"$sabpi" bench "${GRID_ARGS[@]}" -q --csv reference.runs.csv --trace reference.trace.csv ||
  die "the unsharded grid run failed"

# The recipe's last lines in the current shard directory: merge, plot, and compare the merge
# with the unsharded grid.
merge_plot_and_check() {
  ./build/bin/sabpi bench merge -o runs.csv runs.*.csv
  ./build/bin/sabpi bench merge -o trace.csv trace.*.csv
  ./build/bin/sabpi bench plot --csv runs.csv --trace trace.csv --out plots >/dev/null
  check_plots
  check_same_grid runs.csv ../reference.runs.csv "$GRID_RUNS"
  check_same_grid trace.csv ../reference.trace.csv
}

# --- 1. one machine, 2 cores --------------------------------------------------------------------
echo "parallel_grid: parallel -j 2 over $N shards"
sabpi_dir "$tmp/local"
cd "$tmp/local"
parallel -j 2 ./build/bin/sabpi bench "${GRID_ARGS[@]}" \
  --shard {}/$N --csv runs.{}.csv --trace trace.{}.csv -q ::: $(seq 1 $N) </dev/null ||
  die "parallel -j 2: $? shard(s) failed"
merge_plot_and_check

# --- 2. --sshloginfile with the local machine as the host, --resume-failed ----------------------
echo "parallel_grid: parallel --sshloginfile (host ':') over $N shards, shard 2 failing once"
sabpi_dir "$tmp/ssh"
cd "$tmp/ssh"
echo ':' >hosts.txt
recipe() {
  parallel --sshloginfile hosts.txt --workdir "$tmp/ssh" --return runs.{}.csv \
    --return trace.{}.csv --cleanup --joblog bench.joblog "$@" \
    ./build/bin/sabpi bench "${GRID_ARGS[@]}" \
    --shard {}/$N --csv runs.{}.csv --trace trace.{}.csv -q ::: $(seq 1 $N) </dev/null
}
# Shard 2 cannot write its CSV (a directory is in the way): it fails, the others do not.
mkdir runs.2.csv
status=0
recipe 2>parallel.err || status=$?
((status == 1)) || {
  cat parallel.err >&2
  die "the first pass should have failed exactly one shard (parallel's status 1), got status $status"
}
grep -q -F "cannot write the CSV 'runs.2.csv'" parallel.err ||
  { cat parallel.err >&2; die "shard 2 did not fail on its CSV"; }
echo "  first pass: shard 2 failed as arranged ($(grep -F "cannot write the CSV" parallel.err))"
rmdir runs.2.csv
recipe --resume-failed 2>parallel.err ||
  { cat parallel.err >&2; die "parallel --resume-failed: status $?"; }
# The joblog: each shard ran once, shard 2 twice (failed, then 0).
log=$(tail -n +2 bench.joblog | awk -F'\t' '{print $1, $7}')
expected=$(for i in $(seq 1 $N); do
  if ((i == 2)); then echo "2 1"; else echo "$i 0"; fi
done
echo "2 0")
[[ "$(sort <<<"$log")" == "$(sort <<<"$expected")" ]] ||
  die "bench.joblog (seq, exit) should be: $(tr '\n' ';' <<<"$expected") but is: $(tr '\n' ';' <<<"$log")"
merge_plot_and_check

# --- 3. merge refuses shards of other experiments -------------------------------------------------
echo "parallel_grid: bench merge refuses mismatched shards"
cd "$tmp/local"
# expect_refusal NAME PATTERN INPUT...: merge exits 2, says PATTERN, writes no output.
expect_refusal() {
  local name=$1 pattern=$2 status=0
  shift 2
  ./build/bin/sabpi bench merge -o "refused.$name.csv" "$@" 2>"refused.$name.err" >/dev/null ||
    status=$?
  ((status == 2)) || die "merge of $name: status $status, expected 2 (stderr: $(<"refused.$name.err"))"
  grep -q -F -- "$pattern" "refused.$name.err" ||
    die "merge of $name: the message should say '$pattern', it says: $(<"refused.$name.err")"
  [[ ! -e "refused.$name.csv" ]] || die "merge of $name wrote refused.$name.csv"
  echo "  refused $name: $(head -n 1 "refused.$name.err")"
}
mismatch="shards of different experiments (settings must agree)"
# Shard 1 again with another base seed, and with a time limit instead of the iteration limit.
./build/bin/sabpi bench "${GRID_ARGS[@]}" --base-seed 2 --shard 1/$N -q \
  --csv seed.runs.csv --trace seed.trace.csv
time_args=("${GRID_ARGS[@]}")
for ((k = 0; k < ${#time_args[@]}; ++k)); do
  [[ "${time_args[k]}" == --iterations ]] && time_args[k]=--time && time_args[k + 1]=0.05
done
./build/bin/sabpi bench "${time_args[@]}" --shard 1/$N -q --csv time.runs.csv --trace time.trace.csv
# Shard 1 as another version of the tool would have written it.
sed '2,$s/,[^,]*$/,0.0.0-other/' runs.1.csv >version.runs.csv
expect_refusal base_seed "has base_seed '2'" runs.2.csv runs.3.csv seed.runs.csv
grep -q -F "$mismatch" refused.base_seed.err || die "the base_seed refusal does not say '$mismatch'"
expect_refusal base_seed_trace "has base_seed '2'" trace.2.csv trace.3.csv seed.trace.csv
expect_refusal time_limit "has time_limit '0.05'" runs.2.csv runs.3.csv time.runs.csv
expect_refusal time_limit_trace "has time_limit '0.05'" trace.2.csv trace.3.csv time.trace.csv
expect_refusal version "has version '0.0.0-other'" runs.2.csv runs.3.csv version.runs.csv
expect_refusal duplicate "duplicate run" runs.1.csv runs.2.csv runs.3.csv runs.1.csv
ok=1
echo "parallel_grid: PASS: both parallel forms give the unsharded grid ($GRID_RUNS runs over $N shards), seconds aside; mismatched shards refused"
