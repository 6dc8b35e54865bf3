/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "styles/pair_epicell_contact.h"

#include "cells/cell_convention.h"
#include "cells/epicell_error.h"
#include "cells/epicell_params.h"
#include "cells/rerun_frame.h"
#include "cells/ring_topology.h"
#include "compat/epicell_compat.h"
#include "geometry/ring_geometry.h"

#include "atom.h"
#include "bond.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

using namespace LAMMPS_NS;

static const char cmd[] = "pair_style epicell/contact";
static const char coeff_cmd[] = "pair_coeff for pair style epicell/contact";

PairEpiCellContact::PairEpiCellContact(LAMMPS *lmp) :
    Pair(lmp), kR(nullptr), rR(nullptr), kA(nullptr), rA(nullptr), mu(nullptr), cut(nullptr),
    well(nullptr), rmid(nullptr), self_repulsion(0), any_friction(false), tallied_at(-1),
    nmax_tangent(0), tangent(nullptr), ring(nullptr)
{
  writedata = 1;
  restartinfo = 1;
  single_enable = 1;
  ring = new EpiCell::RingTopology(lmp, cmd);
}

PairEpiCellContact::~PairEpiCellContact()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(kR);
    memory->destroy(rR);
    memory->destroy(kA);
    memory->destroy(rA);
    memory->destroy(mu);
    memory->destroy(cut);
    memory->destroy(well);
    memory->destroy(rmid);
  }
  memory->destroy(tangent);
  delete ring;
}

std::uint64_t PairEpiCellContact::contact_key(tagint a, tagint b)
{
  return EpiCell::contact_key(a, b);
}

PairEpiCellContact *PairEpiCellContact::find(LAMMPS *lmp)
{
  // LAMMPS deletes force before modify: a compute's destructor may find none
  if (!lmp->force) return nullptr;
  // the style or its /omp variant, alone or in pair_style hybrid
  return dynamic_cast<PairEpiCellContact *>(lmp->force->pair_match("^epicell/contact", 0));
}

void PairEpiCellContact::require_key_cells(LAMMPS *lmp, std::int64_t largest, const char *who)
{
  if (largest > kMaxKeyCell)
    lmp->error->all(FLERR,
                    "{}: cell (molecule) ID {} is above {}, the largest the contact tally's "
                    "cell-pair keys hold (two IDs in 64 bits): renumber the cells from 1 "
                    "(e.g. write the tissue out and make it anew with tools/epicell-cells), "
                    "or remove dead cells so that fewer IDs are in use",
                    who, largest, kMaxKeyCell);
}

const PairEpiCellContact::ContactMap &PairEpiCellContact::contact_tally(bigint step,
                                                                        const char *who) const
{
  if (tallied_at != step)
    error->all(FLERR,
               "{}: the contact forces of step {} were not tallied ({} tallies them only "
               "on the steps a dump, thermo or fix ave/* scheduled for this style); invoke it "
               "from one of those, or 'run 0' first to use it between runs",
               who, step, cmd);
  return contacts;
}

void PairEpiCellContact::grow_tangents()
{
  nmax_tangent = atom->nmax;
  // grown in place (a fresh array would page-fault all of it in on first use after a
  // division step grew the atoms); the values are recomputed every step
  memory->grow(tangent, nmax_tangent, 2, "pair:tangent");
}

// Unit tangent of each owned bead's membrane, t_i ~ x_{i+1} - x_{i-1}, sent to ghosts.
void PairEpiCellContact::compute_tangents()
{
  if (atom->nmax > nmax_tangent) grow_tangents();
  ring->update();
  double **x = atom->x;
  for (int i = 0; i < atom->nlocal; i++) {
    const int ip = ring->prev(i), in = ring->next(i);
    const double tx = x[in][0] - x[ip][0], ty = x[in][1] - x[ip][1];
    const double len = sqrt(tx * tx + ty * ty);
    tangent[i][0] = len > 0.0 ? tx / len : 0.0;
    tangent[i][1] = len > 0.0 ? ty / len : 0.0;
  }
  EpiCell::forward_comm_pair(comm, this);
}

