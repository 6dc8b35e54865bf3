// Cell-cell contacts from pair style epicell/contact's per-cell-pair tally, combined over
// ranks: every pair once, and per-cell sums over a cell's contacts on every rank that
// holds a bead of it. Shared by compute epicell/cell, compute epicell/contact and fix
// epicell/divide (death by contact pressure).
#ifndef EPICELL_CELL_CONTACTS_H
#define EPICELL_CELL_CONTACTS_H

#include "cells/cell_reduce.h"
#include "cells/cell_sums.h"

#include "lmptype.h"
#include "pointers.h"

#include <array>
#include <unordered_map>
#include <vector>

namespace LAMMPS_NS {
class PairEpiCellContact;
}

namespace EpiCell {

// A pair of cells in contact with the totals of pair style epicell/contact's tally, on
// cell a from cell b, plus the totals of caller columns.
struct CellContact {
  LAMMPS_NS::tagint a, b;    // a < b
  double fc[2], ff[2];       // conservative and friction force
  double contacts;           // bead pairs within the cutoff
  std::vector<double> extra;
};

// Every cell pair in contact at the force evaluation of `step`, each on exactly one rank
// (the lowest-numbered rank that holds a share of its sums), with `nextra` more columns
// summed per cell-pair key (PairEpiCellContact::contact_key) from `extra`. That rank
// holds beads of both cells. An error naming `who` if that evaluation was not tallied.
// Collective.
std::vector<CellContact> cell_contacts(LAMMPS_NS::LAMMPS *lmp,
                                       const LAMMPS_NS::PairEpiCellContact &pair,
                                       LAMMPS_NS::bigint step, const char *who,
                                       const PartialSums &extra = {}, int nextra = 0);

// The pair style epicell/contact in use (alone or in pair hybrid), or nullptr.
LAMMPS_NS::PairEpiCellContact *find_contact_pair(LAMMPS_NS::LAMMPS *lmp);

// For every cell in `cells`: the sum over the cells b it touches of |F_ab| (conservative
// force) and their number, at the force evaluation of `step`. Collective.
std::unordered_map<LAMMPS_NS::tagint, std::array<double, 2>>
cell_contact_sums(LAMMPS_NS::LAMMPS *lmp, const LAMMPS_NS::PairEpiCellContact &pair,
                  const CellMap &cells, LAMMPS_NS::bigint step, const char *who);

}    // namespace EpiCell

#endif
