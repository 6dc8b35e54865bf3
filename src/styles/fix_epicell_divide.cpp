/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "styles/fix_epicell_divide.h"

#include "cells/cell_contacts.h"
#include "cells/cell_convention.h"
#include "cells/cell_sums.h"
#include "cells/epicell_error.h"
#include "cells/epicell_params.h"
#include "cells/id_index.h"
#include "cells/ring_topology.h"
#include "compat/epicell_compat.h"
#include "geometry/cell_random.h"
#include "geometry/ring_geometry.h"
#include "styles/fix_epicell_pressure.h"
#include "styles/pair_epicell_contact.h"

#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>

using namespace LAMMPS_NS;
using namespace FixConst;
using EpiCell::Ring::Vec2;

static const char cmd[] = "fix epicell/divide";

// A bead of a dividing cell, sent to the rank that computes the division.
struct FixEpiCellDivide::MotherBead {
  tagint tag, cell;
  double x[3], v[3];           // x unwrapped
  double pressure_state[2];    // fix epicell/pressure: pressure, growing
  double lineage[FixEpiCellDivide::NLINEAGE];
  int type, bondtype, mask, levels;
  int angletype;    // of the ring angle centred on this bead (LAMMPS's angle styles); 0: none
};

// A bead of a daughter, sent to the rank that owns its position.
// A mother whose ring admits no valid cut comes back unchanged the same way.
struct FixEpiCellDivide::DaughterBead {
  tagint tag, cell;
  tagint ring[6];       // prev, next, then second and third neighbours
  double x[3], v[3];    // x wrapped into the box
  double pressure_state[2];
  double lineage[FixEpiCellDivide::NLINEAGE];
  imageint image;
  int type, bondtype, mask, levels;
  int angletype;
};