void PairEpiCellContact::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  const bool tally = prepare_step();
  eval(0, list->inum, atom->f, tally ? &contacts : nullptr, nullptr);
  if (vflag_fdotr) virial_fdotr_compute();
}

// Tangents for friction; whether this step's evaluation is tallied (then the map is reset).
bool PairEpiCellContact::prepare_step()
{
  // every rank evaluates the forces of a setup: a collective check may go here
  if (update->setupflag) {
    EpiCell::check_rerun_frame(lmp, cmd);
    if (sizeof(tagint) > 4) {
      tagint largest = 0, all;
      for (int i = 0; i < atom->nlocal; i++) largest = std::max(largest, atom->molecule[i]);
      MPI_Allreduce(&largest, &all, 1, MPI_LMP_TAGINT, MPI_MAX, world);
      require_key_cells(lmp, all, cmd);
    }
    if (!kokkosable) warn_crossed_membranes();    // the /kk styles keep no host list
  }
  if (any_friction) compute_tangents();
  // tally only for a force evaluation somebody will read: the hash map costs a few per
  // cent of a step, and outputs run every 10^4 steps
  bool tally = false;
  for (const auto &r : tally_requesters)
    if (r.second(update->ntimestep)) {
      tally = true;
      break;
    }
  if (tally) {
    contacts.clear();
    tallied_at = update->ntimestep;
  }
  return tally;
}

