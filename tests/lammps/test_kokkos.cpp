/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// pair_style epicell/contact/kk and fix epicell/medium/kk (KOKKOS, LAMMPS run with -k on -sf
// kk) against the plain styles: forces, energy, pressure and contact tallies to round-off,
// and the same divisions and trajectory over a growing run in which the KOKKOS atom style,
// integrator and enforce2d run next to the host fixes of the plugin.
#include "variant_compare.h"

#include "fix.h"
#include "force.h"
#include "pair.h"

#include <gtest/gtest.h>

#include <map>

using namespace EpiCell::Test;

#ifdef EPICELL_HAVE_KOKKOS

namespace {
// the kokkos package's neighbour lists on one host thread: half (its default there: the
// pair's half-list loop) and full (the loop a GPU runs)
const std::map<std::string, std::vector<std::string>> kokkos_switches = {
    {"half", {"-k", "on", "-sf", "kk"}},
    {"full", {"-k", "on", "-sf", "kk", "-pk", "kokkos", "neigh", "full"}}};

// The plain styles' result of `run` on the sliding cluster: what each test compares to.
template <class Run> auto plain_result(Run run)
{
  LammpsSession s;
  sliding_cluster(s);
  return run(s);
}
}    // namespace

TEST(Kokkos, TheKkPairGivesThePlainForcesEnergyVirialAndContacts)
{
  const Evaluation plain =
      plain_result([](LammpsSession &s) { return evaluate_cluster(s, "plain"); });
  for (const auto &list : kokkos_switches) {
    SCOPED_TRACE(list.first + " neighbour list");
    LammpsSession s(list.second);
    sliding_cluster(s);
    const Evaluation kokkos = evaluate_cluster(s, "kokkos_" + list.first);
    EXPECT_STREQ(s.lmp()->force->pair_style, "epicell/contact/kk");
    EXPECT_STREQ(s.lmp()->atom->atom_style, "bond/kk");
    expect_same_evaluation(plain, kokkos, "kokkos_" + list.first);
  }
}

TEST(Kokkos, AGrowingRunMakesTheSameDivisionsUnderKokkos)
{
  const Growth plain = plain_result([](LammpsSession &s) { return grow_cluster(s); });
  for (const auto &list : kokkos_switches) {
    SCOPED_TRACE(list.first + " neighbour list");
    LammpsSession s(list.second);
    sliding_cluster(s);
    const Growth kokkos = grow_cluster(s);
    EXPECT_STREQ(s.lmp()->modify->fix[s.lmp()->modify->find_fix("nve")]->style, "nve/kk");
    EXPECT_STREQ(s.lmp()->modify->fix[s.lmp()->modify->find_fix("medium")]->style,
                 "epicell/medium/kk");
    expect_same_growth(plain, kokkos, "kokkos_" + list.first);
  }
}

// The paths a run takes through the /kk styles besides a plain run: a second setup (the
// run split in two), displace_atoms between the parts (every bead moved by one box period,
// so across the periodic boundary and back to its wrapped place), and atom sorting every
// 100 steps. Each gives the plain styles' run in one piece: the same divisions, positions
// to 1e-6 um when split (fix viscous's setup drag uses the full-step velocity: the jump
// Divide.ARunSplitInTwoMakesTheSameDivisionsAndDeaths measures for the plain styles) and
// to round-off when sorted.
TEST(Kokkos, SplitRunsDisplaceAtomsAndSortingGiveThePlainRun)
{
  const Growth plain = plain_result([](LammpsSession &s) { return grow_cluster(s); });
  const auto nothing = [](LammpsSession &) {};
  const auto displace = [](LammpsSession &s) {
    s.cmd("displace_atoms all move 80.0 0.0 0.0 units box");
  };
  {
    LammpsSession s(kokkos_switches.at("half"));
    sliding_cluster(s);
    expect_same_growth(plain, grow_cluster(s, nothing), "kokkos_split", 1e-6);
  }
  {
    LammpsSession s(kokkos_switches.at("half"));
    sliding_cluster(s);
    expect_same_growth(plain, grow_cluster(s, displace), "kokkos_displace", 1e-6);
  }
  {
    LammpsSession s(kokkos_switches.at("half"));
    sliding_cluster(s);
    s.cmd("atom_modify sort 100 2.0");
    expect_same_growth(plain, grow_cluster(s), "kokkos_sorted");
  }
}

TEST(Kokkos, TheKkStylesWithoutKokkosSayHowToEnableIt)
{
  LammpsSession s;
  s.cmds(box_commands(20.0, 1, true));
  expect_error(s, "pair_style epicell/contact/kk", {"KOKKOS is not enabled", "-k on"});
  expect_error(s, "fix m all epicell/medium/kk type * 100.0", {"KOKKOS is not enabled", "-k on"});
}

#else
TEST(Kokkos, BuiltWithoutTheKkStyles)
{
  GTEST_SKIP() << "EPICELL_KOKKOS is off: LAMMPS has no KOKKOS package";
}
#endif
