/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// fix epicell/medium: the medium drag -gamma_m v with gamma_m from the parameter file.
// Against fix viscous (the same trajectory bit for bit), against the analytic terminal
// velocity F / gamma of a cell pulled at constant force (per type), and its input errors.
#include "cell_scene.h"

#include "atom.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

using namespace EpiCell::Test;

namespace {

const std::string params = std::string(EPICELL_POTENTIALS) + "/epicell2d.params";

// Three cells pressed together and growing (pressure, contacts with friction), moving.
void pressed_cells(LammpsSession &s)
{
  s.cmds(box_commands(30.0, 2, true));
  s.cmd("special_bonds lj 0.0 0.0 0.0");
  add_cell(s, 2, 0.0, 0.0);
  add_cell(s, 1, 8.2, 0.0);
  add_cell(s, 2, 4.1, 7.1);
  s.cmd("bond_coeff * file " + params + " stiff soft");
  s.cmd("pair_style epicell/contact self yes");
  s.cmd("pair_coeff * * file " + params + " stiff soft mu 200.0");
  s.cmd("comm_modify vel yes cutoff 2.0");
  s.cmd("fix p all epicell/pressure file " + params + " stiff soft");
  stir(s);
}

std::map<LAMMPS_NS::tagint, std::array<double, 2>> positions(LammpsSession &s)
{
  auto *atom = s.lmp()->atom;
  std::map<LAMMPS_NS::tagint, std::array<double, 2>> out;
  for (int i = 0; i < atom->nlocal; i++) out[atom->tag[i]] = {atom->x[i][0], atom->x[i][1]};
  return out;
}

}    // namespace

TEST(Medium, TheSameTrajectoryAsFixViscousBitForBit)
{
  std::map<std::string, std::map<LAMMPS_NS::tagint, std::array<double, 2>>> end;
  for (const std::string medium :
       {std::string("viscous 100.0"), "epicell/medium file " + params + " stiff soft"}) {
    LammpsSession s;
    pressed_cells(s);
    s.cmds({"fix nve all nve", "fix medium all " + medium, "fix 2d all enforce2d"});
    s.cmd("run 2000 post no");
    end[medium] = positions(s);
  }
  const auto &a = end.begin()->second, &b = end.rbegin()->second;
  ASSERT_EQ(a.size(), 3u * kBeads);
  double moved = 0.0;
  for (const auto &kv : a) {
    EXPECT_EQ(kv.second[0], b.at(kv.first)[0]) << kv.first;
    EXPECT_EQ(kv.second[1], b.at(kv.first)[1]) << kv.first;
    moved = std::max(moved, std::fabs(kv.second[0]));
  }
  EXPECT_GT(moved, 1.0);
}

// A cell pulled by F per bead through the medium reaches v = F / gamma after a few
// m / gamma (0.26 us at gamma 50): types 1 and 2 at their own gamma.
TEST(Medium, ACellPulledAtConstantForceReachesTheVelocityFOverGamma)
{
  LammpsSession s;
  s.cmds(box_commands(60.0, 2, true));
  s.cmd("special_bonds lj 0.0 0.0 0.0");
  add_cell(s, 1, -20.0, 0.0);
  add_cell(s, 2, 20.0, 0.0);
  s.cmd("bond_coeff * file " + params + " stiff soft");
  s.cmd("pair_style epicell/contact");
  s.cmd("pair_coeff * * file " + params + " stiff soft");
  s.cmd("fix pull all addforce 2.0 -1.0 0.0");
  s.cmds({"fix nve all nve", "fix medium all epicell/medium type 1 50.0 type 2 200.0",
          "fix 2d all enforce2d"});
  s.cmd("run 2000 post no");    // 10 us: 38 relaxation times of the slower type
  auto *atom = s.lmp()->atom;
  std::map<int, std::array<double, 3>> sum;    // type -> vx, vy, count
  for (int i = 0; i < atom->nlocal; i++) {
    auto &v = sum[atom->type[i]];
    v[0] += atom->v[i][0];
    v[1] += atom->v[i][1];
    v[2] += 1.0;
  }
  for (const auto &kv : sum) {
    const double gamma = kv.first == 1 ? 50.0 : 200.0;
    const double vx = kv.second[0] / kv.second[2], vy = kv.second[1] / kv.second[2];
    EXPECT_NEAR(vx, 2.0 / gamma, 1e-9) << "type " << kv.first;
    EXPECT_NEAR(vy, -1.0 / gamma, 1e-9) << "type " << kv.first;
  }
}

