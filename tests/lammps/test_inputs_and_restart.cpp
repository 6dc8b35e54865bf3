/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// Parameter files, templates inserted by create_atoms and fix deposit, restarts, and
// the errors users see for bad input.
#include "cell_scene.h"

#include "compat/epicell_compat.h"

#include "atom.h"
#include "bond.h"
#include "compute.h"
#include "force.h"
#include "modify.h"
#include "pair.h"
#include "update.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <map>

using namespace EpiCell::Test;

namespace {

const std::string params = std::string(EPICELL_POTENTIALS) + "/epicell2d.params";

double extract2(LammpsSession &s, const char *name, int i, int j)
{
  int dim;
  auto **a = static_cast<double **>(s.lmp()->force->pair->extract(name, dim));
  return a[i][j];
}

double extract1(LammpsSession &s, const char *name, int i)
{
  int dim;
  return static_cast<double *>(s.lmp()->force->bond->extract(name, dim))[i];
}

std::map<LAMMPS_NS::tagint, std::array<double, 4>> state_by_tag(LammpsSession &s)
{
  auto *atom = s.lmp()->atom;
  std::map<LAMMPS_NS::tagint, std::array<double, 4>> out;
  for (int i = 0; i < atom->nlocal; i++)
    out[atom->tag[i]] = {atom->x[i][0], atom->x[i][1], atom->v[i][0], atom->v[i][1]};
  return out;
}

const char growth[] = "fix p all epicell/pressure law ramp type 1 0 100 0.5 type 2 0 100 0.5";

// A stiff and a soft cell side by side in a periodic box, membranes from the parameter
// file, contact with friction mu, both growing at 0.5 nN/um/us from 0.
void growing_pair(LammpsSession &s, double mu)
{
  s.cmds(box_commands(30.0, 2, true));
  add_cell(s, 1, -4.3, 0.0);
  add_cell(s, 2, 4.3, 0.0);
  s.cmd("bond_coeff * file " + params + " stiff soft");
  s.cmd("pair_style epicell/contact self yes");
  s.cmd("pair_coeff * * 1e4 0.5 100 0.75 " + std::to_string(mu));
  s.cmd(growth);
}

}    // namespace

TEST(Inputs, ParameterFileSetsBondPairAndPressureCoefficients)
{
  LammpsSession s;
  s.cmds(box_commands(30.0, 2, false));
  add_cell(s, 1, -5.0, 0.0);
  add_cell(s, 2, 5.0, 0.0);
  s.cmd("bond_coeff * file " + params + " stiff soft");
  s.cmd("pair_style epicell/contact");
  s.cmd("pair_coeff * * file " + params + " stiff soft");
  s.cmd("fix p all epicell/pressure law ramp file " + params + " stiff soft");
  s.cmd("run 0 post no");
  const double l0 = 2 * 4.0 * std::sin(M_PI / 76);
  EXPECT_DOUBLE_EQ(extract1(s, "l0", 1), l0);
  EXPECT_DOUBLE_EQ(extract1(s, "k", 1), 4000.0);
  EXPECT_DOUBLE_EQ(extract1(s, "k", 2), 1000.0);
  EXPECT_DOUBLE_EQ(extract2(s, "kR", 1, 2), 1.0e4);
  EXPECT_DOUBLE_EQ(extract2(s, "rA", 2, 1), 0.75);
  EXPECT_DOUBLE_EQ(extract2(s, "kA", 2, 2), 100.0);
  // P0 = 0 and rate 0.025 nN/um/us: after 200 steps of 0.005 us, P = 0.025
  s.cmd("run 200 post no");
  EXPECT_NEAR(s.fix_value("p", 2), 0.025, 1e-12);
  EXPECT_DOUBLE_EQ(s.fix_value("p", 1), 2.0);
}

