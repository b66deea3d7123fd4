#!/usr/bin/env bash
# The main demo, from a fresh machine: installs the Debian packages, builds the sabpi tool and
# runs it (build/bin/sabpi).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build --parallel 2 --target sabpi

# DEMO COMMAND (one line; to become: plan one benchmark problem, print the success probability)
build/bin/sabpi --version