void PairEpiCellContact::warn_crossed_membranes()
{
  ring->update();
  const tagint *tag = atom->tag, *mol = atom->molecule;
  double **x = atom->x;
  const auto at = [x](int i) {
    return EpiCell::Ring::Vec2{x[i][0], x[i][1]};
  };
  bigint crossings = 0;
  tagint first[2] = {MAXTAGINT, MAXTAGINT};
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii], in = ring->next(i);
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      if (mol[j] == mol[i]) continue;
      // j's next ring bead: tag + 1 in its cell (the cell's wrap-around bond is left out:
      // crossed rings cross in at least two places)
      // (the map's array holds tags up to map_tag_max only)
      int jn = tag[j] < atom->map_tag_max ? atom->map(tag[j] + 1) : -1;
      if (jn < 0 || mol[jn] != mol[j]) continue;
      jn = domain->closest_image(j, jn);
      if (!EpiCell::Ring::segments_cross(at(i), at(in), at(j), at(jn))) continue;
      crossings++;
      const tagint a = std::min(mol[i], mol[j]), b = std::max(mol[i], mol[j]);
      if (a < first[0] || (a == first[0] && b < first[1])) first[0] = a, first[1] = b;
    }
  }
  bigint total;
  MPI_Allreduce(&crossings, &total, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (total == 0) return;
  tagint lowest;
  MPI_Allreduce(&first[0], &lowest, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  tagint partner = first[0] == lowest ? first[1] : MAXTAGINT, other;
  MPI_Allreduce(&partner, &other, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  if (comm->me == 0)
    error->warning(FLERR,
                   "{}: the membranes of cells {} and {} cross at the setup of this run ({} "
                   "crossings of bead bonds of different cells in all): overlapping cells stay "
                   "entangled and both count their whole areas; place cells apart "
                   "(tools/epicell-cells does) unless the overlap is meant",
                   cmd, lowest, other, total);
}

void PairEpiCellContact::tally_pair(int i, int j, int nlocal, int newton_pair, double energy,
                                    double fx, double fy, double delx, double dely, void *)
{
  ev_tally_xyz(i, j, nlocal, newton_pair, energy, 0.0, fx, fy, 0.0, delx, dely, 0.0);
}

// The neighbour-list entries ilist[from, to): forces into f (atom->f, or a thread's share),
// per-cell-pair sums into `tally` (nullptr: none), energy and virial through tally_pair
// (`ctx` is passed on: the thread's data in the /omp style).
void PairEpiCellContact::eval(int from, int to, double **f, ContactMap *tally, void *ctx)
{
  using Loop = void (PairEpiCellContact::*)(int, int, double **, ContactMap *, void *);
  // [evflag][tally][friction]
  static constexpr Loop loops[2][2][2] = {{{&PairEpiCellContact::eval_loop<false, false, false>,
                                            &PairEpiCellContact::eval_loop<false, false, true>},
                                           {&PairEpiCellContact::eval_loop<false, true, false>,
                                            &PairEpiCellContact::eval_loop<false, true, true>}},
                                          {{&PairEpiCellContact::eval_loop<true, false, false>,
                                            &PairEpiCellContact::eval_loop<true, false, true>},
                                           {&PairEpiCellContact::eval_loop<true, true, false>,
                                            &PairEpiCellContact::eval_loop<true, true, true>}}};
  (this->*loops[evflag != 0][tally != nullptr][any_friction])(from, to, f, tally, ctx);
}

template <bool EVFLAG, bool TALLY, bool FRICTION>
void PairEpiCellContact::eval_loop(int from, int to, double **f, ContactMap *tally, void *ctx)
{
  double **x = atom->x;
  double **v = atom->v;
  int *type = atom->type;
  tagint *molecule = atom->molecule;
  tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;

  int *ilist = list->ilist;
  int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  // the tally's last cell pair (tally_add)
  std::uint64_t last_key = ~std::uint64_t(0);
  size_t last = 0;

  for (int ii = from; ii < to; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    const tagint moli = molecule[i];
    const double xi = x[i][0], yi = x[i][1];
    const EpiCell::ContactCoeff *coeffi = &coeffs[(size_t) itype * coeff_stride];
    int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    double fxi = 0.0, fyi = 0.0;

    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const int jtype = type[j];
      const double delx = xi - x[j][0], dely = yi - x[j][1];
      const double rsq = delx * delx + dely * dely;
      const EpiCell::ContactCoeff &c = coeffi[jtype];
      if (rsq >= c.cutsq) continue;

      const bool same_cell = moli == molecule[j];
      if (same_cell && (!self_repulsion || rsq >= c.rR * c.rR)) continue;

      const double r = sqrt(rsq);
      double energy = 0.0;
      double fpair = 0.0;
      if (same_cell)
        fpair = EpiCell::self_force_law(c, r, energy);
      else
        fpair = EpiCell::contact_force_law(c, r, energy);
      const double fr = r > 0.0 ? fpair / r : 0.0;
      const double fx = fr * delx, fy = fr * dely;

      // friction along the shared tangent of the two membranes (styles/contact_law.h)
      double ffx = 0.0, ffy = 0.0;
      if (FRICTION && !same_cell && c.mu > 0.0 && r < c.rA)
        EpiCell::friction_law(tangent[i][0], tangent[i][1], tangent[j][0], tangent[j][1],
                              v[i][0] - v[j][0], v[i][1] - v[j][1], c.mu, ffx, ffy);

      fxi += fx + ffx;
      fyi += fy + ffy;
      if (newton_pair || j < nlocal) {
        f[j][0] -= fx + ffx;
        f[j][1] -= fy + ffy;
      }

      if (TALLY && !same_cell && (j < nlocal || newton_pair || tag[i] < tag[j]))
        tally_add(*tally, moli, molecule[j], fx, fy, ffx, ffy, last_key, last);

      if (EVFLAG)
        tally_pair(i, j, nlocal, newton_pair, eflag_either ? energy : 0.0, fx + ffx, fy + ffy, delx,
                   dely, ctx);
    }
    f[i][0] += fxi;
    f[i][1] += fyi;
  }
}

void PairEpiCellContact::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) setflag[i][j] = 0;
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  memory->create(kR, n + 1, n + 1, "pair:kR");
  memory->create(rR, n + 1, n + 1, "pair:rR");
  memory->create(kA, n + 1, n + 1, "pair:kA");
  memory->create(rA, n + 1, n + 1, "pair:rA");
  memory->create(mu, n + 1, n + 1, "pair:mu");
  memory->create(cut, n + 1, n + 1, "pair:cut");
  memory->create(well, n + 1, n + 1, "pair:well");
  memory->create(rmid, n + 1, n + 1, "pair:rmid");
}

