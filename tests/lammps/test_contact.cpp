/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// Pair style epicell/contact: conservative forces are exact gradients, friction
// conserves momentum and only dissipates, newton on/off agree, cells pressed together
// at their largest pressure do not interpenetrate.
#include "cell_scene.h"

#include "atom.h"
#include "domain.h"
#include "force.h"
#include "pair.h"
#include "geometry/ring_geometry.h"

#include "compat/epicell_compat.h"
#include "compute.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace EpiCell::Test;
using EpiCell::Ring::Vec2;

namespace {

const double kR = 1.0e4, rR = 0.5, kA = 100.0, rA = 0.75;

std::string contact_coeff(double mu, double krep = kR, double kadh = kA)
{
  return "pair_coeff * * " + std::to_string(krep) + " " + std::to_string(rR) + " " +
      std::to_string(kadh) + " " + std::to_string(rA) + " " + std::to_string(mu);
}

// Two cells of types 1 and 2 side by side along x, gap between their rest rings.
void two_cells(LammpsSession &s, double gap, double K1, double K2, double P1, double P2,
               double mu, bool periodic = false, const std::string &newton = "on")
{
  auto box = box_commands(30.0, 2, periodic);
  box.insert(box.begin(), "newton " + newton);
  s.cmds(box);
  const double cx = kRadius + 0.5 * gap;
  add_cell(s, 1, -cx, 0.0);
  add_cell(s, 2, cx, 0.0);
  s.cmd("bond_coeff 1 " + std::to_string(K1) + " " + std::to_string(rest_length()));
  s.cmd("bond_coeff 2 " + std::to_string(K2) + " " + std::to_string(rest_length()));
  s.cmd("pair_style epicell/contact");
  s.cmd(contact_coeff(mu));
  s.cmd("comm_modify vel yes cutoff 2.0");
  s.cmd("fix p all epicell/pressure type 1 " + std::to_string(P1) + " type 2 " +
        std::to_string(P2));
  s.cmd("fix 2d all enforce2d");
  s.cmd("thermo_style custom step pe ke etotal");
}

std::vector<Vec2> ring_of(LammpsSession &s, int molecule)
{
  auto *atom = s.lmp()->atom;
  std::map<LAMMPS_NS::tagint, Vec2> beads;
  for (int i = 0; i < atom->nlocal; i++) {
    if (atom->molecule[i] != molecule) continue;
    double xu[3];
    s.lmp()->domain->unmap(atom->x[i], atom->image[i], xu);
    beads[atom->tag[i]] = {xu[0], xu[1]};
  }
  std::vector<Vec2> ring;
  for (auto &b : beads) ring.push_back(b.second);
  return ring;
}

double total_momentum(LammpsSession &s, double &scale)
{
  auto *atom = s.lmp()->atom;
  double px = 0.0, py = 0.0;
  scale = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    const double m = atom->mass[atom->type[i]];
    px += m * atom->v[i][0];
    py += m * atom->v[i][1];
    scale += m * std::hypot(atom->v[i][0], atom->v[i][1]);
  }
  return std::hypot(px, py);
}

void set_cell_velocity(LammpsSession &s, int molecule, double vx, double vy)
{
  auto *atom = s.lmp()->atom;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->molecule[i] == molecule) {
      atom->v[i][0] = vx;
      atom->v[i][1] = vy;
    }
}

}    // namespace

