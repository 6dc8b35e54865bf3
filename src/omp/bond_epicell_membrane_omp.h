/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

/* bond_style epicell/membrane/omp: the membrane spring on OpenMP threads (LAMMPS's OPENMP
   package conventions: `package omp N`, `-sf omp`). Each thread takes a slice of the bond
   list and writes into its own force array, reduced by the package; forces equal the
   serial style's to round-off. */
#ifdef BOND_CLASS
// clang-format off
BondStyle(epicell/membrane/omp,BondEpiCellMembraneOMP);
// clang-format on
#else

#ifndef EPICELL_BOND_MEMBRANE_OMP_H
#define EPICELL_BOND_MEMBRANE_OMP_H

#include "styles/bond_epicell_membrane.h"
#include "thr_omp.h"

namespace LAMMPS_NS {

class BondEpiCellMembraneOMP : public BondEpiCellMembrane, public ThrOMP {
 public:
  BondEpiCellMembraneOMP(class LAMMPS *);
  void compute(int, int) override;

 protected:
  void tally_bond(int i1, int i2, int nlocal, int newton_bond, double ebond, double fbond,
                  double delx, double dely, double delz, void *ctx) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
