/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// fix epicell/divide: every division leaves two valid rings of N beads and N bonds,
// Hertwig's rule cuts across the long axis, restarts continue exactly, dead cells lose
// their pressure, collapse, and can be removed.
#include "cell_scene.h"

#include "atom.h"
#include "domain.h"
#include "fix.h"
#include "force.h"
#include "geometry/ring_geometry.h"
#include "modify.h"
#include "update.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <array>
#include <map>
#include <set>

using namespace EpiCell::Test;
using EpiCell::Ring::Vec2;

namespace {

const std::string params = std::string(EPICELL_POTENTIALS) + "/epicell2d.params";

void tissue_box(LammpsSession &s, double half = 40.0, bool periodic = true, bool angles = false)
{
  s.cmds(box_commands(half, 2, periodic, 1000.0 / 76, angles));
  s.cmd("special_bonds lj 0.0 0.0 0.0");
  s.cmd("bond_coeff * file " + params + " stiff soft");
  s.cmd("pair_style epicell/contact self yes");
  s.cmd("pair_coeff * * file " + params + " stiff soft");
  s.cmd("comm_modify vel yes cutoff 2.0");
}

void dynamics(LammpsSession &s)
{
  s.cmds({"fix nve all nve", "fix medium all viscous 100.0", "fix 2d all enforce2d"});
}

// Rings by molecule ID, each in tag order, unwrapped.
std::map<LAMMPS_NS::tagint, std::vector<Vec2>> rings(LammpsSession &s)
{
  auto *atom = s.lmp()->atom;
  std::map<LAMMPS_NS::tagint, std::map<LAMMPS_NS::tagint, Vec2>> beads;
  for (int i = 0; i < atom->nlocal; i++) {
    double xu[3];
    s.lmp()->domain->unmap(atom->x[i], atom->image[i], xu);
    beads[atom->molecule[i]][atom->tag[i]] = {xu[0], xu[1]};
  }
  std::map<LAMMPS_NS::tagint, std::vector<Vec2>> out;
  for (auto &c : beads)
    for (auto &b : c.second) out[c.first].push_back(b.second);
  return out;
}

// Every cell: N beads with consecutive tags, one bond from each bead to the next one
// counter-clockwise, a simple polygon of positive area.
void expect_valid_rings(LammpsSession &s)
{
  auto *atom = s.lmp()->atom;
  std::map<LAMMPS_NS::tagint, std::vector<LAMMPS_NS::tagint>> tags;
  for (int i = 0; i < atom->nlocal; i++) tags[atom->molecule[i]].push_back(atom->tag[i]);
  for (auto &c : tags) {
    auto &t = c.second;
    std::sort(t.begin(), t.end());
    ASSERT_EQ(static_cast<int>(t.size()), kBeads) << "cell " << c.first;
    EXPECT_EQ(t.back() - t.front(), kBeads - 1) << "tags of cell " << c.first << " not consecutive";
  }
  for (int i = 0; i < atom->nlocal; i++) {
    const auto t = atom->tag[i];
    const auto first = tags[atom->molecule[i]].front();
    const auto next = first + (t - first + 1) % kBeads;
    // newton_bond off: each bead also lists the bond from its predecessor
    ASSERT_EQ(atom->num_bond[i], s.lmp()->force->newton_bond ? 1 : 2) << "atom " << t;
    const auto *bonds = atom->bond_atom[i];
    EXPECT_NE(std::find(bonds, bonds + atom->num_bond[i], next), bonds + atom->num_bond[i])
        << "atom " << t << " not bonded to its ring successor";
    EXPECT_EQ(atom->nspecial[i][0], 2);
  }
  for (auto &r : rings(s)) {
    EXPECT_GT(EpiCell::Ring::signed_area(r.second), 0.0) << "cell " << r.first << " not CCW";
    EXPECT_TRUE(EpiCell::Ring::is_simple(r.second)) << "cell " << r.first << " self-intersects";
  }
}

double lineage(LammpsSession &s, int i, int column)
{
  auto *fix = s.lmp()->modify->fix[s.lmp()->modify->find_fix("div")];
  return fix->array_atom[i][column];
}

// One soft cell at constant P = 30, grown for 30,000 steps to about 130 um^2 (> A_div):
// ready to divide once a divide fix is defined.
void grown_soft_cell(LammpsSession &s)
{
  tissue_box(s);
  add_cell(s, 2, 0.0, 0.0);
  s.cmd("fix p all epicell/pressure type * 30");
  dynamics(s);
  s.cmd("run 30000 post no");
}

}    // namespace

