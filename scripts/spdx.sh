#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The licence line at the top of every source file (LICENSE: MIT).
# Usage: scripts/spdx.sh --check   lists every source file without the line and fails if any
#        scripts/spdx.sh --fix     adds the line to those files (after a shebang, which stays first)
# Source files: C++ (*.hpp *.cpp *.h: `// SPDX...`), CMake (CMakeLists.txt *.cmake *.cmake.in),
# shell (*.sh, .ci/run), Python (*.py) (`# SPDX...`). In a git work tree the tracked files
# (and untracked ones not ignored); elsewhere every such file outside build directories.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
readonly TAG="SPDX-License-Identifier: MIT"

mode="${1:-}"
if [[ "$mode" != --check && "$mode" != --fix ]]; then
  echo "usage: $0 --check | --fix" >&2
  exit 2
fi

list_files() {
  local patterns=('*.hpp' '*.cpp' '*.h' 'CMakeLists.txt' '*.cmake' '*.cmake.in' '*.sh' '*.py')
  if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    git -c core.quotepath=off ls-files --cached --others --exclude-standard -- \
      "${patterns[@]}" '**/CMakeLists.txt' .ci/run
  else
    find . \( -path './build*' -o -path './.*' \) -prune -o -type f \
      \( -name '*.hpp' -o -name '*.cpp' -o -name '*.h' -o -name CMakeLists.txt \
      -o -name '*.cmake' -o -name '*.cmake.in' -o -name '*.sh' -o -name '*.py' \) -print |
      sed 's|^\./||'
    [[ -f .ci/run ]] && echo .ci/run
  fi
}

comment_for() {
  case "$1" in
    *.hpp | *.cpp | *.h) echo "// $TAG" ;;
    *) echo "# $TAG" ;;
  esac
}

# The line must be the first, or the second after a shebang.
has_line() {
  local file="$1" want="$2" first second
  first="$(sed -n 1p "$file")"
  second="$(sed -n 2p "$file")"
  [[ "$first" == "$want" ]] || { [[ "$first" == '#!'* ]] && [[ "$second" == "$want" ]]; }
}

missing=0
total=0
while IFS= read -r file; do
  [[ -f "$file" ]] || continue
  total=$((total + 1))
  line="$(comment_for "$file")"
  has_line "$file" "$line" && continue
  if [[ "$mode" == --check ]]; then
    echo "no '$line' at the top: $file"
    missing=$((missing + 1))
  else
    tmp="$(mktemp)"
    if [[ "$(sed -n 1p "$file")" == '#!'* ]]; then
      { sed -n 1p "$file"; echo "$line"; sed 1d "$file"; } >"$tmp"
    else
      { echo "$line"; cat "$file"; } >"$tmp"
    fi
    # Keep the mode (executable scripts stay executable).
    cat "$tmp" >"$file"
    rm -f "$tmp"
    echo "added: $file"
  fi
done < <(list_files | sort -u)

if [[ "$mode" == --check ]]; then
  if ((missing > 0)); then
    echo "$missing of $total source files lack the SPDX line (fix: bash scripts/spdx.sh --fix)" >&2
    exit 1
  fi
  echo "all $total source files carry '$TAG'"
fi
