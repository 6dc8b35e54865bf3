/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// No silently wrong result: a second setup on the same step, inputs that break the cell
// molecule convention, state that a data file or a restart under another fix ID would
// drop, settings that contradict the model, and the new tags of divisions of cells with
// different bead counts. Each case here gave wrong numbers without a word before.
#include "cell_scene.h"

#include "compat/epicell_compat.h"
#include "styles/compute_epicell_cell.h"
#include "styles/fix_epicell_divide.h"
#include "styles/pair_epicell_contact.h"

#include "atom.h"
#include "domain.h"
#include "fix.h"
#include "force.h"
#include "modify.h"
#include "pair.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <set>

using namespace EpiCell::Test;

namespace {

const std::string params = std::string(EPICELL_POTENTIALS) + "/epicell2d.params";

// A stiff cell centred at (x1, y1) and a soft one at (x2, y2), membranes from the
// parameter file, contact without friction.
void stiff_and_soft(LammpsSession &s, double x1, double y1, double x2, double y2)
{
  s.cmds(box_commands(30.0, 2, false));
  add_cell(s, 1, x1, y1);
  add_cell(s, 2, x2, y2);
  s.cmd("bond_coeff * file " + params + " stiff soft");
  s.cmd("pair_style epicell/contact");
  s.cmd("pair_coeff * * 1e4 0.5 100 0.75 0");
}

// The two cells pressed together under `law`, with no friction and no medium: a
// velocity-independent force field, so that a run's setup re-evaluates it exactly.
void pressed_pair(LammpsSession &s, const std::string &law = "law ramp type * 0 100 0.5",
                  double y1 = 0.0)
{
  stiff_and_soft(s, -4.2, y1, 4.2, 0.5);
  s.cmd("fix p all epicell/pressure " + law);
  s.cmds({"fix nve all nve", "fix 2d all enforce2d"});
}

std::map<LAMMPS_NS::tagint, std::array<double, 4>> beads_by_tag(LammpsSession &s)
{
  auto *atom = s.lmp()->atom;
  std::map<LAMMPS_NS::tagint, std::array<double, 4>> out;
  for (int i = 0; i < atom->nlocal; i++)
    out[atom->tag[i]] = {atom->x[i][0], atom->x[i][1], atom->f[i][0], atom->f[i][1]};
  return out;
}

double worst_difference(const std::map<LAMMPS_NS::tagint, std::array<double, 4>> &a,
                        const std::map<LAMMPS_NS::tagint, std::array<double, 4>> &b, int from,
                        int to)
{
  double worst = 0.0;
  for (const auto &kv : a)
    for (int k = from; k < to; k++)
      worst = std::max(worst, std::fabs(kv.second[k] - b.at(kv.first)[k]));
  return worst;
}

double *pressure_state(LammpsSession &s, int i)
{
  return EpiCell::find_fix(s.lmp()->modify, "p")->array_atom[i];
}

}    // namespace

// A run that continues one which ended on a reneighbouring step: the setup sorts the
// atoms on the step of the last neighbour build. The ring neighbours must follow the
// sort (before, they were cached by that step and pointed at the wrong beads).
TEST(SecondSetup, RunSplitOnAReneighbouringStepEqualsOneLongRun)
{
  std::map<LAMMPS_NS::tagint, std::array<double, 4>> result[2];
  double area[2];
  for (int split = 0; split < 2; split++) {
    LammpsSession s;
    pressed_pair(s);
    s.cmd("neigh_modify every 1 delay 0 check no");
    s.cmd("atom_modify sort 1000 2.0");
    if (split) {
      s.cmd("run 700 post no");
      s.cmd("run 1500 upto post no");
    } else {
      s.cmd("run 1500 post no");
    }
    result[split] = beads_by_tag(s);
    area[split] = s.fix_value("p", 4);
  }
  EXPECT_NEAR(area[1], area[0], 1e-9 * area[0]);
  EXPECT_LT(measured("split run position difference (um)",
                     worst_difference(result[0], result[1], 0, 2)), 1e-9);
}

// displace_atoms between two `run 0`: the forces equal those of the same cells set up
// afresh at their new places.
TEST(SecondSetup, ForcesAfterDisplaceAtomsEqualAFreshSetup)
{
  std::map<LAMMPS_NS::tagint, std::array<double, 4>> moved, fresh;
  double area_moved, area_fresh;
  {
    LammpsSession s;
    pressed_pair(s, "type 1 100 type 2 40");
    s.cmd("group c1 molecule 1");
    s.cmd("run 0 post no");
    s.cmd("displace_atoms c1 move 0 8 0 units box");
    s.cmd("run 0 post no");
    moved = beads_by_tag(s);
    area_moved = s.fix_value("p", 4);
  }
  {
    LammpsSession s;
    pressed_pair(s, "type 1 100 type 2 40", 8.0);
    s.cmd("run 0 post no");
    fresh = beads_by_tag(s);
    area_fresh = s.fix_value("p", 4);
  }
  EXPECT_NEAR(area_moved, area_fresh, 1e-9 * area_fresh);
  EXPECT_LT(measured("force difference after displace_atoms (nN)",
                     worst_difference(moved, fresh, 2, 4)), 1e-6);
}

