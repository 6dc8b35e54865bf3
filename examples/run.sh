#!/usr/bin/env bash
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
# Runs one scene of the paper and draws its pictures.
#   examples/run.sh SCENE [quick|paper] [ranks]
#   SCENE: single-cell two-cells mixture friction tumour interface
#   EPICELL_VARS  more LAMMPS variables for every run, e.g. "-var law constant -var cycle 200"
#   EPICELL_OUT   output folder instead of examples/SCENE/out/SIZE
#   EPICELL_LMP, EPICELL_PLUGIN   a LAMMPS binary and plugin instead of the bundled build
# Output goes to examples/SCENE/out/SIZE/ (quick: minutes on 2 cores; paper: the cell
# counts of the paper's figures, hours on 2 cores: better on a cluster). The size goes to
# the input scripts as -var size; they read the cells from examples/data/.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
scene=${1:?usage: examples/run.sh SCENE [quick|paper] [ranks]}
size=${2:-quick}
ranks=${3:-$(nproc)}
py=/usr/bin/python3
[ -x "$py" ] || py=python3
# the Python tools import this checkout's package (tools/epicell2d), not an installed copy
export PYTHONPATH="$root/tools${PYTHONPATH:+:$PYTHONPATH}"
# EPICELL_LMP and EPICELL_PLUGIN: a LAMMPS binary and plugin to use instead of the bundled build
if [ -n "${EPICELL_LMP:-}" ] && [ -n "${EPICELL_PLUGIN:-}" ]; then
  lmp=$EPICELL_LMP plugin=$EPICELL_PLUGIN
else
  read -r lmp plugin < <(bash "$root/tools/setup/plugin.sh")
fi
cells() { "$py" "$root/tools/epicell-cells" "$@" 2>/dev/null; }
analyse() { "$py" "$root/tools/epicell-analyse" "$@"; }
lammps() {
  local input=$1; shift
  local log=log.lammps a
  for a in "$@"; do [ "${prev:-}" = -log ] && log=$a; local prev=$a; done
  rm -f "$log"
  # LAMMPS's screen output goes to $log.screen, not to -screen none: an error LAMMPS raises
  # on one rank is printed there only (with -screen none a paper run died without a word;
  # rank 0's log is not flushed before the abort)
  mpirun --allow-run-as-root --oversubscribe -np "$ranks" "$lmp" -in "$input" \
    -var plugin "$plugin" -var params "$root/potentials/epicell2d.params" \
    -var common "$here/common" -var data_dir "$here/data" -var size "$size" \
    ${EPICELL_VARS:-} "$@" > "$log.screen" 2>&1 &
  local pid=$! status=0
  progress "$log" "$pid" &
  local watcher=$!
  wait "$pid" || status=$?
  kill "$watcher" 2> /dev/null || true
  wait "$watcher" 2> /dev/null || true
  if [ "$status" -ne 0 ]; then
    echo "[$scene/$size] LAMMPS failed (exit $status) in $PWD; the end of $log.screen:" >&2
    grep -v '^ *[0-9]' "$log.screen" | tail -n 15 >&2
  fi
  return $status
}

# Every 30 s while LAMMPS runs: its step, simulated time, living and dead cells and an
# estimate of the time left, from the thermo lines of its log (the scenes' tissue.lmp
# flushes the log at each thermo output and prints step, time, atoms, living, dead, ...).
# A step costs in proportion to the atoms, and a growing tissue keeps adding them: the
# estimate is the wall time per atom-step so far times the atom-steps left, the atom count
# extrapolated at its growth over the last ten thermo lines.
progress() {
  local log=$1 pid=$2 start=$SECONDS
  while kill -0 "$pid" 2> /dev/null; do
    sleep 30
    [ -f "$log" ] || continue
    awk -v took=$((SECONDS - start)) -v where="$PWD" '
      /^run +[0-9]+/ { total = $2 + 0; first = -1; n = 0; work = 0 }
      /^ *Step +v_time +Atoms +f_div\[1\] +f_div\[2\]/ { tissue = 1 }
      $1 ~ /^[0-9]+$/ && NF >= 5 && total > 0 && tissue {
        if (first < 0) first = $1
        else work += atoms * ($1 - step)
        step = $1; time = $2; atoms = $3; living = $4; dead = $5
        s[n % 10] = step; a[n % 10] = atoms; n++ }
      END {
        if (!total || step == "") exit
        done = step - first; left = total - done
        old = n > 10 ? n % 10 : 0
        growth = step > s[old] ? (atoms - a[old]) / (step - s[old]) : 0
        if (growth < 0) growth = 0
        eta = work > 0 ? took / work * (atoms * left + 0.5 * growth * left * left) : 0
        left_text = eta < 120 ? sprintf("%d s", eta + 0.5) : sprintf("%d min", eta / 60 + 0.5)
        printf "[progress] %s: step %d of %d (%.0f%%), %.0f us, %d living and %d dead cells, about %s left\n",
          where, done, total, 100 * done / total, time, living, dead, left_text }' "$log" >&2
  done
}
out=${EPICELL_OUT:-$here/$scene/out/$size}
mkdir -p "$out"
cd "$out"
# a run folder starts empty of an earlier run's results, so no stale picture survives a failure
fresh() { rm -f -- *.png *.csv *.json *.dump.gz *.log *.screen; }
echo "[$scene/$size] in $out" >&2

