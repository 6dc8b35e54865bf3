/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "omp/fix_epicell_medium_omp.h"

#include "atom.h"

using namespace LAMMPS_NS;

void FixEpiCellMediumOMP::post_force(int)
{
  double **v = atom->v;
  double **f = atom->f;
  const int *mask = atom->mask;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
#if defined(_OPENMP)
#pragma omp parallel for schedule(static) default(none) shared(v, f, mask, type, nlocal)
#endif
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) {
      const double drag = gamma[type[i]];
      f[i][0] -= drag * v[i][0];
      f[i][1] -= drag * v[i][1];
      f[i][2] -= drag * v[i][2];
    }
}
