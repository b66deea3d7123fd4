#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs the Debian packages sabpi needs. A quick no-op when everything is there.
# Usage: scripts/install-deps.sh [--bench]   (--bench adds OMPL and nanoflann, the optional comparisons)
set -euo pipefail

packages=(
  cmake ninja-build g++ clang-14 clang-format-14 libclang-rt-14-dev pkg-config
  libeigen3-dev                       # the library's only dependency
  doctest-dev mona                    # tests, MONA as the LTLf oracle
  libbenchmark-dev                    # benchmarks
  libcli11-dev nlohmann-json3-dev     # the sabpi command-line tool
  libyaml-cpp-dev                     # the tool: problem files (docs/problem-files.md)
  librsvg2-bin                        # tests: renders the tool's SVG pictures to PNG
  zlib1g-dev                          # tests: decodes those PNGs (tests/render)
  valgrind                            # tests: the CLI under memcheck
  slurm-wlm munge parallel            # tests: the Slurm and GNU parallel recipes (tests/distributed)
  doxygen                             # the API reference (docs target)
  pybind11-dev python3-dev            # the Python module (python/, docs/python.md)
  python3-numpy python3-pytest python3-matplotlib  # its arrays, its tests, its example's plot
)
if [[ "${1:-}" == "--bench" ]]; then
  packages+=(libompl-dev libnanoflann-dev)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  exit 0
fi

sudo=""
if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
