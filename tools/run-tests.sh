#!/usr/bin/env bash
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
# The whole test suite from a fresh machine: installs what is missing, builds LAMMPS
# (cached outside the repository), the plugin and the tests, and runs them under CTest.
#   EPICELL_BUILD  build folder (default: build/ in the repository)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
prefix=$(bash "$root/tools/setup/setup.sh" --print-prefix)
build=${EPICELL_BUILD:-$root/build}
cmake -S "$root" -B "$build" -D LAMMPS_SOURCE_DIR="$prefix/src" -D CMAKE_BUILD_TYPE=Release >&2
cmake --build "$build" -j"$(nproc)" >&2
ctest --test-dir "$build" --output-on-failure -j"$(nproc)"
