/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "styles/bond_epicell_membrane.h"

#include "cells/cell_convention.h"
#include "cells/epicell_error.h"
#include "cells/epicell_params.h"
#include "compat/epicell_compat.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "math_const.h"
#include "memory.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using MathConst::MY_PI;

static const char cmd[] = "bond_coeff for bond style epicell/membrane";
static const char style[] = "bond style epicell/membrane";

BondEpiCellMembrane::BondEpiCellMembrane(LAMMPS *lmp) :
    Bond(lmp), k(nullptr), l0(nullptr), beads(nullptr)
{
  reinitflag = 1;
  // LAMMPS versions with per-bond extras: compute bond/local ... b1 is the strain
  EpiCell::bond_extra_init(this, 1);
}

BondEpiCellMembrane::~BondEpiCellMembrane()
{
  EpiCell::bond_extra_free(this);
  if (allocated && !copymode) {
    memory->destroy(setflag);
    memory->destroy(k);
    memory->destroy(l0);
    memory->destroy(beads);
  }
}

void BondEpiCellMembrane::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  set_limits();
  const int torn = eval(0, neighbor->nbondlist, atom->f, nullptr);
  if (torn >= 0) blow_up(torn);
}

void BondEpiCellMembrane::tally_bond(int i1, int i2, int nlocal, int newton_bond, double ebond,
                                     double fbond, double delx, double dely, double delz, void *)
{
  ev_tally(i1, i2, nlocal, newton_bond, ebond, fbond, delx, dely, delz);
}

// The bonds bondlist[from, to): forces into f (atom->f, or a thread's share), energy and
// virial through tally_bond (`ctx` passed on). Returns the index of a bond stretched to
// kMaxStretch rest lengths (the caller stops the run), -1 when none is.
int BondEpiCellMembrane::eval(int from, int to, double **f, void *ctx)
{
  double **x = atom->x;
  int **bondlist = neighbor->bondlist;
  const int nlocal = atom->nlocal;
  const int newton_bond = force->newton_bond;
  double ebond = 0.0;

  for (int n = from; n < to; n++) {
    const int i1 = bondlist[n][0], i2 = bondlist[n][1], type = bondlist[n][2];
    const double delx = x[i1][0] - x[i2][0];
    const double dely = x[i1][1] - x[i2][1];
    const double delz = x[i1][2] - x[i2][2];
    const double r = sqrt(delx * delx + dely * dely + delz * delz);
    const double dr = r - l0[type];
    // a growing membrane stretches by tens of percent; ten rest lengths is a blow-up
    // (K = 0, allowed with a warning, is no spring and may stretch at will)
    if (!(r < rmax[type]) && k[type] > 0.0) return n;
    const double fbond = r > 0.0 ? -k[type] * dr / r : 0.0;
    if (eflag_either) ebond = 0.5 * k[type] * dr * dr;

    if (newton_bond || i1 < nlocal) {
      f[i1][0] += delx * fbond;
      f[i1][1] += dely * fbond;
      f[i1][2] += delz * fbond;
    }
    if (newton_bond || i2 < nlocal) {
      f[i2][0] -= delx * fbond;
      f[i2][1] -= dely * fbond;
      f[i2][2] -= delz * fbond;
    }
    if (evflag) tally_bond(i1, i2, nlocal, newton_bond, ebond, fbond, delx, dely, delz, ctx);
  }
  return -1;
}

// The longest a bond may be: kMaxStretch rest lengths, and less than LAMMPS's ghost
// cutoff, beyond which the far atom of a bond goes missing at the next neighbour build
// ("Bond atoms missing", which names no cause).
void BondEpiCellMembrane::set_limits()
{
  if (!update->setupflag && static_cast<int>(rmax.size()) == atom->nbondtypes + 1) return;
  const double ghost = std::max(neighbor->cutneighmax, comm->cutghostuser);
  rmax.assign(atom->nbondtypes + 1, 0.0);
  for (int t = 1; t <= atom->nbondtypes; t++)
    rmax[t] = std::min(kMaxStretch * l0[t], std::max(kGhostShare * ghost, 1.5 * l0[t]));
}

