/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// Regression tests of the EpiCell2D force styles, in the style of LAMMPS's
// unittest/force-styles (test_pair_style.cpp, test_bond_style.cpp, test_fix_timestep.cpp):
// one fixed configuration, stored reference energies, virials and forces per style, and
// the same numbers again with newton on and off, after write_restart/read_restart, after
// write_data/read_data, and through Pair::single() and Bond::single().
//
// The configuration: 4 rings of 76 beads (2 stiff, 2 soft, parameters from
// potentials/epicell2d.params, friction mu = 200) on a 2x2 lattice in a periodic box,
// every cell touching its x and y neighbours, directly and through the periodic boundary
// (gaps of ~0.35 and ~0.45 um between rest rings: repulsion, both adhesion branches and
// friction all act). Two cells cross the box edge (non-zero image flags), each ring is
// rotated, one soft cell has a 3- and 2-fold deformation, every bead is displaced by a
// fixed sin() pattern and moves with its cell's velocity plus a fixed per-bead pattern.
// No random numbers: the same positions and velocities on every machine.
//
// Each style is evaluated alone (the others replaced by bond_style zero / pair_style
// zero / no fix) so that its per-atom forces can be stored, and the full scene once more:
//   bond  bond_style epicell/membrane           energy = Bond::energy, virial = Bond::virial
//   pair  pair_style epicell/contact self yes   energy = Pair::eng_vdwl, virial = Pair::virial
//   fix   fix epicell/pressure (law constant)   energy = -sum_c P_c A_c (compute_scalar),
//                                               virial = Fix::virial (fix_modify virial yes)
//   all   the three together                    energy = thermo pe (fix_modify energy yes),
//                                               virial = the sum of the three virials
//
// Stored references: tests/lammps/reference/epicell_styles.ref, a text file of
// "scene NAME", "energy E", "virial xx yy zz xy xz yz", "force TAG FX FY" (every atom),
// "end" blocks. To regenerate it after an intended change of a style (as LAMMPS's
// `test_pair_style -g` does):
//
//     EPICELL_REGENERATE=1 ./tests/test_lammps --gtest_filter='Regression*'
//
// (from the build directory): the first test that needs the references writes the file
// from this build (newton on) into the source tree, then every test compares against it.
// Review `git diff tests/lammps/reference/` and commit it with the change.
//
// Tolerances (the references were made by the same code, so what is left is summation
// order: newton off sums a pair's or bond's share on both owners, restart and data files
// round-trip the positions exactly; ~1e-16 relative in practice):
//   energy  |E - E_ref| <= 1e-12 |E_ref|
//   virial  max_k |W_k - W_ref,k| <= 1e-12 max_k |W_ref,k|
//   forces  max |f - f_ref| <= 1e-10 max |f_ref| (per scene, over all atoms and components)
// the force bound leaves room for another compiler or libm (the positions come from sin)
// while a change of any coefficient in its 10th digit still fails.
#include "cell_scene.h"

#include "compat/epicell_compat.h"

#include "atom.h"
#include "bond.h"
#include "domain.h"
#include "fix.h"
#include "force.h"
#include "modify.h"
#include "neighbor.h"
#include "pair.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

using namespace EpiCell::Test;
using LAMMPS_NS::tagint;