namespace {

using MotherBead = FixEpiCellDivide::MotherBead;
using DaughterBead = FixEpiCellDivide::DaughterBead;
using Mother = std::vector<const MotherBead *>;

struct DivisionJob {
  FixEpiCellDivide::Settings settings;
  const std::vector<tagint> *order;    // dividing cells, sorted: index -> new IDs
  // first new tag of each dividing cell's daughter B, in `order`: a prefix sum of the
  // mothers' bead counts (cells of one step may have different N)
  const std::vector<tagint> *first_tag;
  tagint cell_base;
  bigint step;
  const FixEpiCellPressure *pressure;    // its growth law gives the daughters' pressure
  Domain *domain;
  Comm *comm;
  Memory *memory;
  int failed;
};

double cut_angle(const FixEpiCellDivide::Settings &s, const std::vector<Vec2> &ring, tagint cell,
                 bigint step, int attempt)
{
  switch (s.plane) {
    case FixEpiCellDivide::LONG:
      return EpiCell::Ring::division_angle_long(ring) + attempt * 0.25 * M_PI;
    case FixEpiCellDivide::SHORT:
      return EpiCell::Ring::division_angle_short(ring) + attempt * 0.25 * M_PI;
    case FixEpiCellDivide::FIXED:
      return s.angle + attempt * 0.25 * M_PI;
    default:
      return M_PI * EpiCell::cell_uniform(s.seed, cell, step, attempt);
  }
}

// The mother's outline: its beads sorted into ring order (tags increase counter-clockwise
// from the cell's first tag).
std::vector<Vec2> mother_ring(Mother &mother)
{
  std::sort(mother.begin(), mother.end(), [](const MotherBead *a, const MotherBead *b) {
    return a->tag < b->tag;
  });
  std::vector<Vec2> ring(mother.size());
  for (std::size_t k = 0; k < mother.size(); k++) ring[k] = {mother[k]->x[0], mother[k]->x[1]};
  return ring;
}

// 'round': the beads either side of a sharp corner that move with it, and the most passes
const int ROUND_SPAN = 3;
const int ROUND_PASSES = 200;

// The cut through the area centroid, trying up to four line directions (with 'round', the
// daughters' sharp corners rounded).
EpiCell::Ring::Division cut_ring(const DivisionJob &job, const std::vector<Vec2> &ring, tagint cell)
{
  const Vec2 centroid = EpiCell::Ring::area_centroid(ring);
  const int nb = static_cast<int>(ring.size());
  EpiCell::Ring::Division cut{{}, {}, false};
  for (int attempt = 0; attempt < 4 && !cut.ok; attempt++) {
    cut = EpiCell::Ring::divide(ring, centroid,
                                cut_angle(job.settings, ring, cell, job.step, attempt),
                                job.settings.gap, nb, job.settings.gap);
    if (cut.ok && job.settings.round > 0.0) {
      // 'round': the corners where the chord meets the arc, for a bending term
      for (auto *daughter : {&cut.a, &cut.b})
        EpiCell::Ring::round_corners(*daughter, job.settings.round, ROUND_SPAN, ROUND_PASSES);
      cut.ok = EpiCell::Ring::signed_area(cut.a) > 0.0 && EpiCell::Ring::signed_area(cut.b) > 0.0 &&
          EpiCell::Ring::is_simple(cut.a) && EpiCell::Ring::is_simple(cut.b);
    }
  }
  return cut;
}

// Bead k of a ring of nb beads whose tags start at `first`: the tags of its ring neighbours.
void set_ring_tags(DaughterBead &b, tagint first, int k, int nb)
{
  const int offsets[6] = {-1, 1, -2, 2, -3, 3};
  for (int s = 0; s < 6; s++) b.ring[s] = first + ((k + offsets[s]) % nb + nb) % nb;
}

// Gives b the per-bead constants of `from`, wraps it into the box and queues it.
void queue(DaughterBead &b, const MotherBead *from, const DivisionJob &job,
           std::vector<DaughterBead> &out)
{
  b.type = from->type;
  b.bondtype = from->bondtype;
  b.angletype = from->angletype;
  b.mask = from->mask;
  b.levels = from->levels;
  b.image = ((imageint) IMGMAX << IMG2BITS) | ((imageint) IMGMAX << IMGBITS) | IMGMAX;
  job.domain->remap(b.x, b.image);
  out.push_back(b);
}

// A mother without a valid cut goes back as it came.
void keep_mother(const Mother &mother, const DivisionJob &job, std::vector<DaughterBead> &out)
{
  const int nb = static_cast<int>(mother.size());
  for (int k = 0; k < nb; k++) {
    const MotherBead *m = mother[k];
    DaughterBead b;
    b.tag = m->tag;
    b.cell = m->cell;
    set_ring_tags(b, mother.front()->tag, k, nb);
    std::copy(m->x, m->x + 3, b.x);
    std::copy(m->v, m->v + 3, b.v);
    std::copy(m->pressure_state, m->pressure_state + 2, b.pressure_state);
    std::copy(m->lineage, m->lineage + FixEpiCellDivide::NLINEAGE, b.lineage);
    queue(b, m, job, out);
  }
}

// A daughter's beads: on the cut's outline, with the velocity of the mother's nearest
// bead (`beads` indexes the mother's positions in ring order), the pressure the growth
// law gives a newborn, and a new lineage.
void add_daughter(const std::vector<Vec2> &outline, tagint first, tagint cell, const Mother &mother,
                  const EpiCell::Ring::PointIndex &beads, const DivisionJob &job,
                  std::vector<DaughterBead> &out)
{
  const int nb = static_cast<int>(outline.size());
  const MotherBead *m0 = mother.front();
  for (int k = 0; k < nb; k++) {
    const MotherBead *near = mother[beads.nearest(outline[k])];
    DaughterBead b;
    b.tag = first + k;
    b.cell = cell;
    set_ring_tags(b, first, k, nb);
    b.x[0] = outline[k].x;
    b.x[1] = outline[k].y;
    b.x[2] = near->x[2];
    std::copy(near->v, near->v + 3, b.v);
    b.pressure_state[0] = job.pressure->newborn_pressure(near->type, m0->pressure_state[0]);
    b.pressure_state[1] = 1.0;
    b.lineage[FixEpiCellDivide::MOTHER] = m0->cell;
    b.lineage[FixEpiCellDivide::GENERATION] = m0->lineage[FixEpiCellDivide::GENERATION] + 1.0;
    b.lineage[FixEpiCellDivide::BIRTH] = job.step;
    b.lineage[FixEpiCellDivide::DWELL] = 0.0;
    b.lineage[FixEpiCellDivide::ALIVE] = 1.0;
    queue(b, near, job, out);
  }
}

// The rendezvous reply: every queued bead to the rank that owns its position.
int address_to_owners(std::vector<DaughterBead> &out, const DivisionJob &job, int &flag,
                      int *&procs, char *&outbuf)
{
  const int nout = static_cast<int>(out.size());
  job.memory->create(procs, nout, "epicell/divide:procs");
  outbuf = static_cast<char *>(
      job.memory->smalloc((bigint) nout * sizeof(DaughterBead) + 1, "epicell/divide:outbuf"));
  for (int k = 0; k < nout; k++) {
    int ix, iy, iz;
    procs[k] = job.comm->coord2proc(out[k].x, ix, iy, iz);
    memcpy(outbuf + k * sizeof(DaughterBead), &out[k], sizeof(DaughterBead));
  }
  flag = 2;
  return nout;
}

// In the rendezvous decomposition: each cell's beads arrive here; cut the ring, re-sample
// both daughters and address every new bead to the rank that owns its position.
int divide_cells(int n, char *inbuf, int &flag, int *&procs, char *&outbuf, void *ptr)
{
  auto *job = static_cast<DivisionJob *>(ptr);
  auto *beads = reinterpret_cast<MotherBead *>(inbuf);
  std::map<tagint, Mother> by_cell;
  for (int k = 0; k < n; k++) by_cell[beads[k].cell].push_back(&beads[k]);

  std::vector<DaughterBead> out;
  for (auto &entry : by_cell) {
    Mother &mother = entry.second;
    const std::vector<Vec2> ring = mother_ring(mother);
    const EpiCell::Ring::Division cut = cut_ring(*job, ring, entry.first);
    if (!cut.ok) {
      job->failed++;
      keep_mother(mother, *job, out);
      continue;
    }
    // daughter A keeps the mother's tags and ID; B's come from the step's numbering
    const auto index =
        std::lower_bound(job->order->begin(), job->order->end(), entry.first) - job->order->begin();
    const EpiCell::Ring::PointIndex beads(ring);
    add_daughter(cut.a, mother.front()->tag, entry.first, mother, beads, *job, out);
    add_daughter(cut.b, (*job->first_tag)[index], job->cell_base + index, mother, beads, *job, out);
  }
  return address_to_owners(out, *job, flag, procs, outbuf);
}

}    // namespace

