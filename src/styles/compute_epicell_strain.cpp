/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "styles/compute_epicell_strain.h"

#include "cells/cell_sums.h"
#include "cells/epicell_error.h"
#include "cells/rerun_frame.h"
#include "cells/ring_topology.h"
#include "geometry/ring_geometry.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;

static const char cmd[] = "compute epicell/strain";

/* compute ID group epicell/strain */
ComputeEpiCellStrain::ComputeEpiCellStrain(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), ring(nullptr), nmax_atom(0), nmax_local(0)
{
  if (narg != 3)
    error->all(FLERR, "{}: takes no arguments (got '{}'); usage: compute ID group epicell/strain",
               cmd, arg[3]);
  if (atom->molecular != Atom::MOLECULAR)
    error->all(FLERR, "{}: cells are rings of bonded beads: use atom_style bond", cmd);
  peratom_flag = 1;
  size_peratom_cols = 0;
  local_flag = 1;
  size_local_rows = 0;
  size_local_cols = NCOLUMNS;
  ring = new EpiCell::RingTopology(lmp, cmd);
}

ComputeEpiCellStrain::~ComputeEpiCellStrain()
{
  memory->destroy(vector_atom);
  memory->destroy(array_local);
  delete ring;
}

void ComputeEpiCellStrain::init()
{
  EpiCell::require_2d(lmp, cmd);
  if (!force->bond)
    error->all(FLERR,
               "{}: needs the membrane bonds' rest lengths: define bond_style "
               "epicell/membrane first",
               cmd);
}

double ComputeEpiCellStrain::strain(int i, int j, const double *l0) const
{
  double **x = atom->x;
  const double r = std::hypot(x[j][0] - x[i][0], x[j][1] - x[i][1]);
  return EpiCell::Ring::bond_strain(r, EpiCell::ring_bond_rest_length(lmp, l0, i, atom->tag[j]));
}

void ComputeEpiCellStrain::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  EpiCell::check_rerun_frame(lmp, cmd);
  if (atom->nmax > nmax_atom) {
    nmax_atom = atom->nmax;
    memory->destroy(vector_atom);
    memory->create(vector_atom, nmax_atom, "epicell/strain:vector_atom");
  }
  ring->update();
  const double *l0 = EpiCell::bond_rest_lengths(lmp);
  for (int i = 0; i < atom->nlocal; i++)
    vector_atom[i] = (atom->mask[i] & groupbit)
        ? 0.5 * (strain(i, ring->next(i), l0) + strain(i, ring->prev(i), l0))
        : 0.0;
}

void ComputeEpiCellStrain::compute_local()
{
  invoked_local = update->ntimestep;
  EpiCell::check_rerun_frame(lmp, cmd);
  ring->update();
  const int *mask = atom->mask;
  int n = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if ((mask[i] & groupbit) && (mask[ring->next(i)] & groupbit)) n++;
  if (n > nmax_local) {
    nmax_local = n;
    memory->destroy(array_local);
    memory->create(array_local, nmax_local, NCOLUMNS, "epicell/strain:array_local");
  }
  size_local_rows = n;
  const double *l0 = EpiCell::bond_rest_lengths(lmp);
  int k = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    const int j = ring->next(i);
    if (!(mask[i] & groupbit) || !(mask[j] & groupbit)) continue;
    array_local[k][ATOM1] = atom->tag[i];
    array_local[k][ATOM2] = atom->tag[j];
    array_local[k][STRAIN] = strain(i, j, l0);
    k++;
  }
}

double ComputeEpiCellStrain::memory_usage()
{
  return (double) nmax_atom * sizeof(double) + (double) nmax_local * NCOLUMNS * sizeof(double);
}
