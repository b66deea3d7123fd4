#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The whole test suite, from a fresh machine: installs the Debian packages, builds build/ (Ninja,
# Release) and runs every CTest test, quality gates included (header checks, format, consumer
# projects, and the nested sanitizer build in build/sanitize). This is what CI runs (.ci/run).
# Fast loop while developing: ctest --test-dir build -LE quality
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build --parallel 2
ctest --test-dir build --output-on-failure --parallel 2