namespace {

constexpr double kEnergyEps = 1e-12;
constexpr double kVirialEps = 1e-12;
constexpr double kForceEps = 1e-10;
// identities that hold to round-off (sums of forces, single() against compute())
constexpr double kRoundoff = 1e-12;

const std::string kParams = std::string(EPICELL_POTENTIALS) + "/epicell2d.params";
const std::string kReferenceFile =
    std::filesystem::path(std::string(EPICELL_POTENTIALS) +
                          "/../tests/lammps/reference/epicell_styles.ref")
        .lexically_normal()
        .string();

// ---- the configuration ---------------------------------------------------------------

// periodic box [-kHx, kHx] x [-kHy, kHy]; neighbours on the 2x2 lattice are kHx and kHy apart
constexpr double kHx = 8.35, kHy = 8.45;
constexpr int kCells = 4;
constexpr double kFriction = 200.0;
constexpr double kSoftPressure = 60.0;    // stiff cells keep the file's P = 100

struct CellSpec {
  int type;                   // 1 stiff, 2 soft
  double cx, cy;              // centre (before the beads are wrapped into the box)
  double rotation;            // angle of bead 0
  double vx, vy;              // velocity of the cell
  double wobble3, wobble2;    // relative amplitudes of the 3- and 2-fold deformation
};

// stiff-stiff contacts along x in the lower row, soft-soft in the upper row, stiff-soft
// along y; cells 1 and 3 reach past x = kHx, cells 2 and 3 past y = kHy
const CellSpec kCellSpecs[kCells] = {
    {1, -kHx / 2 + 1.3, -kHy / 2 + 2.1, 0.00, 0.20, 0.00, 0.0, 0.0},
    {1, kHx / 2 + 1.3, -kHy / 2 + 2.1, 0.10, -0.20, 0.10, 0.0, 0.0},
    {2, -kHx / 2 + 1.3, kHy / 2 + 2.1, 0.20, 0.00, -0.15, 0.0, 0.0},
    {2, kHx / 2 + 1.3, kHy / 2 + 2.1, 0.30, 0.10, 0.20, 0.025, 0.015},
};

enum class Scene { Bond, Pair, Fix, All };
const Scene kScenes[] = {Scene::Bond, Scene::Pair, Scene::Fix, Scene::All};

std::string scene_name(Scene scene)
{
  switch (scene) {
    case Scene::Bond:
      return "bond";
    case Scene::Pair:
      return "pair";
    case Scene::Fix:
      return "fix";
    default:
      return "all";
  }
}

bool bond_live(Scene s)
{
  return s == Scene::Bond || s == Scene::All;
}
bool pair_live(Scene s)
{
  return s == Scene::Pair || s == Scene::All;
}
bool fix_live(Scene s)
{
  return s == Scene::Fix || s == Scene::All;
}

std::string bond_style(Scene s)
{
  return bond_live(s) ? "bond_style epicell/membrane" : "bond_style zero";
}
std::string bond_coeff(Scene s)
{
  return bond_live(s) ? "bond_coeff * file " + kParams + " stiff soft" : "bond_coeff *";
}
std::string pair_style(Scene s)
{
  return pair_live(s) ? "pair_style epicell/contact self yes" : "pair_style zero 0.75";
}
std::string pair_coeff(Scene s)
{
  return pair_live(s)
      ? "pair_coeff * * file " + kParams + " stiff soft mu " + std::to_string(kFriction)
      : "pair_coeff * *";
}
const std::string kFixCommand = "fix p all epicell/pressure file " + kParams +
    " stiff soft type 2 " + std::to_string(kSoftPressure);

// Settings that neither restart nor data files need to carry for these results, as an
// input would give them after reading one (comm_modify is also in restart files).
const std::vector<std::string> kRunSettings = {
    "comm_modify vel yes cutoff 2.0", "neighbor 0.3 bin",
    // pe and press: run 0 then tallies energies and virials of every style
    "thermo_style custom step pe press", "timestep 0.005"};

const std::vector<std::string> kUnits = {"units micro",           "dimension 2",
                                         "atom_style bond",       "boundary p p p",
                                         "atom_modify map array", "special_bonds lj 0.0 1.0 1.0"};

std::vector<std::string> box_and_type_commands()
{
  char region[160];
  std::snprintf(region, sizeof(region), "region box block %.17g %.17g %.17g %.17g -0.5 0.5", -kHx,
                kHx, -kHy, kHy);
  return {region, "create_box 2 box bond/types 2 extra/bond/per/atom 2 extra/special/per/atom 6",
          "mass * 13.157894736842104"};
}

// Positions and velocities of every bead from its tag alone: bead k of cell c has tag
// 76 c + k + 1 (counter-clockwise, the cell molecule convention).
void place_beads(LammpsSession &s)
{
  auto *atom = s.lmp()->atom;
  auto *domain = s.lmp()->domain;
  const LAMMPS_NS::imageint zero_image = ((LAMMPS_NS::imageint) IMGMAX << IMG2BITS) |
      ((LAMMPS_NS::imageint) IMGMAX << IMGBITS) | IMGMAX;
  for (int i = 0; i < atom->nlocal; i++) {
    const tagint t = atom->tag[i];
    const int c = (t - 1) / kBeads, k = (t - 1) % kBeads;
    const CellSpec &cell = kCellSpecs[c];
    ASSERT_EQ(atom->type[i], cell.type);
    ASSERT_EQ(atom->molecule[i], c + 1);
    const double theta = 2.0 * M_PI * k / kBeads + cell.rotation;
    const double r = kRadius *
        (1.0 + cell.wobble3 * std::cos(3.0 * theta) + cell.wobble2 * std::sin(2.0 * theta + 0.4));
    atom->x[i][0] = cell.cx + r * std::cos(theta) + 0.015 * std::sin(12.9898 * t);
    atom->x[i][1] = cell.cy + r * std::sin(theta) + 0.015 * std::sin(78.233 * t);
    atom->x[i][2] = 0.0;
    atom->image[i] = zero_image;
    domain->remap(atom->x[i], atom->image[i]);
    atom->v[i][0] = cell.vx + 0.05 * std::sin(3.1 * t);
    atom->v[i][1] = cell.vy + 0.05 * std::cos(1.7 * t);
    atom->v[i][2] = 0.0;
  }
}

// The fixed configuration with `scene`'s styles, evaluated by `run 0`.
void build_scene(LammpsSession &s, Scene scene, const std::string &newton)
{
  s.cmd("newton " + newton);
  s.cmds(kUnits);
  s.cmds(box_and_type_commands());
  s.cmds({bond_style(scene), bond_coeff(scene), pair_style(scene), pair_coeff(scene)});
  for (const auto &cell : kCellSpecs) add_cell(s, cell.type, cell.cx - 1.3, cell.cy - 2.1);
  ASSERT_EQ(s.lmp()->atom->natoms, kCells * kBeads);
  place_beads(s);
  s.cmds(kRunSettings);
  if (fix_live(scene)) s.cmd(kFixCommand);
  s.cmd("run 0 post no");
}

// `clear` also unloads plugins: load ours again, as an input would.
void clear(LammpsSession &s)
{
  s.cmd("clear");
  s.cmd(std::string("plugin load ") + EPICELL_PLUGIN);
}

// ---- collecting, storing and comparing -------------------------------------------------

struct StyleValues {
  double energy = 0.0;
  std::array<double, 6> virial{};
  std::map<tagint, std::array<double, 2>> force;
};
using Results = std::map<std::string, StyleValues>;

LAMMPS_NS::Fix *pressure_fix(LammpsSession &s)
{
  auto *fix = EpiCell::find_fix(s.lmp()->modify, "p");
  if (!fix) throw std::runtime_error("no fix p");
  return fix;
}

// The energy, virial and per-atom forces of the last `run 0` of `scene`.
StyleValues collect(LammpsSession &s, Scene scene)
{
  auto *lmp = s.lmp();
  StyleValues out;
  const auto add_virial = [&out](const double *v) {
    for (int k = 0; k < 6; k++) out.virial[k] += v[k];
  };
  switch (scene) {
    case Scene::Bond:
      out.energy = lmp->force->bond->energy;
      add_virial(lmp->force->bond->virial);
      break;
    case Scene::Pair:
      out.energy = lmp->force->pair->eng_vdwl + lmp->force->pair->eng_coul;
      add_virial(lmp->force->pair->virial);
      break;
    case Scene::Fix:
      out.energy = pressure_fix(s)->compute_scalar();
      add_virial(pressure_fix(s)->virial);
      break;
    case Scene::All:
      out.energy = s.thermo("pe");
      add_virial(lmp->force->bond->virial);
      add_virial(lmp->force->pair->virial);
      add_virial(pressure_fix(s)->virial);
      break;
  }
  auto *atom = lmp->atom;
  for (int i = 0; i < atom->nlocal; i++) out.force[atom->tag[i]] = {atom->f[i][0], atom->f[i][1]};
  return out;
}

void write_reference(const std::string &path, const Results &results, const char *version)
{
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::FILE *fp = std::fopen(path.c_str(), "w");
  if (!fp) throw std::runtime_error("cannot write " + path);
  std::fprintf(fp,
               "# EpiCell2D force-style regression reference, read by "
               "tests/lammps/test_regression.cpp\n"
               "# (the configuration is described there). Generated with LAMMPS %s, newton on.\n"
               "# Regenerate: EPICELL_REGENERATE=1 tests/test_lammps "
               "--gtest_filter='Regression*'\n"
               "# Per scene: energy E; virial xx yy zz xy xz yz; force TAG FX FY for every atom.\n",
               version);
  for (const auto &scene : results) {
    const auto &v = scene.second;
    std::fprintf(fp, "scene %s\nenergy %.17g\nvirial", scene.first.c_str(), v.energy);
    for (double w : v.virial) std::fprintf(fp, " %.17g", w);
    std::fprintf(fp, "\n");
    for (const auto &f : v.force)
      std::fprintf(fp, "force %ld %.17g %.17g\n", (long) f.first, f.second[0], f.second[1]);
    std::fprintf(fp, "end\n");
  }
  std::fclose(fp);
}

Results read_reference(const std::string &path)
{
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error("no reference file " + path +
                             "; make it with EPICELL_REGENERATE=1 (see test_regression.cpp)");
  Results out;
  StyleValues *current = nullptr;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string key;
    if (!(words >> key) || key[0] == '#') continue;
    if (key == "scene") {
      std::string name;
      words >> name;
      current = &out[name];
      continue;
    }
    if (key == "end") {
      current = nullptr;
      continue;
    }
    if (!current) throw std::runtime_error(path + ": '" + key + "' outside a scene");
    if (key == "energy") {
      words >> current->energy;
    } else if (key == "virial") {
      for (double &w : current->virial) words >> w;
    } else if (key == "force") {
      long tag;
      std::array<double, 2> f;
      words >> tag >> f[0] >> f[1];
      current->force[tag] = f;
    } else {
      throw std::runtime_error(path + ": unknown line '" + line + "'");
    }
    if (words.fail()) throw std::runtime_error(path + ": bad line '" + line + "'");
  }
  return out;
}

