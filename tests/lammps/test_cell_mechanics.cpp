/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// Membrane springs and internal pressure: forces are exact gradients of the energy,
// an isolated cell obeys the discrete Laplace law, and fix nve conserves energy.
#include "cell_scene.h"

#include "atom.h"
#include "domain.h"
#include "geometry/ring_geometry.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace EpiCell::Test;

namespace {

void one_cell(LammpsSession &s, double K, double P, bool periodic, double x = 0.0)
{
  s.cmds(box_commands(30.0, 1, periodic));
  add_cell(s, 1, x, 0.0);
  s.cmd("bond_coeff 1 " + std::to_string(K) + " " + std::to_string(rest_length()));
  s.cmd("fix p all epicell/pressure type 1 " + std::to_string(P));
  s.cmd("fix 2d all enforce2d");
  s.cmd("thermo_style custom step pe ke etotal f_p f_p[1] f_p[4]");
}

// Relaxes a cell in its medium until its area (fix p's vector value 4) stops changing to
// `tolerance` of `expected`; returns the area.
double settled_area(LammpsSession &s, double expected, double tolerance)
{
  double area = 0.0, last = -1.0;
  for (int block = 0; block < 400 && std::fabs(area - last) > tolerance * expected; block++) {
    last = area;
    s.cmd("run 2000 post no");
    area = s.fix_value("p", 4);
  }
  return area;
}

}    // namespace

TEST(CellMechanics, ForcesAreMinusTheEnergyGradientOnADeformedRing)
{
  LammpsSession s;
  one_cell(s, 1000.0, 37.0, false);
  jiggle(s, 0.08, 7);
  EXPECT_LT(measured("gradient_error", gradient_error(s, 1.0e-5)), 1.0e-6);
}

TEST(CellMechanics, ForcesAreExactGradientsAcrossAPeriodicBoundary)
{
  LammpsSession s;
  one_cell(s, 4000.0, 120.0, true, 28.5);    // the ring straddles x = +-30
  jiggle(s, 0.08, 11);
  EXPECT_LT(measured("gradient_error", gradient_error(s, 1.0e-5)), 1.0e-6);
}

TEST(CellMechanics, PressureEnergyIsMinusPTimesTheShoelaceAreaAcrossPeriodicImages)
{
  LammpsSession s;
  one_cell(s, 4000.0, 50.0, true, 29.0);
  s.cmd("bond_coeff 1 0.0 " + std::to_string(rest_length()));
  jiggle(s, 0.05, 3);
  s.cmd("run 0 post no");
  // the unwrapped ring, in tag order (= counter-clockwise by the cell convention)
  auto *atom = s.lmp()->atom;
  std::vector<EpiCell::Ring::Vec2> ring(atom->natoms);
  for (int i = 0; i < atom->nlocal; i++) {
    double xu[3];
    s.lmp()->domain->unmap(atom->x[i], atom->image[i], xu);
    ring[atom->tag[i] - 1] = {xu[0], xu[1]};
  }
  const double area = EpiCell::Ring::signed_area(ring);
  EXPECT_NEAR(s.fix_value("p", 4), area, 1e-9 * area);
  EXPECT_NEAR(s.thermo("pe"), -50.0 * area, 1e-9 * 50.0 * area);
  EXPECT_NEAR(s.fix_value("p", 1), 1.0, 0.0);
}

struct LaplaceCase {
  double K, P;
};
void PrintTo(const LaplaceCase &c, std::ostream *os)
{
  *os << "K=" << c.K << " P=" << c.P;
}

class LaplaceLaw : public ::testing::TestWithParam<LaplaceCase> {};

