/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

/* EpiCell2D membrane strain (r - l0)/l0 of the ring bonds, with l0 the bond style's rest
   length of each bond.

     compute ID group epicell/strain

   Per atom (vector_atom): the mean strain of the bead's two ring bonds (0 outside the
   group), for strain maps (dump custom, dump image colouring).
   Local (array_local): one row per ring bond whose two beads are in the group, reported
   by the owner of its first bead (bonds run counter-clockwise, bead i to bead i+1):
     1 atom1   tag of the first bead
     2 atom2   tag of the next bead counter-clockwise
     3 strain */
#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(epicell/strain,ComputeEpiCellStrain);
// clang-format on
#else

#ifndef EPICELL_COMPUTE_STRAIN_H
#define EPICELL_COMPUTE_STRAIN_H

#include "compute.h"

namespace EpiCell {
class RingTopology;
}

namespace LAMMPS_NS {

class ComputeEpiCellStrain : public Compute {
 public:
  ComputeEpiCellStrain(class LAMMPS *, int, char **);
  ~ComputeEpiCellStrain() override;
  void init() override;
  void compute_peratom() override;
  void compute_local() override;
  double memory_usage() override;

  enum { ATOM1, ATOM2, STRAIN, NCOLUMNS };

 private:
  EpiCell::RingTopology *ring;
  int nmax_atom, nmax_local;

  // strain of the ring bond from owned bead i to its ring neighbour j (a local index);
  // l0: the bond style's rest lengths (EpiCell::bond_rest_lengths)
  double strain(int i, int j, const double *l0) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