tissue_pictures() {    # $1: tag for file names
  analyse snapshot beads.dump.gz --frame 0 --unit10 -o "$1-initial.png" > /dev/null
  analyse snapshot beads.dump.gz --unit10 --alive cell:alive -o "$1-types.png" > /dev/null
  analyse snapshot beads.dump.gz --unit10 --color-by cell:fmean --vmin 0 --vmax 600 \
    --label 'mean contact force (nN)' --mark-type 1 -o "$1-force.png" > /dev/null
  analyse areas beads.dump.gz --alive cell:alive -o "$1-areas.png"
  # the last 10 frames pool enough contacts for the fits at the quick size
  analyse forces contacts.dump.gz --dump beads.dump.gz --frame=-10: -o "$1-forces.png"
  # time from the log's v_time column (us), right for any -var dt
  analyse growth --log log.lammps --columns divide-vector:living:1 divide-vector:living:2 --labels stiff soft \
    --time-column v_time --time-label 'time (us)' -o "$1-growth.png" > /dev/null
}

strain_picture() {    # FILE [snapshot options]: membranes coloured by strain
  local file=$1; shift
  analyse snapshot beads.dump.gz --unit10 --membrane c_strain --vmin -0.3 --vmax 0.3 \
    --label 'membrane strain' "$@" -o "$file" > /dev/null
}

# A scene of soft cells against stiff ones (tumour, interface) at mu = 0 and 200: the tissue
# pictures, the membranes by strain (and a close-up of +-ZOOM um when ZOOM > 0) and the soft
# cells' orientation to the interface.
stiff_soft_scene() {    # SCRIPT ZOOM
  local script=$1 zoom=$2 mu
  for mu in 0 200; do
    mkdir -p "mu$mu"
    (cd "mu$mu" && fresh && lammps "$script" -var mu $mu -log log.lammps &&
      tissue_pictures "mu$mu" && strain_picture "mu$mu-strain.png" &&
      { [ "$zoom" = 0 ] ||
        strain_picture "mu$mu-strain-closeup.png" --limits -$zoom $zoom -$zoom $zoom; } &&
      analyse orientation beads.dump.gz --type 2 -o "mu$mu-orientation.png")
  done
}

case "$scene" in
  single-cell)
    for kind in stiff soft; do
      type=1; [ "$kind" = soft ] && type=2
      cells molecule --type $type -o "$kind.mol"
      lammps "$here/single-cell/in.single-cell" -var kind "$kind" \
        -var scene_params "$root/potentials/single-cell.params" -log "$kind.log"
    done
    "$py" "$root/tools/plot/laplace_chart.py" stiff=stiff.log soft=soft.log -o laplace.png
    ;;
  two-cells)
    for pair in stiff-stiff stiff-soft; do
      types="1 1"; [ "$pair" = stiff-soft ] && types="1 2"
      cells data --layout pair --separation 8.6 --types $types --box -10 10 -15 15 -o "$pair.data"
      lammps "$here/two-cells/in.two-cells" -var pair "$pair" \
        -var scene_params "$root/potentials/two-cells.params" -log "$pair.log"
      analyse snapshot "$pair.dump" -o "$pair.png" > /dev/null
    done
    ;;
  mixture)     # quick: 24 cells, 5 cycles; paper: 100 cells, 6 cycles (in.mixture)
    fresh
    lammps "$here/mixture/in.mixture" -log log.lammps
    tissue_pictures mixture
    ;;
  friction)    # quick: 24 cells, 5 cycles; paper: 100 cells, 10 cycles (in.friction)
    for mu in 0 200; do
      mkdir -p "mu$mu"
      (cd "mu$mu" && fresh && lammps "$here/friction/in.friction" -var mu $mu -log log.lammps &&
        tissue_pictures "mu$mu")
    done
    # the same cells all soft: a one-type tissue, for the force distribution's tail
    mkdir -p soft-only
    (cd soft-only && fresh && lammps "$here/friction/in.friction" -var tissue soft -var mu 0 \
      -log log.lammps && tissue_pictures soft-only)
    ;;
  tumour)      # quick: 61 cells (4 soft), 15 cycles; paper: 331 (7 soft), 70 (in.tumour)
    # the strain close-up (Fig. 7): the tumour and the first matrix rows around it
    zoom=25; [ "$size" = paper ] && zoom=45
    stiff_soft_scene "$here/tumour/in.tumour" $zoom
    ;;
  interface)   # quick: 9 x 8 cells (2 soft rows), 15 cycles; paper: 18 x 16 (4), 30 (in.interface)
    stiff_soft_scene "$here/interface/in.interface" 0
    ;;
  *) echo "unknown scene '$scene' (single-cell two-cells mixture friction tumour interface)" >&2; exit 2 ;;
esac
echo "[$scene/$size] done: $(find "$out" -name "*.png" | wc -l) pictures in $out" >&2