/* fix ID group epicell/divide N pressure PFIX keyword values ...
     type T Adiv Adeath Pdeath dwell     per type; Adeath 0 / Pdeath 0 turn a death rule off
     file PARAMS name1 ... nameNtypes    the same from a parameter file (Adiv; optional
                                         Adeath, Pdeath, dwell, Xdeath)
     aspect T X                          per type: death when the aspect ratio stays above X
                                         for the dwell time (default 0 = off)
     plane random|long|short|angle DEG   orientation of the cut (default random)
     gap G                               distance between the new membranes, and from a daughter bead to
                                         a neighbour's bead resting in a valley of the mother (default 0.5 um)
     round DEG                           round the daughters' corners to turning angles of at most DEG
                                         degrees per bead (for a bending term: angle styles; default off)
     cycle T                             a cell divides only once it is at least T old (time units,
                                         counted from its birth; default 0 = at A_div at once)
     seed S                              random seed (default 20141203)
     remove yes|no                       delete dead cells (default no) */
FixEpiCellDivide::FixEpiCellDivide(LAMMPS *lmp, int narg, char **arg) :
    FixEpiCellState(lmp, narg, arg, NLINEAGE), remove_dead(0), min_cycle(0.0), pressure_id(nullptr),
    pressure(nullptr), contact_pair(nullptr), ring(nullptr), ndivisions(0), ndeaths(0), nfailed(0),
    vector_step(-1)
{
  if (narg < 4)
    error->all(FLERR, "{}: expected 'fix ID group epicell/divide N pressure PFIX ...'", cmd);
  if (atom->molecular != Atom::MOLECULAR || !atom->molecule_flag)
    error->all(FLERR, "{}: needs molecule IDs and bonds (atom_style bond)", cmd);
  nevery = utils::inumeric(FLERR, arg[3], false, lmp);
  if (nevery <= 0) error->all(FLERR, "{}: the check interval N must be > 0 (got {})", cmd, nevery);

  const int ntypes = atom->ntypes;
  adiv.assign(ntypes + 1, 0.0);
  adeath.assign(ntypes + 1, 0.0);
  pdeath.assign(ntypes + 1, 0.0);
  xdeath.assign(ntypes + 1, 0.0);
  dwell.assign(ntypes + 1, 0.0);
  typeset.assign(ntypes + 1, 0);
  settings = {RANDOM, 0.0, 0.5, 20141203, 0.0};

  parse_keywords(narg, arg);
  if (!pressure_id)
    error->all(FLERR,
               "{}: name the cells' fix epicell/pressure with 'pressure <fix-ID>' "
               "(daughters start at the pressure its growth law gives them; dead cells lose "
               "their pressure)",
               cmd);

  force_reneighbor = 1;
  next_reneighbor = -1;
  vector_flag = 1;
  size_vector = 5 + 2 * ntypes;
  extvector = 0;
  global_freq = 1;
  restart_global = 1;
  vector_values.assign(size_vector, 0.0);

  ring = new EpiCell::RingTopology(lmp, cmd);
  require_restart_id();
  init_state();
}

