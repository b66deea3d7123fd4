#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# sabpi ltlf against MONA on LTLf formula files: wall-clock time per formula for both (process
# start included), in the same run, and the largest n per parametric family answered in time.
#
#   bench/bench_ltlf.sh [-t SECONDS] [-j JOBS] [-o CSV] DIR...
#
# Every *.ltlf under each DIR (Spot syntax: the public LTLf synthesis datasets, e.g. a checkout
# of github.com/whitemech/finite-synthesis-datasets, or tests/ltlf/data/synthesis) is given to
# `build/bin/sabpi ltlf --syntax spot --format dot --file F` and to `mona -w -q -n` on its M2L-Str
# encoding (bench/ltlf_mona_encode.cpp, compiled here), each under `timeout SECONDS` (20).
# Also the sequence family F(p1 & F(p2 & ... F pn)), n = 1, 2, ... 40. In a parametric family
# (sequence, and GFand and Uright under Patterns/) MONA is not run again once it timed out, and
# the family stops once both time out. With -j JOBS (default 1), the other formulas run JOBS at a
# time with GNU parallel, each still timing sabpi then MONA alone in its own job (keep JOBS at
# most the number of cores, or the wall-clock times and timeouts stretch).
# CSV columns: family,file,n,sabpi_s,sabpi_states,mona_s,mona_states ("timeout" / "error");
# mona_states is MONA's own count (one dummy initial state more than the minimal DFA, plus
# one when it keeps the empty trace apart). A summary per family goes to standard error.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
limit=20
jobs=1
exec 3>&1
csv=/dev/fd/3
while getopts "t:j:o:" opt; do
  case $opt in
    t) limit=$OPTARG ;;
    j) jobs=$OPTARG ;;
    o) csv=$OPTARG ;;
    *) exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ $# -ge 1 ] || { sed -n '2,17p' "$0" >&2; exit 2; }
[[ $jobs =~ ^[1-9][0-9]*$ ]] || { echo "-j: a positive number of jobs, not '$jobs'" >&2; exit 2; }
if [ "$jobs" -gt 1 ] && ! command -v parallel > /dev/null; then
  echo "-j $jobs needs GNU parallel (scripts/install-deps.sh)" >&2
  exit 2
