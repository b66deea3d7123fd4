#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The performance benchmarks of issue #7 (docs/performance.md), each run N times, then the
# median and the spread (min..max, and (max - min) / median) of every headline number.
#
#   bash scripts/run_perf.sh                 # N = 3, everything (about 8 min on a quiet machine)
#   bash scripts/run_perf.sh -n 5 overhead growth-fire
#   bash scripts/run_perf.sh --build -n 1    # build the targets first (Release, build/)
#   bash scripts/run_perf.sh --summarize /tmp/perf-results/<date>   # re-print a past run
#
# Benchmarks (positional names select a subset; default all):
#   overhead     build/bin/bench_solver_overhead          dynamics share of the solve (item 2)
#   memory       build/bin/bench_solver_memory            bytes per node at 1e5, 3e5, 1e6 (item 3)
#   growth-fire  build/bin/bench_solver_growth --part fire  expansions/s, n = 1..8 sites (item 4)
#   growth-rock  build/bin/bench_solver_growth --part rock  rate per tree size, NN sweep (item 4)
#   quality      build/bin/bench_solver_quality           value at 1, 2, 5, 10 s (item 5); it
#                runs 4 envs x 5 seeds x 10 s itself, so it is run once whatever N is
#   vs-ompl      build/bin/bench_vs_ompl, when it exists  (item 1)
# Raw JSON lines go to $OUT (default /tmp/perf-results/<date>), one file per benchmark and run.
# One benchmark runs at a time (each solve is single-threaded): run on a quiet machine.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

n=3
build=0
summarize_only=0
out="/tmp/perf-results/$(date -u +%Y%m%dT%H%M%SZ)"
names=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    -n) n="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --build) build=1; shift ;;
    --summarize) summarize_only=1; out="$2"; shift 2 ;;
    -h|--help) sed -n '2,20p' "$0"; exit 0 ;;
    *) names+=("$1"); shift ;;
  esac
done
[[ ${#names[@]} -eq 0 ]] && names=(overhead memory growth-fire growth-rock quality vs-ompl)
mkdir -p "$out"
bin=build/bin

if [[ $build -eq 1 && $summarize_only -eq 0 ]]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DSABPI_BENCH_SYNTAX_ONLY=OFF >/dev/null
  targets=(bench_solver_overhead bench_solver_memory bench_solver_growth bench_solver_quality)
  [[ -f bench/bench_vs_ompl.cpp ]] && targets+=(bench_vs_ompl)
  cmake --build build --parallel 2 --target "${targets[@]}"
fi

command_of() {
  case "$1" in
    overhead) echo "$bin/bench_solver_overhead" ;;
    memory) echo "$bin/bench_solver_memory --nodes 1e5,3e5,1e6" ;;
    growth-fire) echo "$bin/bench_solver_growth --part fire" ;;
    growth-rock) echo "$bin/bench_solver_growth --part rock" ;;
    quality) echo "$bin/bench_solver_quality" ;;
    vs-ompl) echo "$bin/bench_vs_ompl" ;;
    *) echo "run_perf.sh: unknown benchmark '$1'" >&2; exit 2 ;;
  esac
}

for name in "${names[@]}"; do
  [[ $summarize_only -eq 1 ]] && break
  cmd=$(command_of "$name")
  exe=${cmd%% *}
  if [[ ! -x $exe ]]; then
    echo "== $name: $exe not built, skipped" >&2
    continue
  fi
  reps=$n
  [[ $name == quality ]] && reps=1
  for r in $(seq 1 "$reps"); do
    echo "== $name run $r/$reps: $cmd" >&2
    start=$(date +%s.%N)
    $cmd >"$out/$name.$r.jsonl"
    echo "   $(awk -v s="$start" -v e="$(date +%s.%N)" 'BEGIN { printf "%.1f s", e - s }')" >&2
  done
done

python3 - "$out" "${names[@]}" <<'EOF'
"""Median and spread over the runs of each benchmark, line by line (line k of every run
describes the same configuration), for the headline fields."""
import glob
import json
import re
import statistics
import sys

out, names = sys.argv[1], sys.argv[2:]
headline = re.compile(
    r"(share|per_s|per_node|ns_per|(^|_)ratio(_exact_nn)?$|median|value|seconds|cpu_s|wall_s|expansions$|nodes$"
    r"|integration_steps|speedup|memory_bytes$)")
skip = re.compile(r"(^|\.)(runs|sink|target_[a-z_]*)(\.|$)")
identity = ("env", "part", "sites", "max_nodes", "at_nodes", "points", "iterations")


def flatten(obj, prefix=""):
    if isinstance(obj, dict):
        for k, v in obj.items():
            yield from flatten(v, f"{prefix}.{k}" if prefix else k)
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            label = i
            if isinstance(v, dict):
                for key in identity + ("seconds",):
                    if key in v:
                        label = f"{key}={v[key]}"
                        break
            yield from flatten(v, f"{prefix}[{label}]")
    elif isinstance(obj, (int, float)) and not isinstance(obj, bool):
        yield prefix, float(obj)


def fmt(x):
    return f"{x:.4g}"


for name in names:
    files = sorted(glob.glob(f"{out}/{name}.*.jsonl"))
    if not files:
        continue
    runs = []
    for f in files:
        with open(f) as fh:
            runs.append([json.loads(line) for line in fh if line.strip().startswith("{")])
    print(f"\n## {name}  ({len(files)} run(s); raw: {out}/{name}.*.jsonl)")
    for k, first in enumerate(runs[0]):
        tag = " ".join(f"{key}={first[key]}" for key in identity if key in first)
        print(f"\n{first.get('bench', name)} {tag}".rstrip())
        series = {}
        for run in runs:
            if k < len(run):
                for path, x in flatten(run[k]):
                    series.setdefault(path, []).append(x)
        print(f"  {'field':60s} {'median':>12s} {'min':>12s} {'max':>12s} {'spread':>8s}")
        for path, xs in series.items():
            if skip.search(path) or not headline.search(path.split(".")[-1]):
                continue
            med = statistics.median(xs)
            spread = (max(xs) - min(xs)) / abs(med) if med else 0.0
            print(f"  {path:60s} {fmt(med):>12s} {fmt(min(xs)):>12s} {fmt(max(xs)):>12s} "
                  f"{100 * spread:7.1f}%")
EOF