/* pair_style epicell/contact [self yes|no] */
void PairEpiCellContact::settings(int narg, char **arg)
{
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "self") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "{}: 'self' needs yes or no", cmd);
      if (strcmp(arg[iarg + 1], "yes") == 0)
        self_repulsion = 1;
      else if (strcmp(arg[iarg + 1], "no") == 0)
        self_repulsion = 0;
      else
        error->all(FLERR, "{}: 'self' takes yes or no, not '{}'", cmd, arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR, "{}: unknown keyword '{}' (expected 'self yes|no')", cmd, arg[iarg]);
    }
  }
}

void PairEpiCellContact::set_pair(int i, int j, double kr, double rr, double ka, double ra,
                                  double mu_one)
{
  for (double v : {kr, rr, ka, ra, mu_one})
    if (!std::isfinite(v))
      error->all(FLERR,
                 "{}: coefficients must be finite numbers (got kR={} rR={} kA={} rA={} "
                 "mu={}) for types {} {}",
                 coeff_cmd, kr, rr, ka, ra, mu_one, i, j);
  if (!(rr > 0.0) || !(kr >= 0.0))
    error->all(FLERR, "{}: need kR >= 0 and rR > 0 (got kR={} rR={}) for types {} {}", coeff_cmd,
               kr, rr, i, j);
  if (!(ka >= 0.0) || (ka > 0.0 && !(ra > rr)))
    error->all(FLERR,
               "{}: need kA >= 0 and rA > rR when kA > 0 (got kA={} rA={} rR={}) for "
               "types {} {}",
               coeff_cmd, ka, ra, rr, i, j);
  if (!(mu_one >= 0.0))
    error->all(FLERR, "{}: friction mu must be >= 0 (got {}) for types {} {}", coeff_cmd, mu_one, i,
               j);
  kR[i][j] = kr;
  rR[i][j] = rr;
  kA[i][j] = ka;
  rA[i][j] = std::max(ra, rr);
  mu[i][j] = mu_one;
  setflag[i][j] = 1;
}

/* As pair_style eam does with its potential files: the file form sets the mass of each
   named atom type, the bead mass = the cell's `mass` / its `beads` (a later `mass` command
   overrides it). Types whose cell has no `mass` key keep their mass. */
void PairEpiCellContact::set_masses_from_file(const EpiCell::ParamFile &params,
                                              const std::vector<std::string> &names)
{
  if (!atom->mass) return;    // per-atom masses (atom_style sphere ...): nothing per type
  for (int i = 1; i <= atom->ntypes; i++) {
    if (names[i] == "NULL" || !params.cell_has(names[i], "mass")) continue;
    double cell_mass = 0.0, beads = 0.0;
    try {
      cell_mass = params.cell(names[i], "mass");
      beads = params.cell(names[i], "beads");
    } catch (EpiCell::ParamError &e) {
      error->all(FLERR, "{}: {} (the bead mass is the cell's mass / beads)", coeff_cmd, e.what());
    }
    if (!(cell_mass > 0.0) || !(beads >= 3.0))
      error->all(FLERR,
                 "{}: cell '{}' needs mass > 0 and beads >= 3 for the bead mass (got {} "
                 "and {})",
                 coeff_cmd, names[i], cell_mass, beads);
    atom->set_mass(FLERR, i, cell_mass / beads);
    if (comm->me == 0)
      utils::logmesg(lmp, "{}: atom type {} ({}): bead mass {} / {} = {:.10g} pg\n", coeff_cmd, i,
                     names[i], cell_mass, beads, cell_mass / beads);
  }
}

/* pair_coeff I J kR rR kA rA mu
   pair_coeff * * file <params> <cell-type name per atom type> [overrides]: also the bead
   masses (set_masses_from_file) */
