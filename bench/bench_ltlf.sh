#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# sabpi ltlf against MONA on LTLf formula files: wall-clock time per formula for both (process
# start included), in the same run, and the largest n per parametric family answered in time.
#
#   bench/bench_ltlf.sh [-t SECONDS] [-o CSV] DIR...
#
# Every *.ltlf under each DIR (Spot syntax: the public LTLf synthesis datasets, e.g. a checkout
# of github.com/whitemech/finite-synthesis-datasets, or tests/ltlf/data/synthesis) is given to
# `build/bin/sabpi ltlf --syntax spot --format dot --file F` and to `mona -w -q -n` on its M2L-Str
# encoding (bench/ltlf_mona_encode.cpp, compiled here), each under `timeout SECONDS` (20).
# Also the sequence family F(p1 & F(p2 & ... F pn)), n = 1, 2, ... 40. In a parametric family
# (sequence, and GFand and Uright under Patterns/) MONA is not run again once it timed out, and
# the family stops once both time out.
# CSV columns: family,file,n,sabpi_s,sabpi_states,mona_s,mona_states ("timeout" / "error");
# mona_states is MONA's own count (one dummy initial state more than the minimal DFA, plus
# one when it keeps the empty trace apart). A summary per family goes to standard error.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
limit=20
exec 3>&1
csv=/dev/fd/3
while getopts "t:o:" opt; do
  case $opt in
    t) limit=$OPTARG ;;
    o) csv=$OPTARG ;;
    *) exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ $# -ge 1 ] || { sed -n '2,14p' "$0" >&2; exit 2; }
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
  local family=$1 file=$2 n=$3 t0 t1 s_time s_states m_time m_states
  t0=$(now)
  if timeout "$limit" "$sabpi" ltlf --syntax spot --format dot --max-states 10000000 \
       --file "$file" > "$work/out.dot" 2> /dev/null; then
    t1=$(now)
    s_time=$(echo "$t1 - $t0" | bc)
    s_states=$(grep -oE '^  [0-9]+ ->' "$work/out.dot" | sort -u | wc -l)
  else
    s_time=timeout s_states=timeout
  fi
  if [ "${4:-}" = skip ]; then
    m_time=timeout m_states=timeout
  elif "$work/encode" "$file" > "$work/f.mona" 2> /dev/null; then
    t0=$(now)
    if timeout "$limit" mona -w -q -n "$work/f.mona" > "$work/mona.out" 2>&1 &&
       grep -q "Automaton has" "$work/mona.out"; then
      t1=$(now)
      m_time=$(echo "$t1 - $t0" | bc)
      m_states=$(grep -m1 "Automaton has" "$work/mona.out" | awk '{print $3}')
    else
      m_time=timeout m_states=timeout
    fi
  else
    m_time=error m_states=error
  fi
  echo "$family,$file,$n,$s_time,$s_states,$m_time,$m_states"
}

{
  echo "family,file,n,sabpi_s,sabpi_states,mona_s,mona_states"
  for dir in "$@"; do
    dead="" mona_out=""
    find "$dir" -name '*.ltlf' | sort | while read -r f; do
      family=$(dirname "${f#"$dir"/}")
      n=$(basename "$f" .ltlf | grep -oE '[0-9]+$' | sed 's/^0*//')
      # A parametric family (Patterns/) stops once both time out, and MONA is not run again
      # on it once it timed out.
      [ "$family" = "$dead" ] && continue
      skip=""
      [ "$family" = "$mona_out" ] && skip=skip
      line=$(run_one "$family" "$f" "${n:-0}" $skip)
      echo "$line"
      case $family,$line in
        Patterns/*,*timeout,timeout,timeout,timeout) dead=$family ;;
        Patterns/*,*,timeout,timeout) mona_out=$family ;;
      esac
    done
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
  }' > /dev/null
