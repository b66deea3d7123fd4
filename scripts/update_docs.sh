#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Rewrites every command output quoted in README.md and docs/*.md (between <!-- output: CMD -->
# or <!-- measured: CMD --> and <!-- /output --> or <!-- /measured -->) by running CMD with the
# built tool; scripts/update_docs.py says how. Build the tool first (cmake --build build
# --target sabpi), then:
#   bash scripts/update_docs.sh                   rewrite them all (measured ones get today's date)
#   bash scripts/update_docs.sh --only output     only the deterministic ones (seconds)
#   bash scripts/update_docs.sh --check           what the quality.docs_outputs test runs
# Options: --bin DIR (default build/bin), and files to limit it to.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
if [[ " $* " == *" --check "* ]]; then
  exec python3 scripts/update_docs.py "$@"
fi
exec python3 scripts/update_docs.py --update "$@"