// The stored references (written first from this build when EPICELL_REGENERATE is set).
const Results &reference()
{
  static const Results ref = [] {
    const char *regenerate = std::getenv("EPICELL_REGENERATE");
    if (regenerate && *regenerate && std::string(regenerate) != "0") {
      Results fresh;
      std::string version;
      for (Scene scene : kScenes) {
        LammpsSession s;
        build_scene(s, scene, "on");
        fresh[scene_name(scene)] = collect(s, scene);
        version = s.lmp()->version;
      }
      write_reference(kReferenceFile, fresh, version.c_str());
      std::printf("[ regenerated ] %s\n", kReferenceFile.c_str());
    }
    return read_reference(kReferenceFile);
  }();
  return ref;
}

const StyleValues &reference(Scene scene)
{
  const auto &all = reference();
  const auto it = all.find(scene_name(scene));
  if (it == all.end()) throw std::runtime_error("no scene " + scene_name(scene) + " in reference");
  return it->second;
}

double max_abs_force(const StyleValues &v)
{
  double m = 0.0;
  for (const auto &f : v.force) m = std::max({m, std::fabs(f.second[0]), std::fabs(f.second[1])});
  return m;
}

// Largest deviations of `got` from `ref`, each relative to its scale (see the top).
struct Deviation {
  double energy = 0.0, virial = 0.0, force = 0.0;
  void merge(const Deviation &d)
  {
    energy = std::max(energy, d.energy);
    virial = std::max(virial, d.virial);
    force = std::max(force, d.force);
  }
};

