/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "styles/compute_epicell_cell.h"

#include "cells/cell_contacts.h"
#include "cells/cell_convention.h"
#include "cells/epicell_error.h"
#include "cells/ring_topology.h"
#include "compat/epicell_compat.h"
#include "geometry/ring_geometry.h"
#include "styles/fix_epicell_pressure.h"
#include "styles/pair_epicell_contact.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;

static const char cmd[] = "compute epicell/cell";

/* compute ID group epicell/cell [pressure <fix-ID>] [lineage <fix-ID>] */
ComputeEpiCellCell::ComputeEpiCellCell(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pressure(nullptr), lineage(nullptr), pair(nullptr), ring(nullptr),
    evaluated_at(-1), nmax_atom(0), nmax_local(0)
{
  if (!atom->molecule_flag || atom->molecular != Atom::MOLECULAR)
    error->all(FLERR, "{}: cells are molecules of bonded beads: use atom_style bond", cmd);
  int iarg = 3;
  while (iarg < narg) {
    const bool is_pressure = strcmp(arg[iarg], "pressure") == 0;
    if (!is_pressure && strcmp(arg[iarg], "lineage") != 0)
      error->all(FLERR,
                 "{}: unknown keyword '{}' (expected 'pressure <fix-ID>' or 'lineage "
                 "<fix-ID>')",
                 cmd, arg[iarg]);
    if (iarg + 2 > narg) error->all(FLERR, "{}: '{}' needs a fix ID", cmd, arg[iarg]);
    (is_pressure ? pressure_id : lineage_id) = arg[iarg + 1];
    iarg += 2;
  }

  peratom_flag = 1;
  size_peratom_cols = NCOLUMNS;
  local_flag = 1;
  timeflag = 1;    // the pair tallies contacts on the steps outputs schedule (matchstep)
  size_local_rows = 0;
  size_local_cols = NCOLUMNS;
  ring = new EpiCell::RingTopology(lmp, cmd);
}

ComputeEpiCellCell::~ComputeEpiCellCell()
{
  if (auto *p = PairEpiCellContact::find(lmp)) p->remove_contact_tally(this);
  memory->destroy(array_atom);
  memory->destroy(array_local);
  delete ring;
}

void ComputeEpiCellCell::init()
{
  EpiCell::require_2d(lmp, cmd);
  pressure = nullptr;
  if (!pressure_id.empty()) {
    Fix *fix = EpiCell::find_fix(modify, pressure_id);
    if (!fix)
      error->all(FLERR,
                 "{}: no fix with ID '{}' (keyword 'pressure'); define it first with "
                 "'fix {} <group> epicell/pressure ...'",
                 cmd, pressure_id, pressure_id);
    pressure = dynamic_cast<FixEpiCellPressure *>(fix);
    if (!pressure)
      error->all(FLERR, "{}: fix '{}' (keyword 'pressure') is a fix {}, not epicell/pressure", cmd,
                 pressure_id, fix->style);
    EpiCell::check_no_other_fix_on_its_cells(
        lmp, fmt::format("compute {} {}", id, style), igroup, "epicell/pressure",
        fmt::format("their pressure column would show fix {}'s values", pressure_id),
        "give the compute a group under the named pressure fix only, or one compute per "
        "pressure fix",
        nullptr, pressure);
  }
  lineage = nullptr;
  if (!lineage_id.empty()) {
    lineage = EpiCell::find_fix(modify, lineage_id);
    if (!lineage)
      error->all(FLERR,
                 "{}: no fix with ID '{}' (keyword 'lineage'); define the fix "
                 "epicell/divide first",
                 cmd, lineage_id);
    // its columns are pressure and growing, which would pass for mother and generation
    if (dynamic_cast<FixEpiCellPressure *>(lineage))
      error->all(FLERR,
                 "{}: fix '{}' (keyword 'lineage') is the fix epicell/pressure; give the "
                 "ID of the cells' fix epicell/divide (its pressure goes with 'pressure {}')",
                 cmd, lineage_id, lineage_id);
    if (!lineage->peratom_flag || lineage->size_peratom_cols < 2)
      error->all(FLERR,
                 "{}: fix '{}' (keyword 'lineage') has no per-atom array with mother "
                 "and generation in columns 1 and 2; give a fix epicell/divide",
                 cmd, lineage_id);
  }

  pair = PairEpiCellContact::find(lmp);
  if (pair)
    pair->add_contact_tally(this, [this](bigint step) {
      return matchstep(step) != 0;
    });
  else if (comm->me == 0)
    error->warning(FLERR, "{}: no pair_style epicell/contact, so the contact columns 14-16 are 0",
                   cmd);
  evaluated_at = -1;
}

void ComputeEpiCellCell::evaluate()
{
  if (evaluated_at == update->ntimestep) return;
  EpiCell::require_whole_cells(lmp, *ring, igroup, cmd);

  enum { GROWING, MOTHER_SUM, GENERATION_SUM, NEXTRA };
  std::function<double(int)> bead_pressure;
  if (pressure)
    bead_pressure = [this](int i) {    // beads outside the fix's group feel no pressure
      return (atom->mask[i] & pressure->groupbit) ? pressure->pressure(i) : 0.0;
    };
  const auto extra = [this](int i, double *v) {
    v[GROWING] = pressure ? (pressure->growing(i) ? 1.0 : 0.0) : 1.0;
    v[MOTHER_SUM] = lineage ? lineage->array_atom[i][0] : 0.0;
    v[GENERATION_SUM] = lineage ? lineage->array_atom[i][1] : 0.0;
  };
  const EpiCell::CellMap cells =
      EpiCell::cell_sums(lmp, *ring, groupbit, bead_pressure, NEXTRA, extra);
  std::unordered_map<tagint, std::array<double, 2>> contact;
  if (pair) contact = EpiCell::cell_contact_sums(lmp, *pair, cells, update->ntimestep, cmd);

  rows.clear();
  for (const auto &kv : cells) {
    const EpiCell::CellTotals &t = kv.second;
    Row &r = rows[kv.first];
    r[ID] = kv.first;
    r[TYPE] = t.type;
    r[ALIVE] = (t.extra[GROWING] > 0.0 || t.pressure() > 0.0) ? 1.0 : 0.0;
    r[AREA] = t.area;
    r[PERIMETER] = t.perimeter;
    r[PRESSURE] = t.pressure();
    r[XU] = t.cx();
    r[YU] = t.cy();
    double wrapped[3] = {t.cx(), t.cy(), 0.0};
    domain->remap(wrapped);
    r[X] = wrapped[0];
    r[Y] = wrapped[1];
    const auto shape = t.shape();
    r[ANGLE] = shape.angle;
    r[ASPECT] = shape.aspect;
    r[STRAIN] = t.mean_strain();
    const auto it = contact.find(kv.first);
    const double ftotal = it == contact.end() ? 0.0 : it->second[0];
    const double ncontacts = it == contact.end() ? 0.0 : it->second[1];
    r[CONTACTS] = ncontacts;
    r[FTOTAL] = ftotal;
    r[FMEAN] = ncontacts > 0.0 ? ftotal / ncontacts : 0.0;
    r[MOTHER] = t.extra[MOTHER_SUM] / t.beads;
    r[GENERATION] = t.extra[GENERATION_SUM] / t.beads;
  }
  evaluated_at = update->ntimestep;
}

void ComputeEpiCellCell::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  evaluate();
  if (atom->nmax > nmax_atom) {
    nmax_atom = atom->nmax;
    memory->destroy(array_atom);
    memory->create(array_atom, nmax_atom, NCOLUMNS, "epicell/cell:array_atom");
  }
  for (int i = 0; i < atom->nlocal; i++) {
    if (atom->mask[i] & groupbit)
      std::copy(rows[atom->molecule[i]].begin(), rows[atom->molecule[i]].end(), array_atom[i]);
    else
      std::fill(array_atom[i], array_atom[i] + NCOLUMNS, 0.0);
  }
}

void ComputeEpiCellCell::compute_local()
{
  invoked_local = update->ntimestep;
  evaluate();
  std::vector<tagint> mine;
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && ring->is_anchor(i)) mine.push_back(atom->molecule[i]);
  std::sort(mine.begin(), mine.end());

  const int n = static_cast<int>(mine.size());
  if (n > nmax_local) {
    nmax_local = n;
    memory->destroy(array_local);
    memory->create(array_local, nmax_local, NCOLUMNS, "epicell/cell:array_local");
  }
  size_local_rows = n;
  for (int k = 0; k < n; k++) std::copy(rows[mine[k]].begin(), rows[mine[k]].end(), array_local[k]);
}

double ComputeEpiCellCell::memory_usage()
{
  return ((double) nmax_atom + nmax_local) * NCOLUMNS * sizeof(double) +
      (double) rows.size() * (sizeof(Row) + sizeof(tagint));
}
