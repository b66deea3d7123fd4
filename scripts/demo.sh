#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The main demo, from a fresh machine: installs the Debian packages, builds the sabpi tool and
# plans one benchmark problem (build/bin/sabpi plan).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build --parallel 2 --target sabpi

# Plan Continuous Rock-Sample (the paper's first prior) for 5 s with SaBPI, print the exact
# success probability of the policy, and check it by 20000 Monte-Carlo executions.
build/bin/sabpi plan --env rock-sample --prior paper --seed 1 --time 5 --evaluate 20000