TEST(Divide, ADivisionLeavesTwoValidRingsThatShareTheMothersArea)
{
  LammpsSession s;
  // a soft cell at constant P = 30 settles near 130 um^2 (> A_div), then divides once
  grown_soft_cell(s);
  const double mother_area = s.fix_value("p", 4);
  ASSERT_GT(mother_area, 100.0);
  s.cmd("fix div all epicell/divide 10 pressure p type * 100 0 0 0 seed 3 gap 0.5");
  s.cmd("run 10 post no");
  EXPECT_EQ(s.lmp()->atom->natoms, 2 * kBeads);
  EXPECT_EQ(s.lmp()->atom->nbonds, 2 * kBeads);
  EXPECT_DOUBLE_EQ(s.fix_value("div", 3), 1.0);
  expect_valid_rings(s);
  const auto daughters = rings(s);
  ASSERT_EQ(daughters.size(), 2u);
  EXPECT_EQ(daughters.begin()->first, 1) << "daughter A keeps the mother's ID";
  EXPECT_EQ(daughters.rbegin()->first, 2) << "daughter B gets the next free ID";
  double sum = 0.0;
  for (auto &d : daughters) sum += EpiCell::Ring::signed_area(d.second);
  // the strip between the two new membranes is ~ gap x chord, the chord ~ the diameter
  const double strip = 0.5 * 2.0 * std::sqrt(mother_area / M_PI);
  EXPECT_NEAR(sum, mother_area - strip, 0.03 * mother_area);
  // no bead of one daughter inside the other
  const auto &a = daughters.begin()->second, &b = daughters.rbegin()->second;
  for (const auto &p : a) EXPECT_FALSE(EpiCell::Ring::point_in_polygon(p, b));
  // daughters restart at P0 = 30 of their type (rate 0: constant), lineage recorded
  EXPECT_DOUBLE_EQ(s.fix_value("p", 2), 30.0);
  for (int i = 0; i < s.lmp()->atom->nlocal; i++) {
    EXPECT_DOUBLE_EQ(lineage(s, i, 0), 1.0) << "mother ID";
    EXPECT_DOUBLE_EQ(lineage(s, i, 1), 1.0) << "generation";
  }
}

TEST(Divide, HertwigRuleCutsAcrossTheLongAxis)
{
  for (double tilt : {0.3, 1.2, -0.7}) {
    LammpsSession s;
    tissue_box(s);
    add_cell(s, 1, 0.0, 0.0);
    // stretch the ring into an ellipse of aspect 2 along direction `tilt`
    auto *atom = s.lmp()->atom;
    for (int i = 0; i < atom->nlocal; i++) {
      const double x = atom->x[i][0], y = atom->x[i][1];
      const double u = (x * cos(tilt) + y * sin(tilt)) * 1.9, v = (-x * sin(tilt) + y * cos(tilt));
      atom->x[i][0] = u * cos(tilt) - v * sin(tilt);
      atom->x[i][1] = u * sin(tilt) + v * cos(tilt);
    }
    s.cmd("fix p all epicell/pressure type * 0");
    s.cmd("fix div all epicell/divide 1 pressure p type * 50 0 0 0 plane long");
    s.cmd("run 1 post no");
    const auto d = rings(s);
    ASSERT_EQ(d.size(), 2u) << "tilt " << tilt;
    const Vec2 ca = EpiCell::Ring::area_centroid(d.begin()->second);
    const Vec2 cb = EpiCell::Ring::area_centroid(d.rbegin()->second);
    double angle = std::atan2(cb.y - ca.y, cb.x - ca.x) - tilt;
    angle = std::remainder(angle, M_PI);
    EXPECT_LT(std::fabs(angle), 5.0 * M_PI / 180.0) << "tilt " << tilt;
  }
}

TEST(Divide, RestartContinuesThroughDivisionsExactly)
{
  const std::string file = scratch_path("divide_restart.bin");
  const std::string fixes = "fix p all epicell/pressure law ramp type * 0 100 0.5";
  const std::string divide = "fix div all epicell/divide 50 pressure p type * 100 0 0 0 seed 9";
  std::map<LAMMPS_NS::tagint, std::array<double, 3>> straight;
  double straight_divisions;
  {
    LammpsSession s;
    tissue_box(s);
    add_cell(s, 2, 0.0, 0.0);
    s.cmd(fixes);
    s.cmd(divide);
    dynamics(s);
    s.cmd("run 14000 post no");
    ASSERT_GE(s.fix_value("div", 3), 1.0) << "a division before the restart";
    s.cmd("write_restart " + file);
    s.cmd("run 20000 post no");
    straight_divisions = s.fix_value("div", 3);
    auto *atom = s.lmp()->atom;
    for (int i = 0; i < atom->nlocal; i++)
      straight[atom->tag[i]] = {atom->x[i][0], atom->x[i][1], double(atom->molecule[i])};
  }
  ASSERT_GT(straight_divisions, 1.0) << "divisions after the restart too";
  LammpsSession s;
  s.cmd("read_restart " + file);
  s.cmd("comm_modify vel yes cutoff 2.0");
  s.cmd(fixes);
  s.cmd(divide);
  dynamics(s);
  s.cmd("run 20000 post no");
  EXPECT_DOUBLE_EQ(s.fix_value("div", 3), straight_divisions);
  auto *atom = s.lmp()->atom;
  ASSERT_EQ(static_cast<size_t>(atom->natoms), straight.size());
  double worst = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    const auto &ref = straight.at(atom->tag[i]);
    EXPECT_EQ(double(atom->molecule[i]), ref[2]);
    worst = std::max({worst, std::fabs(atom->x[i][0] - ref[0]), std::fabs(atom->x[i][1] - ref[1])});
  }
  EXPECT_LT(worst, 1e-10);
}