TEST(Contact, ContactForceIsContinuousAndZeroAtBothEndsOfTheAdhesionRange)
{
  LammpsSession s;
  two_cells(s, 2.0, 1000, 1000, 0, 0, 0.0);
  s.cmd("run 0 post no");
  auto *pair = s.lmp()->force->pair;
  double f;
  const double eps = 1e-9;
  EXPECT_NEAR(pair->single(0, 80, 1, 2, (rR - eps) * (rR - eps), 1, 1, f) -
                  pair->single(0, 80, 1, 2, (rR + eps) * (rR + eps), 1, 1, f),
              0.0, 1e-6);
  pair->single(0, 80, 1, 2, (rR + eps) * (rR + eps), 1, 1, f);
  EXPECT_NEAR(f, 0.0, 1e-5);
  EXPECT_NEAR(pair->single(0, 80, 1, 2, (rA - eps) * (rA - eps), 1, 1, f), 0.0, 1e-9);
  EXPECT_NEAR(f, 0.0, 1e-5);
  const double rm = 0.5 * (rR + rA);
  pair->single(0, 80, 1, 2, rm * rm, 1, 1, f);
  EXPECT_NEAR(f * rm, -kA * (rA - rR) / 2, 1e-9) << "peak adhesion at the midpoint";
  pair->single(0, 80, 1, 2, 0.3 * 0.3, 1, 1, f);
  EXPECT_NEAR(f * 0.3, kR * (rR - 0.3), 1e-9);
}

TEST(Contact, ConservativeForcesAreMinusTheEnergyGradientAcrossRRAndRA)
{
  LammpsSession s;
  two_cells(s, 0.45, 4000, 1000, 60, 20, 0.0);    // bead gaps from ~0.3 to beyond rA
  jiggle(s, 0.12, 21);
  EXPECT_LT(measured("gradient_error", gradient_error(s, 1.0e-6)), 1.0e-6);
}

TEST(Contact, SelfRepulsionOfACrumpledRingIsAnExactGradient)
{
  LammpsSession s;
  s.cmds(box_commands(30.0, 1, false));
  s.cmd("special_bonds lj 0.0 0.0 0.0");
  add_cell(s, 1, 0.0, 0.0);
  s.cmd("bond_coeff 1 1000 " + std::to_string(rest_length()));
  s.cmd("pair_style epicell/contact self yes");
  s.cmd(contact_coeff(0.0));
  // squash the ring into a thin ellipse so that opposite membranes overlap
  auto *atom = s.lmp()->atom;
  for (int i = 0; i < atom->nlocal; i++) atom->x[i][1] *= 0.06;
  s.cmd("run 0 post no");
  EXPECT_GT(s.thermo("epair"), 1.0) << "opposite sides should repel";
  EXPECT_LT(measured("gradient_error", gradient_error(s, 1.0e-6)), 1.0e-6);
}

TEST(Contact, FrictionOfSlidingMembranesMatchesMuTimesTangentialVelocity)
{
  LammpsSession s;
  two_cells(s, 0.6, 0.0, 0.0, 0.0, 0.0, 200.0);
  s.cmd(contact_coeff(200.0, 0.0, 0.0));    // friction alone
  const double v = 0.3;
  set_cell_velocity(s, 1, 0.0, v);
  set_cell_velocity(s, 2, 0.0, -v);
  s.cmd("run 0 post no");

  // analytic: regular rings, bead k of a cell at angle 2 pi k / N from its centre has the
  // membrane tangent (-sin, cos); the pair's shared tangent is the mean of t_i and -t_j
  const int n = kBeads;
  const double cx = kRadius + 0.3;
  double expect_y = 0.0, expect_x = 0.0;
  for (int a = 0; a < n; a++)
    for (int b = 0; b < n; b++) {
      const double ta = 2 * M_PI * a / n, tb = 2 * M_PI * b / n;
      const Vec2 xa{-cx + kRadius * cos(ta), kRadius * sin(ta)};
      const Vec2 xb{cx + kRadius * cos(tb), kRadius * sin(tb)};
      if (std::hypot(xa.x - xb.x, xa.y - xb.y) >= rA) continue;
      const Vec2 t1{-sin(ta), cos(ta)}, t2{-sin(tb), cos(tb)};
      const double sign = t1.x * t2.x + t1.y * t2.y > 0 ? 1.0 : -1.0;
      Vec2 t{t1.x + sign * t2.x, t1.y + sign * t2.y};
      const double len = std::hypot(t.x, t.y);
      t = {t.x / len, t.y / len};
      const double vt = 2 * v * t.y;
      expect_x += -200.0 * vt * t.x;
      expect_y += -200.0 * vt * t.y;
    }
  auto *atom = s.lmp()->atom;
  double fx = 0.0, fy = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->molecule[i] == 1) {
      fx += atom->f[i][0];
      fy += atom->f[i][1];
    }
  ASSERT_LT(expect_y, -200.0 * 2 * v * 2) << "several bead pairs should be in contact";
  EXPECT_NEAR(fy, expect_y, 1e-9 * std::fabs(expect_y));
  EXPECT_NEAR(fx, expect_x, 1e-9 * std::fabs(expect_y));
}

