/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

/* fix epicell/pressure/omp: the growth-pressure forces on OpenMP threads (LAMMPS's OPENMP
   package conventions: `package omp N`, `-sf omp`). Each bead's force needs only its own
   two ring neighbours, so the threads share the beads with no reduction; with a virial
   requested (fix_modify virial yes and a pressure compute on that step) the serial loop
   runs. Forces equal the serial style's exactly. */
#ifdef FIX_CLASS
// clang-format off
FixStyle(epicell/pressure/omp,FixEpiCellPressureOMP);
// clang-format on
#else

#ifndef EPICELL_FIX_PRESSURE_OMP_H
#define EPICELL_FIX_PRESSURE_OMP_H

#include "styles/fix_epicell_pressure.h"

namespace LAMMPS_NS {

class FixEpiCellPressureOMP : public FixEpiCellPressure {
 public:
  FixEpiCellPressureOMP(class LAMMPS *lmp, int narg, char **arg) :
      FixEpiCellPressure(lmp, narg, arg)
  {
  }

 protected:
  void apply_forces(int vflag) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
