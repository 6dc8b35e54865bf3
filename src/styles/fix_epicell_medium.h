/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

/* EpiCell2D medium friction: the drag of the surrounding medium on every bead,
   F = -gamma_m v, with gamma_m per cell type from the parameter file (key gamma_m) or
   given per type. It is LAMMPS's fix viscous (which it extends: the same force, the same
   place in the step, run under minimize and rRESPA as fix viscous is) with the value
   taken from where the model's other values are. */
#ifdef FIX_CLASS
// clang-format off
FixStyle(epicell/medium,FixEpiCellMedium);
// clang-format on
#else

#ifndef EPICELL_FIX_MEDIUM_H
#define EPICELL_FIX_MEDIUM_H

#include "fix_viscous.h"

#include <vector>

namespace LAMMPS_NS {

class FixEpiCellMedium : public FixViscous {
 public:
  FixEpiCellMedium(class LAMMPS *, int, char **);
  void init() override;
  // the drag coefficient of atom type t (mass/time units: ug/s in units micro)
  double drag(int t) const { return gamma[t]; }

 private:
  std::vector<int> typeset;
  void set_type(int ilo, int ihi, double value);
};

}    // namespace LAMMPS_NS

#endif
#endif
