/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "cells/cell_convention.h"

#include "cells/cell_reduce.h"
#include "cells/cell_sums.h"
#include "cells/epicell_error.h"
#include "cells/ring_topology.h"
#include "compat/epicell_compat.h"
#include "params/dump_frame.h"

#include "atom.h"
#include "bond.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "utils.h"

#include <algorithm>
#include <cmath>
#include <string>

using namespace LAMMPS_NS;

namespace EpiCell {

namespace {

  // One violation, ordered so that every rank agrees on the one to report: the smallest
  // cell ID, then the smallest kind.
  enum Kind {
    MOLECULE_ZERO,
    NOT_CONSECUTIVE,
    MIXED_TYPE,
    BOND_TYPE,
    TWO_RINGS,
    CLOCKWISE,
    WRONG_N,
    NKINDS
  };

  struct Violation {
    tagint cell = 0;
    int kind = NKINDS;
    double a = 0.0, b = 0.0, c = 0.0;    // details for the message
    bool found() const { return kind != NKINDS; }
    void keep(tagint cell_, int kind_, double a_, double b_ = 0.0, double c_ = 0.0)
    {
      if (found() && (cell < cell_ || (cell == cell_ && kind <= kind_))) return;
      *this = {cell_, kind_, a_, b_, c_};
    }
  };

  std::string message(const Violation &v, const char *style)
  {
    const auto tag = [](double t) {
      return static_cast<tagint>(t);
    };
    const std::string see = " (the cell molecule convention: doc/epicell_cell_molecule.rst)";
    switch (v.kind) {
      case MOLECULE_ZERO:
        return fmt::format("{}: atom {} has molecule ID 0; every bead needs the ID of its cell "
                           "(one molecule per cell){}",
                           style, tag(v.a), see);
      case NOT_CONSECUTIVE:
        return fmt::format(
            "{}: cell {} is not numbered along its ring: atom {} is bonded to atoms "
            "{} and {}, but the tags of a cell must be one consecutive block that "
            "increases along the ring; renumber the file (tools/epicell-cells writes "
            "it so; 'reset_atom_ids' breaks it){}",
            style, v.cell, tag(v.a), tag(v.b), tag(v.c), see);
      case MIXED_TYPE:
        return fmt::format("{}: cell {} mixes atom types (atom {} has type {}, its ring neighbour "
                           "type {}); a cell has one type{}",
                           style, v.cell, tag(v.a), (int) v.b, (int) v.c, see);
      case BOND_TYPE:
        return fmt::format("{}: cell {}: a bond of atom {} has bond type {}, but the bead's atom "
                           "type is {}; the membrane bonds of a cell have the bond type equal to "
                           "its cell (atom) type{}",
                           style, v.cell, tag(v.a), (int) v.b, (int) v.c, see);
      case TWO_RINGS:
        return fmt::format("{}: molecule {} holds {} rings; each cell is one ring with its own "
                           "molecule ID{}",
                           style, v.cell, (int) v.a, see);
      case CLOCKWISE:
        return fmt::format("{}: cell {} runs clockwise (area {:.4g} um^2 from the ring order); the "
                           "tags must increase counter-clockwise: reverse the order of its beads{}",
                           style, v.cell, v.a, see);
      default:
        return fmt::format(
            "{}: cell {} of type {} has {} beads, but bond type {}'s rest length was "
            "made for {} beads (bond_coeff ... file: key beads); use rings of that "
            "N or a parameter set for {} beads{}",
            style, v.cell, (int) v.b, (int) v.a, (int) v.b, (int) v.c, (int) v.a, see);
    }
  }

}    // namespace

void check_cell_convention(LAMMPS *lmp, RingTopology &ring, int igroup, const char *style)
{
  Atom *atom = lmp->atom;
  const int groupbit = lmp->group->bitmask[igroup];
  require_whole_cells(lmp, ring, igroup, style);
  ring.update();

  Violation v;
  const tagint *tag = atom->tag, *mol = atom->molecule;
  const int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const int ip = ring.prev(i), in = ring.next(i);
    const tagint t = tag[i], tp = tag[ip], tn = tag[in];
    if (mol[i] <= 0) v.keep(0, MOLECULE_ZERO, t);
    // next is tag + 1, except one wrap-around from the largest tag to the smallest; the
    // previous bead mirrors it
    const bool next_ok = tn == t + 1 || tn < t, prev_ok = tp == t - 1 || tp > t;
    if (!next_ok || !prev_ok || mol[in] != mol[i] || mol[ip] != mol[i] || (tn < t && tp > t))
      v.keep(mol[i], NOT_CONSECUTIVE, t, tp, tn);
    if (type[in] != type[i]) v.keep(mol[i], MIXED_TYPE, t, type[i], type[in]);
    for (int k = 0; k < atom->num_bond[i]; k++)
      if (atom->bond_type[i][k] != type[i])
        v.keep(mol[i], BOND_TYPE, t, atom->bond_type[i][k], type[i]);
  }

