#!/usr/bin/env bash
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
# Fuzzes the pure-C++ input paths with libFuzzer (clang, Debian's package): the parameter
# file parser and the division geometry (cut, re-sample, shape) that turns whatever ring a
# data file holds into daughters. A benchmark-style script, not a CI test:
#   bash tools/fuzz/run.sh [SECONDS per harness, default 120] [OUT folder]
# Prints each harness's runs and coverage; a crash leaves its input in OUT and exits 1.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
seconds=${1:-120}
out=${2:-$root/build/fuzz}
if ! command -v clang++ > /dev/null; then
  apt-get install -y clang > /dev/null
fi
mkdir -p "$out"
flags=(-std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
       -I"$root/src" -I/usr/include/eigen3)
status=0
for h in param_file ring_division; do
  src=("$root/tests/fuzz/fuzz_$h.cpp")
  case $h in
    param_file) src+=("$root/src/params/param_file.cpp") ;;
    ring_division) src+=("$root/src/geometry/ring_geometry.cpp") ;;
  esac
  clang++ "${flags[@]}" "${src[@]}" -o "$out/fuzz_$h"
  mkdir -p "$out/corpus_$h"
  # seeds: the real parameter file; regular and squashed rings of 76 and 40 beads
  [ "$h" = param_file ] && cp "$root/potentials/"*.params "$out/corpus_$h/" 2> /dev/null || true
  [ "$h" = ring_division ] && /usr/bin/python3 - "$out/corpus_$h" << 'PY'
import math, struct, sys
for k, (n, squash) in enumerate([(76, 1.0), (76, 0.4), (40, 1.0), (40, 0.7)]):
    data = bytes([n - 3, n - 3]) + struct.pack("<hh", 3000 + 700 * k, 10000)
    for i in range(n):
        a = 2 * math.pi * i / n
        data += struct.pack("<hh", int(5000 * math.cos(a)), int(5000 * squash * math.sin(a)))
    open(f"{sys.argv[1]}/seed{k}", "wb").write(data)
PY
  echo "== fuzz_$h: $seconds s"
  if (cd "$out" && "./fuzz_$h" -max_total_time="$seconds" -timeout=10 -print_final_stats=1 \
        "corpus_$h" > "fuzz_$h.log" 2>&1); then
    grep -E "stat::number_of_executed_units|stat::peak_rss_mb|cov:" "$out/fuzz_$h.log" | tail -3
    echo "fuzz_$h: no crash"
  else
    tail -30 "$out/fuzz_$h.log"
    echo "fuzz_$h: FAILED (input saved in $out)"
    status=1
  fi
done
exit $status