// Every way a file or command can break the cell molecule convention stops the run with
// an error that names the cell and the remedy.
TEST(CellConvention, BrokenConventionsStopWithTheCellAndTheRemedy)
{
  const auto scene = [](LammpsSession &s) { stiff_and_soft(s, -5.0, 0.0, 5.0, 0.0); };
  {    // clockwise ring: mirror cell 1 about its centre
    LammpsSession s;
    scene(s);
    auto *atom = s.lmp()->atom;
    for (int i = 0; i < atom->nlocal; i++)
      if (atom->molecule[i] == 1) atom->x[i][0] = -10.0 - atom->x[i][0];
    s.cmd("fix p all epicell/pressure type * 50");
    expect_error(s, "run 0 post no", {"fix epicell/pressure", "cell 1", "clockwise", "reverse"});
  }
  {    // tags renumbered in space
    LammpsSession s;
    scene(s);
    s.cmd("reset_atom_ids sort yes");
    s.cmd("fix p all epicell/pressure type * 50");
    expect_error(s, "run 0 post no", {"not numbered along its ring", "reset_atom_ids"});
  }
  {    // two rings in one molecule
    LammpsSession s;
    scene(s);
    s.cmd("group c2 molecule 2");
    s.cmd("set group c2 mol 1");
    s.cmd("fix p all epicell/pressure type * 50");
    expect_error(s, "run 0 post no", {"molecule 1 holds 2 rings"});
  }
  {    // molecule ID 0
    LammpsSession s;
    scene(s);
    s.cmd("group c2 molecule 2");
    s.cmd("set group c2 mol 0");
    s.cmd("fix p all epicell/pressure type * 50");
    expect_error(s, "run 0 post no", {"molecule ID 0"});
  }
  {    // bond type different from the cell type
    LammpsSession s;
    scene(s);
    s.cmd("group c2 molecule 2");
    s.cmd("set group c2 type 1");
    s.cmd("fix p all epicell/pressure type * 50");
    expect_error(s, "run 0 post no", {"cell 2", "bond type 2", "atom type is 1"});
  }
  {    // a 40-bead ring with the rest length of a 76-bead one
    LammpsSession s;
    s.cmds(box_commands(30.0, 2, false));
    s.cmd("molecule small " + write_ring_molecule("small40", 40, kRadius, 2, kCellMass));
    s.cmd("create_atoms 0 single 0 0 0 mol small 1 units box");
    s.cmd("bond_coeff * file " + params + " stiff soft");
    s.cmd("pair_style epicell/contact");
    s.cmd("pair_coeff * * 1e4 0.5 100 0.75 0");
    s.cmd("fix p all epicell/pressure type * 50");
    expect_error(s, "run 0 post no", {"cell 1", "40 beads", "made for 76 beads"});
  }
  {    // a group holding half a cell
    LammpsSession s;
    scene(s);
    s.cmd("group half id 1:40");
    s.cmd("fix p half epicell/pressure type * 50");
    expect_error(s, "run 0 post no", {"fix epicell/pressure", "only part of cell 1"});
  }
  {    // the same checks guard fix epicell/divide
    LammpsSession s;
    scene(s);
    s.cmd("reset_atom_ids sort yes");
    s.cmd("fix p all epicell/pressure type * 50");
    s.cmd("fix div all epicell/divide 100 pressure p type * 100 0 0 0");
    expect_error(s, "run 0 post no", {"not numbered along its ring"});
  }
}

TEST(Settings, ContradictoryModelSettingsAreRefused)
{
  LammpsSession s;
  s.cmds(box_commands(30.0, 2, false));
  add_cell(s, 1, 0.0, 0.0);
  s.cmd("bond_coeff * file " + params + " stiff soft");
  s.cmd("fix p all epicell/pressure type * 50");
  // ring neighbours repelling each other inflate every cell
  s.cmd("special_bonds lj 1.0 1.0 1.0");
  s.cmd("pair_style epicell/contact self yes");
  s.cmd("pair_coeff * * 1e4 0.5 100 0.75 0");
  expect_error(s, "run 0 post no",
               {"pair_style epicell/contact", "self yes", "special_bonds lj 0.0"});
  s.cmd("special_bonds lj 0.0 0.5 1.0");
  expect_error(s, "run 0 post no", {"1-3 pairs must be 0", "not 0.5"});
  s.cmd("special_bonds lj 0.0 1.0 1.0");
  // the pressure fix's columns are not a lineage
  s.cmd("compute cells all epicell/cell pressure p lineage p");
  expect_error(s, "run 0 post no", {"compute epicell/cell", "'p'", "epicell/divide"});
}