  // per cell: one anchor (a bead whose previous neighbour has a larger tag) per ring,
  // the signed area, the bead count. cell_sums() is collective: every rank takes this
  // branch or none (a rank that found a per-bead violation must not skip it alone).
  int found_here = v.found() ? 1 : 0, found_anywhere = 0;
  MPI_Allreduce(&found_here, &found_anywhere, 1, MPI_INT, MPI_MAX, lmp->world);
  if (!found_anywhere) {
    const CellMap cells = cell_sums(lmp, ring, groupbit, nullptr, 1, [&ring](int i, double *out) {
      out[0] = ring.is_anchor(i) ? 1.0 : 0.0;
    });
    int dim;
    const double *beads = lmp->force->bond
        ? static_cast<const double *>(lmp->force->bond->extract("beads", dim))
        : nullptr;
    for (const auto &kv : cells) {
      const CellTotals &c = kv.second;
      const int n = static_cast<int>(std::lround(c.beads));
      if (std::lround(c.extra[0]) != 1)
        v.keep(kv.first, TWO_RINGS, std::lround(c.extra[0]));
      else if (!(c.area > 0.0))
        v.keep(kv.first, CLOCKWISE, c.area);
      else if (beads && c.type <= atom->nbondtypes && beads[c.type] > 0.0 &&
               n != std::lround(beads[c.type]))
        v.keep(kv.first, WRONG_N, n, c.type, beads[c.type]);
    }
  }

  // agree on the violation to report: smallest cell, then kind
  struct {
    double key;
    int rank;
  } mine{v.found() ? (double) v.cell * NKINDS + v.kind : INFINITY, lmp->comm->me}, first;
  MPI_Allreduce(&mine, &first, 1, MPI_DOUBLE_INT, MPI_MINLOC, lmp->world);
  if (!std::isfinite(first.key)) return;
  double detail[5] = {(double) v.cell, (double) v.kind, v.a, v.b, v.c};
  MPI_Bcast(detail, 5, MPI_DOUBLE, first.rank, lmp->world);
  Violation shown;
  shown.keep(static_cast<tagint>(detail[0]), static_cast<int>(detail[1]), detail[2], detail[3],
             detail[4]);
  stop_all(lmp, FLERR, message(shown, style));
}

// The partner relation is symmetric (t lists p iff p lists t), so the sum of a hash of every
// listed partner equals the sum of each atom's hash times its number of partners. An atom
// that is gone breaks the balance: its partners still list it.
void check_bond_partners_exist(LAMMPS *lmp, const char *style)
{
  Atom *atom = lmp->atom;
  if (atom->molecular != Atom::MOLECULAR || !atom->nspecial) return;
  const auto residue = [atom](int i) {
    AtomSet listed, own;
    for (int k = 0; k < atom->nspecial[i][0]; k++) {
      listed.add(atom->special[i][k]);
      own.add(atom->tag[i]);
    }
    return std::make_pair(listed.hash_lo - own.hash_lo, listed.hash_hi - own.hash_hi);
  };
  bigint local[2] = {0, 0}, total[2];
  for (int i = 0; i < atom->nlocal; i++) {
    const auto r = residue(i);
    local[0] += r.first;
    local[1] += r.second;
  }
  MPI_Allreduce(local, total, 2, MPI_LMP_BIGINT, MPI_SUM, lmp->world);
  if (total[0] == 0 && total[1] == 0) return;
  // name a cell: the residue per molecule (31-bit halves: exact in doubles)
  PartialSums partials;
  for (int i = 0; i < atom->nlocal; i++) {
    const auto r = residue(i);
    auto &p = partials[static_cast<std::uint64_t>(atom->molecule ? atom->molecule[i] : 0)];
    p.resize(2, 0.0);
    p[0] += static_cast<double>(r.first);
    p[1] += static_cast<double>(r.second);
  }
  const PartialSums totals = reduce_by_key(lmp, partials, 2);
  double first = INFINITY, cell;
  for (const auto &kv : totals)
    if (kv.second[0] != 0.0 || kv.second[1] != 0.0) first = std::min(first, (double) kv.first);
  MPI_Allreduce(&first, &cell, 1, MPI_DOUBLE, MPI_MIN, lmp->world);
  stop_all(lmp, FLERR,
           fmt::format("{}: cell {} has ring neighbours that no longer exist: part of it was "
                       "deleted (delete_atoms leaves the others' special lists, and without "
                       "'bond yes' their bonds, naming the deleted beads: LAMMPS would stop at "
                       "'Bond atoms ... missing'); a cell needs all its beads: delete whole "
                       "cells with 'delete_atoms ... mol yes'",
                       style, std::isfinite(cell) ? static_cast<bigint>(cell) : 0));
}

bigint shared_beads(LAMMPS *lmp, int groupbit, const Fix *other)
{
  const int both = groupbit | other->groupbit;
  bigint mine = 0, shared = 0;
  for (int i = 0; i < lmp->atom->nlocal; i++)
    if ((lmp->atom->mask[i] & both) == both) mine++;
  MPI_Allreduce(&mine, &shared, 1, MPI_LMP_BIGINT, MPI_SUM, lmp->world);
  return shared;
}

void check_no_other_fix_on_its_cells(LAMMPS *lmp, const std::string &who, int igroup,
                                     const char *family, const std::string &why, const char *remedy,
                                     const Fix *self, const Fix *allowed)
{
  Modify *modify = lmp->modify;
  const std::string pattern = std::string("^") + family;
  const int groupbit = lmp->group->bitmask[igroup];
  for (const Fix *other : all_fixes(modify)) {
    if (other == self || other == allowed || !utils::strmatch(other->style, pattern)) continue;
    const bigint shared = shared_beads(lmp, groupbit, other);
    if (shared == 0) continue;
    stop_all(lmp, FLERR,
             fmt::format("{}: {} beads of its group {} are also in group {} of fix {} {}: {}; {}",
                         who, shared, lmp->group->names[igroup], lmp->group->names[other->igroup],
                         other->id, other->style, why, remedy));
  }
}

}    // namespace EpiCell
