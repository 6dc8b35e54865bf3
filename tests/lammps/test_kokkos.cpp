// pair_style epicell/contact/kk (KOKKOS, LAMMPS run with -k on -sf kk) against the plain
// styles: forces, energy, pressure and contact tallies to round-off, and the same divisions
// and trajectory over a growing run in which the KOKKOS atom style, integrator and
// enforce2d run next to the host fixes of the plugin.
#include "variant_compare.h"

#include "fix.h"
#include "force.h"
#include "pair.h"

#include <gtest/gtest.h>

using namespace EpiCell::Test;

#ifdef EPICELL_HAVE_KOKKOS

namespace {
const std::vector<std::string> kokkos_switches = {"-k", "on", "-sf", "kk"};
}

TEST(Kokkos, TheKkPairGivesThePlainForcesEnergyVirialAndContacts)
{
  Evaluation plain, kokkos;
  {
    LammpsSession s;
    sliding_cluster(s);
    plain = evaluate_cluster(s, "plain");
  }
  {
    LammpsSession s(kokkos_switches);
    sliding_cluster(s);
    kokkos = evaluate_cluster(s, "kokkos");
    EXPECT_STREQ(s.lmp()->force->pair_style, "epicell/contact/kk");
    EXPECT_STREQ(s.lmp()->atom->atom_style, "bond/kk");
  }
  expect_same_evaluation(plain, kokkos, "kokkos");
}

TEST(Kokkos, AGrowingRunMakesTheSameDivisionsUnderKokkos)
{
  Growth plain, kokkos;
  {
    LammpsSession s;
    sliding_cluster(s);
    plain = grow_cluster(s);
  }
  {
    LammpsSession s(kokkos_switches);
    sliding_cluster(s);
    kokkos = grow_cluster(s);
    EXPECT_STREQ(s.lmp()->modify->fix[s.lmp()->modify->find_fix("nve")]->style, "nve/kk");
  }
  expect_same_growth(plain, kokkos, "kokkos");
}

TEST(Kokkos, TheKkPairWithoutKokkosSaysHowToEnableIt)
{
  LammpsSession s;
  s.cmds(box_commands(20.0, 1, true));
  expect_error(s, "pair_style epicell/contact/kk", {"KOKKOS is not enabled", "-k on"});
}

#else
TEST(Kokkos, BuiltWithoutTheKkStyles)
{
  GTEST_SKIP() << "EPICELL_KOKKOS is off: LAMMPS has no KOKKOS package";
}
#endif