// A soft cell between two walls that close in: below A_death it dies, loses its pressure
// and collapses; with `remove yes` its beads and bonds are gone.
TEST(Divide, ASqueezedCellDiesLosesItsPressureAndCollapses)
{
  for (bool remove : {false, true}) {
    LammpsSession s;
    tissue_box(s, 30.0, false);
    add_cell(s, 2, 0.0, 0.0);
    add_cell(s, 1, 0.0, 15.0);    // a bystander that must survive
    s.cmd("fix p all epicell/pressure type 1 20 type 2 20");
    s.cmd(std::string("fix div all epicell/divide 100 pressure p type * 100 35 0 0") +
          (remove ? " remove yes" : ""));
    s.cmd("variable wall equal 6.0-4.5*ramp(0,1)");
    s.cmd("region lower block -8 8 -8 8 -0.5 0.5");
    s.cmd("group squeezed molecule 1");
    s.cmd("fix walls squeezed wall/harmonic xlo v_wall_lo 1.0e4 0.0 3.0 xhi v_wall 1.0e4 0.0 3.0 units box");
    s.cmd("variable wall_lo equal -v_wall");
    dynamics(s);
    s.cmd("run 40000 post no");
    if (!remove) {
      EXPECT_DOUBLE_EQ(s.fix_value("div", 2), 1.0) << "one dead cell";
      EXPECT_DOUBLE_EQ(s.fix_value("div", 1), 1.0) << "the bystander lives";
      auto *atom = s.lmp()->atom;
      for (int i = 0; i < atom->nlocal; i++)
        if (atom->molecule[i] == 1) {
          EXPECT_DOUBLE_EQ(lineage(s, i, 4), 0.0);
        }
      const auto r = rings(s);
      EXPECT_LT(EpiCell::Ring::signed_area(r.at(1)), 35.0) << "collapsed below A_death";
    } else {
      EXPECT_EQ(s.lmp()->atom->natoms, kBeads);
      EXPECT_EQ(s.lmp()->atom->nbonds, kBeads);
      EXPECT_DOUBLE_EQ(s.fix_value("div", 4), 1.0) << "one death counted";
      expect_valid_rings(s);
    }
  }
}

// A check that removes dead cells and divides another on the same step: the removal
// deletes atoms before the division looks its cells up (by the cells' slots, rebuilt for
// the atoms that remain, and with the new IDs after the largest remaining), and the
// division still cuts the right cell into valid rings that go on as cells.
TEST(Divide, ARemovalAndADivisionOnOneCheckLeaveValidRings)
{
  std::map<bool, std::array<double, 2>> daughters;
  for (bool remove : {false, true}) {
    LammpsSession s;
    tissue_box(s, 30.0, false);
    // stiff, about 101 um^2 and held there by P = 100 (a free ring settles at 103.1):
    // above its Adiv of 100
    add_cell(s, 1, -8.0, 0.0, 5.7);
    add_cell(s, 2, 8.0, 0.0);     // soft, about 50 um^2: below its Adeath of 55, dies
    add_cell(s, 2, 0.0, 14.0);    // and another one
    s.cmd("fix p all epicell/pressure type 1 100 type 2 20");
    s.cmd(std::string("fix div all epicell/divide 100 pressure p type 1 100 0 0 0 type 2 1000 55 "
                      "0 0") +
          (remove ? " remove yes" : ""));
    dynamics(s);
    s.cmd("run 100 post no");    // one check, at step 100
    EXPECT_DOUBLE_EQ(s.fix_value("div", 3), 1.0) << "one division";
    EXPECT_DOUBLE_EQ(s.fix_value("div", 4), 2.0) << "two deaths";
    EXPECT_EQ(s.lmp()->atom->natoms, (remove ? 2 : 4) * kBeads);
    EXPECT_EQ(s.lmp()->atom->nbonds, (remove ? 2 : 4) * kBeads);
    expect_valid_rings(s);
    const auto r = rings(s);
    ASSERT_EQ(r.size(), remove ? 2u : 4u);
    // the stiff mother's area split between its two daughters, less the strip between the
    // new membranes (the molecule IDs after the largest in use: with the soft cells
    // removed, the new daughter's ID is 2)
    const LAMMPS_NS::tagint b = remove ? 2 : 4;
    daughters[remove] = {EpiCell::Ring::signed_area(r.at(1)), EpiCell::Ring::signed_area(r.at(b))};
    EXPECT_GT(daughters[remove][0] + daughters[remove][1], 88.0);
    EXPECT_LT(daughters[remove][0] + daughters[remove][1], 101.0);
    auto *atom = s.lmp()->atom;
    for (int i = 0; i < atom->nlocal; i++)
      if (atom->molecule[i] == 1 || atom->molecule[i] == b) EXPECT_EQ(atom->type[i], 1);
    s.cmd("run 2000 post no");    // and they go on as cells: no stale ring neighbours
    SCOPED_TRACE("after 2000 more steps");
    expect_valid_rings(s);
  }
  // the removal changes nothing in the division (the other cells are out of reach)
  for (int d = 0; d < 2; d++)
    EXPECT_NEAR(daughters[true][d], daughters[false][d], 1e-9 * daughters[false][d]) << d;
}

// A soft cell pressed by a stiff one between walls carries a contact force per unit
// perimeter above P_death: after the dwell time it dies and the stiff cell overruns it.
TEST(Divide, ContactPressureAboveThresholdForTheDwellTimeKills)
{
  for (double threshold : {1.0, 1.0e3}) {
    LammpsSession s;
    tissue_box(s, 30.0, false);
    add_cell(s, 1, -4.3, 0.0);
    add_cell(s, 2, 4.3, 0.0);
    s.cmd("fix p all epicell/pressure type 1 100 type 2 5");
    s.cmd("fix div all epicell/divide 100 pressure p type 1 1000 0 0 0 type 2 1000 0 " +
          std::to_string(threshold) + " 10.0");
    s.cmd("fix walls all wall/harmonic xlo -10.0 1.0e4 0.0 1.0 xhi 10.0 1.0e4 0.0 1.0 units box");
    dynamics(s);
    s.cmd("run 20000 post no");
    const auto r = rings(s);
    if (threshold < 10.0) {
      EXPECT_DOUBLE_EQ(s.fix_value("div", 4), 1.0) << "the soft cell died";
      EXPECT_DOUBLE_EQ(s.fix_value("div", 7 + 2 * (2 - 1)), 1.0) << "one dead soft cell";
      EXPECT_DOUBLE_EQ(s.fix_value("div", 6), 1.0) << "the stiff cell lives";
      EXPECT_LT(EpiCell::Ring::signed_area(r.at(2)), 40.0) << "and was overrun";
    } else {
      EXPECT_DOUBLE_EQ(s.fix_value("div", 4), 0.0);
      EXPECT_GT(EpiCell::Ring::signed_area(r.at(2)), 40.0);
    }
  }
}