Deviation deviation(const StyleValues &got, const StyleValues &ref)
{
  Deviation d;
  d.energy = std::fabs(got.energy - ref.energy) / std::fabs(ref.energy);
  double vmax = 0.0, dv = 0.0;
  for (int k = 0; k < 6; k++) {
    vmax = std::max(vmax, std::fabs(ref.virial[k]));
    dv = std::max(dv, std::fabs(got.virial[k] - ref.virial[k]));
  }
  d.virial = dv / vmax;
  if (got.force.size() != ref.force.size()) {
    d.force = std::numeric_limits<double>::infinity();
    return d;
  }
  double df = 0.0;
  for (const auto &f : ref.force) {
    const auto it = got.force.find(f.first);
    if (it == got.force.end()) {
      d.force = std::numeric_limits<double>::infinity();
      return d;
    }
    for (int k = 0; k < 2; k++) df = std::max(df, std::fabs(it->second[k] - f.second[k]));
  }
  d.force = df / max_abs_force(ref);
  return d;
}

// Compares `got` with the reference of `scene`; returns the deviations.
Deviation expect_reference(const StyleValues &got, Scene scene, const std::string &what)
{
  const auto d = deviation(got, reference(scene));
  const std::string where = scene_name(scene) + " (" + what + ")";
  EXPECT_LE(d.energy, kEnergyEps) << where << ": energy " << got.energy << " reference "
                                  << reference(scene).energy;
  EXPECT_LE(d.virial, kVirialEps) << where << ": virial";
  EXPECT_LE(d.force, kForceEps) << where << ": forces";
  std::printf("[ deviation ] %-46s energy %.1e  virial %.1e  forces %.1e\n", where.c_str(),
              d.energy, d.virial, d.force);
  return d;
}

void report(const std::string &check, const Deviation &d)
{
  measured(check + "_energy_rel", d.energy);
  measured(check + "_virial_rel", d.virial);
  measured(check + "_force_rel", d.force);
}

// ---- independent forms of the pair and bond forces ----------------------------------------

double coeff2(LammpsSession &s, const char *name, int i, int j)
{
  int dim;
  return static_cast<double **>(s.lmp()->force->pair->extract(name, dim))[i][j];
}

double coeff1(LammpsSession &s, const char *name, int type)
{
  int dim;
  return static_cast<double *>(s.lmp()->force->bond->extract(name, dim))[type];
}

// The contact energy and force along r (positive apart) of doc/pair_epicell_contact.rst.
struct Contact {
  double kR, rR, kA, rA;
  double rmid() const { return 0.5 * (rR + rA); }
  double well() const { return 0.25 * kA * (rA - rR) * (rA - rR); }
  double energy(double r) const
  {
    if (r < rR) return 0.5 * kR * (rR - r) * (rR - r) - well();
    if (r < rmid()) return 0.5 * kA * (r - rR) * (r - rR) - well();
    if (r < rA) return -0.5 * kA * (rA - r) * (rA - r);
    return 0.0;
  }
  double force(double r) const
  {
    if (r < rR) return kR * (rR - r);
    if (r < rmid()) return -kA * (r - rR);
    if (r < rA) return -kA * (rA - r);
    return 0.0;
  }
};

// Closest-image separation x_i - x_j.
std::array<double, 2> separation(LammpsSession &s, int i, int j)
{
  double **x = s.lmp()->atom->x;
  double d[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], 0.0};
  s.lmp()->domain->minimum_image(d);
  return {d[0], d[1]};
}

// Accumulates pairwise forces (on i, minus on j), energy and virial like LAMMPS does.
struct Tally {
  std::map<tagint, std::array<double, 2>> force;
  double energy = 0.0;
  std::array<double, 6> virial{};
  void add(tagint ti, tagint tj, const std::array<double, 2> &del, double fx, double fy, double e)
  {
    force[ti][0] += fx;
    force[ti][1] += fy;
    force[tj][0] -= fx;
    force[tj][1] -= fy;
    energy += e;
    virial[0] += del[0] * fx;
    virial[1] += del[1] * fy;
    virial[3] += del[0] * fy;
  }
};

// max |a - b| over atoms and components, relative to max |b|.
double force_difference(const std::map<tagint, std::array<double, 2>> &a,
                        const std::map<tagint, std::array<double, 2>> &b)
{
  double diff = 0.0, scale = 0.0;
  for (const auto &f : b) {
    const auto it = a.find(f.first);
    const std::array<double, 2> fa = it == a.end() ? std::array<double, 2>{0.0, 0.0} : it->second;
    for (int k = 0; k < 2; k++) {
      diff = std::max(diff, std::fabs(fa[k] - f.second[k]));
      scale = std::max(scale, std::fabs(f.second[k]));
    }
  }
  return diff / scale;
}