TEST(Contact, FrictionConservesMomentumAndNeverAddsEnergy)
{
  LammpsSession s;
  // membranes only (no contact springs, no pressure): kinetic energy can only fall
  two_cells(s, -0.4, 0.0, 0.0, 0.0, 0.0, 200.0);
  s.cmd(contact_coeff(200.0, 0.0, 0.0));
  s.cmd("fix nve all nve");
  set_cell_velocity(s, 1, 0.05, 0.4);
  set_cell_velocity(s, 2, -0.05, -0.4);
  auto *atom = s.lmp()->atom;
  for (int i = 0; i < atom->nlocal; i++) atom->v[i][0] += 0.01 * std::sin(1.0 * atom->tag[i]);
  double scale;
  const double p0 = total_momentum(s, scale);
  s.cmd("run 0 post no");
  double ke = s.thermo("ke");
  const double ke0 = ke;
  for (int block = 0; block < 200; block++) {
    s.cmd("run 10 post no");
    const double now = s.thermo("ke");
    EXPECT_LE(now, ke * (1.0 + 1e-12)) << "block " << block;
    ke = now;
  }
  EXPECT_LT(ke, 0.9 * ke0) << "friction should have dissipated energy";
  const double p = total_momentum(s, scale);
  EXPECT_LT(measured("momentum_change_over_scale", std::fabs(p - p0) / scale), 1e-12);
}

TEST(Contact, NewtonOnAndOffGiveTheSameForces)
{
  std::map<std::string, std::vector<double>> forces;
  for (std::string newton : {"on", "off"}) {
    LammpsSession s;
    two_cells(s, 0.3, 4000, 1000, 100, 24.2, 200.0, true, newton);
    jiggle(s, 0.1, 99);
    set_cell_velocity(s, 1, 0.0, 0.2);
    set_cell_velocity(s, 2, 0.1, -0.2);
    s.cmd("run 0 post no");
    auto *atom = s.lmp()->atom;
    std::vector<double> f(2 * atom->natoms);
    for (int i = 0; i < atom->nlocal; i++)
      for (int d = 0; d < 2; d++) f[2 * (atom->tag[i] - 1) + d] = atom->f[i][d];
    forces[newton] = f;
    forces[newton + "_pe"] = {s.thermo("pe"), s.thermo("press")};
  }
  double fmax = 0.0, worst = 0.0;
  for (size_t k = 0; k < forces["on"].size(); k++) {
    fmax = std::max(fmax, std::fabs(forces["on"][k]));
    worst = std::max(worst, std::fabs(forces["on"][k] - forces["off"][k]));
  }
  EXPECT_LT(measured("newton_force_difference", worst / fmax), 1e-10);
  EXPECT_NEAR(forces["on_pe"][0], forces["off_pe"][0], 1e-10 * std::fabs(forces["on_pe"][0]));
  EXPECT_NEAR(forces["on_pe"][1], forces["off_pe"][1], 1e-10 * std::fabs(forces["on_pe"][1]));
}

TEST(Contact, FrictionWithoutGhostVelocitiesIsAClearError)
{
  LammpsSession s;
  two_cells(s, 1.0, 1000, 1000, 0, 0, 200.0);
  s.cmd("comm_modify vel no");
  try {
    s.cmd("run 0 post no");
    FAIL() << "no error";
  } catch (std::runtime_error &e) {
    EXPECT_NE(std::string(e.what()).find("comm_modify vel yes"), std::string::npos) << e.what();
  }
}