// The parameter file is the one source of the model's values: each value changed in a copy
// of the file reaches the run through the file forms (no number of the model in the input).
TEST(Inputs, AValueChangedInACopyOfTheParameterFileReachesTheRun)
{
  std::ifstream in(params);
  std::stringstream text;
  text << in.rdbuf();
  std::string changed = text.str();
  const auto replace = [&](const std::string &from, const std::string &to) {
    const auto at = changed.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    changed.replace(at, from.size(), to);
  };
  replace("cell stiff K       4000.0", "cell stiff K       3000.0");
  replace("cell stiff mass    1000.0", "cell stiff mass    2000.0");
  replace("cell soft  P       100.0", "cell soft  P       80.0");
  replace("pair stiff soft  mu  0.0", "pair stiff soft  mu  50.0");
  const std::string copy = ::testing::TempDir() + "epicell2d-changed.params";
  std::ofstream(copy) << changed;

  for (const auto &file : {params, copy}) {
    const bool edited = file == copy;
    LammpsSession s;
    s.cmds(box_commands(30.0, 2, false));
    add_cell(s, 1, -5.0, 0.0);
    add_cell(s, 2, 5.0, 0.0);
    s.cmd("comm_modify vel yes");
    s.cmd("mass * 1.0");    // overwritten by the file form, as pair_style eam does
    s.cmd("bond_coeff * file " + file + " stiff soft");
    s.cmd("pair_style epicell/contact");
    s.cmd("pair_coeff * * file " + file + " stiff soft");
    s.cmd("fix p all epicell/pressure file " + file + " stiff soft");
    s.cmd("run 0 post no");
    auto *atom = s.lmp()->atom;
    EXPECT_DOUBLE_EQ(atom->mass[1], (edited ? 2000.0 : 1000.0) / 76);
    EXPECT_DOUBLE_EQ(atom->mass[2], 1000.0 / 76);
    EXPECT_DOUBLE_EQ(extract1(s, "k", 1), edited ? 3000.0 : 4000.0);
    EXPECT_DOUBLE_EQ(extract1(s, "k", 2), 1000.0);
    EXPECT_DOUBLE_EQ(extract2(s, "mu", 1, 2), edited ? 50.0 : 0.0);
    EXPECT_DOUBLE_EQ(extract2(s, "mu", 1, 1), 0.0);
    // law constant: the mean over the two cells of 100 (stiff) and 100 or 80 (soft)
    EXPECT_DOUBLE_EQ(s.fix_value("p", 2), edited ? 90.0 : 100.0);
    // and the run feels it: one step from rest, a bead's velocity is F dt / m
    s.cmd("fix nve all nve");
    s.cmd("run 1 post no");
    double f_over_v = 0.0;
    for (int i = 0; i < atom->nlocal; i++)
      if (atom->type[i] == 1 && std::hypot(atom->v[i][0], atom->v[i][1]) > 0.0) {
        f_over_v = std::hypot(atom->f[i][0], atom->f[i][1]) /
                   std::hypot(atom->v[i][0], atom->v[i][1]);
        break;
      }
    // velocity Verlet from rest: v = (f0 + f1) dt / 2m, f1 ~ f0: m ~ |f| dt / |v|
    EXPECT_NEAR(f_over_v * 0.005, atom->mass[1], 0.02 * atom->mass[1]);
  }
}

// Layered parameter files: a scene's own file after the model's sets only the keys it has
// (here the soft cell's Pmax); the ramp stops there, and f_p[5] counts the cells at their
// Pmax. A file lacking a key no earlier keyword gave is an error that names the key.
TEST(Inputs, ALaterFileWithoutAKeyKeepsTheEarlierValue)
{
  const std::string scene = ::testing::TempDir() + "scene.params";
  {
    std::ofstream f(scene);
    f << "# DATE: 2026-12-15 UNITS: micro\ncell soft Pmax 30.0\n";
  }
  LammpsSession s;
  s.cmds(box_commands(40.0, 2, false));
  add_cell(s, 1, -12.0, 0.0);
  add_cell(s, 2, 12.0, 0.0);
  s.cmd("bond_coeff * file " + params + " stiff soft");
  s.cmd("pair_style epicell/contact");
  s.cmd("pair_coeff * * file " + params + " stiff soft");
  expect_error(s, "fix p all epicell/pressure law ramp file " + scene + " NULL soft",
               {"cell type 'soft' has no", "value"});
  // the model's rate is 0.025 nN/um/us: the stiff cell reaches Pmax 100 at 4000 us, the
  // soft one its Pmax 30 at 1200 us
  s.cmd("fix p all epicell/pressure law ramp file " + params + " stiff soft file " + scene +
        " NULL soft");
  s.cmds({"fix nve all nve", "fix medium all epicell/medium file " + params + " stiff soft",
          "fix 2d all enforce2d", "timestep 0.01"});
  s.cmd("run 130000 post no");    // 1300 us
  EXPECT_NEAR(s.fix_value("p", 3), 1300 * 0.025, 1e-9) << "the stiff cell ramps on";
  EXPECT_DOUBLE_EQ(s.fix_value("p", 5), 1.0) << "the soft cell at its Pmax, the stiff not";
}

