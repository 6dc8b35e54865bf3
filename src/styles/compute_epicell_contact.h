/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

/* EpiCell2D cell-cell contacts: one local row per pair of different cells in contact at
   the last force evaluation (at least one bead pair within the pair cutoff of pair
   style epicell/contact), each pair reported once whatever the number of ranks.

     compute ID group epicell/contact

   Columns (array_local, c_ID[k]), forces on cell a from cell b (F_ba = -F_ab):
     1 a       lower cell (molecule) ID
     2 b       higher cell ID
     3 fx      conservative (repulsion + adhesion) force, sum over bead pairs of f_ij
     4 fy
     5 fmag    |F_ab| of the conservative force
     6 ffx     friction force
     7 ffy
     8 contacts  bead pairs within the cutoff
     9 length  contact length: mean over the two cells of the membrane length (half the
               two bonds of each bead) of the beads within the cutoff of the other cell
   A row appears when both cells are in the group; groups must hold whole cells. */
#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(epicell/contact,ComputeEpiCellContact);
// clang-format on
#else

#ifndef EPICELL_COMPUTE_CONTACT_H
#define EPICELL_COMPUTE_CONTACT_H

#include "compute.h"

#include "cells/contact_tally.h"

#include "lmptype.h"

#include <vector>

namespace EpiCell {
class RingTopology;
}

namespace LAMMPS_NS {
class PairEpiCellContact;
}

namespace LAMMPS_NS {

class ComputeEpiCellContact : public Compute {
 public:
  ComputeEpiCellContact(class LAMMPS *, int, char **);
  ~ComputeEpiCellContact() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void compute_local() override;
  double memory_usage() override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;

  enum { A, B, FX, FY, FMAG, FFX, FFY, CONTACTS, LENGTH, NCOLUMNS };

 private:
  PairEpiCellContact *pair;
  class NeighList *list;
  EpiCell::RingTopology *ring;
  int nmax;

  // The other cells each bead touches (molecule IDs, 0 = none), up to kTouch: filled
  // from the pair style's half list, the ghosts' entries merged into their owners by
  // reverse communication. More cells at one bead: the occasional full list instead.
  static constexpr int kTouch = 4;
  tagint **touch;
  int nmax_touch;
  bool touch_overflow;
  static bool add_touch(tagint *set, tagint cell);
  bool touching_from_half_list();

  // per cell-pair key, the membrane lengths of both cells' beads in the contact (kept:
  // refilling allocates nothing)
  EpiCell::KeyTable<double> membrane;
  const EpiCell::KeyTable<double> &contact_membrane();
};

}    // namespace LAMMPS_NS

#endif
#endif