struct SqueezeCase {
  double K1, K2, P1, P2;
  bool equal;
};
void PrintTo(const SqueezeCase &c, std::ostream *os)
{
  *os << "K=" << c.K1 << "," << c.K2 << " P=" << c.P1 << "," << c.P2;
}

class Squeeze : public ::testing::TestWithParam<SqueezeCase> {};

// Two cells squeezed between two walls at the largest pressure their type reaches
// before dividing (stiff: P_max = 100; soft: 24.2, where it reaches A_div).
TEST_P(Squeeze, CellsPressedTogetherDoNotInterpenetrate)
{
  const auto c = GetParam();
  LammpsSession s;
  two_cells(s, 0.6, c.K1, c.K2, c.P1, c.P2, 0.0);
  s.cmd("fix walls all wall/harmonic xlo -10.0 1.0e4 0.0 1.0 xhi 10.0 1.0e4 0.0 1.0 units box");
  s.cmd("fix nve all nve");
  s.cmd("fix medium all viscous 100.0");
  s.cmd("run 60000 post no");
  const auto a = ring_of(s, 1), b = ring_of(s, 2);
  int inside = 0;
  for (const auto &p : a) inside += EpiCell::Ring::point_in_polygon(p, b);
  for (const auto &p : b) inside += EpiCell::Ring::point_in_polygon(p, a);
  EXPECT_EQ(inside, 0);
  EXPECT_TRUE(EpiCell::Ring::is_simple(a));
  EXPECT_TRUE(EpiCell::Ring::is_simple(b));
  // the cells are really pressed: their rest-free equilibrium would not fit
  const double need = 2 * EpiCell::Ring::laplace_radius(c.K1, rest_length(), kBeads, c.P1) +
      2 * EpiCell::Ring::laplace_radius(c.K2, rest_length(), kBeads, c.P2);
  ASSERT_GT(need, 20.0 + 1.0);
  if (c.equal) {
    // a flat contact line: beads of cell 1 facing cell 2 (|y| < 2) share one x
    double lo = 1e9, hi = -1e9;
    for (const auto &p : a)
      if (p.x > 0.0 - 1.5 && std::fabs(p.y) < 2.0) {
        lo = std::min(lo, p.x);
        hi = std::max(hi, p.x);
      }
    EXPECT_LT(hi - lo, 0.1) << "contact line not flat: x spans " << lo << ".." << hi;
    EXPECT_NEAR(0.5 * (lo + hi), -0.25, 0.1) << "the contact line sits at the midline";
  }
}

INSTANTIATE_TEST_SUITE_P(StiffSoftPairs, Squeeze,
                         ::testing::Values(SqueezeCase{4000, 4000, 100, 100, true},
                                           SqueezeCase{1000, 1000, 24.2, 24.2, true},
                                           SqueezeCase{4000, 1000, 100, 24.2, false}),
                         [](const auto &info) {
                           const auto &c = info.param;
                           return std::string(c.K1 > 2000 ? "stiff" : "soft") + "_" +
                               (c.K2 > 2000 ? "stiff" : "soft");
                         });

// compute pair/local reads single(): its energies add up to the pair energy and its
// forces are the conservative pair forces.
TEST(Contact, ComputePairLocalAgreesWithThePairEnergy)
{
  LammpsSession s;
  two_cells(s, 0.35, 4000, 1000, 60, 20, 0.0);
  jiggle(s, 0.05, 4);
  s.cmd("compute pl all pair/local eng force dist");
  s.cmd("run 0 post no");
  const double epair = s.thermo("epair");
  ASSERT_GT(std::fabs(epair), 1.0) << "the cells should touch";
  // summed here: compute reduce takes local input only on newer LAMMPS versions
  auto *pl = EpiCell::find_compute(s.lmp()->modify, "pl");
  pl->compute_local();
  double sum = 0.0;
  for (int k = 0; k < pl->size_local_rows; k++) sum += pl->array_local[k][0];
  EXPECT_NEAR(sum, epair, 1e-10 * std::fabs(epair));
}
