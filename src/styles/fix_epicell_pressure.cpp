/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "styles/fix_epicell_pressure.h"

#include "cells/cell_convention.h"
#include "cells/cell_sums.h"
#include "cells/epicell_error.h"
#include "cells/epicell_params.h"
#include "cells/ring_topology.h"
#include "cells/unwrap.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "memory.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

static const char cmd[] = "fix epicell/pressure";

/* fix ID group epicell/pressure [law constant|ramp|inherit|tissue] keyword values ...
     law constant (default)   every living cell of type T at the same P, daughters included:
                                type <T or range> <P>          file <params> <names> (key P)
     law ramp                 each cell ramps from P0 at its birth at `rate` to Pmax
     law inherit              as ramp, but a daughter keeps its mother's pressure
     law tissue               one pressure per cell type, the same for every cell of the type at
                              each moment: P_T(t) = min(P0_T + rate_T t, Pmax_T), t the time since
                              the fix was defined; daughters get P_T(t) (one pressure for the
                              whole tissue when the types share P0, Pmax and rate)
                                type <T or range> <P0> <Pmax> <rate>
                                file <params> <names>          (keys P0, Pmax, rate)
     law area                 a pressure set by the cell's own area at every force evaluation,
                              P_c = P_T (Aref_T / A_c)^alpha_T, the exact gradient of the energy
                              U_c = -P_T Aref_T g(A_c / Aref_T), g(u) = (u^(1-alpha) - 1)/(1-alpha)
                              (ln u at alpha = 1): a cell pushes less as it grows, more when squeezed
                                type <T or range> <P> <Aref> <alpha>
                                file <params> <names>          (keys P, Aref, alpha)
   Units: pressure nN/um (2D), rate nN/um/us, Aref um^2. A dead cell (fix epicell/divide) has
   P = 0. */
FixEpiCellPressure::FixEpiCellPressure(LAMMPS *lmp, int narg, char **arg) :
    FixEpiCellState(lmp, narg, arg, NSTATE), ring(nullptr), vector_step(-1), law(CONSTANT),
    tissue_time(0.0)
{
  if (atom->molecular != Atom::MOLECULAR)
    error->all(FLERR, "{}: needs a molecular atom style with bonds (atom_style bond)", cmd);
  EpiCell::require_2d(lmp, cmd);

  const int ntypes = atom->ntypes;
  p0.assign(ntypes + 1, 0.0);
  pmax.assign(ntypes + 1, 0.0);
  rate.assign(ntypes + 1, 0.0);
  aref.assign(ntypes + 1, 0.0);
  alpha.assign(ntypes + 1, 0.0);
  typeset.assign(ntypes + 1, 0);

  read_law(narg, arg);
  parse_keywords(narg, arg);

  scalar_flag = 1;
  extscalar = 1;
  energy_global_flag = 1;
  virial_global_flag = 1;
  thermo_energy = 1;
  thermo_virial = 1;
  vector_flag = 1;
  size_vector = 5;
  extvector = 0;
  restart_global = 1;
  ring = new EpiCell::RingTopology(lmp, cmd);
  require_restart_id();
  init_state();
}

// 'law NAME' anywhere among the keywords: the law decides how many values 'type' takes, so
// it is read before the others.
void FixEpiCellPressure::read_law(int narg, char **arg)
{
  int given = -1;
  for (int k = 3; k < narg; k++) {
    if (strcmp(arg[k], "law") != 0) continue;
    if (k + 1 >= narg)
      error->all(FLERR, "{}: 'law' needs constant, ramp, inherit, tissue or area", cmd);
    if (given >= 0)
      error->all(FLERR,
                 "{}: 'law' is given twice ('law {}' and 'law {}'); one fix has one growth law: "
                 "keep one, or use one fix epicell/pressure per law on disjoint groups",
                 cmd, arg[given + 1], arg[k + 1]);
    given = k;
    const std::string name = arg[k + 1];
    if (name == "constant")
      law = CONSTANT;
    else if (name == "ramp")
      law = RAMP;
    else if (name == "inherit")
      law = INHERIT;
    else if (name == "tissue")
      law = TISSUE;
    else if (name == "area")
      law = AREA;
    else
      error->all(FLERR, "{}: unknown growth law '{}' (constant, ramp, inherit, tissue or area)",
                 cmd, name);
  }
}