void PairEpiCellContact::coeff(int narg, char **arg)
{
  if (!allocated) allocate();
  if (narg >= 3 && strcmp(arg[2], "file") == 0) {
    if (strcmp(arg[0], "*") != 0 || strcmp(arg[1], "*") != 0)
      error->all(FLERR, "{}: the file form sets every type pair: use 'pair_coeff * * file ...'",
                 coeff_cmd);
    if (narg < 4) error->all(FLERR, "{}: 'file' needs a parameter file name", coeff_cmd);
    const auto params = EpiCell::load_param_file(lmp, arg[3], coeff_cmd);
    // one cell-type name per atom type, then optional 'key value' overrides for every pair
    // (e.g. 'mu 200': a scene's friction without a second copy of the other values)
    const int nnames = std::min(narg - 4, atom->ntypes);
    const auto names =
        EpiCell::map_type_names(lmp, params, atom->ntypes, nnames, &arg[4], coeff_cmd, "atom");
    std::map<std::string, double> overrides;
    for (int k = 4 + nnames; k < narg; k += 2) {
      const std::string key = arg[k];
      if (key != "kR" && key != "rR" && key != "kA" && key != "rA" && key != "mu")
        error->all(FLERR,
                   "{}: '{}' after the cell-type names is no coefficient (override with "
                   "kR, rR, kA, rA or mu and a value)",
                   coeff_cmd, key);
      if (k + 1 >= narg) error->all(FLERR, "{}: override '{}' needs a value", coeff_cmd, key);
      overrides[key] = utils::numeric(FLERR, arg[k + 1], false, lmp);
    }
    const auto value = [&](const std::string &a, const std::string &b, const char *key,
                           double fallback, bool required) {
      const auto it = overrides.find(key);
      if (it != overrides.end()) return it->second;
      return required ? params.pair(a, b, key) : params.pair_or(a, b, key, fallback);
    };
    for (int i = 1; i <= atom->ntypes; i++)
      for (int j = i; j <= atom->ntypes; j++) {
        if (names[i] == "NULL" || names[j] == "NULL") continue;
        try {
          const auto &a = names[i], &b = names[j];
          if (value(a, b, "kA", 0.0, false) > 0.0 && !overrides.count("rA") &&
              !params.pair_has(a, b, "rA"))
            error->all(FLERR,
                       "{}: {}: pair {} {} gives adhesion kA but no range rA; add 'pair "
                       "{} {} rA <um>'",
                       coeff_cmd, arg[3], a, b, a, b);
          set_pair(i, j, value(a, b, "kR", 0.0, true), value(a, b, "rR", 0.0, true),
                   value(a, b, "kA", 0.0, false), value(a, b, "rA", 0.0, false),
                   value(a, b, "mu", 0.0, false));
        } catch (EpiCell::ParamError &e) {
          error->all(FLERR, "{}: {}", coeff_cmd, e.what());
        }
      }
    set_masses_from_file(params, names);
    return;
  }

  if (narg != 7)
    error->all(FLERR, "{}: expected 'I J kR rR kA rA mu' or '* * file F names'", coeff_cmd);
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  double values[5];
  for (int k = 0; k < 5; k++) values[k] = utils::numeric(FLERR, arg[2 + k], false, lmp);
  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = std::max(jlo, i); j <= jhi; j++) {
      set_pair(i, j, values[0], values[1], values[2], values[3], values[4]);
      count++;
    }
  if (count == 0)
    error->all(FLERR, "{}: the type ranges '{} {}' select no pair", coeff_cmd, arg[0], arg[1]);
}

void PairEpiCellContact::init_style()
{
  EpiCell::require_2d(lmp, "pair_style epicell/contact");
  EpiCell::check_bond_partners_exist(lmp, cmd);    // before the setup's neighbour build
  if (!atom->molecule_flag)
    error->all(FLERR, "{} needs molecule IDs (one molecule per cell): use atom_style bond", cmd);
  any_friction = false;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (setflag[i][j] && mu[i][j] > 0.0) any_friction = true;
  if (any_friction) {
    if (!comm->ghost_velocity)
      error->all(FLERR,
                 "{}: friction (mu > 0) needs the velocities of ghost atoms: add "
                 "'comm_modify vel yes' to the input",
                 cmd);
    if (!atom->molecular)
      error->all(FLERR, "{}: friction needs ring topology (atom_style bond)", cmd);
  }
  // the pair applies no special_bonds factor: same-cell pairs repel fully or not at all
  if (self_repulsion) {
    const double *slj = force->special_lj;
    if (slj[1] != 0.0)
      error->all(FLERR,
                 "{}: with 'self yes' the ring neighbours must be excluded, but "
                 "special_bonds gives 1-2 pairs lj {}: use 'special_bonds lj 0.0 1.0 1.0' (else "
                 "every membrane bond also repels and inflates the cell)",
                 cmd, slj[1]);
    for (int k = 2; k <= 3; k++)
      if (slj[k] != 0.0 && slj[k] != 1.0)
        error->all(FLERR,
                   "{}: with 'self yes' the special_bonds lj factor of 1-{} pairs must be 0 "
                   "(excluded) or 1 (repel), not {}",
                   cmd, k + 1, slj[k]);
  }
  comm_forward = any_friction ? 2 : 0;
  if (any_friction) warn_friction_time_step();
  Pair::init_style();
}