TEST(Inputs, MembraneModulusIsKTimesRestLength)
{
  LammpsSession s;
  s.cmds(box_commands(30.0, 1, false));
  add_cell(s, 1, 0.0, 0.0);
  s.cmd("bond_coeff 1 modulus 330.6 0.3306");
  s.cmd("run 0 post no");
  EXPECT_NEAR(extract1(s, "k", 1), 1000.0, 1e-9);
}

TEST(Inputs, BadInputGivesErrorsThatNameCommandArgumentAndRemedy)
{
  LammpsSession s;
  s.cmds(box_commands(30.0, 2, false));
  add_cell(s, 1, 0.0, 0.0);
  expect_error(s, "bond_coeff 1 -5 0.33", "K must be >= 0");
  expect_number_refused(s, "bond_coeff 1 1e400 0.33", "K must be >= 0 and finite");
  expect_error(s, "bond_coeff 1 1000 0", "l0 must be > 0");
  expect_error(s, "bond_coeff * file " + params + " stiff", "one cell-type name per bond type");
  expect_error(s, "bond_coeff * file " + params + " stiff squishy", "'squishy'");
  expect_error(s, "bond_coeff * file /nonexistent/x.params stiff soft", "cannot open");
  expect_error(s, "fix p all epicell/pressure law ramp type 1 0 100 -1", "rate must be >= 0");
  expect_error(s, "fix p all epicell/pressure law ramp type 1 50 10 0", "Pmax");
  expect_error(s, "fix p all epicell/pressure law ramp", "type T P0 Pmax rate");
  expect_error(s, "fix p all epicell/pressure", "type T P");
  expect_error(s, "fix p all epicell/pressure type 1 0 100 0.5", "law ramp type T P0 Pmax rate");
  expect_error(s, "fix p all epicell/pressure type 1 -5", "pressure must be >= 0");
  expect_number_refused(s, "fix p all epicell/pressure type 1 1e400", "finite");
  expect_error(s, "fix p all epicell/pressure law sometimes type 1 5", "unknown growth law");
  // two laws: one error that names both (before, one form said "Expected floating point
  // parameter instead of 'law'" and another offered as remedy the text already written)
  expect_error(s, "fix p all epicell/pressure law ramp type 1 0 100 0.5 law constant",
               {"'law' is given twice", "'law ramp' and 'law constant'"});
  expect_error(s, "fix p all epicell/pressure law constant type 1 100 law ramp",
               {"'law' is given twice"});
  expect_error(s, "fix d all epicell/divide 100 pressure p type * 100 0 0 0 aspect * 0.5",
               "aspect ratio must be > 1");
  expect_error(s, "fix d all epicell/divide 100 pressure p aspect 1", "'aspect T X'");
  s.cmd("pair_style epicell/contact");
  expect_error(s, "pair_coeff 1 1 1e4 0.5 100 0.4 0", "rA > rR");
  expect_error(s, "pair_coeff 1 1 1e4 0.5 100 0.75 -3", "mu must be >= 0");
  expect_error(s, "pair_style epicell/contact self maybe", "yes or no");
  // a type in the group without a growth law is caught at run time
  s.cmd("bond_coeff * 1000 0.33");
  s.cmd("pair_coeff * * 1e4 0.5 0 0.75 0");
  s.cmd("fix p all epicell/pressure type 2 10");
  expect_error(s, "run 0", "atom type 1");
}

