#!/usr/bin/env bash
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
# Soak run (not a unit test): grows a tissue past 5000 cells on 4 MPI ranks through a
# restart and a write_data/read_data round trip, and checks every invariant at each stop
# (tools/soak/check.py): one CCW ring of N beads and N bonds per cell, unique IDs, the fix's
# counts, no bead of a living cell inside another, per-cell state preserved.
#   bash tools/soak/soak.sh [OUT folder, default build/soak] [target cells, default 5000]
# Starts from the paper mixture (100 cells) under the default growth law (constant P).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
out=${1:-$root/build/soak}
target=${2:-5000}
read -r lmp plugin < <(bash "$root/tools/setup/plugin.sh")
py=/usr/bin/python3
mkdir -p "$out"
cd "$out"
rm -f ./*.data ./*.restart ./counts-*.txt ./log.* ./screen.* ./in.*
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_mpi_yield_when_idle=1
params=$root/potentials/epicell2d.params
run() {    # NAME: runs in.NAME on 4 ranks
  # the screen to a file, not -screen none: an error raised on one rank is printed there only
  mpirun --oversubscribe -np 4 "$lmp" -in "in.$1" -var plugin "$plugin" -log "log.$1" \
    -nocite > "screen.$1" 2>&1
}
head="plugin load \${plugin}
units micro
dimension 2
atom_style bond
atom_modify map array"
styles="bond_style epicell/membrane
bond_coeff * file $params stiff soft
pair_style epicell/contact self yes
pair_coeff * * file $params stiff soft"
fixes="fix p all epicell/pressure file $params stiff soft
fix div all epicell/divide 200 pressure p file $params stiff soft seed 7"
dynamics="special_bonds lj 0.0 0.0 0.0
mass * 13.157894736842
comm_modify cutoff 2.0
neighbor 0.3 bin
neigh_modify every 1 delay 0 check yes
fix nve all nve
fix medium all viscous 100.0
fix 2d all enforce2d
fix bal all balance 2000 1.05 shift xy 10 1.05
timestep 0.005
thermo_style custom step atoms f_div[1] f_div[2] f_div[3] f_div[4] cpu
thermo 2000"
grow() {    # CELLS NAME: the commands that run until CELLS living cells, then save
  printf '%s\n' "variable living equal f_div[1]" \
    "fix stop all halt 200 v_living >= $1 error continue" \
    "run 2000000" \
    "unfix stop" \
    "write_restart $2.restart" \
    "write_data $2.data pair ij" \
    "print \"\$(f_div[1]) \$(f_div[2])\" file counts-$2.txt"
}

t0=$(date +%s)
# stage 1: from the paper mixture, grown to target/8 living cells
{
  echo "$head"
  echo "boundary s s p"
  echo "read_data $root/examples/data/mixture-paper.data.gz extra/bond/per/atom 2 extra/special/per/atom 6"
  echo "$styles"
  echo "$fixes"
  echo "$dynamics"
  grow $((target / 8)) s1
} > in.s1
run s1
# stage 2: from the restart; the state right after reading is the saved state
{
  echo "$head"
  echo "read_restart s1.restart"
  echo "$styles"
  echo "$fixes"
  echo "$dynamics"
  echo "run 0"
  echo "write_data s2start.data pair ij"
  grow $((target * 2 / 5)) s2
} > in.s2
run s2
# stage 3: from the data file, with the fixes defined before read_data
box=$(awk '/xlo xhi/ {x0=$1; x1=$2} /ylo yhi/ {y0=$1; y1=$2} /zlo zhi/ {z0=$1; z1=$2}
  END {print x0-1, x1+1, y0-1, y1+1, z0, z1}' s2.data)
{
  echo "$head"
  echo "boundary s s p"
  echo "region box block $box"
  echo "create_box 2 box bond/types 2 extra/bond/per/atom 2 extra/special/per/atom 6"
  echo "$styles"
  echo "$fixes"
  echo "read_data s2.data add append fix p EpiCellGlobal-p EpiCellState fix div EpiCellGlobal-div NULL"
  echo "$dynamics"
  echo "run 0"
  echo "write_data s3start.data pair ij"
  grow "$target" s3
} > in.s3
run s3
t1=$(date +%s)

"$py" "$root/tools/soak/check.py" s1.data --counts counts-s1.txt
"$py" "$root/tools/soak/check.py" s2start.data --same-as s1.data
"$py" "$root/tools/soak/check.py" s2.data --counts counts-s2.txt
"$py" "$root/tools/soak/check.py" s3start.data --same-as s2.data
"$py" "$root/tools/soak/check.py" s3.data --counts counts-s3.txt
echo "soak: $((t1 - t0)) s of LAMMPS on 4 ranks ($(nproc) cores); living and dead cells at" \
  "the end: $(cat counts-s3.txt)"
