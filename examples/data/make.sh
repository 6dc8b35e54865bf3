#!/usr/bin/env bash
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
# Writes the scenes' starting cells (examples/data/*.data.gz), the files that the input
# scripts read for `-var size quick|paper`:
#   bash examples/data/make.sh [DIR]        (default: this folder)
# mixture-SIZE: even stiff/soft mixture at random in a disc (scenes mixture, friction);
# soft-SIZE: the same cells all soft (friction's one-type tissue);
# tumour-SIZE: hexagonal patch of stiff cells with a soft cluster at its centre;
# interface-SIZE: a band of soft rows between stiff rows, periodic along x (in.interface).
# The files are deterministic (fixed seeds, gzip -n): tests/python checks that this script
# rewrites the committed files exactly.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
out=${1:-$here}
mkdir -p "$out"
out=$(cd "$out" && pwd)
py=/usr/bin/python3
[ -x "$py" ] || py=python3
cells() {    # NAME ARGS...: one data file, gzipped without a time stamp
  local name=$1; shift
  # run inside DIR: the file's header records the command line, so it names no folder
  (cd "$out" && "$py" "$root/tools/epicell-cells" data "$@" -o "$name.data" 2> /dev/null &&
    gzip -n -9 -f "$name.data")
}
box=(--box -300 300 -300 300)
for size in quick paper; do
  if [ "$size" = paper ]; then n=100 r=64; else n=24 r=34; fi
  cells "mixture-$size" --layout random --count $n --fraction-soft 0.5 --region disc:$r "${box[@]}" --seed 4
  cells "soft-$size" --layout random --count $n --fraction-soft 1.0 --region disc:$r "${box[@]}" --seed 4
  # box half-width: room for the arena wall of in.tumour (its radius by size)
  if [ "$size" = paper ]; then n=331 k=7 half=120; else n=61 k=4 half=60; fi
  cells "tumour-$size" --layout cluster --count $n --cluster $k --min-gap 0.3 --box -$half $half -$half $half
  # columns x rows cells 10.9 um apart, the spacing of a hexagonal tissue of 103 um^2 cells (a
  # stiff ring's area at P = 100), so that the box, as wide as the columns (periodic along x),
  # neither stretches nor squeezes the stiff layers along the band; 1.5 times the patch's
  # height (rows x 9.44 um) across it
  if [ "$size" = paper ]; then c=18 r=16 b=4 hx=98.1 hy=114; else c=9 r=8 b=2 hx=49.05 hy=57; fi
  cells "interface-$size" --layout band --columns $c --rows $r --band $b --min-gap 2.9 \
    --box -$hx $hx -$hy $hy --wrap
done