TEST(Inputs, ParameterFileWithWrongUnitsIsRejected)
{
  LammpsSession s;
  auto box = box_commands(30.0, 2, false);
  box[0] = "units lj";
  s.cmds(box);
  expect_error(s, "bond_coeff * file " + params + " stiff soft", "micro");
}

TEST(Inputs, TemplateWorksWithFixDepositAndThePressureFixAdoptsNewCells)
{
  LammpsSession s;
  s.cmds(box_commands(40.0, 1, false));
  s.cmd("molecule cell " + write_ring_molecule("deposit", kBeads, kRadius, 1, kCellMass));
  s.cmd("bond_coeff 1 4000 " + std::to_string(rest_length()));
  s.cmd("pair_style epicell/contact");
  s.cmd("pair_coeff * * 1e4 0.5 100 0.75 0");
  s.cmd("region slot block -30 30 -30 30 -0.1 0.1");
  s.cmd("fix p all epicell/pressure type 1 20");
  s.cmd("fix nve all nve");
  s.cmd("fix 2d all enforce2d");
  s.cmd("fix add all deposit 3 0 100 7431 region slot near 10.0 mol cell");
  s.cmd("run 301 post no");
  EXPECT_EQ(s.lmp()->atom->natoms, 3 * kBeads);
  EXPECT_EQ(s.lmp()->atom->nbonds, 3 * kBeads);
  EXPECT_DOUBLE_EQ(s.fix_value("p", 1), 3.0);
  EXPECT_DOUBLE_EQ(s.fix_value("p", 2), 20.0);
  // undisturbed rings at P = 20 stay close to their rest area (tags are CCW: area > 0)
  EXPECT_NEAR(s.fix_value("p", 4), 3 * 50.2, 3 * 6.0);
}

TEST(Restart, RunRestartRunEqualsOneLongRun)
{
  const std::string file = scratch_path("restart.bin");
  const std::vector<std::string> dynamics = {
      "comm_modify vel yes cutoff 2.0", "fix nve all nve", "fix medium all viscous 100.0",
      "fix 2d all enforce2d"};
  std::map<LAMMPS_NS::tagint, std::array<double, 4>> straight;
  double pressure_straight;
  {
    LammpsSession s;
    growing_pair(s, 200.0);
    s.cmds(dynamics);
    s.cmd("velocity all create 1e-3 77 loop geom");
    s.cmd("run 1000 post no");
    s.cmd("write_restart " + file);
    s.cmd("run 1000 post no");
    straight = state_by_tag(s);
    pressure_straight = s.fix_value("p", 2);
  }
  LammpsSession s;
  s.cmd("read_restart " + file);
  s.cmd(growth);
  s.cmds(dynamics);
  s.cmd("run 1000 post no");
  EXPECT_NEAR(s.fix_value("p", 2), pressure_straight, 1e-12) << "pressure state restored";
  EXPECT_NEAR(pressure_straight, 0.5 * 2000 * 0.005, 1e-9);
  int dyn;
  EXPECT_DOUBLE_EQ(static_cast<double **>(s.lmp()->force->pair->extract("mu", dyn))[1][2], 200.0);
  const auto restarted = state_by_tag(s);
  ASSERT_EQ(restarted.size(), straight.size());
  double worst = 0.0;
  for (const auto &kv : straight)
    for (int k = 0; k < 2; k++)
      worst = std::max(worst, std::fabs(kv.second[k] - restarted.at(kv.first)[k]));
  EXPECT_LT(worst, 1e-10);
}