// The keywords after 'fix ID group epicell/pressure': law (read already), file, type.
void FixEpiCellPressure::parse_keywords(int narg, char **arg)
{
  const int ntypes = atom->ntypes;
  const bool constant = law == CONSTANT, by_area = law == AREA;
  const char *usage = constant ? "type T P" : by_area ? "type T P Aref alpha" : "type T P0 Pmax rate";

  int iarg = 3;
  bool any = false;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "law") == 0) {
      iarg += 2;
    } else if (strcmp(arg[iarg], "file") == 0) {
      iarg += EpiCell::parse_file_keyword(
          lmp, narg, arg, iarg, cmd,
          [this, constant, by_area](int t, const EpiCell::ParamFile &params,
                                    const std::string &name) {
            // a key the file lacks keeps the value an earlier 'file' or 'type' gave the
            // type (layered files: the model's, then a scene's own); with none, it is an
            // error that names the key
            const auto value = [&](const char *key, double earlier) {
              return params.cell_has(name, key) || !typeset[t] ? params.cell(name, key) : earlier;
            };
            if (by_area) {
              const double p = params.cell_has(name, "P") ? params.cell(name, "P")
                                                          : value("Pmax", pmax[t]);
              parse_area_type(t, t, p, value("Aref", aref[t]), value("alpha", alpha[t]));
            } else if (constant) {
              const double p = params.cell_has(name, "P") ? params.cell(name, "P")
                                                          : value("Pmax", pmax[t]);
              parse_type(t, t, p, p, 0.0);
            } else {
              parse_type(t, t, value("P0", p0[t]), value("Pmax", pmax[t]), value("rate", rate[t]));
            }
          });
      any = true;
    } else if (strcmp(arg[iarg], "type") == 0) {
      const int nvalues = constant ? 1 : 3;
      if (iarg + 2 + nvalues > narg)
        error->all(FLERR, "{}: expected '{}' (law {})", cmd, usage, law_name());
      int ilo, ihi;
      utils::bounds(FLERR, arg[iarg + 1], 1, ntypes, ilo, ihi, error);
      double v[3];
      for (int k = 0; k < nvalues; k++) v[k] = utils::numeric(FLERR, arg[iarg + 2 + k], false, lmp);
      if (constant) {
        // 'type T P0 Pmax rate' under the default law: refuse rather than guess
        if (iarg + 3 < narg && utils::is_double(arg[iarg + 3]))
          error->all(FLERR,
                     "{}: under law constant 'type' takes one pressure ('type T P'), but "
                     "more numbers follow '{}'; for a per-cell ramp write 'law ramp type T P0 Pmax "
                     "rate'",
                     cmd, arg[iarg + 2]);
        v[1] = v[0];
        v[2] = 0.0;
      }
      if (by_area)
        parse_area_type(ilo, ihi, v[0], v[1], v[2]);
      else
        parse_type(ilo, ihi, v[0], v[1], v[2]);
      iarg += 2 + nvalues;
      any = true;
    } else {
      error->all(FLERR, "{}: unknown keyword '{}' (expected 'law', 'file' or 'type')", cmd,
                 arg[iarg]);
    }
  }
  if (!any)
    error->all(FLERR, "{}: give the pressures with 'file <params> <names>' or '{}' (law {})", cmd,
               usage, law_name());
}

FixEpiCellPressure::~FixEpiCellPressure()
{
  delete ring;
}

void FixEpiCellPressure::parse_type(int ilo, int ihi, double p0_one, double pmax_one,
                                    double rate_one)
{
  if (!std::isfinite(p0_one) || !std::isfinite(pmax_one) || !std::isfinite(rate_one))
    error->all(FLERR, "{}: pressures and rate must be finite numbers (got P0={} Pmax={} rate={})",
               cmd, p0_one, pmax_one, rate_one);
  if (p0_one < 0.0)
    error->all(FLERR, "{}: pressure must be >= 0 (got {}); a cell under suction would collapse",
               cmd, p0_one);
  if (rate_one < 0.0)
    error->all(FLERR, "{}: growth rate must be >= 0 (got {}); a constant pressure has rate 0", cmd,
               rate_one);
  if (pmax_one < p0_one)
    error->all(FLERR, "{}: Pmax ({}) must be >= P0 ({})", cmd, pmax_one, p0_one);
  for (int t = ilo; t <= ihi; t++) {
    p0[t] = p0_one;
    pmax[t] = pmax_one;
    rate[t] = rate_one;
    typeset[t] = 1;
  }
}