// Velocity Verlet integrates the friction between sliding membranes explicitly: a bead
// facing z beads of the other membrane (z = 2 sqrt(rA^2 - rR^2) / l0 within reach) relaxes
// their relative velocity in m / (z mu), and a longer time step overshoots and grows. The
// stability chart (doc/performance.md, "Stability") measured the largest stable step at this limit
// (0.0205 us at mu = 200 against 0.0195 predicted), so a step above it is reported before
// the run, rather than left to the blow-up check.
void PairEpiCellContact::warn_friction_time_step()
{
  if (comm->me != 0 || !(update->dt > 0.0) || !atom->mass) return;
  const int n = atom->ntypes;
  // the type pair with the shortest limit
  double limit = 0.0, m = 0.0, z = 0.0;
  int ti = 0, tj = 0;
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) {
      if (!setflag[i][j] || !(mu[i][j] > 0.0)) continue;
      if (!atom->mass_setflag[i] || !atom->mass_setflag[j]) return;
      const double mij = std::min(atom->mass[i], atom->mass[j]);
      double l0 = rR[i][j];    // without the bond style's rest lengths: a bead per rR
      if (force->bond) {
        const double li = force->bond->equilibrium_distance(i);
        const double lj = force->bond->equilibrium_distance(j);
        if (li > 0.0 && lj > 0.0) l0 = std::min(li, lj);
      }
      const double reach = std::sqrt(std::max(0.0, rA[i][j] * rA[i][j] - rR[i][j] * rR[i][j]));
      const double zij = std::max(1.0, 2.0 * reach / l0);
      const double lij = mij / (zij * mu[i][j]);
      if (ti == 0 || lij < limit) {
        limit = lij;
        m = mij;
        z = zij;
        ti = i;
        tj = j;
      }
    }
  if (ti > 0 && update->dt > limit)
    error->warning(FLERR,
                   "{}: timestep {} us is above the friction stability limit m / (z mu) = {:.4g} "
                   "us of atom types {} {} (bead mass {:.4g} pg, mu = {} ug/s, z = {:.3g} facing "
                   "beads): sliding membranes overshoot and the run may blow up; use a timestep "
                   "of at most {:.3g} us (doc/performance.md, Stability)",
                   cmd, update->dt, limit, ti, tj, m, mu[ti][tj], z, 0.5 * limit);
}

double PairEpiCellContact::init_one(int i, int j)
{
  if (setflag[i][j] == 0)
    error->all(FLERR,
               "{}: no coefficients for atom types {} {}; pair_coeff sets each pair "
               "explicitly (there is no mixing rule)",
               coeff_cmd, i, j);
  const bool reach = kA[i][j] > 0.0 || mu[i][j] > 0.0;
  cut[i][j] = reach ? rA[i][j] : rR[i][j];
  well[i][j] = well[j][i] = 0.25 * kA[i][j] * (rA[i][j] - rR[i][j]) * (rA[i][j] - rR[i][j]);
  rmid[i][j] = rmid[j][i] = 0.5 * (rR[i][j] + rA[i][j]);
  kR[j][i] = kR[i][j];
  rR[j][i] = rR[i][j];
  kA[j][i] = kA[i][j];
  rA[j][i] = rA[i][j];
  mu[j][i] = mu[i][j];
  cut[j][i] = cut[i][j];
  const int n = atom->ntypes;
  if (coeff_stride != n + 1) {
    coeff_stride = n + 1;
    coeffs.assign((size_t) coeff_stride * coeff_stride, EpiCell::ContactCoeff());
  }
  EpiCell::ContactCoeff c;
  c.kR = kR[i][j];
  c.rR = rR[i][j];
  c.kA = kA[i][j];
  c.rA = rA[i][j];
  c.mu = mu[i][j];
  c.cutsq = cut[i][j] * cut[i][j];
  c.well = well[i][j];
  c.rmid = rmid[i][j];
  coeffs[(size_t) i * coeff_stride + j] = coeffs[(size_t) j * coeff_stride + i] = c;
  return cut[i][j];
}