// The keywords after 'fix ID group epicell/divide N'.
void FixEpiCellDivide::parse_keywords(int narg, char **arg)
{
  const int ntypes = atom->ntypes;
  int iarg = 4;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "pressure") {
      if (iarg + 2 > narg)
        error->all(FLERR, "{}: 'pressure' needs the ID of fix epicell/pressure", cmd);
      delete[] pressure_id;
      pressure_id = utils::strdup(arg[iarg + 1]);
      iarg += 2;
    } else if (key == "type") {
      if (iarg + 6 > narg) error->all(FLERR, "{}: expected 'type T Adiv Adeath Pdeath dwell'", cmd);
      int ilo, ihi;
      utils::bounds(FLERR, arg[iarg + 1], 1, ntypes, ilo, ihi, error);
      double v[4];
      for (int k = 0; k < 4; k++) v[k] = utils::numeric(FLERR, arg[iarg + 2 + k], false, lmp);
      parse_type(ilo, ihi, v[0], v[1], v[2], v[3]);
      iarg += 6;
    } else if (key == "file") {
      iarg += EpiCell::parse_file_keyword(
          lmp, narg, arg, iarg, cmd,
          [this](int t, const EpiCell::ParamFile &params, const std::string &name) {
            parse_type(t, t, params.cell(name, "Adiv"), params.cell_or(name, "Adeath", 0.0),
                       params.cell_or(name, "Pdeath", 0.0), params.cell_or(name, "dwell", 0.0));
            // a file without Xdeath leaves an 'aspect' keyword's value in place
            if (params.cell_has(name, "Xdeath")) parse_aspect(t, t, params.cell(name, "Xdeath"));
          });
    } else if (key == "aspect") {
      if (iarg + 3 > narg) error->all(FLERR, "{}: expected 'aspect T X' (X = 0: off)", cmd);
      int ilo, ihi;
      utils::bounds(FLERR, arg[iarg + 1], 1, ntypes, ilo, ihi, error);
      parse_aspect(ilo, ihi, utils::numeric(FLERR, arg[iarg + 2], false, lmp));
      iarg += 3;
    } else if (key == "plane") {
      iarg = parse_plane(narg, arg, iarg + 1);
    } else if (key == "gap") {
      if (iarg + 2 > narg) error->all(FLERR, "{}: 'gap' needs a distance", cmd);
      settings.gap = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (settings.gap < 0.0) error->all(FLERR, "{}: gap must be >= 0 (got {})", cmd, settings.gap);
      iarg += 2;
    } else if (key == "round") {
      if (iarg + 2 > narg) error->all(FLERR, "{}: 'round' needs an angle in degrees", cmd);
      const double deg = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(deg > 0.0 && deg < 90.0))
        error->all(FLERR,
                   "{}: round {}: the largest turning angle per bead must be > 0 and < 90 "
                   "degrees (a regular ring of N beads turns 360/N at each); leave 'round' out "
                   "for none",
                   cmd, arg[iarg + 1]);
      settings.round = deg * M_PI / 180.0;
      iarg += 2;
    } else if (key == "cycle") {
      if (iarg + 2 > narg) error->all(FLERR, "{}: 'cycle' needs a time", cmd);
      min_cycle = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(min_cycle >= 0.0))
        error->all(FLERR,
                   "{}: cycle {}: the shortest cell cycle must be >= 0 (time units; 0 or no "
                   "'cycle' divides a cell as soon as it reaches A_div)",
                   cmd, arg[iarg + 1]);
      iarg += 2;
    } else if (key == "seed") {
      if (iarg + 2 > narg) error->all(FLERR, "{}: 'seed' needs a positive integer", cmd);
      settings.seed = utils::bnumeric(FLERR, arg[iarg + 1], false, lmp);
      if (settings.seed <= 0) error->all(FLERR, "{}: seed must be > 0", cmd);
      iarg += 2;
    } else if (key == "remove") {
      if (iarg + 2 > narg) error->all(FLERR, "{}: 'remove' needs yes or no", cmd);
      const std::string v = arg[iarg + 1];
      if (v != "yes" && v != "no")
        error->all(FLERR, "{}: 'remove' takes yes or no, not '{}'", cmd, v);
      remove_dead = v == "yes";
      iarg += 2;
    } else {
      error->all(FLERR, "{}: unknown keyword '{}'", cmd, key);
    }
  }
}

// 'plane random|long|short|angle DEG' from arg[iarg]; returns the index after it.
int FixEpiCellDivide::parse_plane(int narg, char **arg, int iarg)
{
  if (iarg + 1 > narg) error->all(FLERR, "{}: 'plane' needs random, long, short or angle", cmd);
  const std::string p = arg[iarg++];
  if (p == "random")
    settings.plane = RANDOM;
  else if (p == "long")
    settings.plane = LONG;
  else if (p == "short")
    settings.plane = SHORT;
  else if (p == "angle") {
    if (iarg + 1 > narg) error->all(FLERR, "{}: 'plane angle' needs an angle in degrees", cmd);
    settings.plane = FIXED;
    settings.angle = utils::numeric(FLERR, arg[iarg++], false, lmp) * M_PI / 180.0;
  } else
    error->all(FLERR, "{}: unknown plane rule '{}' (random, long, short or angle DEG)", cmd, p);
  return iarg;
}

FixEpiCellDivide::~FixEpiCellDivide()
{
  if (auto *pair = PairEpiCellContact::find(lmp)) pair->remove_contact_tally(this);
  delete[] pressure_id;
  delete ring;
}

void FixEpiCellDivide::parse_type(int ilo, int ihi, double a_div, double a_death, double p_death,
                                  double t_dwell)
{
  if (!(a_div > 0.0)) error->all(FLERR, "{}: division area Adiv must be > 0 (got {})", cmd, a_div);
  if (a_death < 0.0 || a_death >= a_div)
    error->all(FLERR, "{}: Adeath must be >= 0 (0 = off) and below Adiv (got {})", cmd, a_death);
  if (p_death < 0.0 || t_dwell < 0.0)
    error->all(FLERR, "{}: Pdeath and dwell must be >= 0 (Pdeath 0 = off)", cmd);
  for (int t = ilo; t <= ihi; t++) {
    adiv[t] = a_div;
    adeath[t] = a_death;
    pdeath[t] = p_death;
    dwell[t] = t_dwell;
    typeset[t] = 1;
  }
}

void FixEpiCellDivide::parse_aspect(int ilo, int ihi, double x_death)
{
  if (x_death != 0.0 && !(x_death > 1.0))
    error->all(FLERR,
               "{}: aspect: the death aspect ratio must be > 1 (or 0 = off; got {}); "
               "a circle has aspect ratio 1",
               cmd, x_death);
  for (int t = ilo; t <= ihi; t++) xdeath[t] = x_death;
}

bool FixEpiCellDivide::any_pressure_death() const
{
  return std::any_of(pdeath.begin(), pdeath.end(), [](double p) {
    return p > 0.0;
  });
}

int FixEpiCellDivide::setmask()
{
  return POST_INTEGRATE | PRE_EXCHANGE;
}