double virial_difference(const std::array<double, 6> &a, const double *b)
{
  double diff = 0.0, scale = 0.0;
  for (int k = 0; k < 6; k++) {
    diff = std::max(diff, std::fabs(a[k] - b[k]));
    scale = std::max(scale, std::fabs(b[k]));
  }
  return diff / scale;
}

// Unit membrane tangent of the bead with `tag`, from its ring neighbours' positions.
std::array<double, 2> tangent(LammpsSession &s, tagint tag)
{
  const int c = (tag - 1) / kBeads, k = (tag - 1) % kBeads;
  const int next = s.local(c * kBeads + (k + 1) % kBeads + 1);
  const int prev = s.local(c * kBeads + (k + kBeads - 1) % kBeads + 1);
  const auto t = separation(s, next, prev);
  const double len = std::hypot(t[0], t[1]);
  return {t[0] / len, t[1] / len};
}

}    // namespace

// Loads (or regenerates) the references before a test opens its LAMMPS instance: a
// second instance loading the plugin while the first lives does not get its styles, and
// the two unloads crash.
class Regression : public ::testing::Test {
 protected:
  void SetUp() override { reference(); }
};

// (1) The stored references with newton on and with newton off (pair and bond shares of
// ghost atoms summed on both owners instead of communicated back).
TEST_F(Regression, NewtonOnAndOffBothEqualTheReference)
{
  for (const std::string newton : {"on", "off"}) {
    Deviation worst;
    for (Scene scene : kScenes) {
      LammpsSession s;
      build_scene(s, scene, newton);
      worst.merge(expect_reference(collect(s, scene), scene, "newton " + newton));
    }
    report("newton_" + newton, worst);
  }
}

// (2) write_restart, clear, read_restart: the coefficients of both styles come from the
// restart file, the pressure fix is defined again under its ID (its per-bead pressures
// come from the file), then run 0.
TEST_F(Regression, RestartEqualsTheReference)
{
  const std::string file = scratch_path("regression.restart");
  for (const std::string newton : {"on", "off"}) {
    Deviation worst;
    for (Scene scene : kScenes) {
      LammpsSession s;
      build_scene(s, scene, newton);
      s.cmd("write_restart " + file);
      clear(s);
      // read_restart keeps the input's newton pair setting (and warns if the file's differs)
      s.cmd("newton " + newton);
      s.cmd("read_restart " + file);
      EXPECT_EQ(s.lmp()->force->newton_pair, newton == "on");
      EXPECT_EQ(s.lmp()->force->newton_bond, newton == "on");
      s.cmds(kRunSettings);
      if (fix_live(scene)) s.cmd(kFixCommand);
      s.cmd("run 0 post no");
      worst.merge(expect_reference(collect(s, scene), scene, "restart, newton " + newton));
    }
    report("restart_newton_" + newton, worst);
  }
  std::remove(file.c_str());
}

namespace {

// write_data FILE pair ij, clear, read_data as doc/epicell_cell_molecule.rst says: plain
// for the scenes without fix epicell/pressure; with it, the box, the styles and the fix
// first, then read_data ... fix p EpiCellGlobal-p EpiCellState. `redefine`: bond_coeff
// and pair_coeff again from the parameter file after read_data (else the data file's
// Bond Coeffs and PairIJ Coeffs sections stand).
Deviation data_file_round_trip(bool redefine)
{
  const std::string file = scratch_path("regression.data");
  Deviation worst;
  for (const std::string newton : {"on", "off"})
    for (Scene scene : kScenes) {
      LammpsSession s;
      build_scene(s, scene, newton);
      s.cmd("write_data " + file + " pair ij");
      clear(s);
      s.cmd("newton " + newton);
      s.cmds(kUnits);
      s.cmds({bond_style(scene), pair_style(scene)});
      if (fix_live(scene)) {
        s.cmds(box_and_type_commands());
        s.cmd(kFixCommand);
        s.cmd("read_data " + file + " add append fix p EpiCellGlobal-p EpiCellState");
      } else {
        s.cmd("read_data " + file);
      }
      if (redefine) s.cmds({bond_coeff(scene), pair_coeff(scene)});
      s.cmds(kRunSettings);
      s.cmd("run 0 post no");
      worst.merge(expect_reference(collect(s, scene), scene,
                                   std::string("data file, ") +
                                       (redefine ? "coefficients redefined" : "its coefficients") +
                                       ", newton " + newton));
    }
  std::remove(file.c_str());
  return worst;
}

}    // namespace

// (3a) write_data/read_data with the coefficients as the data file stores them. Its
// Bond Coeffs keep 15 digits (%.15g): l0 = 2 R sin(pi/N) moves by 3e-16 um, which moves
// the (cancelling, ~260) bond virial by ~2e-13 relative, the largest deviation here.
TEST_F(Regression, DataFileWithItsCoefficientsEqualsTheReference)
{
  report("data_file_coefficients", data_file_round_trip(false));
}

