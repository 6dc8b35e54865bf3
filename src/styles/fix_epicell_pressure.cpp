#include "styles/fix_epicell_pressure.h"

#include "styles/epicell_params.h"
#include "styles/ring_topology.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "memory.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

static const char cmd[] = "fix epicell/pressure";

/* fix ID group epicell/pressure keyword values ...
     file <params> <cell-type name per atom type>   P0, Pmax, rate from the file
     type <T or range> <P0> <Pmax> <rate>            explicit, repeatable
   Units: pressure nN/um (2D), rate nN/um/us. */
FixEpiCellPressure::FixEpiCellPressure(LAMMPS *lmp, int narg, char **arg) :
    FixEpiCellState(lmp, narg, arg, NSTATE), ring(nullptr), vector_step(-1)
{
  if (atom->molecular != Atom::MOLECULAR)
    error->all(FLERR, "{}: needs a molecular atom style with bonds (atom_style bond)", cmd);
  if (domain->dimension != 2)
    error->all(FLERR, "{}: cells are 2D rings; use 'dimension 2' and fix enforce2d", cmd);

  const int ntypes = atom->ntypes;
  p0.assign(ntypes + 1, 0.0);
  pmax.assign(ntypes + 1, 0.0);
  rate.assign(ntypes + 1, 0.0);
  typeset.assign(ntypes + 1, 0);

  int iarg = 3;
  if (iarg >= narg)
    error->all(FLERR, "{}: give the growth law with 'file <params> <names>' or 'type T P0 Pmax rate'",
               cmd);
  while (iarg < narg) {
    if (strcmp(arg[iarg], "file") == 0) {
      iarg += EpiCell::parse_file_keyword(
          lmp, narg, arg, iarg, cmd,
          [this](int t, const EpiCell::ParamFile &params, const std::string &name) {
            parse_type(t, t, params.cell(name, "P0"), params.cell(name, "Pmax"),
                       params.cell(name, "rate"));
          });
    } else if (strcmp(arg[iarg], "type") == 0) {
      if (iarg + 5 > narg) error->all(FLERR, "{}: expected 'type T P0 Pmax rate'", cmd);
      int ilo, ihi;
      utils::bounds(FLERR, arg[iarg + 1], 1, ntypes, ilo, ihi, error);
      parse_type(ilo, ihi, utils::numeric(FLERR, arg[iarg + 2], false, lmp),
                 utils::numeric(FLERR, arg[iarg + 3], false, lmp),
                 utils::numeric(FLERR, arg[iarg + 4], false, lmp));
      iarg += 5;
    } else {
      error->all(FLERR, "{}: unknown keyword '{}' (expected 'file' or 'type')", cmd, arg[iarg]);
    }
  }

  scalar_flag = 1;
  extscalar = 1;
  energy_global_flag = 1;
  virial_global_flag = 1;
  thermo_energy = 1;
  thermo_virial = 1;
  vector_flag = 1;
  size_vector = 4;
  extvector = 0;
  ring = new EpiCell::RingTopology(lmp, cmd);
  init_state();
}

FixEpiCellPressure::~FixEpiCellPressure()
{
  delete ring;
}

void FixEpiCellPressure::parse_type(int ilo, int ihi, double p0_one, double pmax_one,
                                    double rate_one)
{
  if (rate_one < 0.0)
    error->all(FLERR, "{}: growth rate must be >= 0 (got {}); a constant pressure has rate 0",
               cmd, rate_one);
  if (pmax_one < p0_one)
    error->all(FLERR, "{}: Pmax ({}) must be >= P0 ({})", cmd, pmax_one, p0_one);
  for (int t = ilo; t <= ihi; t++) {
    p0[t] = p0_one;
    pmax[t] = pmax_one;
    rate[t] = rate_one;
    typeset[t] = 1;
  }
}

int FixEpiCellPressure::setmask()
{
  return POST_FORCE | MIN_POST_FORCE | INITIAL_INTEGRATE;
}

void FixEpiCellPressure::init()
{
  if (const int any = EpiCell::first_unset_type(lmp, groupbit, typeset))
    error->all(FLERR, "{}: atom type {} is in group {} but has no growth law; add 'type {} P0 "
               "Pmax rate' or name it in 'file'", cmd, any, group->names[igroup], any);
}

