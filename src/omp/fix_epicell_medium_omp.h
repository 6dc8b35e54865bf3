/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

/* fix epicell/medium/omp: the medium drag on OpenMP threads (LAMMPS's OPENMP package
   conventions: `package omp N`, `-sf omp`). Each bead's drag needs only its own velocity,
   so the threads share the beads with no reduction; forces equal the serial style's
   exactly. (LAMMPS's OPENMP package has no fix viscous/omp.) */
#ifdef FIX_CLASS
// clang-format off
FixStyle(epicell/medium/omp,FixEpiCellMediumOMP);
// clang-format on
#else

#ifndef EPICELL_FIX_MEDIUM_OMP_H
#define EPICELL_FIX_MEDIUM_OMP_H

#include "styles/fix_epicell_medium.h"

namespace LAMMPS_NS {

class FixEpiCellMediumOMP : public FixEpiCellMedium {
 public:
  FixEpiCellMediumOMP(class LAMMPS *lmp, int narg, char **arg) : FixEpiCellMedium(lmp, narg, arg) {}
  void post_force(int) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