void FixEpiCellPressure::parse_area_type(int ilo, int ihi, double p_one, double aref_one,
                                         double alpha_one)
{
  if (!std::isfinite(p_one) || !std::isfinite(aref_one) || !std::isfinite(alpha_one))
    error->all(FLERR, "{}: law area: P, Aref and alpha must be finite numbers (got {} {} {})",
               cmd, p_one, aref_one, alpha_one);
  if (p_one < 0.0)
    error->all(FLERR, "{}: law area: P must be >= 0 (got {}); a cell under suction would collapse",
               cmd, p_one);
  if (!(aref_one > 0.0))
    error->all(FLERR,
               "{}: law area: Aref must be > 0 (got {}): the area (um^2) at which a cell's "
               "pressure is P, e.g. the rest area of its ring",
               cmd, aref_one);
  if (alpha_one < 0.0)
    error->all(FLERR,
               "{}: law area: alpha must be >= 0 (got {}); 0 is a constant pressure, 1/2 a fixed "
               "force per bead on a round ring, 1 an ideal osmotic pressure",
               cmd, alpha_one);
  for (int t = ilo; t <= ihi; t++) {
    p0[t] = pmax[t] = p_one;
    rate[t] = 0.0;
    aref[t] = aref_one;
    alpha[t] = alpha_one;
    typeset[t] = 1;
  }
}

double FixEpiCellPressure::area_pressure(int type, double area) const
{
  return pmax[type] * std::pow(aref[type] / area, alpha[type]);
}

// U_c = -P Aref g(A / Aref), g(u) = (u^(1-alpha) - 1) / (1 - alpha), ln u at alpha = 1:
// dU/dA = -P (Aref / A)^alpha, the pressure of area_pressure.
double FixEpiCellPressure::area_energy(int type, double area) const
{
  const double u = area / aref[type], a = alpha[type];
  const double g = std::fabs(1.0 - a) < 1e-12 ? std::log(u) : (std::pow(u, 1.0 - a) - 1.0) / (1.0 - a);
  return -pmax[type] * aref[type] * g;
}

// law area: each living cell's pressure from its area at this force evaluation (a
// collective per-cell sum; cells cut by a processor boundary are reduced by key).
void FixEpiCellPressure::update_area_pressures()
{
  const EpiCell::CellMap cells =
      EpiCell::cell_sums(lmp, *ring, groupbit, nullptr, 0, nullptr, 0u);
  const EpiCell::RingTopology::Cells &slots = ring->cells();
  std::vector<double> area(slots.id.size(), 0.0);
  for (const auto &entry : cells) area[entry.second.slot] = entry.second.area;
  int *mask = atom->mask, *type = atom->type;
  area_energy_local = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit) || state[i][GROWING] == 0.0) continue;
    const double a = area[slots.slot[i]];
    if (!(a > 0.0))
      EpiCell::stop_one(lmp, FLERR,
                        fmt::format("{}: law area: cell {} has area {:.4g} um^2 at step {}: its "
                                    "ring is turned inside out or crossed, and its pressure "
                                    "(Aref/A)^alpha is undefined; the simulation is blowing up "
                                    "(reduce the time step, now {} us, or the pressure)",
                                    cmd, atom->molecule[i], a, update->ntimestep, update->dt));
    state[i][PRESSURE] = area_pressure(type[i], a);
    // each cell's energy once, on the rank of its anchor bead, for compute_scalar: the
    // positions stay those of this force evaluation until the step's output
    if (ring->is_anchor(i)) area_energy_local += area_energy(type[i], a);
  }
}

namespace {
const char *const law_names[] = {"constant", "ramp", "inherit", "tissue", "area"};
}

const char *FixEpiCellPressure::law_name() const
{
  return law_names[law];
}

double FixEpiCellPressure::tissue_pressure(int type) const
{
  return std::min(p0[type] + rate[type] * tissue_time, pmax[type]);
}

double FixEpiCellPressure::newborn_pressure(int type, double mother) const
{
  switch (law) {
    case RAMP:
      return p0[type];
    case INHERIT:
      return mother;
    case TISSUE:
      return tissue_pressure(type);
    default:
      return pmax[type];
  }
}

int FixEpiCellPressure::setmask()
{
  return POST_FORCE | MIN_POST_FORCE | INITIAL_INTEGRATE;
}

void FixEpiCellPressure::init()
{
  choose_data_section();
  if (const int any = EpiCell::first_unset_type(lmp, groupbit, typeset))
    error->all(FLERR,
               "{}: atom type {} is in group {} but has no growth law; add 'type {} {}' "
               "or name it in 'file'",
               cmd, any, group->names[igroup], any,
               law == CONSTANT ? "P" : law == AREA ? "P Aref alpha" : "P0 Pmax rate");
  EpiCell::check_no_other_fix_on_its_cells(
      lmp, fmt::format("fix {} {}", id, style), igroup, "epicell/pressure",
      "their cells would feel both pressures",
      "give each cell one epicell/pressure fix (its 'type' keyword sets each type's law) or "
      "make the groups disjoint",
      this);
}