// (3b) write_data/read_data, then bond_coeff and pair_coeff from the parameter file.
TEST_F(Regression, DataFileWithCoefficientsRedefinedEqualsTheReference)
{
  report("data_file_redefined", data_file_round_trip(true));
}

// (4a) Pair::single() returns the conservative part only (friction depends on velocities
// and tangents, not on r). With every velocity zero the friction vanishes, so then the
// pair's forces, energy and virial must be exactly the sums of single() over all pairs
// of beads of different cells; single() itself must be the documented E(r), F(r) and
// F = -dE/dr by a central difference.
TEST_F(Regression, PairSingleIsTheDocumentedContactAndSumsToThePairsForces)
{
  LammpsSession s;
  build_scene(s, Scene::Pair, "on");
  auto *atom = s.lmp()->atom;
  for (int i = 0; i < atom->nlocal; i++) atom->v[i][0] = atom->v[i][1] = 0.0;
  s.cmd("run 0 post no");
  auto *pair = s.lmp()->force->pair;

  Tally sum;
  double worst_formula = 0.0, worst_fd = 0.0, closest_same_cell = 1e30;
  int regimes[3] = {0, 0, 0};    // repulsion, inner adhesion, outer adhesion
  const double h = 1e-5;
  for (int i = 0; i < atom->nlocal; i++)
    for (int j = i + 1; j < atom->nlocal; j++) {
      const auto del = separation(s, i, j);
      const double rsq = del[0] * del[0] + del[1] * del[1], r = std::sqrt(rsq);
      const int ti = atom->type[i], tj = atom->type[j];
      if (atom->molecule[i] == atom->molecule[j]) {
        // self yes, but no same-cell pair other than ring neighbours is within rR here
        const tagint gap = std::labs(long(atom->tag[i] - atom->tag[j]));
        if (gap != 1 && gap != kBeads - 1) closest_same_cell = std::min(closest_same_cell, r);
        continue;
      }
      const Contact c{coeff2(s, "kR", ti, tj), coeff2(s, "rR", ti, tj), coeff2(s, "kA", ti, tj),
                      coeff2(s, "rA", ti, tj)};
      if (r >= c.rA) continue;
      double fforce;
      const double e = pair->single(i, j, ti, tj, rsq, 1.0, 1.0, fforce);
      const double escale = 0.5 * c.kR * c.rR * c.rR, fscale = c.kR * c.rR;
      worst_formula = std::max({worst_formula, std::fabs(e - c.energy(r)) / escale,
                                std::fabs(fforce * r - c.force(r)) / fscale});
      regimes[r < c.rR ? 0 : r < c.rmid() ? 1 : 2]++;
      const bool near_a_kink = std::fabs(r - c.rR) < 2 * h || std::fabs(r - c.rmid()) < 2 * h ||
          std::fabs(r - c.rA) < 2 * h;
      if (!near_a_kink) {
        double unused;
        const double ep = pair->single(i, j, ti, tj, (r + h) * (r + h), 1.0, 1.0, unused);
        const double em = pair->single(i, j, ti, tj, (r - h) * (r - h), 1.0, 1.0, unused);
        worst_fd = std::max(worst_fd, std::fabs(-(ep - em) / (2 * h) - fforce * r) / fscale);
      }
      sum.add(atom->tag[i], atom->tag[j], del, fforce * del[0], fforce * del[1], e);
    }
  EXPECT_GE(closest_same_cell, coeff2(s, "rR", 1, 1)) << "a same-cell pair would repel";
  for (int k = 0; k < 3; k++) EXPECT_GT(regimes[k], 4) << "regime " << k << " barely sampled";
  std::printf("[ measured ] contacts: %d repulsive, %d inner adhesion, %d outer adhesion\n",
              regimes[0], regimes[1], regimes[2]);
  EXPECT_LT(measured("single_vs_formula", worst_formula), kRoundoff);
  EXPECT_LT(measured("single_vs_central_difference", worst_fd), 1e-9);

  std::map<tagint, std::array<double, 2>> computed;
  for (int i = 0; i < atom->nlocal; i++) computed[atom->tag[i]] = {atom->f[i][0], atom->f[i][1]};
  EXPECT_LT(measured("sum_single_vs_pair_forces", force_difference(sum.force, computed)),
            kRoundoff);
  EXPECT_LT(measured("sum_single_vs_pair_energy",
                     std::fabs(sum.energy - pair->eng_vdwl) / std::fabs(pair->eng_vdwl)),
            kRoundoff);
  EXPECT_LT(measured("sum_single_vs_pair_virial", virial_difference(sum.virial, pair->virial)),
            kRoundoff);
}

