/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// The /omp styles (bond epicell/membrane/omp, pair epicell/contact/omp, fix
// epicell/pressure/omp, fix epicell/medium/omp) on 2 threads against the serial styles: forces, energy, virial and
// contact tallies to round-off, and the same divisions and trajectory over a growing run.
#include "variant_compare.h"

#include "bond.h"
#include "fix.h"
#include "force.h"
#include "pair.h"

#include <gtest/gtest.h>

#include <cstring>

using namespace EpiCell::Test;

#ifdef EPICELL_HAVE_OMP

namespace {
const std::vector<std::string> omp_switches = {"package omp 2", "suffix omp"};
}

TEST(Omp, ThreadedStylesGiveTheSerialForcesEnergyVirialAndContacts)
{
  Evaluation plain, threads;
  {
    LammpsSession s;
    sliding_cluster(s);
    plain = evaluate_cluster(s, "serial");
  }
  {
    LammpsSession s;
    s.cmds(omp_switches);
    sliding_cluster(s);
    threads = evaluate_cluster(s, "omp");
    EXPECT_STREQ(s.lmp()->force->pair_style, "epicell/contact/omp");
    EXPECT_STREQ(s.lmp()->force->bond_style, "epicell/membrane/omp");
    EXPECT_STREQ(s.lmp()->modify->fix[s.lmp()->modify->find_fix("p")]->style,
                 "epicell/pressure/omp");
  }
  expect_same_evaluation(plain, threads, "omp");
}

TEST(Omp, AGrowingRunMakesTheSameDivisionsOnThreads)
{
  Growth plain, threads;
  {
    LammpsSession s;
    sliding_cluster(s);
    plain = grow_cluster(s);
  }
  {
    LammpsSession s;
    s.cmds(omp_switches);
    sliding_cluster(s);
    threads = grow_cluster(s);
    EXPECT_STREQ(s.lmp()->modify->fix[s.lmp()->modify->find_fix("medium")]->style,
                 "epicell/medium/omp");
  }
  expect_same_growth(plain, threads, "omp");
}

#else
TEST(Omp, BuiltWithoutTheOmpStyles)
{
  GTEST_SKIP() << "EPICELL_OMP is off: LAMMPS has no OPENMP package";
}
#endif