void FixEpiCellPressure::setup(int vflag)
{
  EpiCell::check_cell_convention(lmp, *ring, igroup, cmd);
  post_force(vflag);
  check_first_step();
}

// A time step so large that a bead leaves its neighbours behind in the first step: the
// next neighbour build would stop at LAMMPS's "Bond atoms missing" (LAMMPS 4 Feb 2025 builds
// on that step, before any style sees the stretched bond). The setup's forces and
// velocities predict the step's move, v dt + f dt^2 / m; more than half the ghost cutoff
// is a blow-up. Setup only: no cost per step (later blow-ups grow over steps, and the
// bond style stops them).
void FixEpiCellPressure::check_first_step()
{
  if (update->nsteps == 0) return;    // run 0 takes no step
  const double dt = update->dt;
  const double limit = 0.5 * std::max(neighbor->cutneighmax, comm->cutghostuser);
  double **v = atom->v, **f = atom->f;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double m = atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]];
    const double dx = (v[i][0] + f[i][0] * dt / m) * dt, dy = (v[i][1] + f[i][1] * dt / m) * dt;
    const double move = std::sqrt(dx * dx + dy * dy);
    if (!(move <= limit))
      EpiCell::stop_one(
          lmp, FLERR,
          fmt::format("{}: atom {} (cell {}) would move {:.3g} um in the first step of this run "
                      "(force {:.4g} nN, mass {:.4g} pg), more than half the ghost cutoff "
                      "{:.4g} um: the simulation is blowing up. Reduce the time step (now {} "
                      "us; doc/performance.md, Stability, shows where it fails) or the "
                      "pressure or contact stiffness",
                      cmd, atom->tag[i], atom->molecule[i], move,
                      std::sqrt(f[i][0] * f[i][0] + f[i][1] * f[i][1]), m, 2.0 * limit, dt));
  }
}

void FixEpiCellPressure::min_setup(int vflag)
{
  EpiCell::check_cell_convention(lmp, *ring, igroup, cmd);
  post_force(vflag);
}

void FixEpiCellPressure::min_post_force(int vflag)
{
  post_force(vflag);
}

void FixEpiCellPressure::post_force(int vflag)
{
  ring->update();
  if (law == AREA) update_area_pressures();
  apply_forces(vflag);
}

EpiCell::Ring::Vec2 FixEpiCellPressure::pressure_force(int i, double **x) const
{
  const int ip = ring->prev(i), in = ring->next(i);
  return EpiCell::Ring::pressure_force({x[ip][0], x[ip][1]}, {x[in][0], x[in][1]},
                                       state[i][PRESSURE]);
}

void FixEpiCellPressure::non_finite(int i)
{
  EpiCell::stop_one(lmp, FLERR,
                    fmt::format("{}: atom {} (cell {}) has a non-finite position at step {}: the "
                                "simulation blew up (reduce the timestep, now {} us, or the "
                                "pressure)",
                                cmd, atom->tag[i], atom->molecule[i], update->ntimestep,
                                update->dt));
}

void FixEpiCellPressure::apply_forces(int vflag)
{
  ring->update();
  v_init(vflag);

  double **x = atom->x;
  double **f = atom->f;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  // Forces only: the energy and area are summed when output asks (compute_scalar,
  // compute_vector), from the same positions and pressures, as they do not change
  // between this force evaluation and the end of the step.
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (!std::isfinite(x[i][0]) || !std::isfinite(x[i][1])) non_finite(i);
    const auto force = pressure_force(i, x);
    f[i][0] += force.x;
    f[i][1] += force.y;
    if (evflag) {
      const double fx = force.x, fy = force.y;
      double xu[3];
      domain->unmap(x[i], atom->image[i], xu);
      double v[6] = {fx * xu[0], fy * xu[1], 0.0, fx * xu[1], 0.0, 0.0};
      v_tally(i, v);
    }
  }
  vector_step = -1;
}