void FixEpiCellDivide::init()
{
  EpiCell::require_2d(lmp, cmd);
  choose_data_section();
  // create_atoms gives a new atom its fix values (set_arrays) before its molecule ID: a
  // cell inserted so has mother 0, which no cell can be (IDs are > 0): it is its own mother
  for (int i = 0; i < atom->nlocal; i++)
    if (state[i][MOTHER] == 0.0) state[i][MOTHER] = atom->molecule[i];
  // delete_atoms and create_atoms between runs change the cells on the same step: the
  // counts of this step must be counted again
  vector_step = -1;
  Fix *f = EpiCell::find_fix(modify, pressure_id);
  pressure = dynamic_cast<FixEpiCellPressure *>(f);    // or its /omp variant
  if (!pressure)
    error->all(FLERR, "{}: 'pressure {}' is not a fix epicell/pressure", cmd, pressure_id);

  if (const int any = EpiCell::first_unset_type(lmp, groupbit, typeset))
    error->all(FLERR,
               "{}: atom type {} is in the group but has no division area; add 'type {} "
               "Adiv Adeath Pdeath dwell' or name it in 'file'",
               cmd, any, any);

  const std::string who = fmt::format("fix {} {}", id, style);
  EpiCell::check_no_other_fix_on_its_cells(
      lmp, who, igroup, "epicell/pressure",
      fmt::format("a death would not remove that fix's pressure, nor a division set its "
                  "daughters' (this fix names 'pressure {}')",
                  pressure_id),
      "put these cells under the named pressure fix only, or use one fix epicell/divide per "
      "pressure fix",
      this, pressure);
  EpiCell::check_no_other_fix_on_its_cells(lmp, who, igroup, "epicell/divide",
                                           "a cell would be checked, divided and killed twice",
                                           "give each cell one epicell/divide fix", this);

  contact_pair = PairEpiCellContact::find(lmp);
  if (any_pressure_death()) {
    if (!contact_pair)
      error->all(FLERR,
                 "{}: death by contact pressure (Pdeath > 0) needs pair_style "
                 "epicell/contact",
                 cmd);
    // check_cells (pre_exchange of a multiple of N) reads the evaluation of the step before
    contact_pair->add_contact_tally(this, [this](bigint step) {
      return (step + 1) % nevery == 0;
    });
  }
}

void FixEpiCellDivide::setup_pre_exchange()
{
  next_reneighbor = -1;
  pending_removal.clear();
  pending_division.clear();
}

// after the setup's neighbour build, when ghosts and ring neighbours are current
void FixEpiCellDivide::setup(int)
{
  EpiCell::check_cell_convention(lmp, *ring, igroup, cmd);
}

// The check, every N steps, after the step's first half-kick and drift (the positions
// the topology change will see). Deaths apply at once (a state change); divisions and
// removals wait for pre_exchange, which runs on this step only when one is pending: a
// check step without them costs no neighbour-list rebuild.
// The ghosts still hold the previous step's positions here (the integrator communicates
// them after post_integrate): a ring whose neighbour is a ghost (another rank's bead, a
// periodic image) would be summed with two edges a step old, its area off by about
// y v dt. So the check first brings the ghosts to this step; the integrator's own
// communication that follows sends the same values again.
void FixEpiCellDivide::post_integrate()
{
  if (update->ntimestep % nevery) return;
  comm->forward_comm();
  check_cells();
}

void FixEpiCellDivide::pre_exchange()
{
  if (update->ntimestep != next_reneighbor) return;
  if (remove_dead) remove_cells(pending_removal);    // collective: every rank
  divide(pending_division);
  pending_removal.clear();
  pending_division.clear();
  vector_step = -1;
}

void FixEpiCellDivide::check_cells()
{
  bool aspect = false;
  for (int t = 1; t <= atom->ntypes; t++) aspect = aspect || xdeath[t] > 0.0;
  ring->update();
  // the area, perimeter and bead count, and the moments only for a death by aspect ratio
  const auto cells = EpiCell::cell_sums(lmp, *ring, groupbit, nullptr, 0, nullptr,
                                        aspect ? unsigned(EpiCell::CELL_MOMENTS) : 0u);
  std::unordered_map<tagint, std::array<double, 2>> contact;
  if (any_pressure_death())
    contact = EpiCell::cell_contact_sums(lmp, *contact_pair, cells, update->ntimestep - 1, cmd);

  // every rank holding beads of a cell sees the same totals, so all make the same call
  // (every bead of a cell carries its state: one bead per cell is read)
  const EpiCell::RingTopology::Cells &slots = ring->cells();
  const double interval = nevery * update->dt;
  std::vector<tagint> dividing, dying;
  std::vector<double> new_dwell(slots.id.size(), -1.0);    // -1: unchanged
  bool any_dwell = false;
  for (const auto &kv : cells) {
    const tagint cell = kv.first;
    const auto &c = kv.second;
    if (state[c.bead][ALIVE] == 0.0) continue;
    const int t = c.type;
    bool dies = adeath[t] > 0.0 && c.area < adeath[t];
    if (pdeath[t] > 0.0 || xdeath[t] > 0.0) {
      // one dwell clock: the time the cell has been stressed by either measure
      const bool pressed = pdeath[t] > 0.0 && contact.at(cell)[0] / c.perimeter > pdeath[t];
      const bool deformed = xdeath[t] > 0.0 && c.shape().aspect > xdeath[t];
      const bool stressed = pressed || deformed;
      const double was = state[c.bead][DWELL];
      const double d = stressed ? was + interval : 0.0;
      if (d != was) {
        new_dwell[c.slot] = d;
        any_dwell = true;
      }
      if (stressed && d >= dwell[t]) dies = true;
    }
    if (dies)
      dying.push_back(cell);
    else if (c.area >= adiv[t] && old_enough(state[c.bead][BIRTH]))
      dividing.push_back(cell);
  }
  if (any_dwell)
    for (int i = 0; i < atom->nlocal; i++)
      if ((atom->mask[i] & groupbit) && new_dwell[slots.slot[i]] >= 0.0)
        state[i][DWELL] = new_dwell[slots.slot[i]];

  kill(dying);
  pending_removal = remove_dead ? dying : std::vector<tagint>();
  pending_division.clear();
  for (tagint c : dividing) pending_division[c] = static_cast<int>(std::lround(cells.at(c).beads));
  // a topology change needs a neighbour-list rebuild on this step, the check alone none
  int mine = !pending_removal.empty() || !pending_division.empty(), any;
  MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, world);
  if (any) next_reneighbor = update->ntimestep;
  vector_step = -1;
}

