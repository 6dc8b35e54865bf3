/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "cells/cell_sums.h"

#include "cells/cell_reduce.h"
#include "cells/epicell_error.h"
#include "cells/rerun_frame.h"
#include "cells/ring_topology.h"
#include "cells/unwrap.h"

#include "atom.h"
#include "bond.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;

namespace EpiCell {

namespace {
  enum { AREA, PERIMETER, SX, SY, SXX, SYY, SXY, BEADS, PRESSURE, STRAIN, TYPE, NFIXED };
}

const double *bond_rest_lengths(LAMMPS *lmp)
{
  if (!lmp->force->bond)
    lmp->error->all(FLERR, "EpiCell2D cell values need a bond style (bond_style epicell/membrane)");
  int dim;
  const double *l0 = static_cast<const double *>(lmp->force->bond->extract("l0", dim));
  if (!l0) l0 = static_cast<const double *>(lmp->force->bond->extract("r0", dim));
  if (!l0)
    lmp->error->all(FLERR,
                    "EpiCell2D cell values need the bond rest length: use bond_style "
                    "epicell/membrane (or a style that extracts r0)");
  return l0;
}

double ring_bond_rest_length(LAMMPS *lmp, const double *l0, int i, tagint next_tag)
{
  Atom *atom = lmp->atom;
  int btype = atom->type[i];
  for (int k = 0; k < atom->num_bond[i]; k++)
    if (atom->bond_atom[i][k] == next_tag) btype = atom->bond_type[i][k];
  return l0[btype];
}

void require_whole_cells(LAMMPS *lmp, RingTopology &ring, int igroup, const char *style)
{
  Atom *atom = lmp->atom;
  const int groupbit = lmp->group->bitmask[igroup];
  check_rerun_frame(lmp, style);
  ring.update();
  if (igroup == 0) return;    // group all holds every bead (the same on every rank)
  tagint split = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if (((atom->mask[i] ^ atom->mask[ring.next(i)]) & groupbit) != 0)
      split = std::max(split, atom->tag[i]);
  tagint any;
  MPI_Allreduce(&split, &any, 1, MPI_LMP_TAGINT, MPI_MAX, lmp->world);
  if (!any) return;
  const int i = atom->map(any);
  tagint cell = (i >= 0 && i < atom->nlocal) ? atom->molecule[i] : 0, which;
  MPI_Allreduce(&cell, &which, 1, MPI_LMP_TAGINT, MPI_MAX, lmp->world);
  stop_all(lmp, FLERR,
           fmt::format("{}: group {} holds only part of cell {} (atom {} and its next ring bead "
                       "differ in membership); put whole cells in the group, e.g. 'group NAME "
                       "molecule ...' or 'group NAME type ...'",
                       style, lmp->group->names[igroup], which, any));
}

CellMap cell_sums(LAMMPS *lmp, RingTopology &ring, int groupbit,
                  const std::function<double(int)> &pressure, int nextra,
                  const std::function<void(int, double *)> &extra, unsigned columns)
{
  Atom *atom = lmp->atom;
  ring.update();
  const RingTopology::Cells &slots = ring.cells();
  double **x = atom->x;
  const int nlocal = atom->nlocal;
  const int width = NFIXED + nextra;
  const size_t ncells = slots.id.size();

  // dense per-slot sums (the slots of this rank's cells, see RingTopology::cells)
  std::vector<double> local(ncells * width, 0.0);
  std::vector<char> split(ncells, 0);
  std::vector<int> first(ncells, -1);    // the first owned bead of each slot
  std::vector<double> more(nextra);
  const bool moments = columns & CELL_MOMENTS, strain = columns & CELL_STRAIN;
  const double *l0s = strain ? bond_rest_lengths(lmp) : nullptr;
  const double *h = lmp->domain->h;
  const imageint *image = atom->image;
  for (int i = 0; i < nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const int in = ring.next(i), ip = ring.prev(i);
    const int slot = slots.slot[i];
    double *v = &local[static_cast<size_t>(slot) * width];
    if (first[slot] < 0) first[slot] = i;
    // a neighbour owned elsewhere (map() prefers the owned copy) puts the cell on
    // several ranks; an owned neighbour is never elsewhere
    const auto elsewhere = [&](int j) {
      if (j < nlocal) return false;
      const int o = atom->map(atom->tag[j]);
      return o < 0 || o >= nlocal;
    };
    if (elsewhere(in) || elsewhere(ip)) split[slot] = 1;

    double xu0, xu1;
    unwrapped_xy(x[i], image[i], h, xu0, xu1);
    const double dx = x[in][0] - x[i][0], dy = x[in][1] - x[i][1];
    const double r = sqrt(dx * dx + dy * dy);
    if (moments) {
      Ring::AreaIntegrals edge;
      edge.add_edge({xu0, xu1}, {xu0 + dx, xu1 + dy});
      v[AREA] += edge.area;
      v[SX] += edge.sx;
      v[SY] += edge.sy;
      v[SXX] += edge.sxx;
      v[SYY] += edge.syy;
      v[SXY] += edge.sxy;
    } else
      v[AREA] += Ring::AreaIntegrals::edge_area({xu0, xu1}, {xu0 + dx, xu1 + dy});
    v[PERIMETER] += r;
    v[BEADS] += 1.0;
    if (pressure) v[PRESSURE] += pressure(i);
    if (strain) {
      const double l0 = ring_bond_rest_length(lmp, l0s, i, atom->tag[in]);
      v[STRAIN] += Ring::bond_strain(r, l0);
    }
    v[TYPE] += atom->type[i];    // all beads of a cell share its type
    if (nextra) {
      extra(i, more.data());
      for (int k = 0; k < nextra; k++) v[NFIXED + k] += more[k];
    }
  }

  PartialSums shared;
  for (size_t c = 0; c < ncells; c++)
    if (split[c])
      shared[slots.id[c]].assign(local.begin() + c * width, local.begin() + (c + 1) * width);
  const PartialSums totals = reduce_by_key(lmp, shared, width);

  CellMap cells;
  cells.reserve(ncells);
  for (size_t c = 0; c < ncells; c++) {
    if (first[c] < 0) continue;
    const double *v = &local[c * width];
    if (split[c]) v = totals.at(slots.id[c]).data();
    CellTotals &t = cells[slots.id[c]];
    t.slot = static_cast<int>(c);
    t.bead = first[c];
    t.integrals = {v[AREA], v[SX], v[SY], v[SXX], v[SYY], v[SXY]};
    t.area = v[AREA];
    t.perimeter = v[PERIMETER];
    t.beads = v[BEADS];
    t.pressure_sum = v[PRESSURE];
    t.strain_sum = v[STRAIN];
    t.type = static_cast<int>(std::lround(v[TYPE] / v[BEADS]));
    t.extra.assign(v + NFIXED, v + width);
  }
  return cells;
}

}    // namespace EpiCell