// The pressure grows at the start of each step, before that step's force evaluation: the
// pressures of the last force evaluation stay in place until the step's output, and a
// run continues (or restarts) exactly where the previous one stopped.
void FixEpiCellPressure::initial_integrate(int)
{
  if (law == CONSTANT || law == AREA) return;    // area: set at each force evaluation
  const double dt = update->dt;
  int *mask = atom->mask;
  int *type = atom->type;
  if (law == TISSUE) {
    tissue_time += dt;
    for (int i = 0; i < atom->nlocal; i++)
      if ((mask[i] & groupbit) && state[i][GROWING] != 0.0)
        state[i][PRESSURE] = tissue_pressure(type[i]);
    return;
  }
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit) || state[i][GROWING] == 0.0) continue;
    const int t = type[i];
    state[i][PRESSURE] = std::min(state[i][PRESSURE] + rate[t] * dt, pmax[t]);
  }
}

void FixEpiCellPressure::set_global_state(const std::vector<double> &values)
{
  const int saved = static_cast<int>(values[0]);
  if (saved != law)
    error->all(FLERR,
               "{}: fix {} was saved with law {}, but is defined with law {}; give the same "
               "law to continue the run",
               cmd, id, saved >= 0 && saved < 5 ? law_names[saved] : "?", law_name());
  tissue_time = values[1];
}

// This rank's shares of the total area A = sum_i xu_i x d_i / 2 (d_i the closest-image
// bond vector, xu unwrapped, so that shares add up across ranks) and of the energy
// -sum_c P_c A_c (law area: sum_c U_c, summed where the forces were).
void FixEpiCellPressure::local_area_energy(double &area, double &energy)
{
  ring->update();
  double **x = atom->x;
  int *mask = atom->mask;
  imageint *image = atom->image;
  // unwrapping inlined (cells/unwrap.h), sums in locals
  const double *h = domain->h;
  area = energy = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const int in = ring->next(i);
    double xu0, xu1;
    EpiCell::unwrapped_xy(x[i], image[i], h, xu0, xu1);
    const double share = 0.5 * (xu0 * (x[in][1] - x[i][1]) - xu1 * (x[in][0] - x[i][0]));
    area += share;
    energy -= state[i][PRESSURE] * share;
  }
  // law area: the energy of the cells' whole areas, summed at the last force evaluation
  if (law == AREA) energy = area_energy_local;
}

double FixEpiCellPressure::compute_scalar()
{
  double area_local, energy_local, energy;
  local_area_energy(area_local, energy_local);
  MPI_Allreduce(&energy_local, &energy, 1, MPI_DOUBLE, MPI_SUM, world);
  return energy;
}

// Global reductions happen only when thermo or a compute asks, never in the force path.
void FixEpiCellPressure::reduce_vector()
{
  if (vector_step == update->ntimestep) return;
  double local[3] = {0.0, 0.0, 0.0}, largest = 0.0;    // cells, sum of P, cells at Pmax
  double area_local, energy_local;
  local_area_energy(area_local, energy_local);
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit) || !ring->is_anchor(i)) continue;
    local[0] += 1.0;
    local[1] += state[i][PRESSURE];
    largest = std::max(largest, state[i][PRESSURE]);
    if (state[i][GROWING] != 0.0 && state[i][PRESSURE] >= pmax[atom->type[i]]) local[2] += 1.0;
  }
  double sums[3];
  MPI_Allreduce(local, sums, 3, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&largest, &vector_values[2], 1, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(&area_local, &vector_values[3], 1, MPI_DOUBLE, MPI_SUM, world);
  vector_values[0] = sums[0];
  vector_values[1] = sums[0] > 0.0 ? sums[1] / sums[0] : 0.0;
  vector_values[4] = sums[2];
  vector_step = update->ntimestep;
}

/* 1: number of cells in the group, 2: mean cell pressure, 3: largest cell pressure,
   4: total cell area (at the pressures and positions of the last force evaluation),
   5: cells whose pressure has reached their type's Pmax (law constant: every living cell;
      a dead cell is never counted) */
double FixEpiCellPressure::compute_vector(int n)
{
  reduce_vector();
  return vector_values[n];
}

void FixEpiCellPressure::set_state(int i, double p, bool grows)
{
  state[i][PRESSURE] = p;
  state[i][GROWING] = grows ? 1.0 : 0.0;
}

// Cells that exist before the fix, or are inserted by other commands, start as newborns
// of the law: at P (constant), P0 (ramp, inherit) or the tissue's P(t).
void FixEpiCellPressure::initial_state(int i)
{
  const int t = atom->type[i];
  state[i][PRESSURE] = typeset[t] ? newborn_pressure(t, p0[t]) : 0.0;
  state[i][GROWING] = 1.0;
}
