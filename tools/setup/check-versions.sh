#!/usr/bin/env bash
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
# The whole test suite against every LAMMPS version the README names: Debian 12's (29 Sep
# 2021 update 2, what CI runs) and Debian 13's (4 Feb 2025, built by setup.sh's trixie
# suite, without KOKKOS: Debian 12's Kokkos is too old for it). Each is built once and
# cached as setup.sh does (the first trixie build takes about 20 minutes on 2 cores); the
# plugin and tests are built in a scratch folder per version, and each suite's last lines
# are printed. Not run by CI (its time), run it before changing src/compat.
#   usage: bash tools/setup/check-versions.sh [SUITE ...]   (default: bookworm trixie)
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
suites=("$@")
[ ${#suites[@]} -gt 0 ] || suites=(bookworm trixie)
status=0
for suite in "${suites[@]}"; do
  echo "== LAMMPS of Debian $suite" >&2
  if [ "$suite" = bookworm ]; then
    prefix=$(bash "$root/tools/setup/setup.sh" --print-prefix) || { status=1; continue; }
  else
    prefix=$(EPICELL_LAMMPS_SUITE=$suite bash "$root/tools/setup/setup.sh" --print-prefix) \
      || { status=1; continue; }
  fi
  build=$(mktemp -d "/tmp/epicell-$suite.XXXXXX")
  if cmake -S "$root" -B "$build" -D LAMMPS_SOURCE_DIR="$prefix/src" -D CMAKE_BUILD_TYPE=Release \
      > "$build/cmake.log" 2>&1 && cmake --build "$build" -j"$(nproc)" > "$build/build.log" 2>&1; then
    ctest --test-dir "$build" -j"$(nproc)" > "$build/ctest.log" 2>&1 || status=1
    echo "-- $suite ($prefix): $(grep -E 'tests passed' "$build/ctest.log")" >&2
    grep -A50 "The following tests FAILED" "$build/ctest.log" >&2 || true
  else
    status=1
    echo "-- $suite: the build failed; see $build/cmake.log and $build/build.log" >&2
  fi
done
exit $status