// Two pressure fixes on one cell added their pressures (two fixes at 50 nN/um inflated it
// as one at 100, while compute epicell/cell and the death rule saw 50), and a divide fix
// naming one pressure fix killed cells of another without removing their pressure: both
// are refused; pressure fixes on disjoint groups, each cell under one, still work.
TEST(Settings, ACellUnderTwoPressureOrDivideFixesIsRefused)
{
  LammpsSession s;
  stiff_and_soft(s, -10.0, 0.0, 10.0, 0.0);
  s.cmds({"group stiff type 1", "group soft type 2"});
  s.cmd("fix p all epicell/pressure type * 50");
  s.cmd("fix q all epicell/pressure type * 50");
  expect_error(s, "run 0 post no", {"fix p epicell/pressure", "fix q epicell/pressure",
                                    "152 beads", "both pressures", "disjoint"});
  s.cmds({"unfix q", "unfix p"});

  // one fix per type group: each cell feels its own fix's pressure only
  s.cmd("fix p stiff epicell/pressure type * 50");
  s.cmd("fix q soft epicell/pressure type * 30");
  s.cmd("run 0 post no");
  const double area = 0.5 * kBeads * kRadius * kRadius * std::sin(2.0 * M_PI / kBeads);
  EXPECT_NEAR(s.fix_value("p", 0), -50.0 * area, 1e-9 * 50.0 * area);
  EXPECT_NEAR(s.fix_value("q", 0), -30.0 * area, 1e-9 * 30.0 * area);

  s.cmd("fix div all epicell/divide 10 pressure p type * 100 0 0 0");
  expect_error(s, "run 0 post no",
               {"fix div epicell/divide", "fix q epicell/pressure", "'pressure p'", "death"});
  s.cmd("fix div stiff epicell/divide 10 pressure p type * 100 0 0 0");
  s.cmd("run 0 post no");
  s.cmd("fix div2 all epicell/divide 10 pressure q type * 100 0 0 0");
  expect_error(s, "run 0 post no", {"fix div2 epicell/divide", "fix div epicell/divide",
                                    "twice"});
  s.cmd("fix div2 soft epicell/divide 10 pressure q type * 100 0 0 0");
  s.cmd("run 0 post no");

  // compute epicell/cell reads the pressure of the fix it names only
  s.cmd("compute cells all epicell/cell pressure p");
  expect_error(s, "run 0 post no",
               {"compute cells epicell/cell", "fix q epicell/pressure", "pressure column"});
  s.cmds({"unfix div2", "unfix q", "run 0 post no"});
  // the soft cell is under no pressure fix now: its pressure is 0, not fix p's 50
  auto *c = EpiCell::find_compute(s.lmp()->modify, "cells");
  c->compute_local();
  ASSERT_EQ(c->size_local_rows, 2);
  using Cell = LAMMPS_NS::ComputeEpiCellCell;
  for (int r = 0; r < 2; r++)
    EXPECT_EQ(c->array_local[r][Cell::PRESSURE], c->array_local[r][Cell::TYPE] == 1 ? 50.0 : 0.0)
        << "cell of type " << c->array_local[r][Cell::TYPE];
}

// Two cells of different N divide on the same step: daughter B's tags are a prefix sum of
// the mothers' bead counts (index * N gave duplicates).
TEST(Division, CellsOfDifferentBeadCountsDivideWithUniqueTags)
{
  LammpsSession s;
  s.cmds(box_commands(40.0, 2, false));
  s.cmd("molecule big " + write_ring_molecule("big76", 76, 6.5, 1, kCellMass));
  s.cmd("molecule small " + write_ring_molecule("small40", 40, 6.5, 2, kCellMass));
  s.cmd("create_atoms 0 single -10 0 0 mol big 1 units box");
  s.cmd("create_atoms 0 single 10 0 0 mol small 1 units box");
  s.cmd("bond_coeff 1 4000 " + std::to_string(rest_length(6.5, 76)));
  s.cmd("bond_coeff 2 4000 " + std::to_string(rest_length(6.5, 40)));
  s.cmd("pair_style epicell/contact");
  s.cmd("pair_coeff * * 1e4 0.5 100 0.75 0");
  s.cmd("fix p all epicell/pressure type * 20");
  s.cmd("fix div all epicell/divide 10 pressure p type * 100 0 0 0 seed 5");
  s.cmds({"fix nve all nve", "fix medium all viscous 100.0", "fix 2d all enforce2d"});
  s.cmd("run 10 post no");
  auto *atom = s.lmp()->atom;
  EXPECT_DOUBLE_EQ(s.fix_value("div", 3), 2.0) << "both cells divided";
  ASSERT_EQ(atom->natoms, 2 * (76 + 40));
  std::set<LAMMPS_NS::tagint> tags;
  std::map<LAMMPS_NS::tagint, int> per_cell;
  for (int i = 0; i < atom->nlocal; i++) {
    tags.insert(atom->tag[i]);
    per_cell[atom->molecule[i]]++;
  }
  EXPECT_EQ(static_cast<int>(tags.size()), atom->nlocal) << "duplicate atom tags";
  EXPECT_EQ(*tags.rbegin(), atom->natoms) << "tags 1..natoms";
  ASSERT_EQ(per_cell.size(), 4u);
  // the daughters are valid rings (the convention check at the next setup passes)
  s.cmd("run 0 post no");
}