// 'cycle T': whether a cell born on step `birth` is at least T old (steps times the current
// time step; without 'cycle', always).
bool FixEpiCellDivide::old_enough(double birth) const
{
  return min_cycle <= 0.0 || (static_cast<double>(update->ntimestep) - birth) * update->dt >=
                                 min_cycle * (1.0 - 1e-12);
}

// The cells as a set of molecule IDs.
static EpiCell::IdIndex id_set(const std::vector<tagint> &cells)
{
  EpiCell::IdIndex set(cells.size());
  bool added;
  for (tagint c : cells) set.find_or_add(c, 0, added);
  return set;
}

void FixEpiCellDivide::kill(const std::vector<tagint> &cells)
{
  const EpiCell::IdIndex set = id_set(cells);
  bigint local = 0;
  for (int i = 0; !cells.empty() && i < atom->nlocal; i++) {
    if (set.find(atom->molecule[i]) < 0) continue;
    state[i][ALIVE] = 0.0;
    pressure->set_state(i, 0.0, false);
    if (ring->is_anchor(i)) local++;
  }
  bigint all;
  MPI_Allreduce(&local, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  ndeaths += all;
}

void FixEpiCellDivide::remove_cells(const std::vector<tagint> &cells)
{
  const EpiCell::IdIndex set = id_set(cells);
  std::vector<int> del;
  for (int i = 0; !cells.empty() && i < atom->nlocal; i++)
    if (set.find(atom->molecule[i]) >= 0) del.push_back(i);
  delete_local(del);
  recount();
}

// Deletes the owned atoms del[] (in increasing order), each after save(i) if given, with
// LAMMPS's idiom applied in increasing order of i: the last owned atom is copied over the
// deleted one (and, if it is to go as well, deleted from there in turn). Only the deleted
// atoms are visited; the atoms end in the order a scan of every atom would leave them.
void FixEpiCellDivide::delete_local(const std::vector<int> &del,
                                    const std::function<void(int)> &save)
{
  std::size_t lo = 0, hi = del.size();    // del[lo, hi): still to go
  while (lo < hi) {
    const int i = del[lo];
    if (save) save(i);
    const int last = atom->nlocal - 1;
    atom->avec->copy(last, i, 1);
    atom->nlocal--;
    if (del[hi - 1] == last)
      hi--;    // the atom now at i (or i itself, if it was the last) is one to go
    else
      lo++;
  }
}

// The global, rank-independent order of this step's divisions, which fixes the new IDs:
// `order` the dividing cells sorted, `first_tag` the first tag of each one's daughter B
// (after every tag in use), `cell_base` the molecule ID of the first daughter B.
// Returns the number of divisions. Collective.
int FixEpiCellDivide::number_divisions(std::vector<tagint> &mine, tagint maxes[2],
                                       std::vector<tagint> &order, std::vector<tagint> &first_tag,
                                       tagint &cell_base)
{
  // (LAMMPS's serial STUBS take no const buffers)
  tagint maxes_all[2];
  MPI_Allreduce(maxes, maxes_all, 2, MPI_LMP_TAGINT, MPI_MAX, world);
  int nmine = static_cast<int>(mine.size()), nall;
  MPI_Allreduce(&nmine, &nall, 1, MPI_INT, MPI_SUM, world);
  if (nall == 0) return 0;
  std::vector<int> counts(comm->nprocs), displs(comm->nprocs, 0);
  MPI_Allgather(&nmine, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int p = 1; p < comm->nprocs; p++) displs[p] = displs[p - 1] + counts[p - 1];
  std::vector<tagint> pairs(nall);
  MPI_Allgatherv(mine.data(), nmine, MPI_LMP_TAGINT, pairs.data(), counts.data(), displs.data(),
                 MPI_LMP_TAGINT, world);

  const int ntotal = nall / 2;
  std::vector<std::pair<tagint, tagint>> sorted(ntotal);
  for (int k = 0; k < ntotal; k++) sorted[k] = {pairs[2 * k], pairs[2 * k + 1]};
  std::sort(sorted.begin(), sorted.end());
  order.resize(ntotal);
  first_tag.resize(ntotal);
  tagint next_tag = maxes_all[0] + 1;
  for (int k = 0; k < ntotal; k++) {
    order[k] = sorted[k].first;
    first_tag[k] = next_tag;
    next_tag += sorted[k].second;
  }
  cell_base = maxes_all[1] + 1;
  // the contact tally keys two cell IDs in 64 bits (all ranks hold the same numbers)
  PairEpiCellContact::require_key_cells(lmp, static_cast<std::int64_t>(cell_base) + ntotal - 1,
                                        cmd);
  return ntotal;
}

// Takes the beads of the dividing cells out of this rank, addressed to rank
// (cell % nprocs), which cuts them.
void FixEpiCellDivide::take_out_mothers(const std::vector<int> &beads, std::vector<MotherBead> &out,
                                        std::vector<int> &procs)
{
  out.reserve(beads.size());
  procs.reserve(beads.size());
  delete_local(beads, [&](int i) {
    MotherBead b;
    b.tag = atom->tag[i];
    b.cell = atom->molecule[i];
    domain->unmap(atom->x[i], atom->image[i], b.x);
    std::copy(atom->v[i], atom->v[i] + 3, b.v);
    b.pressure_state[0] = pressure->pressure(i);
    b.pressure_state[1] = pressure->growing(i) ? 1.0 : 0.0;
    std::copy(state[i], state[i] + NLINEAGE, b.lineage);
    b.type = atom->type[i];
    b.bondtype = atom->num_bond[i] > 0 ? atom->bond_type[i][0] : atom->type[i];
    b.mask = atom->mask[i];
    b.angletype = centred_angle_type(i);
    b.levels = (atom->nspecial[i][1] > atom->nspecial[i][0]) +
        (atom->nspecial[i][2] > atom->nspecial[i][1]);
    out.push_back(b);
    procs.push_back(static_cast<int>(b.cell % comm->nprocs));
  });
}

// A daughter's (or a kept mother's) bead becomes an owned atom here, with its ring bond
// and its special neighbours.
void FixEpiCellDivide::insert_bead(DaughterBead &b)
{
  atom->avec->create_atom(b.type, b.x);
  const int j = atom->nlocal - 1;
  atom->tag[j] = b.tag;
  atom->molecule[j] = b.cell;
  atom->mask[j] = b.mask;
  atom->image[j] = b.image;
  std::copy(b.v, b.v + 3, atom->v[j]);
  // the ring bond to the next bead lives on this bead; with newton_bond off every
  // bead also lists the bond from its previous bead
  const int newton_bond = force->newton_bond;
  atom->num_bond[j] = newton_bond ? 1 : 2;
  atom->bond_type[j][0] = b.bondtype;
  atom->bond_atom[j][0] = b.ring[1];
  if (!newton_bond) {
    atom->bond_type[j][1] = b.bondtype;
    atom->bond_atom[j][1] = b.ring[0];
  }
  insert_angles(j, b);
  const int nspecial = 2 * (b.levels + 1);
  atom->nspecial[j][0] = 2;
  atom->nspecial[j][1] = b.levels >= 1 ? 4 : 2;
  atom->nspecial[j][2] = nspecial;
  for (int s = 0; s < nspecial; s++) atom->special[j][s] = b.ring[s];
  modify->create_attribute(j);
  pressure->set_state(j, b.pressure_state[0], b.pressure_state[1] != 0.0);
  std::copy(b.lineage, b.lineage + NLINEAGE, state[j]);
}

// The type of the ring angle centred on bead i (a bending term of LAMMPS's angle styles:
// atom_style angle or molecular, an angle prev-i-next per bead), or 0 when it has none.
int FixEpiCellDivide::centred_angle_type(int i) const
{
  if (!atom->avec->angles_allow) return 0;
  for (int k = 0; k < atom->num_angle[i]; k++)
    if (atom->angle_atom2[i][k] == atom->tag[i]) return atom->angle_type[i][k];
  return 0;
}

// A daughter's bead gets the ring angle centred on it, prev-j-next, of its mother's
// angle type. LAMMPS keeps an angle with its middle atom under newton_bond on, and with
// each of its three atoms under newton_bond off (then also the angles centred on the
// bead's two ring neighbours).
void FixEpiCellDivide::insert_angles(int j, const DaughterBead &b)
{
  if (!atom->avec->angles_allow) return;
  atom->num_angle[j] = 0;
  if (b.angletype <= 0) return;
  const tagint self = b.tag;
  const tagint prev = b.ring[0], next = b.ring[1], prev2 = b.ring[2], next2 = b.ring[3];
  auto add = [&](tagint a1, tagint a2, tagint a3) {
    const int k = atom->num_angle[j]++;
    atom->angle_type[j][k] = b.angletype;
    atom->angle_atom1[j][k] = a1;
    atom->angle_atom2[j][k] = a2;
    atom->angle_atom3[j][k] = a3;
  };
  add(prev, self, next);
  if (!force->newton_bond) {
    add(prev2, prev, self);
    add(self, next, next2);
  }
}

// `beads`: the cells to divide, with their bead counts (every rank holding a bead of one).
void FixEpiCellDivide::divide(const std::unordered_map<tagint, int> &beads)
{
  // the beads of dividing cells, looked up once per run of beads of one cell (they lie
  // together in memory); each dividing cell once, from the rank of its anchor bead, as
  // (cell, bead count); and the largest IDs in use. Not through the ring table: a removal
  // on this step deleted atoms and took the ghosts out of the atom map, so the table
  // cannot be rebuilt here.
  std::vector<int> taken;
  std::vector<tagint> mine;
  tagint maxes[2] = {0, 0};
  tagint last = -1;
  int count = -1;
  for (int i = 0; i < atom->nlocal; i++) {
    maxes[0] = std::max(maxes[0], atom->tag[i]);
    maxes[1] = std::max(maxes[1], atom->molecule[i]);
    if (atom->molecule[i] != last) {
      last = atom->molecule[i];
      const auto it = beads.find(last);
      count = it == beads.end() ? -1 : it->second;
    }
    if (count < 0) continue;
    taken.push_back(i);
    if (ring->is_anchor(i)) {
      mine.push_back(atom->molecule[i]);
      mine.push_back(count);
    }
  }

  std::vector<tagint> order, first_tag;
  tagint cell_base = 0;
  const int ntotal = number_divisions(mine, maxes, order, first_tag, cell_base);
  if (ntotal == 0) return;

  std::vector<MotherBead> mothers;
  std::vector<int> procs;
  take_out_mothers(taken, mothers, procs);
  DivisionJob job{settings, &order, &first_tag, cell_base, update->ntimestep,
                  pressure, domain, comm,       memory,    0};
  char *received = nullptr;
  const int nnew = comm->rendezvous(
      0, static_cast<int>(mothers.size()), reinterpret_cast<char *>(mothers.data()),
      sizeof(MotherBead), 0, procs.data(), divide_cells, 0, received, sizeof(DaughterBead), &job);
  // room for every new bead at once, and for as many ghosts as the last borders made:
  // create_atom (and borders) grow the per-atom arrays, and every fix's, by a fixed
  // increment each time they fill, an O(atoms) pass per increment
  const int room = atom->nlocal + nnew + atom->nghost;
  if (room > atom->nmax) atom->avec->grow(room);
  for (int k = 0; k < nnew; k++) {
    DaughterBead b;
    memcpy(&b, received + k * sizeof(DaughterBead), sizeof(DaughterBead));
    insert_bead(b);
  }
  memory->sfree(received);

  int failed;
  MPI_Allreduce(&job.failed, &failed, 1, MPI_INT, MPI_SUM, world);
  if (failed && comm->me == 0)
    error->warning(FLERR,
                   "{}: {} of {} divisions at step {} found no valid cut (cell too "
                   "crumpled); those cells are left out of this step",
                   cmd, failed, ntotal, update->ntimestep);
  ndivisions += ntotal - failed;
  nfailed += failed;
  recount();
}

void FixEpiCellDivide::recount()
{
  bigint local[3] = {atom->nlocal, 0, 0};
  for (int i = 0; i < atom->nlocal; i++) local[1] += atom->num_bond[i];
  if (atom->avec->angles_allow)
    for (int i = 0; i < atom->nlocal; i++) local[2] += atom->num_angle[i];
  bigint all[3];
  MPI_Allreduce(local, all, 3, MPI_LMP_BIGINT, MPI_SUM, world);
  atom->natoms = all[0];
  atom->nbonds = force->newton_bond ? all[1] : all[1] / 2;
  if (atom->avec->angles_allow) atom->nangles = force->newton_bond ? all[2] : all[2] / 3;
  if (atom->map_style != Atom::MAP_NONE) {
    atom->nghost = 0;
    atom->map_init();
    atom->map_set();
  }
}

/* 1 living cells, 2 dead cells, 3 divisions so far, 4 deaths so far, 5 failed division
   attempts, then per atom type t: 6+2(t-1) living cells of type t, 7+2(t-1) dead ones */
double FixEpiCellDivide::compute_vector(int n)
{
  if (vector_step != update->ntimestep) {
    ring->update();
    const int ntypes = atom->ntypes;
    std::vector<double> local(2 * ntypes + 2, 0.0), all(2 * ntypes + 2);
    for (int i = 0; i < atom->nlocal; i++) {
      if (!(atom->mask[i] & groupbit) || !ring->is_anchor(i)) continue;
      const int dead = state[i][ALIVE] == 0.0;
      local[dead] += 1.0;
      local[2 + 2 * (atom->type[i] - 1) + dead] += 1.0;
    }
    MPI_Allreduce(local.data(), all.data(), 2 * ntypes + 2, MPI_DOUBLE, MPI_SUM, world);
    vector_values[0] = all[0];
    vector_values[1] = all[1];
    vector_values[2] = ndivisions;
    vector_values[3] = ndeaths;
    vector_values[4] = nfailed;
    for (int k = 0; k < 2 * ntypes; k++) vector_values[5 + k] = all[2 + k];
    vector_step = update->ntimestep;
  }
  return vector_values[n];
}

void FixEpiCellDivide::set_global_state(const std::vector<double> &values)
{
  ndivisions = static_cast<bigint>(values[0]);
  ndeaths = static_cast<bigint>(values[1]);
  nfailed = static_cast<bigint>(values[2]);
}

// Cells that exist before the fix (or are inserted by other commands) are generation 0,
// their own mothers (init() completes this for atoms made before their molecule ID was
// set), born now, alive.
void FixEpiCellDivide::initial_state(int i)
{
  state[i][MOTHER] = atom->molecule[i];
  state[i][GENERATION] = 0.0;
  state[i][BIRTH] = update->ntimestep;
  state[i][DWELL] = 0.0;
  state[i][ALIVE] = 1.0;
}