void FixEpiCellPressure::setup(int vflag)
{
  post_force(vflag);
}

void FixEpiCellPressure::min_setup(int vflag)
{
  post_force(vflag);
}

void FixEpiCellPressure::min_post_force(int vflag)
{
  post_force(vflag);
}

void FixEpiCellPressure::post_force(int vflag)
{
  apply_forces(vflag);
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
    if (!std::isfinite(x[i][0]) || !std::isfinite(x[i][1]))
      error->one(FLERR, "{}: atom {} has a non-finite position at step {}: the simulation blew "
                 "up (reduce the timestep or check the forces)", cmd, atom->tag[i],
                 update->ntimestep);
    const int ip = ring->prev(i), in = ring->next(i);
    const double p = state[i][PRESSURE];
    const double fx = 0.5 * p * (x[in][1] - x[ip][1]);
    const double fy = 0.5 * p * (x[ip][0] - x[in][0]);
    f[i][0] += fx;
    f[i][1] += fy;
    if (evflag) {
      double xu[3];
      domain->unmap(x[i], atom->image[i], xu);
      double v[6] = {fx * xu[0], fy * xu[1], 0.0, fx * xu[1], 0.0, 0.0};
      v_tally(i, v);
    }
  }
  vector_step = -1;
}

// The pressure ramps at the start of each step, before that step's force evaluation: the
// pressures of the last force evaluation stay in place until the step's output, and a
// run continues (or restarts) exactly where the previous one stopped.
void FixEpiCellPressure::initial_integrate(int)
{
  const double dt = update->dt;
  int *mask = atom->mask;
  int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit) || state[i][GROWING] == 0.0) continue;
    const int t = type[i];
    state[i][PRESSURE] = std::min(state[i][PRESSURE] + rate[t] * dt, pmax[t]);
  }
}

// This rank's shares of the total area A = sum_i xu_i x d_i / 2 (d_i the closest-image
// bond vector, xu unwrapped, so that shares add up across ranks) and of the energy
// -sum_c P_c A_c.
void FixEpiCellPressure::local_area_energy(double &area, double &energy)
{
  ring->update();
  double **x = atom->x;
  int *mask = atom->mask;
  imageint *image = atom->image;
  // unwrapping inlined (Domain::unmap is an out-of-line call per bead), sums in locals
  const double *h = domain->h;
  area = energy = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const int in = ring->next(i);
    const imageint img = image[i];
    const int xbox = (img & IMGMASK) - IMGMAX;
    const int ybox = (img >> IMGBITS & IMGMASK) - IMGMAX;
    const int zbox = (img >> IMG2BITS) - IMGMAX;
    const double xu0 = x[i][0] + h[0] * xbox + h[5] * ybox + h[4] * zbox;
    const double xu1 = x[i][1] + h[1] * ybox + h[3] * zbox;
    const double share = 0.5 * (xu0 * (x[in][1] - x[i][1]) - xu1 * (x[in][0] - x[i][0]));
    area += share;
    energy -= state[i][PRESSURE] * share;
  }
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
  double local[4] = {0.0, 0.0, 0.0, 0.0};
  double area_local, energy_local;
  local_area_energy(area_local, energy_local);
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit) || !ring->is_anchor(i)) continue;
    local[0] += 1.0;
    local[1] += state[i][PRESSURE];
    local[2] = std::max(local[2], state[i][PRESSURE]);
  }
  double sums[2];
  MPI_Allreduce(local, sums, 2, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&local[2], &vector_values[2], 1, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(&area_local, &vector_values[3], 1, MPI_DOUBLE, MPI_SUM, world);
  vector_values[0] = sums[0];
  vector_values[1] = sums[0] > 0.0 ? sums[1] / sums[0] : 0.0;
  vector_step = update->ntimestep;
}

/* 1: number of cells in the group, 2: mean cell pressure, 3: largest cell pressure,
   4: total cell area (at the pressures and positions of the last force evaluation) */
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

void FixEpiCellPressure::set_arrays(int i)
{
  const int t = atom->type[i];
  state[i][PRESSURE] = typeset[t] ? p0[t] : 0.0;
  state[i][GROWING] = 1.0;
}