// write_data keeps the per-cell state; read_data with the fix sections restores it, and a
// plain read_data of such a file stops instead of resetting every cell to P0.
TEST(DataFile, WriteDataReadDataKeepsPressuresAndLineage)
{
  const std::string file = scratch_path("grown.data");
  std::map<LAMMPS_NS::tagint, std::array<double, 4>> saved;
  double pe_saved;
  const std::string law = "fix p all epicell/pressure law tissue type * 10 100 0.5";
  {
    LammpsSession s;
    pressed_pair(s, "law tissue type * 10 100 0.5");
    s.cmd("fix div all epicell/divide 100 pressure p type * 100 0 0 0");
    s.cmd("run 2000 post no");
    auto *atom = s.lmp()->atom;
    auto *div = EpiCell::find_fix(s.lmp()->modify, "div");
    // distinct per-cell values, as a grown tissue has
    for (int i = 0; i < atom->nlocal; i++) {
      div->array_atom[i][1] = atom->molecule[i] + 2.0;    // generation
      saved[atom->tag[i]] = {pressure_state(s, i)[0], pressure_state(s, i)[1],
                             div->array_atom[i][1], div->array_atom[i][2]};
    }
    pe_saved = s.energy();
    s.cmd("write_data " + file + " pair ij");
  }
  {    // plain read_data: an error, not P0 everywhere, whose text says how to read the file
    LammpsSession s;
    s.cmds({"units micro", "dimension 2", "atom_style bond", "boundary f f p"});
    expect_error(s, "read_data " + file,
                 {"EpiCellGlobal-p", "read_data FILE ... fix p EpiCellGlobal-p EpiCellState",
                  "nofix"});
  }
  // the fixes defined in the writing run's order, and the other way round: the section's
  // columns follow the file's header lines, not the reading input's definitions
  for (const bool divide_first : {false, true}) {
    SCOPED_TRACE(divide_first ? "fix div defined before fix p" : "fix p defined first");
    LammpsSession s;
    s.cmds({"units micro", "dimension 2", "atom_style bond", "boundary f f p",
            "atom_modify map array", "region box block -30 30 -30 30 -0.5 0.5",
            "create_box 2 box bond/types 2 extra/bond/per/atom 2 extra/special/per/atom 6",
            "special_bonds lj 0.0 1.0 1.0", "bond_style epicell/membrane",
            "comm_modify cutoff 2.0", "timestep 0.005"});
    s.cmd("pair_style epicell/contact");
    const std::string divide = "fix div all epicell/divide 100 pressure p type * 100 0 0 0";
    if (divide_first) {    // fix div names fix p, which must exist: define p, div, then p again
      s.cmd(law);
      s.cmd(divide);
      s.cmd("unfix p");
    }
    s.cmd(law);
    if (!divide_first) s.cmd(divide);
    s.cmd("read_data " + file + " add append fix p EpiCellGlobal-p EpiCellState "
          "fix div EpiCellGlobal-div NULL");
    auto *atom = s.lmp()->atom;
    auto *div = EpiCell::find_fix(s.lmp()->modify, "div");
    ASSERT_EQ(EpiCell::find_fix(s.lmp()->modify, "div") == s.lmp()->modify->fix[0],
              divide_first);
    ASSERT_EQ(atom->natoms, static_cast<LAMMPS_NS::bigint>(saved.size()));
    double worst = 0.0;
    for (int i = 0; i < atom->nlocal; i++) {
      const auto &v = saved.at(atom->tag[i]);
      worst = std::max({worst, std::fabs(pressure_state(s, i)[0] - v[0]),
                        std::fabs(div->array_atom[i][1] - v[2]),
                        std::fabs(div->array_atom[i][2] - v[3])});
      EXPECT_EQ(pressure_state(s, i)[1], v[1]);
    }
    EXPECT_EQ(worst, 0.0) << "per-cell state read back";
    EXPECT_NEAR(s.energy(), pe_saved, 1e-9 * std::fabs(pe_saved));
    // the tissue clock went along: the next step ramps from where the saved run stopped
    s.cmds({"fix nve all nve", "fix 2d all enforce2d"});
    s.cmd("run 1 post no");
    EXPECT_NEAR(s.fix_value("p", 2), std::min(10.0 + 0.5 * 2001 * 0.005, 100.0), 1e-9);
  }
}

// A restart file's fix state is matched by fix ID: under another ID it would be dropped.
TEST(Restart, PressureFixUnderAnotherIdIsAnError)
{
  const std::string file = scratch_path("renamed.restart");
  {
    LammpsSession s;
    pressed_pair(s);
    s.cmd("run 100 post no");
    s.cmd("write_restart " + file);
  }
  LammpsSession s;
  s.cmd("read_restart " + file);
  expect_error(s, "fix grow all epicell/pressure law ramp type * 0 100 0.5",
               {"fix epicell/pressure", "with ID p, not grow", "define the fix with that ID"});
}

// The growth laws: what a daughter starts with, and one pressure for the whole tissue.
TEST(GrowthLaw, DaughtersStartAsTheLawSays)
{
  struct Case {
    std::string law;
    double expected_daughters;    // the pressure both daughters have right after division
  };
  // a soft cell divides at once (radius 6.5: area 131 > 100); its pressure at the division
  // (step 10) is P0 + rate * 10 dt = 20 + 0.05 under the ramps
  const double at_division = 20.0 + 1.0 * 10 * 0.005;
  for (const Case &c : {Case{"type * 20", 20.0}, Case{"law ramp type * 5 100 1.0", 5.0},
                        Case{"law inherit type * 20 100 1.0", at_division},
                        Case{"law tissue type * 20 100 1.0", at_division}}) {
    LammpsSession s;
    s.cmds(box_commands(40.0, 2, false));
    s.cmd("molecule big " + write_ring_molecule("big76", 76, 6.5, 2, kCellMass));
    s.cmd("create_atoms 0 single 0 0 0 mol big 1 units box");
    s.cmd("bond_coeff * 1000 " + std::to_string(rest_length(6.5, 76)));
    s.cmd("pair_style epicell/contact");
    s.cmd("pair_coeff * * 1e4 0.5 100 0.75 0");
    s.cmd("fix p all epicell/pressure " + c.law);
    s.cmd("fix div all epicell/divide 10 pressure p type * 100 0 0 0 seed 5");
    s.cmds({"fix nve all nve", "fix medium all viscous 100.0", "fix 2d all enforce2d"});
    s.cmd("run 10 post no");    // divides at step 10 (the ramp's mother then has 5.05)
    ASSERT_DOUBLE_EQ(s.fix_value("div", 3), 1.0) << c.law;
    EXPECT_NEAR(s.fix_value("p", 2), c.expected_daughters, 1e-9) << c.law;
    EXPECT_NEAR(s.fix_value("p", 3), c.expected_daughters, 1e-9) << c.law;
  }
}