void BondEpiCellMembrane::blow_up(int n)
{
  const int i1 = neighbor->bondlist[n][0], i2 = neighbor->bondlist[n][1];
  const int type = neighbor->bondlist[n][2];
  double **x = atom->x;
  const double r =
      sqrt(pow(x[i1][0] - x[i2][0], 2) + pow(x[i1][1] - x[i2][1], 2) + pow(x[i1][2] - x[i2][2], 2));
  const tagint *mol = atom->molecule;
  // a long bond that no ring has: a topology error, not a blow-up
  if (mol && mol[i1] != mol[i2])
    EpiCell::stop_one(lmp, FLERR,
                      fmt::format("{}: a bond joins atoms {} and {} of two cells ({} and {}), "
                                  "{:.4g} um apart: a membrane bond joins ring neighbours of "
                                  "one cell; remove the bonds between cells (a data file's extra "
                                  "bond, create_bonds, fix bond/create) with delete_bonds; see "
                                  "doc/epicell_cell_molecule.rst",
                                  style, atom->tag[i1], atom->tag[i2], mol[i1], mol[i2], r));
  for (int i : {i1, i2})
    if (i < atom->nlocal && atom->nspecial[i][0] != 2)
      EpiCell::stop_one(lmp, FLERR,
                        fmt::format("{}: atom {} (cell {}) has {} bond partners, but a cell bead "
                                    "has exactly 2, its ring neighbours, and its bond to atom {} "
                                    "is {:.4g} um long: remove the extra bonds (delete_bonds); "
                                    "see doc/epicell_cell_molecule.rst",
                                    style, atom->tag[i], mol ? mol[i] : 0, atom->nspecial[i][0],
                                    atom->tag[i == i1 ? i2 : i1], r));
  if (r < kMaxStretch * l0[type]) {    // stopped at the ghost cutoff's limit
    const double nb = beads ? beads[type] : 0.0;
    const std::string critical = nb >= 3.0
        ? fmt::format(" {:.4g} nN/um (2 K tan(pi/N), K = {:.4g} nN/um, N = {:g})",
                      2.0 * k[type] * tan(MY_PI / nb), k[type], nb)
        : std::string(" 2 K tan(pi/N)");
    EpiCell::stop_one(
        lmp, FLERR,
        fmt::format("{}: the bond between atoms {} and {} (cell {}) is {:.4g} um long, {:.3g} "
                    "times its rest length, at step {}: near LAMMPS's ghost cutoff {:.4g} um, "
                    "beyond which a bond loses its far atom ('Bond atoms missing'). Either the "
                    "cell inflates without bound (a ring has no equilibrium above the critical "
                    "pressure{} of its membrane: lower the pressure, or let the cell divide "
                    "before), or the simulation is blowing up (reduce the time step, now {} us). "
                    "A larger 'comm_modify cutoff' only delays the stop",
                    style, atom->tag[i1], atom->tag[i2], mol ? mol[i1] : 0, r, r / l0[type],
                    update->ntimestep, std::max(neighbor->cutneighmax, comm->cutghostuser),
                    critical, update->dt));
  }
  EpiCell::stop_one(lmp, FLERR,
                    fmt::format("{}: the bond between atoms {} and {} (cell {}) is {:.4g} um "
                                "long, {:.3g} times its rest length {:.4g} um, at step {}: the "
                                "simulation is blowing up. Reduce the time step (now {} us; "
                                "examples/charts/stability.png shows where it fails) or the "
                                "pressure or contact stiffness",
                                style, atom->tag[i1], atom->tag[i2], atom->molecule[i1], r,
                                r / l0[type], l0[type], update->ntimestep, update->dt));
}

void BondEpiCellMembrane::init_style()
{
  EpiCell::require_2d(lmp, "bond_style epicell/membrane");
  // before the setup's neighbour build, which would stop at the first missing bond atom
  EpiCell::check_bond_partners_exist(lmp, "bond_style epicell/membrane");
}

void BondEpiCellMembrane::settings(int narg, char **arg)
{
  if (narg > 0)
    error->all(FLERR, "bond_style epicell/membrane takes no arguments (got '{}')", arg[0]);
  EpiCell::bond_extra_hybrid_guard(this, lmp);
}

void BondEpiCellMembrane::allocate()
{
  allocated = 1;
  const int n = atom->nbondtypes;
  memory->create(k, n + 1, "bond:k");
  memory->create(l0, n + 1, "bond:l0");
  memory->create(beads, n + 1, "bond:beads");
  memory->create(setflag, n + 1, "bond:setflag");
  for (int i = 0; i <= n; i++) {
    setflag[i] = 0;
    beads[i] = 0.0;
  }
}

void BondEpiCellMembrane::set_type(int type, double k_one, double l0_one, double beads_one)
{
  if (!(l0_one > 0.0) || !std::isfinite(l0_one))
    error->all(FLERR, "{}: rest length l0 must be > 0 (got {}) for bond type {}", cmd, l0_one,
               type);
  if (!(k_one >= 0.0) || !std::isfinite(k_one))
    error->all(FLERR, "{}: stiffness K must be >= 0 and finite (got {}) for bond type {}", cmd,
               k_one, type);
  if (k_one == 0.0 && comm->me == 0)
    error->warning(FLERR,
                   "{}: K = 0 for bond type {}: its membranes have no stiffness, so any "
                   "internal pressure inflates them without bound",
                   cmd, type);
  k[type] = k_one;
  l0[type] = l0_one;
  beads[type] = beads_one;
  setflag[type] = 1;
}

/* Forms:
     bond_coeff T K l0
     bond_coeff T modulus E_m l0                 K = E_m / l0
     bond_coeff * file <params> <name per bond type>
   In the parameter file a cell type gives `K` or `modulus`, and `l0` or both `radius`
   (rest radius R0) and `beads` (N), l0 = 2 R0 sin(pi/N). */