// A soft cell flattened between two walls (aspect ratio well above 2, area above any
// A_death): the shape rule kills it only when its threshold is below the cell's aspect
// ratio and it has stayed above it for the dwell time.
TEST(Divide, AnElongatedCellDiesByTheShapeRuleAfterTheDwellTime)
{
  struct Case {
    double x_death, dwell;
    bool dies;
  };
  // the same rule from a parameter file without Xdeath after 'aspect': the file's Adiv and
  // dwell, and the aspect keyword's X (a file without the key leaves it in place)
  const std::string no_xdeath = ::testing::TempDir() + "no_xdeath.params";
  {
    std::ofstream f(no_xdeath);
    f << "# DATE: 2026-12-15 UNITS: micro\n";
    for (const char *name : {"stiff", "soft"})
      f << "cell " << name << " Adiv 1000.0\ncell " << name << " dwell 10.0\n";
  }
  for (const Case c : {Case{2.0, 10.0, true}, Case{2.0, 1.0e4, false}, Case{50.0, 10.0, false},
                       Case{2.0, -1.0, true}}) {
    LammpsSession s;
    tissue_box(s, 30.0, false);
    add_cell(s, 2, 0.0, 0.0);
    s.cmd("fix p all epicell/pressure type * 20");
    if (c.dwell < 0.0)
      s.cmd("fix div all epicell/divide 100 pressure p aspect * " + std::to_string(c.x_death) +
            " file " + no_xdeath + " stiff soft");
    else
      s.cmd("fix div all epicell/divide 100 pressure p type * 1000 0 0 " +
            std::to_string(c.dwell) + " aspect * " + std::to_string(c.x_death));
    s.cmd("variable wall equal 6.0-3.5*ramp(0,1)");
    s.cmd("variable wall_lo equal -v_wall");
    s.cmd("fix walls all wall/harmonic xlo v_wall_lo 1.0e4 0.0 0.5 xhi v_wall 1.0e4 0.0 0.5 units box");
    dynamics(s);
    s.cmd("run 40000 post no");
    const auto r = rings(s);
    const auto shape = EpiCell::Ring::shape(r.at(1));
    if (c.dies) {
      EXPECT_DOUBLE_EQ(s.fix_value("div", 4), 1.0) << "X " << c.x_death << " dwell " << c.dwell;
      EXPECT_DOUBLE_EQ(s.fix_value("div", 2), 1.0);
    } else {
      EXPECT_DOUBLE_EQ(s.fix_value("div", 4), 0.0) << "X " << c.x_death << " dwell " << c.dwell;
      EXPECT_GT(shape.aspect, 2.0) << "the walls flattened the living cell";
      EXPECT_GT(EpiCell::Ring::signed_area(r.at(1)), 40.0);
    }
  }
}

namespace {

// Two runs of one growing tissue (index 0 and 1) made the same divisions, deaths and atoms
// (counts) and ended at the same positions (end, by tag) to `tolerance` um; `what` names
// the measured difference.
void expect_same_tissue(std::map<int, std::array<double, 3>> &counts,
                        std::map<int, std::map<LAMMPS_NS::tagint, std::array<double, 2>>> &end,
                        const std::string &what, double tolerance = 1e-8)
{
  EXPECT_GT(counts[0][0], 0.0) << "soft cells divided";
  EXPECT_EQ(counts[1], counts[0]);
  ASSERT_EQ(end[1].size(), end[0].size());
  double worst = 0.0;
  for (const auto &kv : end[0])
    for (int d = 0; d < 2; d++)
      worst = std::max(worst, std::fabs(kv.second[d] - end[1].at(kv.first)[d]));
  EXPECT_LT(measured(what, worst), tolerance);
}

// A soft cell ringed by six stiff and soft ones in a periodic box, under the parameter
// file's pressure and medium and the given fix epicell/divide command: a cluster that grows
// and divides within a few thousand steps.
// `bend`: with a bending term, angle_style cosine on every ring angle (K = 20 and 5 uJ-ish
// units for the two types; E = K (1 + cos theta)).
void growing_cluster(LammpsSession &s, const std::string &divide, bool bend = false)
{
  tissue_box(s, 40.0, true, bend);
  if (bend) s.cmds({"angle_style cosine", "angle_coeff 1 20.0", "angle_coeff 2 5.0"});
  add_cell(s, 2, 0.0, 0.0);
  for (int k = 0; k < 6; k++)
    add_cell(s, 1 + k % 2, 8.3 * std::cos(k * M_PI / 3), 8.3 * std::sin(k * M_PI / 3));
  s.cmd("fix p all epicell/pressure file " + params + " stiff soft");
  s.cmd(divide);
  s.cmds({"fix nve all nve", "fix medium all epicell/medium file " + params + " stiff soft",
          "fix 2d all enforce2d"});
}

}    // namespace

