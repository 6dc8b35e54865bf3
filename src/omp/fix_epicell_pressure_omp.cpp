/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "omp/fix_epicell_pressure_omp.h"

#include "cells/ring_topology.h"

#include "atom.h"

#include <cmath>

using namespace LAMMPS_NS;

void FixEpiCellPressureOMP::apply_forces(int vflag)
{
  v_init(vflag);
  if (evflag) {    // v_tally accumulates into shared sums: serial
    FixEpiCellPressure::apply_forces(vflag);
    return;
  }
  ring->update();
  double **x = atom->x;
  double **f = atom->f;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  int bad = nlocal;    // the first bead with a non-finite position, reported after the threads

#if defined(_OPENMP)
#pragma omp parallel for default(shared) schedule(static) reduction(min : bad)
#endif
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (!std::isfinite(x[i][0]) || !std::isfinite(x[i][1])) {
      if (i < bad) bad = i;
      continue;
    }
    const auto force = pressure_force(i, x);
    f[i][0] += force.x;
    f[i][1] += force.y;
  }
  if (bad < nlocal) non_finite(bad);
  vector_step = -1;
}