// (4b) With the velocities, the pair's forces and virial are the conservative sums of
// single() plus the documented friction -mu (v_ij . t) t of each pair of beads of
// different cells closer than rA, t the shared tangent from the ring neighbours.
TEST_F(Regression, PairForcesWithFrictionAreSinglePlusTheDocumentedFriction)
{
  LammpsSession s;
  build_scene(s, Scene::Pair, "on");
  auto *atom = s.lmp()->atom;
  auto *pair = s.lmp()->force->pair;
  Tally sum, friction;
  for (int i = 0; i < atom->nlocal; i++)
    for (int j = i + 1; j < atom->nlocal; j++) {
      if (atom->molecule[i] == atom->molecule[j]) continue;
      const auto del = separation(s, i, j);
      const double rsq = del[0] * del[0] + del[1] * del[1];
      const int ti = atom->type[i], tj = atom->type[j];
      if (rsq >= std::pow(coeff2(s, "rA", ti, tj), 2)) continue;
      double fforce;
      const double e = pair->single(i, j, ti, tj, rsq, 1.0, 1.0, fforce);
      const auto t1 = tangent(s, atom->tag[i]), t2 = tangent(s, atom->tag[j]);
      const double sign = t1[0] * t2[0] + t1[1] * t2[1] > 0.0 ? 1.0 : -1.0;
      std::array<double, 2> t{t1[0] + sign * t2[0], t1[1] + sign * t2[1]};
      const double len = std::hypot(t[0], t[1]);
      t = {t[0] / len, t[1] / len};
      const double vt =
          (atom->v[i][0] - atom->v[j][0]) * t[0] + (atom->v[i][1] - atom->v[j][1]) * t[1];
      const double mu = coeff2(s, "mu", ti, tj);
      const double fx = -mu * vt * t[0], fy = -mu * vt * t[1];
      sum.add(atom->tag[i], atom->tag[j], del, fforce * del[0] + fx, fforce * del[1] + fy, e);
      friction.add(atom->tag[i], atom->tag[j], del, fx, fy, 0.0);
    }
  std::map<tagint, std::array<double, 2>> computed;
  for (int i = 0; i < atom->nlocal; i++) computed[atom->tag[i]] = {atom->f[i][0], atom->f[i][1]};
  // the friction is a real part of the reference (up to a few hundred nN here)
  double fmax = 0.0;
  for (const auto &f : friction.force)
    fmax = std::max({fmax, std::fabs(f.second[0]), std::fabs(f.second[1])});
  EXPECT_GT(measured("largest_friction_force", fmax), 5.0);
  EXPECT_LT(measured("single_plus_friction_vs_pair_forces", force_difference(sum.force, computed)),
            kRoundoff);
  EXPECT_LT(
      measured("single_plus_friction_vs_pair_virial", virial_difference(sum.virial, pair->virial)),
      kRoundoff);
}

// (4c) Bond::single() is (K/2)(r - l0)^2 with fforce = -K (r - l0)/r = -(dE/dr)/r, and
// summed over the bond list gives the style's forces, energy and virial.
TEST_F(Regression, BondSingleIsTheHarmonicMembraneAndSumsToTheBondsForces)
{
  LammpsSession s;
  build_scene(s, Scene::Bond, "on");
  auto *atom = s.lmp()->atom;
  auto *bond = s.lmp()->force->bond;
  auto *neighbor = s.lmp()->neighbor;
  ASSERT_EQ(neighbor->nbondlist, kCells * kBeads) << "newton on: each bond once";
  Tally sum;
  double worst_formula = 0.0, worst_fd = 0.0;
  const double h = 1e-6;
  for (int n = 0; n < neighbor->nbondlist; n++) {
    const int i1 = neighbor->bondlist[n][0], i2 = neighbor->bondlist[n][1];
    const int type = neighbor->bondlist[n][2];
    // the bond list's atoms are the closest images already
    const std::array<double, 2> del{atom->x[i1][0] - atom->x[i2][0],
                                    atom->x[i1][1] - atom->x[i2][1]};
    const double rsq = del[0] * del[0] + del[1] * del[1], r = std::sqrt(rsq);
    const double K = coeff1(s, "k", type), l0 = coeff1(s, "l0", type);
    double fforce, unused;
    const double e = bond->single(type, rsq, i1, i2, fforce);
    const double escale = 0.5 * K * l0 * l0, fscale = K * l0;
    worst_formula = std::max({worst_formula, std::fabs(e - 0.5 * K * (r - l0) * (r - l0)) / escale,
                              std::fabs(fforce * r + K * (r - l0)) / fscale});
    const double ep = bond->single(type, (r + h) * (r + h), i1, i2, unused);
    const double em = bond->single(type, (r - h) * (r - h), i1, i2, unused);
    worst_fd = std::max(worst_fd, std::fabs(-(ep - em) / (2 * h) - fforce * r) / fscale);
    sum.add(atom->tag[i1], atom->tag[i2], del, fforce * del[0], fforce * del[1], e);
  }
  EXPECT_LT(measured("bond_single_vs_formula", worst_formula), kRoundoff);
  EXPECT_LT(measured("bond_single_vs_central_difference", worst_fd), 1e-8);
  std::map<tagint, std::array<double, 2>> computed;
  for (int i = 0; i < atom->nlocal; i++) computed[atom->tag[i]] = {atom->f[i][0], atom->f[i][1]};
  EXPECT_LT(measured("sum_single_vs_bond_forces", force_difference(sum.force, computed)),
            kRoundoff);
  EXPECT_LT(measured("sum_single_vs_bond_energy",
                     std::fabs(sum.energy - bond->energy) / std::fabs(bond->energy)),
            kRoundoff);
  EXPECT_LT(measured("sum_single_vs_bond_virial", virial_difference(sum.virial, bond->virial)),
            kRoundoff);
}