// Atom sorting reorders the beads (the check's per-cell sums and state reads
// take the beads in memory order): a growing cluster with divisions, sorted
// every 100 steps or never, makes the same divisions and deaths at the same
// steps and ends at the same positions to round-off (the sums' order changes,
// nothing else).
TEST(Divide, AtomSortingDoesNotChangeTheDivisions) {
  std::map<int, std::map<LAMMPS_NS::tagint, std::array<double, 2>>> end;
  std::map<int, std::array<double, 3>> counts; // divisions, deaths, atoms
  for (int sorted = 0; sorted < 2; sorted++) {
    LammpsSession s;
    growing_cluster(s, "fix div all epicell/divide 100 pressure p file " + params + " stiff soft");
    s.cmd(sorted ? "atom_modify sort 100 2.0" : "atom_modify sort 0 0.0");
    s.cmd("run 3000 post no");
    counts[sorted] = {s.fix_value("div", 3), s.fix_value("div", 4),
                      double(s.lmp()->atom->natoms)};
    auto *atom = s.lmp()->atom;
    for (int i = 0; i < atom->nlocal; i++)
      end[sorted][atom->tag[i]] = {atom->x[i][0], atom->x[i][1]};
  }
  expect_same_tissue(counts, end, "sorted vs unsorted position difference (um)");
}

// A run split in two makes the same divisions and deaths, also through the death rule's
// dwell clocks and the contact tally it reads on the step before each check: split on the
// step before a check (that step's tally comes from the second run's setup) or on an
// ordinary step, a growing cluster under a low contact-pressure threshold divides and dies
// as the run in one piece. Positions agree to 1e-6 um, not to round-off: the medium drag is
// LAMMPS's fix viscous, whose setup evaluates -gamma v with the step's full velocity where
// the running step used the half-step one (a jump of 3e-8 um one step after the split,
// 1e-7 um later, measured with no death rule as well; the events do not move).
TEST(Divide, ARunSplitInTwoMakesTheSameDivisionsAndDeaths)
{
  const auto grow = [](int split) {
    LammpsSession s;
    // death above 40 nN/um of contact pressure for 1 us (200 steps)
    growing_cluster(s, "fix div all epicell/divide 100 pressure p type * 100 0 40 1.0 seed 4");
    if (split) {
      s.cmd("run " + std::to_string(split) + " post no");
      s.cmd("run 3000 upto post no");
    } else {
      s.cmd("run 3000 post no");
    }
    std::pair<std::array<double, 3>, std::map<LAMMPS_NS::tagint, std::array<double, 2>>> out;
    out.first = {s.fix_value("div", 3), s.fix_value("div", 4), double(s.lmp()->atom->natoms)};
    auto *atom = s.lmp()->atom;
    for (int i = 0; i < atom->nlocal; i++) out.second[atom->tag[i]] = {atom->x[i][0], atom->x[i][1]};
    return out;
  };
  const auto whole = grow(0);
  EXPECT_GT(whole.first[1], 0.0) << "cells died by contact pressure";
  for (int split : {1599, 1537}) {
    SCOPED_TRACE("split at step " + std::to_string(split));
    const auto parts = grow(split);
    std::map<int, std::array<double, 3>> counts{{0, whole.first}, {1, parts.first}};
    std::map<int, std::map<LAMMPS_NS::tagint, std::array<double, 2>>> end{{0, whole.second},
                                                                          {1, parts.second}};
    expect_same_tissue(counts, end, "split vs whole run position difference (um)", 1e-6);
  }
}

// The check sums each cell at the step's new positions, ghosts included: a ring bead
// whose neighbour is a ghost (here the periodic image across the boundary; on several
// ranks also a bead of another rank) must see that neighbour where it is now, not where
// the previous step's communication left it. A rigid ring at rest shape (P = 0, every
// bond at l0) translating across the periodic boundary keeps its area exactly; with
// thresholds 0.1% either side of it, a check every step must neither divide nor kill it.
// (Ghosts one step old shift the two edges that cross the boundary by v dt, which at
// y = 20 um moves the area by about y v dt = 5 um^2, 10%.)
TEST(Divide, TheCheckSeesGhostNeighboursAtTheStepsPositions)
{
  const double area = 0.5 * kBeads * kRadius * kRadius * std::sin(2.0 * M_PI / kBeads);
  for (const double v : {50.0, -50.0}) {
    LammpsSession s;
    tissue_box(s);
    add_cell(s, 1, v > 0 ? 36.0 : -36.0, 20.0);
    s.cmd("fix p all epicell/pressure type * 0");
    s.cmd("fix div all epicell/divide 1 pressure p type * " + std::to_string(1.001 * area) + " " +
          std::to_string(0.999 * area) + " 0 0 seed 5");
    s.cmds({"velocity all set " + std::to_string(v) + " 0.0 0.0", "fix nve all nve",
            "fix 2d all enforce2d"});
    s.cmd("run 100 post no");
    EXPECT_NEAR(s.fix_value("p", 4), area, 1e-9 * area) << "the ring stays rigid";
    EXPECT_DOUBLE_EQ(s.fix_value("div", 3), 0.0) << "divisions, v = " << v;
    EXPECT_DOUBLE_EQ(s.fix_value("div", 4), 0.0) << "deaths, v = " << v;
  }
}