TEST(Medium, BadInputNamesTheCommandTheArgumentAndTheRemedy)
{
  LammpsSession s;
  s.cmds(box_commands(30.0, 2, true));
  add_cell(s, 1, 0.0, 0.0);
  add_cell(s, 2, 10.0, 0.0);
  s.cmd("bond_coeff * file " + params + " stiff soft");
  s.cmd("pair_style epicell/contact");
  s.cmd("pair_coeff * * file " + params + " stiff soft");
  s.cmd("fix nve all nve");
  expect_error(s, "fix m all epicell/medium", {"fix epicell/medium", "type T gamma"});
  expect_error(s, "fix m all epicell/medium type 1 -5.0", {"fix epicell/medium", ">= 0"});
  expect_error(s, "fix m all epicell/medium gamma 5.0", {"fix epicell/medium", "unknown keyword 'gamma'"});
  s.cmd("fix m all epicell/medium type 1 50.0");
  expect_error(s, "run 0", {"fix epicell/medium", "atom type 2", "type 2 gamma"});
  s.cmd("unfix m");
  // a parameter file without the key
  const std::string no_gamma = ::testing::TempDir() + "no_gamma.params";
  {
    std::ofstream f(no_gamma);
    f << "# DATE: 2026-12-15 UNITS: micro\ncell stiff Adiv 100.0\ncell soft Adiv 100.0\n";
  }
  expect_error(s, "fix m all epicell/medium file " + no_gamma + " stiff soft", "gamma_m");
}

// Two epicell/medium fixes on one bead would add their drag, with compute and parameter
// file saying gamma_m: refused, naming both fixes; on disjoint groups they work, each bead
// with its one drag (a bead moving at v feels -gamma_m v from its type's fix only).
TEST(Medium, TwoMediaOnOneBeadAreRefused)
{
  LammpsSession s;
  s.cmds(box_commands(30.0, 2, true));
  add_cell(s, 1, 0.0, 0.0);
  add_cell(s, 2, 10.0, 0.0);
  s.cmd("bond_coeff * 0.0 " + std::to_string(rest_length()));
  s.cmd("pair_style epicell/contact");
  s.cmd("pair_coeff * * 1e4 0.5 100 0.75 0");
  s.cmds({"group stiff type 1", "group soft type 2"});
  s.cmd("fix m all epicell/medium type * 100.0");
  s.cmd("fix m2 soft epicell/medium type * 50.0");
  expect_error(s, "run 0 post no",
               {"fix m epicell/medium", "fix m2 epicell/medium", "76 beads", "gamma_m twice"});
  s.cmds({"unfix m", "fix m stiff epicell/medium type * 100.0"});
  auto *atom = s.lmp()->atom;
  for (int i = 0; i < atom->nlocal; i++) {
    atom->v[i][0] = 0.2;
    atom->v[i][1] = -0.1;
  }
  s.cmd("run 0 post no");
  double worst = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    const double gamma = atom->type[i] == 1 ? 100.0 : 50.0;
    worst = std::max({worst, std::fabs(atom->f[i][0] + gamma * 0.2),
                      std::fabs(atom->f[i][1] - gamma * 0.1)});
  }
  EXPECT_LT(measured("largest drag deviation (nN)", worst), 1e-12);
}
