/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// Cell-cell contacts from pair style epicell/contact's per-cell-pair tally, combined over
// ranks: every pair once, and per-cell sums over a cell's contacts on every rank that
// holds a bead of it. Shared by compute epicell/cell, compute epicell/contact and fix
// epicell/divide (death by contact pressure).
#ifndef EPICELL_CELL_CONTACTS_H
#define EPICELL_CELL_CONTACTS_H

#include "cells/cell_sums.h"
#include "cells/contact_tally.h"

#include "lmptype.h"
#include "pointers.h"

#include <array>
#include <unordered_map>
#include <vector>

namespace EpiCell {

// What the functions below read: a per-cell-pair contact tally of a force evaluation
// (pair style epicell/contact implements it). `who` names the caller in the error when
// the evaluation at `step` was not tallied.
class ContactTallySource {
 public:
  virtual const ContactTally &contact_tally(LAMMPS_NS::bigint step, const char *who) const = 0;

 protected:
  ~ContactTallySource() = default;
};

// A pair of cells in contact with the totals of pair style epicell/contact's tally, on
// cell a from cell b, plus the total of a caller column.
struct CellContact {
  LAMMPS_NS::tagint a, b;    // a < b
  double fc[2], ff[2];       // conservative and friction force
  double contacts;           // bead pairs within the cutoff
  double extra;              // the caller's column (0 without one)
};

// Every cell pair in contact at the force evaluation of `step`, each on exactly one rank
// (the lowest-numbered rank that holds a share of its sums), with one more column summed
// over ranks per cell-pair key (contact_key) from `extra` when given.
// That rank holds beads of both cells. An error naming `who` if that evaluation was not
// tallied. Collective.
std::vector<CellContact> cell_contacts(LAMMPS_NS::LAMMPS *lmp, const ContactTallySource &pair,
                                       LAMMPS_NS::bigint step, const char *who,
                                       const KeyTable<double> *extra = nullptr);

// For every cell in `cells`: the sum over the cells b it touches of |F_ab| (conservative
// force) and their number, at the force evaluation of `step`. Collective.
std::unordered_map<LAMMPS_NS::tagint, std::array<double, 2>>
cell_contact_sums(LAMMPS_NS::LAMMPS *lmp, const ContactTallySource &pair, const CellMap &cells,
                  LAMMPS_NS::bigint step, const char *who);

}    // namespace EpiCell

#endif