TEST(GrowthLaw, TissuePressureIsOneValueForEveryLivingCellAtEveryStep)
{
  LammpsSession s;
  stiff_and_soft(s, -5.0, 0.0, 5.0, 0.0);
  s.cmd("fix p all epicell/pressure law tissue type * 10 60 2.0");
  s.cmds({"fix nve all nve", "fix medium all viscous 100.0", "fix 2d all enforce2d"});
  s.cmd("run 1000 post no");
  // the mean equals the largest: one pressure, min(P0 + rate t, Pmax)
  EXPECT_NEAR(s.fix_value("p", 2), 10.0 + 2.0 * 1000 * 0.005, 1e-9);
  EXPECT_NEAR(s.fix_value("p", 3), s.fix_value("p", 2), 1e-12);
  // a cell added now joins at the tissue's pressure, not at P0
  s.cmd("create_atoms 0 single 0 15 0 mol ring2_4000 4321 units box");
  s.cmd("run 1 post no");
  EXPECT_NEAR(s.fix_value("p", 1), 3.0, 0.0);
  EXPECT_NEAR(s.fix_value("p", 2), 10.0 + 2.0 * 1001 * 0.005, 1e-9);
  EXPECT_NEAR(s.fix_value("p", 3), s.fix_value("p", 2), 1e-12);
  s.cmd("run 10000 post no");
  EXPECT_NEAR(s.fix_value("p", 2), 60.0, 1e-12) << "capped at Pmax";
}

// The parameter file's constant pressure P (the default law) reaches every cell.
TEST(GrowthLaw, ConstantLawReadsPFromTheParameterFile)
{
  LammpsSession s;
  stiff_and_soft(s, -5.0, 0.0, 5.0, 0.0);
  s.cmd("fix p all epicell/pressure file " + params + " stiff soft");
  s.cmds({"fix nve all nve", "fix medium all viscous 100.0", "fix 2d all enforce2d"});
  s.cmd("run 100 post no");
  EXPECT_DOUBLE_EQ(s.fix_value("p", 2), 100.0);
  EXPECT_DOUBLE_EQ(s.fix_value("p", 3), 100.0);
}

// A blow-up is stopped at the first force evaluation that sees it, naming the cause and
// the remedy, before LAMMPS's own "Lost atoms" or non-numeric coordinates.
TEST(BlowUp, TooLargeATimeStepOrPressureIsDiagnosed)
{
  {
    LammpsSession s;
    pressed_pair(s, "type * 100");
    s.cmd("timestep 1.0");
    // stopped at the setup, before the first step leaves bond partners behind (LAMMPS
    // 4 Feb 2025 then stopped at "Bond atoms 1 2 missing" before any style saw the bond)
    expect_error(s, "run 200 post no", {"fix epicell/pressure", "in the first step of this run",
                                        "is blowing up", "Reduce the time step (now 1 us"});
  }
  {
    LammpsSession s;
    pressed_pair(s, "type * 1e6");
    expect_error(s, "run 2000 post no", {"is blowing up", "pressure"});
  }
}

// A soft cell above its membrane's critical pressure 2 K tan(pi/N) has no equilibrium and
// inflates until its bonds outgrow the ghost cutoff: LAMMPS then stopped with "Bond atoms
// missing", naming no cause (the blow-up check fired only at 10 rest lengths, 3.3 um,
// beyond the 2 um cutoff). The run stops before, naming the critical pressure.
TEST(BlowUp, ACellInflatingWithoutBoundIsNamedBeforeItsBondsGoMissing)
{
  LammpsSession s;
  s.cmds(box_commands(60.0, 2, false));
  add_cell(s, 2, 0.0, 0.0);
  s.cmd("bond_coeff * file " + params + " stiff soft");
  s.cmds({"pair_style epicell/contact self yes", "pair_coeff * * 1e4 0.5 100 0.75 0",
          "fix p all epicell/pressure type * 100.0", "fix nve all nve",
          "fix medium all viscous 100.0", "fix 2d all enforce2d"});
  expect_error(s, "run 400000 post no",
               {"cell 1", "near LAMMPS's ghost cutoff 2 um", "inflates without bound",
                "critical pressure 82.", "lower the pressure"});
}

// A time step above the friction limit m / (z mu) is reported before the run, with the
// limit and the remedy; at the scenes' steps (0.005 and 0.01 us at mu = 200, limit 0.0194
// us: bead mass 1000/76 pg, z = 2 sqrt(0.75^2 - 0.5^2) / l0 = 3.38) nothing is said.
TEST(BlowUp, ATimeStepAboveTheFrictionLimitIsReported)
{
  auto warned = [](double dt, double mu) {
    LammpsSession s;
    stiff_and_soft(s, -4.2, 0.0, 4.2, 0.5);
    s.cmd("comm_modify vel yes");
    s.cmd("pair_coeff * * 1e4 0.5 100 0.75 " + std::to_string(mu));
    s.cmds({"fix nve all nve", "fix 2d all enforce2d", "timestep " + std::to_string(dt)});
    const std::string log = scratch_path("friction_limit.log");
    s.cmd("log " + log);
    s.cmd("run 0 post no");
    s.cmd("log none");
    std::ifstream in(log);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return text;
  };
  const std::string over = warned(0.025, 200.0);
  // one warning, for the type pair with the shortest limit (here all three are equal)
  EXPECT_EQ(over.find("friction stability limit"), over.rfind("friction stability limit"));
  for (const char *needle : {"pair_style epicell/contact: timestep 0.025 us is above the friction "
                             "stability limit m / (z mu) = 0.0194",
                             "atom types 1 1", "z = 3.38", "use a timestep of at most 0.00973"})
    EXPECT_NE(over.find(needle), std::string::npos) << needle << "\n" << over;
  for (double dt : {0.005, 0.01})
    EXPECT_EQ(warned(dt, 200.0).find("friction stability limit"), std::string::npos) << dt;
  EXPECT_EQ(warned(0.025, 0.0).find("friction stability limit"), std::string::npos);
}