// displace_atoms between two runs reorders and re-wraps the beads without a run: the
// ring table and the cell slots of the check must follow, and with `cycle` each cell's
// birth step (per-bead state). A growing cluster moved by 30 um (across the periodic
// boundary) after 1537 steps makes the same divisions and deaths as the unmoved one and
// ends at the same positions, shifted, to round-off. Its first divisions come at about
// step 2000 (10 us); `cycle 12` holds them past step 2100, after the move.
TEST(Divide, DisplaceAtomsBetweenRunsKeepsTheDivisions)
{
  std::map<std::string, double> by_2100;    // divisions by step 2100, unmoved
  for (const std::string cycle : {"", " cycle 12.0"}) {
    SCOPED_TRACE("fix epicell/divide ..." + cycle);
    std::map<int, std::map<LAMMPS_NS::tagint, std::array<double, 2>>> end;
    std::map<int, std::array<double, 3>> counts;    // divisions, deaths, atoms
    for (int moved = 0; moved < 2; moved++) {
      LammpsSession s;
      growing_cluster(s, "fix div all epicell/divide 100 pressure p file " + params + " stiff soft" + cycle);
      s.cmd("run 1537 post no");
      if (moved) s.cmd("displace_atoms all move 30.0 0.0 0.0 units box");
      s.cmd("run 563 post no");
      if (!moved) by_2100[cycle] = s.fix_value("div", 3);
      s.cmd("run 900 post no");
      counts[moved] = {s.fix_value("div", 3), s.fix_value("div", 4),
                       double(s.lmp()->atom->natoms)};
      auto *atom = s.lmp()->atom;
      for (int i = 0; i < atom->nlocal; i++) {
        double xu[3];
        s.lmp()->domain->unmap(atom->x[i], atom->image[i], xu);
        end[moved][atom->tag[i]] = {xu[0] - (moved ? 30.0 : 0.0), xu[1]};
      }
    }
    EXPECT_GT(counts[0][0], 0.0) << "the cluster divides by step 3000";
    expect_same_tissue(counts, end, "moved vs unmoved position difference (um)");
  }
  EXPECT_LT(by_2100[" cycle 12.0"], by_2100[""]) << "the cycle holds the first divisions past the move";
}

// A bending term of LAMMPS's angle styles (atom_style angle, one angle prev-i-next per
// bead): a division gives every daughter bead the ring angle centred on it, of its
// mother's angle type, under newton_bond on (kept by the middle atom) and off (by all
// three); the count is one per bead, and the angle energy LAMMPS computes equals the
// rings' bending energy summed from the beads' positions.
TEST(Divide, RingAnglesFollowTheDaughters)
{
  for (const std::string newton : {"on", "off"}) {
    SCOPED_TRACE("newton_bond " + newton);
    LammpsSession s;
    auto box = box_commands(40.0, 2, true, 1000.0 / 76, true);
    box.insert(box.begin(), "newton on " + newton);
    s.cmds(box);
    s.cmd("special_bonds lj 0.0 0.0 0.0");
    s.cmd("bond_coeff * file " + params + " stiff soft");
    s.cmd("pair_style epicell/contact self yes");
    s.cmd("pair_coeff * * file " + params + " stiff soft");
    s.cmd("comm_modify vel yes cutoff 2.0");
    const double kb[3] = {0.0, 20.0, 5.0};    // angle_style cosine: E = K (1 + cos theta)
    s.cmd("angle_style cosine");
    s.cmd("angle_coeff 1 " + std::to_string(kb[1]));
    s.cmd("angle_coeff 2 " + std::to_string(kb[2]));
    add_cell(s, 2, 0.0, 0.0);
    add_cell(s, 1, 20.0, 0.0);
    s.cmd("fix p all epicell/pressure type 1 30 type 2 30");
    dynamics(s);
    s.cmd("run 20000 post no");
    ASSERT_GT(s.fix_value("p", 4), 160.0);    // the two cells' area: soft ~130, stiff ~55 um^2
    // the soft cell divides; the stiff one does not
    s.cmd("fix div all epicell/divide 10 pressure p type * 100 0 0 0 seed 3 gap 0.5");
    s.cmd("run 10 post no");
    auto *atom = s.lmp()->atom;
    ASSERT_EQ(atom->natoms, 3 * kBeads);
    EXPECT_EQ(atom->nangles, 3 * kBeads);
    expect_valid_rings(s);
    std::map<LAMMPS_NS::tagint, LAMMPS_NS::tagint> first;
    for (int i = 0; i < atom->nlocal; i++) {
      auto &f = first[atom->molecule[i]];
      f = f ? std::min(f, atom->tag[i]) : atom->tag[i];
    }
    for (int i = 0; i < atom->nlocal; i++) {
      const auto t = atom->tag[i], f = first[atom->molecule[i]];
      const auto next = f + (t - f + 1) % kBeads, prev = f + (t - f + kBeads - 1) % kBeads;
      ASSERT_EQ(atom->num_angle[i], newton == "on" ? 1 : 3) << "atom " << t;
      int centred = 0;
      for (int k = 0; k < atom->num_angle[i]; k++) {
        EXPECT_EQ(atom->angle_type[i][k], atom->type[i]) << "atom " << t;
        if (atom->angle_atom2[i][k] != t) continue;
        centred++;
        EXPECT_EQ(atom->angle_atom1[i][k], prev) << "atom " << t;
        EXPECT_EQ(atom->angle_atom3[i][k], next) << "atom " << t;
      }
      EXPECT_EQ(centred, 1) << "atom " << t;
    }
    // the bending energy from the positions: sum over beads of K (1 + cos theta), theta
    // the angle at the bead between its two ring neighbours
    s.cmd("thermo_style custom step eangle");
    s.cmd("run 0 post no");
    double bending = 0.0;
    for (auto &r : rings(s)) {
      const auto &p = r.second;
      const int n = static_cast<int>(p.size());
      const int type = atom->type[s.local(first[r.first])];
      for (int k = 0; k < n; k++) {
        const Vec2 a = p[(k + n - 1) % n], b = p[k], c = p[(k + 1) % n];
        const double ux = a.x - b.x, uy = a.y - b.y, wx = c.x - b.x, wy = c.y - b.y;
        const double cos_t = (ux * wx + uy * wy) / std::hypot(ux, uy) / std::hypot(wx, wy);
        bending += kb[type] * (1.0 + cos_t);
      }
    }
    EXPECT_NEAR(s.thermo("eangle"), bending, 1e-9 * bending);
    measured("bending energy after the division", bending);
    // and the tissue runs on: LAMMPS finds every angle's atoms
    s.cmd("run 2000 post no");
    EXPECT_EQ(atom->nangles, 3 * kBeads);
  }
}

