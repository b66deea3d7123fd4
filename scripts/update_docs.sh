#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Rewrites every command output quoted in README.md and docs/*.md (between <!-- output: CMD -->
# or <!-- measured: CMD --> and <!-- /output --> or <!-- /measured -->, and the rows of the
# <!-- usage-table --> tables of failing runs) by running CMD with the built tool;
# scripts/update_docs.py says how. Build what the blocks run first:
#   cmake --build build --target sabpi example_readme_sample example_your_robot_your_task
# then:
#   bash scripts/update_docs.sh                   rewrite them all (measured ones get today's date)
#   bash scripts/update_docs.sh --only output     only the deterministic ones (seconds)
#   bash scripts/update_docs.sh --check           what the quality.docs_outputs test runs
# All of them take about a minute (the measured ones have time limits: 5 + 10 + 10 + 5 s).
# Options: --bin DIR (default build/bin), and files to limit it to.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
if [[ " $* " == *" --check "* ]]; then
  exec python3 scripts/update_docs.py "$@"
fi
exec python3 scripts/update_docs.py --update "$@"