fi
sabpi=${SABPI:-$here/build/bin/sabpi}
[ -x "$sabpi" ] || { echo "no $sabpi: build the sabpi target" >&2; exit 2; }
command -v mona > /dev/null || { echo "mona not on PATH (scripts/install-deps.sh)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
c++ -std=c++20 -O1 -I"$here/include" -I"$here/tests" -I/usr/include/eigen3 \
  "$here/bench/ltlf_mona_encode.cpp" -o "$work/encode"

now() { date +%s.%N; }
# run_one NAME FILE N [skip]: one CSV line (skip: MONA is not run, it timed out on a smaller n).
run_one() {
  local family=$1 file=$2 n=$3 t0 t1 s_time s_states m_time m_states tmp
  tmp=$(mktemp -d "$work/run.XXXXXX")  # its own files: jobs may run side by side
  t0=$(now)
  if timeout "$limit" "$sabpi" ltlf --syntax spot --format dot --max-states 10000000 \
       --file "$file" > "$tmp/out.dot" 2> /dev/null; then
    t1=$(now)
    s_time=$(echo "$t1 - $t0" | bc)
    s_states=$(grep -oE '^  [0-9]+ ->' "$tmp/out.dot" | sort -u | wc -l)
  else
    s_time=timeout s_states=timeout
  fi
  if [ "${4:-}" = skip ]; then
    m_time=timeout m_states=timeout
  elif "$work/encode" "$file" > "$tmp/f.mona" 2> /dev/null; then
    t0=$(now)
    if timeout "$limit" mona -w -q -n "$tmp/f.mona" > "$tmp/mona.out" 2>&1 &&
       grep -q "Automaton has" "$tmp/mona.out"; then
      t1=$(now)
      m_time=$(echo "$t1 - $t0" | bc)
      m_states=$(grep -m1 "Automaton has" "$tmp/mona.out" | awk '{print $3}')
    else
      m_time=timeout m_states=timeout
    fi
  else
    m_time=error m_states=error
  fi
  rm -rf "$tmp"
  echo "$family,$file,$n,$s_time,$s_states,$m_time,$m_states"
}

# run_file DIR FILE: run_one on a formula file of a family that is not parametric.
run_file() {
  local dir=$1 f=$2 n
  n=$(basename "$f" .ltlf | grep -oE '[0-9]+$' | sed 's/^0*//')
  run_one "$(dirname "${f#"$dir"/}")" "$f" "${n:-0}"
}
export -f now run_one run_file
export limit sabpi work

{
  echo "family,file,n,sabpi_s,sabpi_states,mona_s,mona_states"
  for dir in "$@"; do
    dead="" mona_out=""
    # A parametric family (Patterns/) stops once both time out, and MONA is not run again on it
    # once it timed out: its files run in order, one at a time.
    find "$dir" -name '*.ltlf' -path '*Patterns/*' | sort | while read -r f; do
      family=$(dirname "${f#"$dir"/}")
      n=$(basename "$f" .ltlf | grep -oE '[0-9]+$' | sed 's/^0*//')
      [ "$family" = "$dead" ] && continue
      skip=""
      [ "$family" = "$mona_out" ] && skip=skip
      line=$(run_one "$family" "$f" "${n:-0}" $skip)
      echo "$line"
      case $line in
        *,timeout,timeout,timeout,timeout) dead=$family ;;
        *,timeout,timeout) mona_out=$family ;;
      esac
    done
    if [ "$jobs" -gt 1 ]; then
      find "$dir" -name '*.ltlf' -not -path '*Patterns/*' | sort |
        parallel -j "$jobs" --keep-order run_file "$dir" {}
    else
      find "$dir" -name '*.ltlf' -not -path '*Patterns/*' | sort | while read -r f; do
        run_file "$dir" "$f"
      done
    fi
  done
  # The sequence family, until both time out.
  skip=""
  for n in $(seq 1 40); do
    formula="p$n"
    for i in $(seq $((n - 1)) -1 1); do formula="p$i & F($formula)"; done
    echo "F($formula)" > "$work/seq$n.ltlf"
    line=$(run_one sequence "$work/seq$n.ltlf" "$n" $skip)
    echo "$line"
    case $line in
      *,timeout,timeout,timeout,timeout) break ;;
      *,timeout,timeout) skip=skip ;;
    esac
  done
} | tee "$csv" | awk -F, -v limit="$limit" 'NR > 1 {
    f = $1; count[f]++
    if ($4 != "timeout") { s_ok[f]++; s_t[f] += $4; if ($3 + 0 > s_n[f]) s_n[f] = $3 + 0 }
    if ($6 != "timeout" && $6 != "error") { m_ok[f]++; m_t[f] += $6; if ($3 + 0 > m_n[f]) m_n[f] = $3 + 0 }
    if ($4 != "timeout" && $6 != "timeout" && $6 != "error") { both[f]++; bs[f] += $4; bm[f] += $6 }
    if ($4 == "timeout" && $6 != "timeout" && $6 != "error") miss[f]++
  }
  END {
    printf "%-40s %5s %6s %6s %6s %9s %9s %6s %6s\n", "family", "files", "sabpi", "mona", "missed",
           "sabpi_s*", "mona_s*", "max_n_s", "max_n_m" > "/dev/stderr"
    for (f in count)
      printf "%-40s %5d %6d %6d %6d %9.2f %9.2f %6d %6d\n", f, count[f], s_ok[f], m_ok[f], miss[f],
             bs[f], bm[f], s_n[f], m_n[f] > "/dev/stderr"
    print "(* total seconds over the formulas both answered within " limit " s; missed: MONA answered, sabpi did not)" > "/dev/stderr"
    for (f in count) { all += count[f]; mona_all += m_ok[f]; missed_all += miss[f]; both_all += both[f]; bs_all += bs[f]; bm_all += bm[f] }
    printf "all families: %d formulas, MONA answered %d, sabpi missed %d of them; over the %d both answered: sabpi %.2f s, MONA %.2f s\n", all, mona_all, missed_all, both_all, bs_all, bm_all > "/dev/stderr"
  }' > /dev/null
