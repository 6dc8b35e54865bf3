// The /omp styles (bond epicell/membrane/omp, pair epicell/contact/omp, fix
// epicell/pressure/omp, fix epicell/medium/omp) on 2 threads against the serial styles: forces, energy, virial and
// contact tallies to round-off, and the same divisions and trajectory over a growing run.
#include "cell_scene.h"

#include "atom.h"
#include "bond.h"
#include "fix.h"
#include "force.h"
#include "modify.h"
#include "compat/epicell_compat.h"
#include "compute.h"
#include "pair.h"
#include "update.h"

#include <gtest/gtest.h>

#include <cstring>
#include <map>

using namespace EpiCell::Test;

#ifdef EPICELL_HAVE_OMP

namespace {

const std::string params = std::string(EPICELL_POTENTIALS) + "/epicell2d.params";

// Seven cells (a soft one inside a hexagon of stiff and soft ones), pressed, sliding, with
// friction and self-repulsion on; `omp`: the same with 2 threads and suffix omp.
void cluster(LammpsSession &s, bool omp)
{
  if (omp) s.cmds({"package omp 2", "suffix omp"});
  s.cmds(box_commands(40.0, 2, true));
  s.cmd("special_bonds lj 0.0 0.0 0.0");
  add_cell(s, 2, 0.0, 0.0);
  for (int k = 0; k < 6; k++)
    add_cell(s, 1 + k % 2, 8.3 * std::cos(k * M_PI / 3), 8.3 * std::sin(k * M_PI / 3));
  s.cmd("bond_coeff * file " + params + " stiff soft");
  s.cmd("pair_style epicell/contact self yes");
  s.cmd("pair_coeff * * file " + params + " stiff soft mu 200.0");
  s.cmd("comm_modify vel yes cutoff 2.0");
  s.cmd("fix p all epicell/pressure file " + params + " stiff soft");
  s.cmd("fix_modify p virial yes");
  s.cmd("fix 2d all enforce2d");
  s.cmd("thermo_style custom step pe press");
  jiggle(s, 0.12, 7);
  stir(s);
}

std::map<LAMMPS_NS::tagint, std::array<double, 4>> by_tag(LammpsSession &s)
{
  auto *atom = s.lmp()->atom;
  std::map<LAMMPS_NS::tagint, std::array<double, 4>> out;
  for (int i = 0; i < atom->nlocal; i++)
    out[atom->tag[i]] = {atom->f[i][0], atom->f[i][1], atom->x[i][0], atom->x[i][1]};
  return out;
}

}    // namespace

TEST(Omp, ThreadedStylesGiveTheSerialForcesEnergyVirialAndContacts)
{
  std::map<bool, std::map<LAMMPS_NS::tagint, std::array<double, 4>>> f;
  std::map<bool, std::array<double, 2>> thermo;
  // compute epicell/contact rows (cell1, cell2, contacts, F_conservative x y, F_friction x y)
  std::map<bool, std::map<std::pair<int, int>, std::vector<double>>> tally;
  for (bool omp : {false, true}) {
    LammpsSession s;
    cluster(s, omp);
    s.cmd("compute contact all epicell/contact");
    // a dump schedules the tally of the evaluation at step 0
    s.cmd("dump d all local 100 " + scratch_path(omp ? "omp.dump" : "serial.dump") +
          " c_contact[1] c_contact[2]");
    s.cmd("run 0 post no");
    auto *c = EpiCell::find_compute(s.lmp()->modify, "contact");
    ASSERT_NE(c, nullptr);
    if (c->invoked_local != s.lmp()->update->ntimestep) c->compute_local();
    for (int r = 0; r < c->size_local_rows; r++) {
      const double *row = c->array_local[r];
      tally[omp][{int(row[0]), int(row[1])}] = std::vector<double>(row + 2, row + c->size_local_cols);
    }
    s.cmd("undump d");
    if (omp) {
      EXPECT_STREQ(s.lmp()->force->pair_style, "epicell/contact/omp");
      EXPECT_STREQ(s.lmp()->force->bond_style, "epicell/membrane/omp");
      EXPECT_STREQ(s.lmp()->modify->fix[s.lmp()->modify->find_fix("p")]->style,
                   "epicell/pressure/omp");
    }
    f[omp] = by_tag(s);
    thermo[omp] = {s.thermo("pe"), s.thermo("press")};
  }
  double fmax = 0.0, worst = 0.0;
  for (const auto &kv : f[false])
    for (int d = 0; d < 2; d++) {
      fmax = std::max(fmax, std::fabs(kv.second[d]));
      worst = std::max(worst, std::fabs(kv.second[d] - f[true].at(kv.first)[d]));
    }
  ASSERT_GT(fmax, 100.0) << "the cells press and slide";
  EXPECT_LT(measured("omp_force_difference", worst / fmax), 1e-12);
  for (int k = 0; k < 2; k++)
    EXPECT_NEAR(thermo[true][k], thermo[false][k], 1e-10 * std::fabs(thermo[false][k])) << k;
  // the same cell pairs in contact, each with the same bead contacts and force sums
  ASSERT_GE(tally[false].size(), 6u) << "the ring of six touches the centre cell";
  ASSERT_EQ(tally[true].size(), tally[false].size());
  for (const auto &kv : tally[false]) {
    const auto &mine = tally[true].at(kv.first);
    for (size_t d = 0; d < mine.size(); d++) EXPECT_NEAR(mine[d], kv.second[d], 1e-9 * fmax) << d;
  }
}

TEST(Omp, AGrowingRunMakesTheSameDivisionsOnThreads)
{
  std::map<bool, std::map<LAMMPS_NS::tagint, std::array<double, 4>>> end;
  std::map<bool, double> divisions;
  for (bool omp : {false, true}) {
    LammpsSession s;
    cluster(s, omp);
    s.cmd("fix div all epicell/divide 100 pressure p file " + params + " stiff soft");
    s.cmds({"fix nve all nve", "fix medium all epicell/medium file " + params + " stiff soft"});
    if (omp)
      EXPECT_STREQ(s.lmp()->modify->fix[s.lmp()->modify->find_fix("medium")]->style,
                   "epicell/medium/omp");
    s.cmd("run 3000 post no");
    divisions[omp] = s.fix_value("div", 3);
    end[omp] = by_tag(s);
  }
  EXPECT_GT(divisions[false], 0.0) << "soft cells divided";
  EXPECT_EQ(divisions[true], divisions[false]);
  ASSERT_EQ(end[true].size(), end[false].size());
  double worst = 0.0;
  for (const auto &kv : end[false])
    for (int d = 2; d < 4; d++)
      worst = std::max(worst, std::fabs(kv.second[d] - end[true].at(kv.first)[d]));
  EXPECT_LT(measured("omp_position_difference_um", worst), 1e-8);
}

#else
TEST(Omp, BuiltWithoutTheOmpStyles)
{
  GTEST_SKIP() << "EPICELL_OMP is off: LAMMPS has no OPENMP package";
}
#endif