// An isolated cell at constant pressure in a viscous medium settles to the regular
// polygon whose bond tension balances the pressure: R = K l0 / (2K sin(pi/N) - P cos(pi/N)).
TEST_P(LaplaceLaw, IsolatedCellSettlesToTheDiscreteLaplaceRadius)
{
  const auto c = GetParam();
  LammpsSession s;
  one_cell(s, c.K, c.P, false);
  s.cmd("fix nve all nve");
  s.cmd("fix medium all viscous 100.0");
  const double l0 = rest_length();
  const double R = EpiCell::Ring::laplace_radius(c.K, l0, kBeads, c.P);
  const double expected = EpiCell::Ring::regular_area(kBeads, R);
  // relax until the area stops changing (slow near the critical pressure)
  const double area = settled_area(s, expected, 1e-7);
  measured("relative_area_error", std::fabs(area - expected) / expected);
  EXPECT_NEAR(area, expected, 0.005 * expected) << "K=" << c.K << " P=" << c.P;
  EXPECT_NEAR(area, expected, 1e-4 * expected) << "K=" << c.K << " P=" << c.P;
}

INSTANTIATE_TEST_SUITE_P(StiffAndSoft, LaplaceLaw,
                         ::testing::Values(LaplaceCase{1000.0, 10.0}, LaplaceCase{1000.0, 24.2},
                                           LaplaceCase{1000.0, 60.0}, LaplaceCase{4000.0, 50.0},
                                           LaplaceCase{4000.0, 100.0},
                                           LaplaceCase{4000.0, 250.0}),
                         [](const auto &info) {
                           return "K" + std::to_string(int(info.param.K)) + "_P" +
                               std::to_string(int(info.param.P * 10)) + "tenths";
                         });

// The paper's calibration: a stiff cell at P_max = 100 reaches ~103 um^2 (just past
// A_div = 100), and a soft cell passes A_div at P ~ 24 and has no equilibrium above
// P = 2K tan(pi/N) ~ 83 nN/um.
TEST(CellMechanics, StartingParametersMeetTheModelConditions)
{
  const double l0 = rest_length();
  const double stiff = EpiCell::Ring::regular_area(
      kBeads, EpiCell::Ring::laplace_radius(4000.0, l0, kBeads, 100.0));
  EXPECT_NEAR(stiff, 103.1, 0.1);
  const double soft = EpiCell::Ring::regular_area(
      kBeads, EpiCell::Ring::laplace_radius(1000.0, l0, kBeads, 24.2));
  EXPECT_NEAR(soft, 100.3, 0.1);
  EXPECT_NEAR(2.0 * 1000.0 * std::tan(M_PI / kBeads), 82.7, 0.1);
}

TEST(CellMechanics, AboveTheCriticalPressureTheCellInflatesWithoutBound)
{
  LammpsSession s;
  const double K = 1000.0;
  const double pc = 2.0 * K * std::tan(M_PI / kBeads);
  one_cell(s, K, 1.1 * pc, false);
  s.cmd("fix nve all nve");
  s.cmd("fix medium all viscous 100.0");
  s.cmd("comm_modify cutoff 4.0");
  s.cmd("run 0 post no");
  const double a0 = s.fix_value("p", 4);
  double last = a0;
  for (int block = 0; block < 40 && last < 4.0 * a0; block++) {
    s.cmd("run 500 post no");
    const double a = s.fix_value("p", 4);
    EXPECT_GT(a, last) << "block " << block;
    last = a;
  }
  EXPECT_GT(last, 4.0 * a0) << "a pressure above 2K tan(pi/N) has no equilibrium";
}

