/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "styles/compute_epicell_contact.h"

#include "compat/epicell_compat.h"

#include "cells/cell_contacts.h"
#include "cells/cell_sums.h"
#include "cells/epicell_error.h"
#include "cells/id_index.h"
#include "cells/ring_topology.h"
#include "styles/pair_epicell_contact.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;

static const char cmd[] = "compute epicell/contact";

namespace {

// Calls touch(j) for every neighbour j of bead i in `list` that belongs to another cell
// and lies within the pair cutoff.
template <class F>
void for_each_contact(const Atom *atom, double **cutsq, const NeighList *list, int i, F touch)
{
  double **x = atom->x;
  const int *type = atom->type;
  const tagint *molecule = atom->molecule;
  const int *jlist = list->firstneigh[i];
  for (int jj = 0; jj < list->numneigh[i]; jj++) {
    const int j = jlist[jj] & NEIGHMASK;
    if (molecule[j] == molecule[i]) continue;
    const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1];
    if (dx * dx + dy * dy < cutsq[type[i]][type[j]]) touch(j);
  }
}

}    // namespace

/* compute ID group epicell/contact */
ComputeEpiCellContact::ComputeEpiCellContact(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pair(nullptr), list(nullptr), ring(nullptr), nmax(0), touch(nullptr),
    nmax_touch(0), touch_overflow(false)
{
  if (narg != 3)
    error->all(FLERR, "{}: takes no arguments (got '{}'); usage: compute ID group epicell/contact",
               cmd, arg[3]);
  if (!atom->molecule_flag || atom->molecular != Atom::MOLECULAR)
    error->all(FLERR, "{}: cells are molecules of bonded beads: use atom_style bond", cmd);
  local_flag = 1;
  timeflag = 1;    // the pair tallies contacts on the steps outputs schedule (matchstep)
  size_local_rows = 0;
  size_local_cols = NCOLUMNS;
  comm_reverse = kTouch;
  ring = new EpiCell::RingTopology(lmp, cmd);
}

ComputeEpiCellContact::~ComputeEpiCellContact()
{
  if (auto *p = PairEpiCellContact::find(lmp)) p->remove_contact_tally(this);
  memory->destroy(array_local);
  memory->destroy(touch);
  delete ring;
}

void ComputeEpiCellContact::init()
{
  EpiCell::require_2d(lmp, cmd);
  pair = PairEpiCellContact::find(lmp);
  if (!pair)
    error->all(FLERR,
               "{}: needs pair_style epicell/contact (alone or in pair_style hybrid), "
               "whose force evaluation tallies the contact forces",
               cmd);
  pair->add_contact_tally(this, [this](bigint step) {
    return matchstep(step) != 0;
  });

  // occasional full list, built only when a bead touches more than kTouch cells: each
  // owned bead sees every bead near it, so the cells it touches are found on its owner
  EpiCell::request_neighbor_list(neighbor, this, instance_me,
                                 EpiCell::REQ_FULL | EpiCell::REQ_OCCASIONAL);
}

void ComputeEpiCellContact::init_list(int, NeighList *ptr)
{
  list = ptr;
}

// Adds `cell` to a bead's set; false when the set is full.
bool ComputeEpiCellContact::add_touch(tagint *set, tagint cell)
{
  for (int k = 0; k < kTouch; k++) {
    if (set[k] == cell) return true;
    if (set[k] == 0) {
      set[k] = cell;
      return true;
    }
  }
  return false;
}

// touch[i] for every owned bead i: the other cells with a bead within the pair cutoff of
// it. Every bead pair within the cutoff is in some rank's half list (the pair style's,
// current since the last build: no list to build), a pair with a ghost on one rank only
// under newton, on both without; the ghost's entries go back to its owner, where the sets
// merge (a union, so a pair seen twice counts once). Collective; false when a bead
// touches more than kTouch cells on some rank, or the pair style is a KOKKOS one (the
// caller uses the full list).
bool ComputeEpiCellContact::touching_from_half_list()
{
  // a KOKKOS pair style holds its list on the device, and a full one: use the own list
  if (pair->kokkosable) return false;
  if (atom->nmax > nmax_touch) {
    nmax_touch = atom->nmax;
    memory->grow(touch, nmax_touch, kTouch, "epicell/contact:touch");    // refilled below
  }
  const int nall = atom->nlocal + atom->nghost;
  if (nall > 0) std::fill(&touch[0][0], &touch[0][0] + (size_t) nall * kTouch, 0);
  const tagint *molecule = atom->molecule;
  const NeighList *half = pair->list;
  bool fits = true;
  for (int ii = 0; ii < half->inum; ii++) {
    const int i = half->ilist[ii];
    for_each_contact(atom, pair->cutsq, half, i, [&](int j) {
      fits &= add_touch(touch[i], molecule[j]);
      fits &= add_touch(touch[j], molecule[i]);
    });
  }
  touch_overflow = !fits;
  EpiCell::reverse_comm_compute(comm, this);
  int mine = touch_overflow ? 1 : 0, any = 0;
  MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, world);
  return any == 0;
}

