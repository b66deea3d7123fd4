#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The whole test suite, from a fresh machine: installs the Debian packages, builds build/ (Ninja,
# Release) and runs every CTest test, quality gates included (header checks, format, consumer
# projects, and the nested sanitizer build in build/sanitize). This is what CI runs (.ci/run).
# The benchmarks are only checked (-fsyntax-only, quality.bench_syntax.*), not built: to build
# them in build/, configure with -DSABPI_BENCH_SYNTAX_ONLY=OFF (scripts/run_perf.sh does).
# Fast loop while developing: ctest --test-dir build -LE quality
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DSABPI_BENCH_SYNTAX_ONLY=ON
cmake --build build --parallel 2
ctest --test-dir build --output-on-failure --parallel 2