// (5) The references obey Newton's third law: pair forces (friction included, it is
// pairwise) and bond forces sum to zero over all atoms; the pressure forces of each
// closed ring sum to zero (P/2 times the telescoping sum of x_{i+1} - x_{i-1}).
TEST_F(Regression, ReferenceForcesSumToZeroPerStyleAndPerRing)
{
  for (Scene scene : kScenes) {
    const auto &ref = reference(scene);
    ASSERT_EQ(ref.force.size(), static_cast<size_t>(kCells * kBeads)) << scene_name(scene);
    std::array<double, 2> total{}, ring[kCells] = {};
    double magnitude = 0.0, ring_magnitude[kCells] = {};
    for (const auto &f : ref.force) {
      const int c = (f.first - 1) / kBeads;
      for (int k = 0; k < 2; k++) {
        total[k] += f.second[k];
        ring[c][k] += f.second[k];
        magnitude += std::fabs(f.second[k]);
        ring_magnitude[c] += std::fabs(f.second[k]);
      }
    }
    EXPECT_GT(max_abs_force(ref), 1.0) << scene_name(scene) << ": no forces";
    EXPECT_LT(
        measured(scene_name(scene) + "_net_force_rel", std::hypot(total[0], total[1]) / magnitude),
        kRoundoff);
    if (scene == Scene::Fix) {
      double worst = 0.0;
      for (int c = 0; c < kCells; c++)
        worst = std::max(worst, std::hypot(ring[c][0], ring[c][1]) / ring_magnitude[c]);
      EXPECT_LT(measured("fix_net_force_per_ring_rel", worst), kRoundoff);
    }
  }
}

// (5) The fix's reference energy is -sum_c P_c A_c with the shoelace areas of the
// unwrapped rings, and its virial sum_i f_i (x) x_i is P_c A_c on each of xx and yy and
// zero off the diagonal (vxx = P/2 sum x_i (y_{i+1} - y_{i-1}) = P A, vxy telescopes).
TEST_F(Regression, ReferencePressureEnergyIsMinusPAAndItsVirialPAOnTheDiagonal)
{
  LammpsSession s;
  build_scene(s, Scene::Fix, "on");
  auto *atom = s.lmp()->atom;
  double pa = 0.0;
  for (int c = 0; c < kCells; c++) {
    const double p = kCellSpecs[c].type == 2 ? kSoftPressure : 100.0;
    double area = 0.0;
    for (int k = 0; k < kBeads; k++) {
      const int i = s.local(c * kBeads + k + 1), j = s.local(c * kBeads + (k + 1) % kBeads + 1);
      double xi[3], xj[3];
      s.lmp()->domain->unmap(atom->x[i], atom->image[i], xi);
      s.lmp()->domain->unmap(atom->x[j], atom->image[j], xj);
      area += 0.5 * (xi[0] * xj[1] - xj[0] * xi[1]);
    }
    EXPECT_NEAR(area, M_PI * kRadius * kRadius, 3.0) << "cell " << c;
    pa += p * area;
  }
  const auto &ref = reference(Scene::Fix);
  EXPECT_LT(measured("fix_energy_vs_minus_PA", std::fabs(ref.energy + pa) / pa), kRoundoff);
  double off_diagonal = 0.0;
  for (int k : {2, 3, 4, 5}) off_diagonal = std::max(off_diagonal, std::fabs(ref.virial[k]));
  EXPECT_LT(measured("fix_virial_xx_vs_PA", std::fabs(ref.virial[0] - pa) / pa), kRoundoff);
  EXPECT_LT(measured("fix_virial_yy_vs_PA", std::fabs(ref.virial[1] - pa) / pa), kRoundoff);
  EXPECT_LT(measured("fix_virial_off_diagonal_vs_PA", off_diagonal / pa), kRoundoff);
}

// (5) The styles are independent: the full scene's references are the sums of the three
// styles' (and its thermo pe includes the fix energy: fix_modify energy yes by default).
TEST_F(Regression, ReferenceOfTheFullSceneIsTheSumOfTheStyles)
{
  const auto &all = reference(Scene::All);
  StyleValues sum;
  for (Scene scene : {Scene::Bond, Scene::Pair, Scene::Fix}) {
    const auto &ref = reference(scene);
    sum.energy += ref.energy;
    for (int k = 0; k < 6; k++) sum.virial[k] += ref.virial[k];
    for (const auto &f : ref.force)
      for (int k = 0; k < 2; k++) sum.force[f.first][k] += f.second[k];
  }
  const auto d = deviation(sum, all);
  // the styles' energies partly cancel (-P A against the rest): relative to the largest
  const double escale =
      std::max({std::fabs(reference(Scene::Bond).energy), std::fabs(reference(Scene::Pair).energy),
                std::fabs(reference(Scene::Fix).energy)});
  EXPECT_LT(measured("sum_of_styles_energy_rel", std::fabs(sum.energy - all.energy) / escale),
            kRoundoff);
  EXPECT_LT(measured("sum_of_styles_virial_rel", d.virial), kRoundoff);
  EXPECT_LT(measured("sum_of_styles_force_rel", d.force), kRoundoff);
}