// 'round DEG': right after a division no daughter bead turns by more than DEG degrees, where
// without it the chord meets the arc at a corner of more than 60; out-of-range angles are
// refused with the remedy.
TEST(Divide, RoundKeywordGivesDaughtersNoSharpCorners)
{
  std::map<std::string, double> sharpest;
  for (const std::string round : {"", " round 15"}) {
    LammpsSession s;
    grown_soft_cell(s);
    s.cmd("fix div all epicell/divide 10 pressure p type * 100 0 0 0 seed 3 gap 0.5" + round);
    s.cmd("run 10 post no");
    ASSERT_EQ(s.lmp()->atom->natoms, 2 * kBeads);
    expect_valid_rings(s);
    double most = 0.0;
    for (auto &r : rings(s)) {
      const auto turn = EpiCell::Ring::turning_angles(r.second);
      most = std::max(most, *std::max_element(turn.begin(), turn.end()));
    }
    sharpest[round] = most * 180.0 / M_PI;
    measured("sharpest turn after a division (deg)" + round, sharpest[round]);
  }
  EXPECT_GT(sharpest[""], 60.0);
  // ten steps of motion after the cut: a little slack over the 15 degrees
  EXPECT_LT(sharpest[" round 15"], 16.0);
  LammpsSession s;
  tissue_box(s);
  add_cell(s, 2, 0.0, 0.0);
  s.cmd("fix p all epicell/pressure type * 30");
  for (const char *bad : {"round 0", "round 90", "round -5"})
    expect_error(s, std::string("fix div all epicell/divide 10 pressure p type * 100 0 0 0 ") + bad,
                 {"fix epicell/divide: round", "> 0 and < 90 degrees", "leave 'round' out"});
}

// 'cycle T': a cell above A_div divides only once it is T old. The grown cell is born when
// the fix is made (step 30,000); with cycle 1 (200 steps of 0.005 us) checked every 10 steps
// it is still whole after 190 steps and divided after 200, exactly, where without 'cycle' it
// divides on the first check. The daughters are born on the division's step. A negative
// cycle is refused with the remedy.
TEST(Divide, CycleKeywordHoldsADivisionUntilTheCellIsOldEnough)
{
  for (const std::string cycle : {"", " cycle 1.0"}) {
    LammpsSession s;
    grown_soft_cell(s);
    ASSERT_DOUBLE_EQ(s.lmp()->update->dt, 0.005);
    const auto made = s.lmp()->update->ntimestep;
    s.cmd("fix div all epicell/divide 10 pressure p type * 100 0 0 0 seed 3 gap 0.5" + cycle);
    s.cmd("run 10 post no");
    if (cycle.empty()) {
      EXPECT_EQ(s.lmp()->atom->natoms, 2 * kBeads) << "no cycle: divides on the first check";
      continue;
    }
    s.cmd("run 180 post no");
    EXPECT_EQ(s.lmp()->atom->natoms, kBeads) << "190 steps old: 0.95 of the cycle";
    EXPECT_DOUBLE_EQ(s.fix_value("div", 3), 0.0);
    s.cmd("run 10 post no");
    EXPECT_EQ(s.lmp()->atom->natoms, 2 * kBeads) << "200 steps old: one cycle";
    expect_valid_rings(s);
    for (int i = 0; i < s.lmp()->atom->nlocal; i++)
      EXPECT_DOUBLE_EQ(lineage(s, i, 2), static_cast<double>(made + 200)) << "birth step";
  }
  LammpsSession s;
  tissue_box(s);
  add_cell(s, 2, 0.0, 0.0);
  s.cmd("fix p all epicell/pressure type * 30");
  expect_error(s, "fix div all epicell/divide 10 pressure p type * 100 0 0 0 cycle -1",
               {"fix epicell/divide: cycle -1", "must be >= 0", "divides a cell as soon as"});
}

// 'cycle T' across a restart: the cell's birth step is restart state, so a cell that is
// waiting when the restart is written divides at the same step after it (30,200: one cycle
// after the fix first saw it at 30,000), not one cycle after the restart's step, which a
// birth reset by the new fix would give.
TEST(Divide, CycleAgeSurvivesARestart)
{
  const std::string file = scratch_path("divide_cycle_restart.bin");
  const std::string divide = "fix div all epicell/divide 10 pressure p type * 100 0 0 0 seed 3 cycle 1.0";
  LAMMPS_NS::bigint written;
  {
    LammpsSession s;
    grown_soft_cell(s);
    s.cmd(divide);
    s.cmd("run 100 post no");
    ASSERT_EQ(s.lmp()->atom->natoms, kBeads) << "still waiting";
    written = s.lmp()->update->ntimestep;
    s.cmd("write_restart " + file);
  }
  LammpsSession s;
  s.cmd("read_restart " + file);
  s.cmd("comm_modify vel yes cutoff 2.0");
  s.cmd("fix p all epicell/pressure type * 30");
  s.cmd(divide);
  dynamics(s);
  s.cmd("run 90 post no");
  EXPECT_EQ(s.lmp()->atom->natoms, kBeads) << "190 steps old";
  s.cmd("run 10 post no");
  EXPECT_EQ(s.lmp()->atom->natoms, 2 * kBeads) << "200 steps old: one cycle after its birth";
  for (int i = 0; i < s.lmp()->atom->nlocal; i++)
    EXPECT_DOUBLE_EQ(lineage(s, i, 2), static_cast<double>(written + 100)) << "birth step";
}