// The growth pressure ramps at the start of each step, so a run split in two is the one
// long run: the second run's setup evaluates the forces with the pressures the long run
// used at that step (ramping at the end of the step instead fed the second run's first
// half-kick a pressure one step ahead). The energy reported with the positions is that
// of the same pressures: -sum_c P_c A_c from compute epicell/cell.
TEST(Restart, RunSplitInTwoEqualsOneRunWhileThePressureRamps)
{
  std::map<LAMMPS_NS::tagint, std::array<double, 4>> result[2];
  for (int split = 0; split < 2; split++) {
    LammpsSession s;
    growing_pair(s, 0.0);
    // no velocity-dependent force (fix viscous, friction): those are re-evaluated at a
    // run's setup with the full-step velocities and would part the two runs by themselves
    s.cmds({"fix nve all nve", "fix 2d all enforce2d"});
    s.cmd("compute cell all epicell/cell pressure p");
    s.cmd("thermo_style custom step pe f_p");
    s.cmd("dump d all local 1000 " + scratch_path("cells.dump") + " c_cell[4] c_cell[6]");
    if (split) {
      s.cmd("run 1000 post no");
      s.cmd("run 1000 post no");
    } else {
      s.cmd("run 2000 post no");
    }
    result[split] = state_by_tag(s);
    EXPECT_NEAR(s.fix_value("p", 2), 0.5 * 2000 * 0.005, 1e-9) << "split " << split;

    // -sum_c P_c A_c over the compute's per-cell rows (the dump made them current)
    auto *c = EpiCell::find_compute(s.lmp()->modify, "cell");
    ASSERT_EQ(c->invoked_local, s.lmp()->update->ntimestep);
    double expected = 0.0;
    for (int r = 0; r < c->size_local_rows; r++)
      expected -= c->array_local[r][5] * c->array_local[r][3];    // pressure x area
    ASSERT_EQ(c->size_local_rows, 2);
    EXPECT_NEAR(s.fix_value("p", 0), expected, 1e-9 * std::fabs(expected));
    s.cmd("undump d");
  }
  double worst = 0.0;
  for (const auto &kv : result[0])
    for (int k = 0; k < 2; k++)
      worst = std::max(worst, std::fabs(kv.second[k] - result[1].at(kv.first)[k]));
  EXPECT_LT(worst, 1e-12) << "the split run left the long run's trajectory";
}

// Law area sets each cell's pressure from its area at every force evaluation, so nothing
// carries over between runs but the positions: a run split in two at a step that is neither
// a sort nor a multiple of it, with every bead moved by one box period (displace_atoms) and
// atom sorting on in between, follows the one long run.
TEST(Restart, LawAreaRunSplitMovedAndSortedEqualsOneRun)
{
  std::map<LAMMPS_NS::tagint, std::array<double, 4>> result[2];
  for (int split = 0; split < 2; split++) {
    LammpsSession s;
    growing_pair(s, 0.0);
    s.cmd("unfix p");
    // no medium, so the rings swing about their equilibria: P low enough to stay bounded
    s.cmd("fix p all epicell/pressure law area type 1 40.0 50.21 0.5 type 2 40.0 50.21 0.5");
    s.cmds({"fix nve all nve", "fix 2d all enforce2d"});
    if (split) {
      s.cmd("atom_modify sort 100 2.0");
      s.cmd("run 1037 post no");
      s.cmd("displace_atoms all move 60.0 0.0 0.0 units box");
      s.cmd("run 963 post no");
    } else {
      s.cmd("atom_modify sort 0 0.0");
      s.cmd("run 2000 post no");
    }
    // the pressures follow the areas: the cells have grown past their reference area
    EXPECT_LT(s.fix_value("p", 2), 40.0) << "split " << split;
    result[split] = state_by_tag(s);
  }
  // positions (x, y) against the box's 30 um, velocities (vx, vy) against the largest
  double worst_x = 0.0, worst_v = 0.0, vscale = 0.0;
  for (const auto &kv : result[0])
    for (int k = 0; k < 4; k++) {
      const double d = std::fabs(kv.second[k] - result[1].at(kv.first)[k]);
      (k < 2 ? worst_x : worst_v) = std::max(k < 2 ? worst_x : worst_v, d);
      if (k >= 2) vscale = std::max(vscale, std::fabs(kv.second[k]));
    }
  EXPECT_GT(vscale, 1e-3) << "the rings should move";
  EXPECT_LT(worst_x, 1e-9 * 30.0) << "the split, moved and sorted run left the long run";
  EXPECT_LT(worst_v, 1e-9 * vscale);
}