// Velocity Verlet with constant pressure and no damping conserves
// E_kin + E_bond - sum P A (the fix's energy is in pe through fix_modify energy yes).
TEST(CellMechanics, NveConservesKineticPlusBondMinusPressureEnergy)
{
  LammpsSession s;
  one_cell(s, 4000.0, 100.0, true, 27.0);
  jiggle(s, 0.02, 5);
  s.cmd("fix nve all nve");
  s.cmd("run 0 post no");
  const double e0 = s.thermo("etotal");
  const double pe0 = s.thermo("pe");
  double worst = 0.0, kemax = 0.0, early = 0.0, late = 0.0;
  for (int block = 0; block < 100; block++) {
    s.cmd("run 100 post no");
    const double e = s.thermo("etotal");
    worst = std::max(worst, std::fabs(e - e0));
    kemax = std::max(kemax, s.thermo("ke"));
    if (block < 20) early += e / 20;
    if (block >= 80) late += e / 20;
  }
  EXPECT_GT(kemax, 1e-4 * std::fabs(pe0)) << "the ring should vibrate";
  EXPECT_LT(measured("energy_error_over_E0", worst / std::fabs(e0)), 1.0e-4);
  measured("energy_drift_over_kemax", std::fabs(late - early) / kemax);
  EXPECT_LT(worst / kemax, 1.0e-2) << "error relative to the vibrational energy";
  EXPECT_LT(std::fabs(late - early) / kemax, 1.0e-3) << "secular drift";
}

// ---- law area: P_c = P (Aref / A_c)^alpha, the gradient of U_c = -P Aref g(A_c / Aref) ----