void BondEpiCellMembrane::coeff(int narg, char **arg)
{
  if (!allocated) allocate();
  if (narg < 2)
    error->all(FLERR, "{}: expected 'T K l0', 'T modulus E_m l0' or '* file F names'", cmd);

  if (strcmp(arg[1], "file") == 0) {
    if (strcmp(arg[0], "*") != 0)
      error->all(FLERR, "{}: the file form maps every bond type: use 'bond_coeff * file ...'", cmd);
    if (narg < 3) error->all(FLERR, "{}: 'file' needs a parameter file name", cmd);
    const auto params = EpiCell::load_param_file(lmp, arg[2], cmd);
    const auto names =
        EpiCell::map_type_names(lmp, params, atom->nbondtypes, narg - 3, &arg[3], cmd, "bond");
    for (int t = 1; t <= atom->nbondtypes; t++) {
      const std::string &name = names[t];
      if (name == "NULL") continue;
      try {
        if (!params.cell_has(name, "K") && !params.cell_has(name, "modulus"))
          error->all(FLERR,
                     "{}: cell type '{}' in {} needs the membrane stiffness: key K (nN/um) "
                     "or modulus (E_m = K l0, nN)",
                     cmd, name, arg[2]);
        if (!params.cell_has(name, "l0") &&
            !(params.cell_has(name, "radius") && params.cell_has(name, "beads")))
          error->all(FLERR,
                     "{}: cell type '{}' in {} needs the rest length: key l0 (um), or "
                     "radius (um) and beads",
                     cmd, name, arg[2]);
        double l0_one;
        const double n = params.cell_or(name, "beads", 0.0);
        if (params.cell_has(name, "beads") && !(n >= 3.0 && n == std::floor(n)))
          error->all(FLERR,
                     "{}: cell type '{}' in {}: beads must be a whole number >= 3 (got "
                     "{})",
                     cmd, name, arg[2], n);
        if (params.cell_has(name, "l0"))
          l0_one = params.cell(name, "l0");
        else
          l0_one = 2.0 * params.cell(name, "radius") * sin(M_PI / params.cell(name, "beads"));
        const double k_one = params.cell_has(name, "K") ? params.cell(name, "K")
                                                        : params.cell(name, "modulus") / l0_one;
        set_type(t, k_one, l0_one, n);
      } catch (EpiCell::ParamError &e) {
        error->all(FLERR, "{}: {}", cmd, e.what());
      }
    }
    return;
  }

  int ilo, ihi;
  utils::bounds(FLERR, arg[0], 1, atom->nbondtypes, ilo, ihi, error);
  double k_one, l0_one;
  if (strcmp(arg[1], "modulus") == 0) {
    if (narg != 4) error->all(FLERR, "{}: expected 'T modulus E_m l0'", cmd);
    l0_one = utils::numeric(FLERR, arg[3], false, lmp);
    k_one = utils::numeric(FLERR, arg[2], false, lmp) / l0_one;
  } else {
    if (narg != 3) error->all(FLERR, "{}: expected 'T K l0'", cmd);
    k_one = utils::numeric(FLERR, arg[1], false, lmp);
    l0_one = utils::numeric(FLERR, arg[2], false, lmp);
  }
  if (ihi < ilo) error->all(FLERR, "{}: bond type range '{}' is empty", cmd, arg[0]);
  for (int i = ilo; i <= ihi; i++) set_type(i, k_one, l0_one);
}

double BondEpiCellMembrane::equilibrium_distance(int i)
{
  return l0[i];
}

void BondEpiCellMembrane::write_restart(FILE *fp)
{
  fwrite(&k[1], sizeof(double), atom->nbondtypes, fp);
  fwrite(&l0[1], sizeof(double), atom->nbondtypes, fp);
}

void BondEpiCellMembrane::read_restart(FILE *fp)
{
  allocate();
  if (comm->me == 0) {
    utils::sfread(FLERR, &k[1], sizeof(double), atom->nbondtypes, fp, nullptr, error);
    utils::sfread(FLERR, &l0[1], sizeof(double), atom->nbondtypes, fp, nullptr, error);
  }
  MPI_Bcast(&k[1], atom->nbondtypes, MPI_DOUBLE, 0, world);
  MPI_Bcast(&l0[1], atom->nbondtypes, MPI_DOUBLE, 0, world);
  for (int i = 1; i <= atom->nbondtypes; i++) setflag[i] = 1;
}

void BondEpiCellMembrane::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->nbondtypes; i++) fprintf(fp, "%d %.17g %.17g\n", i, k[i], l0[i]);
}

double BondEpiCellMembrane::single(int type, double rsq, int, int, double &fforce)
{
  const double r = sqrt(rsq);
  const double dr = r - l0[type];
  fforce = r > 0.0 ? -k[type] * dr / r : 0.0;
  EpiCell::bond_extra_set(this, 0, dr / l0[type]);
  return 0.5 * k[type] * dr * dr;
}

void *BondEpiCellMembrane::extract(const char *str, int &dim)
{
  dim = 1;
  if (strcmp(str, "k") == 0) return (void *) k;
  if (strcmp(str, "l0") == 0 || strcmp(str, "r0") == 0) return (void *) l0;
  if (strcmp(str, "beads") == 0) return (void *) beads;
  return nullptr;
}