TEST(BadInput, ParameterFilesAndCoefficientsNameWhatIsMissing)
{
  const std::string file = scratch_path("partial.params");
  {
    std::FILE *fp = std::fopen(file.c_str(), "w");
    std::fputs("# UNITS: micro\ncell a radius 4\ncell a beads 76\n"
               "cell b K 1000\ncell b radius 4\npair a a kR 1e4\npair a a rR 0.5\n"
               "pair a a kA 100\ncell c K 1000\ncell c radius 4\ncell c beads 75.5\n", fp);
    std::fclose(fp);
  }
  LammpsSession s;
  s.cmds(box_commands(30.0, 1, false));
  expect_error(s, "bond_coeff * file " + file + " a", {"'a'", "key K (nN/um) or modulus"});
  expect_error(s, "bond_coeff * file " + file + " b", {"'b'", "radius (um) and beads"});
  expect_error(s, "bond_coeff * file " + file + " c", {"'c'", "whole number >= 3", "75.5"});
  s.cmd("pair_style epicell/contact");
  expect_error(s, "pair_coeff * * file " + file + " a", {"kA but no range rA", "pair a a rA"});
  expect_number_refused(s, "pair_coeff 1 1 1e400 0.5 100 0.75 0", "must be finite");
}

// A parameter file in micro units read under 'units real' ran without a word, its numbers
// taken as kcal/mol/A^2 and Angstrom; LAMMPS refuses a potential file whose UNITS: line
// is not the units in use, and so does every 'file' keyword here.
TEST(BadInput, AParameterFileInOtherUnitsIsRefused)
{
  LammpsSession s;
  auto lines = box_commands(30.0, 2, false);
  for (auto &line : lines)
    if (line == "units micro") line = "units real";
  s.cmds(lines);
  for (const std::string &command :
       {"bond_coeff * file " + params + " stiff soft", "fix p all epicell/pressure file " +
            params + " stiff soft"})
    expect_error(s, command, {"epicell2d.params has its values in units micro",
                              "'units real'", "use 'units micro'"});
  s.cmd("pair_style epicell/contact");
  expect_error(s, "pair_coeff * * file " + params + " stiff soft", {"units micro", "'units real'"});
}

TEST(BadInput, DeletingPartOfACellNamesTheRemedy)
{
  LammpsSession s;
  stiff_and_soft(s, -5.0, 0.0, 5.0, 0.0);
  s.cmd("fix p all epicell/pressure type * 50");
  s.cmd("group half id 1:30");
  s.cmd("delete_atoms group half bond yes");
  expect_error(s, "run 0 post no", {"cell 1", "delete whole cells", "mol yes"});
}

// Without 'bond yes' the survivors' bonds still name the deleted beads: LAMMPS stopped at
// "Bond atoms 76 1 missing". And a bond that no ring has (between two cells, or a third
// bond of a bead) was reported as a blow-up ("24.2 times its rest length ... reduce the
// time step"): both are named as what they are.
TEST(BadInput, BrokenTopologyIsNamedAsSuchNotAsABlowUp)
{
  {
    LammpsSession s;
    stiff_and_soft(s, -5.0, 0.0, 5.0, 0.0);
    s.cmd("fix p all epicell/pressure type * 50");
    s.cmd("group half id 20:40");
    s.cmd("delete_atoms group half");
    expect_error(s, "run 0 post no",
                 {"cell 1 has ring neighbours that no longer exist", "delete_atoms ... mol yes"});
  }
  {    // a bond between the two cells
    LammpsSession s;
    stiff_and_soft(s, -5.0, 0.0, 5.0, 0.0);
    s.cmd("fix p all epicell/pressure type * 50");
    s.cmd("create_bonds single/bond 1 20 96 special yes");
    expect_error(s, "run 0 post no", {"atom 20 (cell 1) has 3 bond partners", "delete_bonds"});
  }
  {    // a third bond of bead 1, to a bead of its own cell across the ring
    LammpsSession s;
    stiff_and_soft(s, -5.0, 0.0, 5.0, 0.0);
    s.cmd("fix p all epicell/pressure type * 50");
    s.cmd("create_bonds single/bond 1 1 38 special yes");
    expect_error(s, "run 0 post no", {"(cell 1) has 3 bond partners", "delete_bonds"});
  }
}

