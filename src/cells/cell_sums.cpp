#include "cells/cell_sums.h"

#include "cells/cell_reduce.h"
#include "cells/epicell_error.h"
#include "cells/ring_topology.h"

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
  ring.update();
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
                  const std::function<void(int, double *)> &extra)
{
  Atom *atom = lmp->atom;
  ring.update();
  double **x = atom->x;
  const int nlocal = atom->nlocal;
  const int width = NFIXED + nextra;

  std::unordered_map<tagint, std::vector<double>> local;
  std::unordered_map<tagint, bool> split;
  std::vector<double> more(nextra);
  const double *l0s = bond_rest_lengths(lmp);
  // beads of one cell often follow each other in memory: look the cell up once per run
  tagint last_cell = -1;
  std::vector<double> *last = nullptr;
  for (int i = 0; i < nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const int in = ring.next(i), ip = ring.prev(i);
    const tagint cell = atom->molecule[i];
    if (cell != last_cell) {
      last = &local[cell];
      last_cell = cell;
      if (last->empty()) last->assign(width, 0.0);
    }
    auto &v = *last;
    // a neighbour owned elsewhere (map() prefers the owned copy) puts the cell on
    // several ranks; an owned neighbour is never elsewhere
    const auto elsewhere = [&](int j) {
      if (j < nlocal) return false;
      const int o = atom->map(atom->tag[j]);
      return o < 0 || o >= nlocal;
    };
    if (elsewhere(in) || elsewhere(ip)) split[cell] = true;

    double xu[3];
    lmp->domain->unmap(x[i], atom->image[i], xu);
    const double dx = x[in][0] - x[i][0], dy = x[in][1] - x[i][1];
    Ring::AreaIntegrals edge;
    edge.add_edge({xu[0], xu[1]}, {xu[0] + dx, xu[1] + dy});
    const double r = sqrt(dx * dx + dy * dy);
    v[AREA] += edge.area;
    v[PERIMETER] += r;
    v[SX] += edge.sx;
    v[SY] += edge.sy;
    v[SXX] += edge.sxx;
    v[SYY] += edge.syy;
    v[SXY] += edge.sxy;
    v[BEADS] += 1.0;
    if (pressure) v[PRESSURE] += pressure(i);
    const double l0 = ring_bond_rest_length(lmp, l0s, i, atom->tag[in]);
    v[STRAIN] += Ring::bond_strain(r, l0);
    v[TYPE] += atom->type[i];    // all beads of a cell share its type
    if (nextra) {
      extra(i, more.data());
      for (int k = 0; k < nextra; k++) v[NFIXED + k] += more[k];
    }
  }

  PartialSums shared;
  for (const auto &kv : split) shared[kv.first] = local[kv.first];
  const PartialSums totals = reduce_by_key(lmp, shared, width);

  CellMap cells;
  cells.reserve(local.size());
  for (const auto &kv : local) {
    const auto it = totals.find(kv.first);
    const std::vector<double> &v = it == totals.end() ? kv.second : it->second;
    CellTotals &t = cells[kv.first];
    t.integrals = {v[AREA], v[SX], v[SY], v[SXX], v[SYY], v[SXY]};
    t.area = v[AREA];
    t.perimeter = v[PERIMETER];
    t.beads = v[BEADS];
    t.pressure_sum = v[PRESSURE];
    t.strain_sum = v[STRAIN];
    t.type = static_cast<int>(std::lround(v[TYPE] / v[BEADS]));
    t.extra.assign(v.begin() + NFIXED, v.end());
  }
  return cells;
}

}    // namespace EpiCell