void PairEpiCellContact::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) {
        const double values[5] = {kR[i][j], rR[i][j], kA[i][j], rA[i][j], mu[i][j]};
        fwrite(values, sizeof(double), 5, fp);
      }
    }
}

void PairEpiCellContact::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (setflag[i][j]) {
        double values[5];
        if (me == 0) utils::sfread(FLERR, values, sizeof(double), 5, fp, nullptr, error);
        MPI_Bcast(values, 5, MPI_DOUBLE, 0, world);
        kR[i][j] = values[0];
        rR[i][j] = values[1];
        kA[i][j] = values[2];
        rA[i][j] = values[3];
        mu[i][j] = values[4];
      }
    }
}

void PairEpiCellContact::write_restart_settings(FILE *fp)
{
  fwrite(&self_repulsion, sizeof(int), 1, fp);
}

void PairEpiCellContact::read_restart_settings(FILE *fp)
{
  if (comm->me == 0) utils::sfread(FLERR, &self_repulsion, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&self_repulsion, 1, MPI_INT, 0, world);
}

void PairEpiCellContact::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    fprintf(fp, "%d %.17g %.17g %.17g %.17g %.17g\n", i, kR[i][i], rR[i][i], kA[i][i], rA[i][i],
            mu[i][i]);
}

void PairEpiCellContact::write_data_all(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      fprintf(fp, "%d %d %.17g %.17g %.17g %.17g %.17g\n", i, j, kR[i][j], rR[i][j], kA[i][j],
              rA[i][j], mu[i][j]);
}

// Conservative part only: friction depends on velocities and tangents, not on r.
double PairEpiCellContact::single(int i, int j, int itype, int jtype, double rsq, double, double,
                                  double &fforce)
{
  const double r = sqrt(rsq);
  double energy = 0.0;
  double fpair;
  if (atom->molecule[i] == atom->molecule[j]) {
    if (!self_repulsion || r >= rR[itype][jtype]) {
      fforce = 0.0;
      return 0.0;
    }
    fpair = EpiCell::self_force_law(pair_coeffs(itype, jtype), r, energy);
  } else {
    fpair = contact_force(itype, jtype, r, energy);
  }
  fforce = r > 0.0 ? fpair / r : 0.0;
  return energy;
}

int PairEpiCellContact::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  int m = 0;
  for (int k = 0; k < n; k++) {
    buf[m++] = tangent[list[k]][0];
    buf[m++] = tangent[list[k]][1];
  }
  return m;
}

void PairEpiCellContact::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    tangent[i][0] = buf[m++];
    tangent[i][1] = buf[m++];
  }
}

void *PairEpiCellContact::extract(const char *str, int &dim)
{
  dim = 2;
  if (strcmp(str, "kR") == 0) return (void *) kR;
  if (strcmp(str, "rR") == 0) return (void *) rR;
  if (strcmp(str, "kA") == 0) return (void *) kA;
  if (strcmp(str, "rA") == 0) return (void *) rA;
  if (strcmp(str, "mu") == 0) return (void *) mu;
  return nullptr;
}

double PairEpiCellContact::memory_usage()
{
  return Pair::memory_usage() + (double) nmax_tangent * 2 * sizeof(double) +
      contacts.memory_bytes();
}