// A scene's friction from the command line, every other contact value from the file: one
// source for each value (the scenes used to repeat all five numbers).
TEST(ParameterFile, PairCoeffFileTakesOverridesAfterTheNames)
{
  LammpsSession s;
  s.cmds(box_commands(30.0, 2, false));
  s.cmd("pair_style epicell/contact");
  s.cmd("pair_coeff * * file " + params + " stiff soft mu 200 kR 2e4");
  int dim;
  auto **mu = static_cast<double **>(s.lmp()->force->pair->extract("mu", dim));
  auto **kr = static_cast<double **>(s.lmp()->force->pair->extract("kR", dim));
  auto **ra = static_cast<double **>(s.lmp()->force->pair->extract("rA", dim));
  EXPECT_DOUBLE_EQ(mu[1][2], 200.0);
  EXPECT_DOUBLE_EQ(mu[2][2], 200.0);
  EXPECT_DOUBLE_EQ(kr[1][1], 2e4);
  EXPECT_DOUBLE_EQ(ra[1][2], 0.75) << "not overridden: from the file";
  expect_error(s, "pair_coeff * * file " + params + " stiff soft gamma 3", {"'gamma'", "kR, rR"});
  expect_error(s, "pair_coeff * * file " + params + " stiff soft mu", {"'mu' needs a value"});
}

// change_box ... remap and minimize also re-sort the atoms at their setup (a minimizer also
// rebuilds the lists within one step): forces after change_box equal with and without
// LAMMPS's atom sorting, and the energy after minimize equals that of the same positions
// set up afresh from a data file.
TEST(SecondSetup, ChangeBoxAndMinimizeLeaveNoStaleRingNeighbours)
{
  std::map<LAMMPS_NS::tagint, std::array<double, 4>> boxed[2];
  const std::string file = scratch_path("minimized.data");
  double minimized = 0.0;
  for (int sorted = 0; sorted < 2; sorted++) {
    LammpsSession s;
    if (!sorted) s.cmd("atom_modify sort 0 0.0");
    pressed_pair(s, "type 1 100 type 2 40");
    s.cmd("run 0 post no");
    s.cmd("change_box all x scale 1.2 y scale 1.2 remap units box");
    s.cmd("run 0 post no");
    boxed[sorted] = beads_by_tag(s);
    if (sorted) {
      s.cmd("minimize 0.0 0.0 200 1000");
      minimized = s.energy();
      s.cmd("write_data " + file + " nofix");
    }
  }
  EXPECT_LT(measured("change_box: force difference sorted vs unsorted (nN)",
                     worst_difference(boxed[0], boxed[1], 2, 4)), 1e-8);
  LammpsSession fresh;
  fresh.cmds({"units micro", "dimension 2", "atom_style bond", "boundary f f p",
              "atom_modify map array", "special_bonds lj 0.0 1.0 1.0",
              "bond_style epicell/membrane", "pair_style epicell/contact",
              "read_data " + file + " extra/special/per/atom 6", "comm_modify cutoff 2.0",
              "pair_coeff * * 1e4 0.5 100 0.75 0",
              "fix p all epicell/pressure type 1 100 type 2 40"});
  EXPECT_LT(measured("minimize: relative energy difference to a fresh setup",
                     std::fabs(fresh.energy() - minimized) / std::fabs(minimized)), 1e-10);
}

// Under every growth law, with divisions on the way, a run split at a step that is not a
// division check equals the long run: the tissue clock and the mothers' pressures carry
// over the second setup.
TEST(GrowthLaw, ARunSplitInTwoEqualsTheLongRunUnderEveryLaw)
{
  for (const std::string law : {"type * 60", "law ramp type * 30 100 2.0",
                                "law inherit type * 30 100 2.0", "law tissue type * 30 100 2.0"}) {
    std::map<LAMMPS_NS::tagint, std::array<double, 4>> result[2];
    double pressure[2];
    for (int split = 0; split < 2; split++) {
      LammpsSession s;
      // the second setup's atom sort changes the summation order: round-off that a growing,
      // undamped tissue amplifies (0.01 um after 2000 steps at P = 60). Without it the split
      // run must be the long run to the last bit: that tests the state, not the chaos.
      s.cmd("atom_modify sort 0 0.0");
      s.cmds(box_commands(40.0, 2, true));
      add_cell(s, 1, -4.2, 0.0);
      add_cell(s, 2, 4.2, 0.5);
      s.cmd("bond_coeff * file " + params + " stiff soft");
      s.cmd("pair_style epicell/contact");
      s.cmd("pair_coeff * * 1e4 0.5 100 0.75 0");
      s.cmd("fix p all epicell/pressure " + law);
      s.cmds({"fix nve all nve", "fix 2d all enforce2d"});
      s.cmd("fix div all epicell/divide 100 pressure p type * 60 0 0 0 seed 9");
      // 1500 steps: undamped, the dividing pair gains kinetic energy at every division and
      // by step ~1900 stretches bonds tenfold (the blow-up check stops it)
      if (split) {
        s.cmd("run 850 post no");
        s.cmd("run 1500 upto post no");
      } else {
        s.cmd("run 1500 post no");
      }
      ASSERT_GE(s.fix_value("div", 3), 1.0) << law << ": a cell should have divided";
      result[split] = beads_by_tag(s);
      pressure[split] = s.fix_value("p", 2);
    }
    ASSERT_EQ(result[0].size(), result[1].size()) << law;
    EXPECT_EQ(pressure[0], pressure[1]) << law;
    EXPECT_LT(worst_difference(result[0], result[1], 0, 2), 1e-10) << law;
  }
}