int ComputeEpiCellContact::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < kTouch; k++) buf[m++] = static_cast<double>(touch[i][k]);
  return m;
}

void ComputeEpiCellContact::unpack_reverse_comm(int n, int *list_in, double *buf)
{
  int m = 0;
  for (int i = 0; i < n; i++) {
    tagint *set = touch[list_in[i]];
    for (int k = 0; k < kTouch; k++, m++) {
      const auto cell = static_cast<tagint>(buf[m]);    // IDs are exact in a double
      if (cell != 0 && !add_touch(set, cell)) touch_overflow = true;
    }
  }
}

// Per cell-pair key, the membrane length (half of each of its two bonds) of the owned
// beads that lie within the pair cutoff of a bead of the other cell, both cells' beads
// under the one key.
const EpiCell::KeyTable<double> &ComputeEpiCellContact::contact_membrane()
{
  ring->update();
  const bool from_half = touching_from_half_list();
  if (!from_half) neighbor->build_one(list);
  double **x = atom->x;
  const tagint *molecule = atom->molecule;

  membrane.clear();
  std::uint64_t last_key = ~std::uint64_t(0);    // the last key's entry: a run of beads
  size_t last = 0;                               // touching one cell adds to one entry
  std::vector<tagint> touched;
  const int n = from_half ? atom->nlocal : list->inum;
  for (int ii = 0; ii < n; ii++) {
    const int i = from_half ? ii : list->ilist[ii];
    touched.clear();
    if (from_half) {
      for (int k = 0; k < kTouch && touch[i][k] != 0; k++) touched.push_back(touch[i][k]);
    } else {
      for_each_contact(atom, pair->cutsq, list, i, [&](int j) {
        if (std::find(touched.begin(), touched.end(), molecule[j]) == touched.end())
          touched.push_back(molecule[j]);
      });
    }
    if (touched.empty()) continue;
    const int in = ring->next(i), ip = ring->prev(i);
    const double ax = x[in][0] - x[i][0], ay = x[in][1] - x[i][1];
    const double bx = x[i][0] - x[ip][0], by = x[i][1] - x[ip][1];
    const double share = 0.5 * (sqrt(ax * ax + ay * ay) + sqrt(bx * bx + by * by));
    for (const tagint other : touched) {
      const std::uint64_t key = PairEpiCellContact::contact_key(molecule[i], other);
      if (key != last_key) {
        last = membrane.index(key);
        last_key = key;
      }
      membrane.at(last) += share;
    }
  }
  return membrane;
}

void ComputeEpiCellContact::compute_local()
{
  invoked_local = update->ntimestep;
  EpiCell::require_whole_cells(lmp, *ring, igroup, cmd);
  const auto contacts =
      EpiCell::cell_contacts(lmp, *pair, update->ntimestep, cmd, &contact_membrane());

  // the reporting rank holds beads of both cells, as owned atoms or ghosts (slot 1: in the
  // group, 0: not; whole cells are in or out); group all holds every cell
  const bool all = igroup == 0;
  EpiCell::IdIndex member(all ? 0 : contacts.size() + 1);
  tagint last_cell = -1;
  for (int i = 0; !all && i < atom->nlocal + atom->nghost; i++)
    if (atom->molecule[i] != last_cell) {
      last_cell = atom->molecule[i];
      bool added;
      member.find_or_add(last_cell, (atom->mask[i] & groupbit) != 0, added);
    }
  const auto in_group = [&member, all](tagint cell) {
    return all || member.find(cell) == 1;
  };

  int rows = 0;
  for (const auto &c : contacts)
    if (in_group(c.a) && in_group(c.b)) rows++;
  if (rows > nmax) {
    nmax = rows;
    memory->destroy(array_local);
    memory->create(array_local, nmax, NCOLUMNS, "epicell/contact:array_local");
  }
  size_local_rows = rows;

  int n = 0;
  for (const auto &c : contacts) {
    if (!in_group(c.a) || !in_group(c.b)) continue;
    double *row = array_local[n++];
    row[A] = c.a;
    row[B] = c.b;
    row[FX] = c.fc[0];
    row[FY] = c.fc[1];
    row[FMAG] = std::hypot(c.fc[0], c.fc[1]);
    row[FFX] = c.ff[0];
    row[FFY] = c.ff[1];
    row[CONTACTS] = c.contacts;
    row[LENGTH] = 0.5 * c.extra;
  }
}

double ComputeEpiCellContact::memory_usage()
{
  return (double) nmax * NCOLUMNS * sizeof(double) + (double) nmax_touch * kTouch * sizeof(tagint) +
      membrane.memory_bytes();
}