namespace {

void one_area_cell(LammpsSession &s, double K, double P, double aref, double alpha,
                   bool periodic, double x = 0.0)
{
  s.cmds(box_commands(30.0, 1, periodic));
  add_cell(s, 1, x, 0.0);
  s.cmd("bond_coeff 1 " + std::to_string(K) + " " + std::to_string(rest_length()));
  s.cmd("fix p all epicell/pressure law area type 1 " + std::to_string(P) + " " +
        std::to_string(aref) + " " + std::to_string(alpha));
  s.cmd("fix 2d all enforce2d");
  s.cmd("thermo_style custom step pe ke etotal f_p f_p[1] f_p[2] f_p[4]");
}

// The free ring's area under law area with Aref its rest area: where the pressure at its own
// area meets the discrete Laplace law, A = regular_area(N, laplace_radius(K, l0, N,
// P (Aref/A)^alpha)), by bisection (the difference changes sign once above the rest area).
double area_law_equilibrium(double K, double P, double alpha)
{
  const double l0 = rest_length();
  const double rest = EpiCell::Ring::regular_area(kBeads, l0 / (2.0 * std::sin(M_PI / kBeads)));
  double lo = rest, hi = 40.0 * rest;
  for (int k = 0; k < 200; k++) {
    const double mid = 0.5 * (lo + hi);
    const double r = EpiCell::Ring::regular_area(
        kBeads, EpiCell::Ring::laplace_radius(K, l0, kBeads, P * std::pow(rest / mid, alpha)));
    (r > mid && r > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double area_energy(double P, double aref, double alpha, double area)
{
  const double u = area / aref;
  return -P * aref * (alpha == 1.0 ? std::log(u) : (std::pow(u, 1.0 - alpha) - 1.0) / (1.0 - alpha));
}

}    // namespace

TEST(CellMechanics, AreaLawForcesAreMinusTheEnergyGradient)
{
  for (const double alpha : {0.5, 1.0, 2.0}) {
    LammpsSession s;
    one_area_cell(s, 1000.0, 90.0, 40.0, alpha, alpha == 1.0, alpha == 1.0 ? 28.5 : 0.0);
    jiggle(s, 0.08, 7);
    EXPECT_LT(measured("gradient_error", gradient_error(s, 1.0e-5)), 1.0e-6) << "alpha " << alpha;
  }
}

TEST(CellMechanics, AreaLawEnergyAndPressureFollowTheCellsArea)
{
  LammpsSession s;
  one_area_cell(s, 4000.0, 140.0, 60.0, 0.5, true, 29.0);
  s.cmd("bond_coeff 1 0.0 " + std::to_string(rest_length()));
  jiggle(s, 0.05, 3);
  s.cmd("run 0 post no");
  const double area = s.fix_value("p", 4);
  EXPECT_NEAR(s.thermo("pe"), area_energy(140.0, 60.0, 0.5, area), 1e-9 * 140.0 * area);
  // the cell's pressure (the fix's mean over cells) is P (Aref / A)^alpha
  EXPECT_NEAR(s.fix_value("p", 2), 140.0 * std::sqrt(60.0 / area), 1e-9 * 140.0);
}

// An isolated cell settles where its pressure at its own area meets the discrete Laplace
// law: A = regular_area(N, laplace_radius(K, l0, N, P (Aref/A)^alpha)), solved by bisection.
// At alpha = 1/2 and Aref the ring's rest area, a pressure far above the constant law's
// critical 2K tan(pi/N) still has an equilibrium.
TEST(CellMechanics, AreaLawCellSettlesAtItsAnalyticEquilibrium)
{
  const double rest =
      EpiCell::Ring::regular_area(kBeads, rest_length() / (2.0 * std::sin(M_PI / kBeads)));
  struct Case {
    double K, P, alpha;
  };
  for (const Case c : {Case{1000.0, 143.3, 0.5}, Case{4000.0, 143.3, 0.5}, Case{1000.0, 60.0, 1.0}}) {
    const double expected = area_law_equilibrium(c.K, c.P, c.alpha);
    LammpsSession s;
    one_area_cell(s, c.K, c.P, rest, c.alpha, false);
    s.cmd("fix nve all nve");
    s.cmd("fix medium all viscous 100.0");
    s.cmd("comm_modify cutoff 8.0");
    const double area = settled_area(s, expected, 1e-8);
    measured("relative_area_error", std::fabs(area - expected) / expected);
    EXPECT_NEAR(area, expected, 1e-4 * expected) << "K=" << c.K << " P=" << c.P << " alpha=" << c.alpha;
  }
}

// The free equilibria of the paper's two types under law area at alpha = 1/2, Aref the rest
// area, P = 143.3 nN/um (the value that puts the stiff cell where the constant law's P = 100
// put it): the stiff ring settles just above A_div, the soft ring far above it (S1, S2).
TEST(CellMechanics, AreaLawMeetsTheStiffAndSoftConditions)
{
  EXPECT_NEAR(area_law_equilibrium(4000.0, 143.3, 0.5), 103.1, 0.5);
  EXPECT_GT(area_law_equilibrium(1000.0, 143.3, 0.5), 3.0 * 100.0);
}

TEST(CellMechanics, AreaLawNveConservesKineticPlusBondPlusPressureEnergy)
{
  LammpsSession s;
  one_area_cell(s, 4000.0, 140.0, 50.0, 0.5, true, 27.0);
  jiggle(s, 0.02, 5);
  s.cmd("fix nve all nve");
  s.cmd("run 0 post no");
  const double e0 = s.thermo("etotal");
  double worst = 0.0, kemax = 0.0;
  for (int block = 0; block < 100; block++) {
    s.cmd("run 100 post no");
    worst = std::max(worst, std::fabs(s.thermo("etotal") - e0));
    kemax = std::max(kemax, s.thermo("ke"));
  }
  EXPECT_GT(kemax, 1e-4 * std::fabs(s.thermo("pe"))) << "the ring should vibrate";
  EXPECT_LT(measured("energy_error_over_kemax", worst / kemax), 1.0e-2);
}

TEST(CellMechanics, AreaLawRefusesAMissingOrBadReferenceArea)
{
  LammpsSession s;
  s.cmds(box_commands(30.0, 1, false));
  add_cell(s, 1, 0.0, 0.0);
  s.cmd("bond_coeff 1 1000.0 " + std::to_string(rest_length()));
  expect_error(s, "fix p all epicell/pressure law area type 1 100.0 0.0 0.5", "Aref must be > 0");
  expect_error(s, "fix p all epicell/pressure law area type 1 100.0 50.0 -1", "alpha must be >= 0");
  expect_error(s, "fix p all epicell/pressure law area type 1 100.0", "expected 'type T P Aref alpha'");
}