// The tissue clock and the law go into restart files: a restarted run ramps on from where
// it stopped, and a restart under another law is refused.
TEST(GrowthLaw, TheTissueClockSurvivesARestart)
{
  const std::string file = scratch_path("tissue.restart");
  {
    LammpsSession s;
    pressed_pair(s, "law tissue type * 10 60 2.0");
    s.cmd("run 1000 post no");
    s.cmd("write_restart " + file);
  }
  {
    LammpsSession s;
    s.cmd("read_restart " + file);
    expect_error(s, "fix p all epicell/pressure law ramp type * 10 60 2.0",
                 {"saved with law tissue", "defined with law ramp"});
  }
  LammpsSession s;
  s.cmd("read_restart " + file);
  s.cmd("fix p all epicell/pressure law tissue type * 10 60 2.0");
  s.cmds({"fix nve all nve", "fix 2d all enforce2d"});
  s.cmd("run 1 post no");
  EXPECT_NEAR(s.fix_value("p", 2), 10.0 + 2.0 * 1001 * 0.005, 1e-9);
}

// The model is 2D. In a 3d box with a periodic z the pair counted each bead's own z image
// as a contact (energy 189,996 instead of -3.708 for this pair) without a word: every
// style refuses 'dimension 3' at its init, naming itself and the remedy.
TEST(BadInput, EveryStyleRefusesDimension3)
{
  const auto scene = [](LammpsSession &s, bool membrane) {
    auto lines = box_commands(30.0, 2, false);
    for (auto &line : lines) {
      if (line == "dimension 2") line = "dimension 3";
      if (!membrane && line == "bond_style epicell/membrane") line = "bond_style harmonic";
    }
    s.cmds(lines);
    add_cell(s, 1, -4.2, 0.0);
    add_cell(s, 2, 4.2, 0.5);
    s.cmd(membrane ? "bond_coeff * file " + params + " stiff soft" : "bond_coeff * 100.0 0.33");
  };
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"pair_style zero 1.0", "pair_coeff * *"}, "bond_style epicell/membrane"},
      {{"pair_style epicell/contact", "pair_coeff * * 1e4 0.5 100 0.75 0"},
       "pair_style epicell/contact"},
      {{"fix medium all epicell/medium type * 100.0"}, "fix epicell/medium"},
      {{"compute c all epicell/cell"}, "compute epicell/cell"},
      {{"compute c all epicell/strain"}, "compute epicell/strain"},
  };
  for (size_t k = 0; k < cases.size(); k++) {
    SCOPED_TRACE(cases[k].second);
    LammpsSession s;
    scene(s, k == 0);
    if (k > 1) s.cmds({"pair_style zero 1.0", "pair_coeff * *"});
    s.cmds(cases[k].first);
    expect_error(s, "run 0 post no", {cases[k].second, "dimension 3", "'dimension 2'"});
  }
  {    // fix epicell/pressure refuses at once (fix epicell/divide and compute epicell/contact
       // need it or the pair, so they never get this far; they check all the same)
    LammpsSession s;
    scene(s, false);
    expect_error(s, "fix p all epicell/pressure type * 100", {"fix epicell/pressure", "dimension 3"});
  }
}

// A cell that create_atoms inserts got mother 0 (create_atoms gives the fixes a new atom
// before its molecule ID), and after delete_atoms or create_atoms on the step of the last
// output, the living-cell count was the old one (24 while f_p[1] said 19).
TEST(Division, CellsInsertedOrDeletedBetweenRunsAreTheirOwnMothersAndCounted)
{
  LammpsSession s;
  pressed_pair(s);
  s.cmd("fix div all epicell/divide 100 pressure p type * 100 0 0 0");
  s.cmd("run 10 post no");
  ASSERT_EQ(s.fix_value("div", 1), 2.0);    // read (and kept) at this step
  add_cell(s, 1, 0.0, 15.0);
  s.cmd("run 0 post no");
  EXPECT_EQ(s.fix_value("div", 1), 3.0);
  EXPECT_EQ(s.fix_value("div", 1), s.fix_value("p", 1));
  auto *atom = s.lmp()->atom;
  auto *div = EpiCell::find_fix(s.lmp()->modify, "div");
  int inserted = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    EXPECT_EQ(div->array_atom[i][LAMMPS_NS::FixEpiCellDivide::MOTHER], atom->molecule[i])
        << "atom " << atom->tag[i];
    inserted += atom->molecule[i] == 3;
  }
  EXPECT_EQ(inserted, 76);
  s.cmd("group gone molecule 1");
  s.cmd("delete_atoms group gone mol yes bond yes");
  s.cmd("run 0 post no");
  EXPECT_EQ(s.fix_value("div", 1), 2.0);
  EXPECT_EQ(s.fix_value("div", 1), s.fix_value("p", 1));
}

// Cells that a data file places overlapping were never reported: their membranes stayed
// crossed (35 beads of each inside the other after 3000 steps) and both counted their full
// areas. The setup warns, naming the cells; cells that only touch are not named.
TEST(BadInput, CellsPlacedOverlappingAreNamedAtSetup)
{
  const auto setup_log = [](double gap) {
    LammpsSession s;
    stiff_and_soft(s, -gap / 2, 0.0, gap / 2, 0.0);
    s.cmds({"fix p all epicell/pressure type * 50", "fix nve all nve", "fix 2d all enforce2d"});
    const std::string log = scratch_path("overlap.log");
    s.cmd("log " + log);
    s.cmd("run 0 post no");
    s.cmd("log none");
    std::ifstream in(log);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  const std::string overlapping = setup_log(6.0);    // radius 4: the rings cross twice
  EXPECT_NE(overlapping.find("the membranes of cells 1 and 2 cross at the setup"),
            std::string::npos)
      << overlapping;
  for (double gap : {8.4, 12.0})
    EXPECT_EQ(setup_log(gap).find("membranes of cells"), std::string::npos) << gap;
}