// 'cycle T' with atom sorting and a run split in two (at step 1537, neither a check nor a
// sort step): the birth steps move with their beads, so the growing cluster makes the same
// divisions at the same steps as one unsorted run in one piece. Its first divisions come at
// about step 2000 without a cycle (DisplaceAtomsBetweenRunsKeepsTheDivisions); `cycle 12`
// holds them past step 2100, after the split.
TEST(Divide, CycleKeepsTheDivisionsUnderSortingAndASplitRun)
{
  std::map<int, std::map<LAMMPS_NS::tagint, std::array<double, 2>>> end;
  std::map<int, std::array<double, 3>> counts;    // divisions, deaths, atoms
  for (int variant = 0; variant < 2; variant++) {
    LammpsSession s;
    growing_cluster(s, "fix div all epicell/divide 100 pressure p file " + params + " stiff soft cycle 12.0");
    if (variant) {
      s.cmd("atom_modify sort 100 2.0");
      s.cmd("run 1537 post no");
      s.cmd("run 2100 upto post no");
    } else {
      s.cmd("atom_modify sort 0 0.0");
      s.cmd("run 2100 post no");
    }
    EXPECT_DOUBLE_EQ(s.fix_value("div", 3), 0.0) << "held by the cycle at step 2100";
    s.cmd("run 3000 upto post no");
    counts[variant] = {s.fix_value("div", 3), s.fix_value("div", 4), double(s.lmp()->atom->natoms)};
    auto *atom = s.lmp()->atom;
    for (int i = 0; i < atom->nlocal; i++) end[variant][atom->tag[i]] = {atom->x[i][0], atom->x[i][1]};
  }
  EXPECT_GT(counts[0][0], 0.0) << "divided by step 3000";
  expect_same_tissue(counts, end, "cycle: sorted and split vs one run position difference (um)", 1e-6);
}

// The bending term's ring angles through what reorders or re-wraps the beads without a
// division's say: atom sorting, a run split in two, displace_atoms across the boundary. The
// growing cluster with angles divides as one unsorted run in one piece does, to round-off,
// and every bead keeps one ring angle, before and after the divisions (at about step 2000
// and 3500; the split and the move at step 2537, between them).
TEST(Divide, RingAnglesSurviveSortingASplitRunAndDisplaceAtoms)
{
  std::map<int, std::map<LAMMPS_NS::tagint, std::array<double, 2>>> end;
  std::map<int, std::array<double, 3>> counts;    // divisions, deaths, atoms
  std::map<int, double> bending;                  // the angle energy at the end
  double at_split = 0.0;                          // divisions by step 2537
  for (int variant = 0; variant < 3; variant++) {
    SCOPED_TRACE(variant == 0 ? "one run" : variant == 1 ? "sorted, split" : "displaced");
    LammpsSession s;
    growing_cluster(s, "fix div all epicell/divide 100 pressure p file " + params + " stiff soft", true);
    s.cmd(variant == 1 ? "atom_modify sort 100 2.0" : "atom_modify sort 0 0.0");
    s.cmd("run 2537 post no");
    at_split = s.fix_value("div", 3);
    ASSERT_GT(at_split, 0.0) << "divided before the split";
    if (variant == 2) s.cmd("displace_atoms all move 30.0 0.0 0.0 units box");
    s.cmd("run 4000 upto post no");
    auto *atom = s.lmp()->atom;
    EXPECT_EQ(atom->nangles, atom->natoms) << "one ring angle per bead";
    expect_valid_rings(s);
    s.cmd("compute ea all pe angle");
    s.cmd("thermo_style custom step c_ea");
    s.cmd("run 0 post no");
    bending[variant] = s.compute_value("ea", 0);
    counts[variant] = {s.fix_value("div", 3), s.fix_value("div", 4), double(atom->natoms)};
    for (int i = 0; i < atom->nlocal; i++) {
      double xu[3];
      s.lmp()->domain->unmap(atom->x[i], atom->image[i], xu);
      end[variant][atom->tag[i]] = {xu[0] - (variant == 2 ? 30.0 : 0.0), xu[1]};
    }
  }
  EXPECT_GT(counts[0][0], at_split) << "daughters divide again after the split";
  for (int variant = 1; variant < 3; variant++) {
    std::map<int, std::map<LAMMPS_NS::tagint, std::array<double, 2>>> pair{{0, end[0]}, {1, end[variant]}};
    std::map<int, std::array<double, 3>> pair_counts{{0, counts[0]}, {1, counts[variant]}};
    expect_same_tissue(pair_counts, pair, variant == 1 ? "bending: sorted and split vs one run (um)"
                                                       : "bending: displaced vs one run (um)", 1e-6);
    EXPECT_NEAR(bending[variant], bending[0], 1e-6 * std::abs(bending[0]));
  }
}
