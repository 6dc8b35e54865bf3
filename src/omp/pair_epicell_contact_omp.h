/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

/* pair_style epicell/contact/omp: repulsion, adhesion and friction on OpenMP threads
   (LAMMPS's OPENMP package conventions: `package omp N`, `-sf omp`). Each thread takes a
   slice of the neighbour list, writes into its own force array (reduced by the package)
   and tallies cell-cell contacts into its own map (merged after the threads join). Forces
   and contact sums equal the serial style's to round-off. */
#ifdef PAIR_CLASS
// clang-format off
PairStyle(epicell/contact/omp,PairEpiCellContactOMP);
// clang-format on
#else

#ifndef EPICELL_PAIR_CONTACT_OMP_H
#define EPICELL_PAIR_CONTACT_OMP_H

#include "styles/pair_epicell_contact.h"
#include "thr_omp.h"

#include <vector>

namespace LAMMPS_NS {

class PairEpiCellContactOMP : public PairEpiCellContact, public ThrOMP {
 public:
  PairEpiCellContactOMP(class LAMMPS *);
  void compute(int, int) override;
  double memory_usage() override;

 protected:
  void tally_pair(int i, int j, int nlocal, int newton_pair, double energy, double fx, double fy,
                  double delx, double dely, void *ctx) override;

 private:
  std::vector<ContactMap> thread_contacts;
};

}    // namespace LAMMPS_NS

#endif
#endif
