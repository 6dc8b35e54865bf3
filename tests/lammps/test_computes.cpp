/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// Computes epicell/cell, epicell/contact and epicell/strain: polygon values against
// analytic rings, orientation of an elliptical ring, contact forces against LAMMPS's own
// compute group/group and against the walls that squeeze two cells, friction against the
// total force, newton off and periodic images, strain against compute bond/local.
#include "cell_scene.h"

#include "compat/epicell_compat.h"
#include "geometry/ring_geometry.h"

#include "atom.h"
#include "compute.h"
#include "fix.h"
#include "modify.h"
#include "update.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

using namespace EpiCell::Test;

namespace {

using Table = std::vector<std::vector<double>>;

// documented column numbers (1-based, as c_ID[k])
namespace Cell {
enum { ID = 1, TYPE, ALIVE, AREA, PERIMETER, PRESSURE, XU, YU, X, Y, ANGLE, ASPECT, STRAIN,
       CONTACTS, FTOTAL, FMEAN, MOTHER, GENERATION, NCOLUMNS = GENERATION };
}
namespace Contact {
enum { A = 1, B, FX, FY, FMAG, FFX, FFY, CONTACTS, LENGTH, NCOLUMNS = LENGTH };
}

const double kRep = 1.0e4, rR = 0.5, kAdh = 100.0, rA = 0.75;

LAMMPS_NS::Compute *compute(LammpsSession &s, const std::string &id)
{
  auto *c = EpiCell::find_compute(s.lmp()->modify, id);
  if (!c) throw std::runtime_error("no compute " + id);
  return c;
}

// Local rows of a compute at the current step, each row 1-based (row[0] unused).
Table local_rows(LammpsSession &s, const std::string &id)
{
  auto *c = compute(s, id);
  if (c->invoked_local != s.lmp()->update->ntimestep) c->compute_local();
  Table rows(c->size_local_rows);
  const int ncols = std::max(c->size_local_cols, 1);
  for (int r = 0; r < c->size_local_rows; r++) {
    rows[r].assign(ncols + 1, 0.0);
    for (int k = 0; k < ncols; k++)
      rows[r][k + 1] = c->size_local_cols ? c->array_local[r][k] : c->vector_local[r];
  }
  return rows;
}

std::map<int, std::vector<double>> rows_by_cell(LammpsSession &s, const std::string &id)
{
  std::map<int, std::vector<double>> cells;
  for (auto &row : local_rows(s, id)) {
    const int cell = static_cast<int>(row[Cell::ID]);
    EXPECT_EQ(cells.count(cell), 0u) << "cell " << cell << " reported twice";
    cells[cell] = row;
  }
  return cells;
}

double **peratom_array(LammpsSession &s, const std::string &id)
{
  auto *c = compute(s, id);
  if (c->invoked_peratom != s.lmp()->update->ntimestep) c->compute_peratom();
  return c->array_atom;
}

// Box and contact pair style; then the caller adds cells and calls bonds_and_pressure.
void scene(LammpsSession &s, double half_width, bool periodic, double mu = 0.0,
           const std::string &newton = "on")
{
  auto box = box_commands(half_width, 2, periodic);
  box.insert(box.begin(), "newton " + newton);
  s.cmds(box);
  s.cmd("pair_style epicell/contact");
  s.cmd("pair_coeff * * " + std::to_string(kRep) + " " + std::to_string(rR) + " " +
        std::to_string(kAdh) + " " + std::to_string(rA) + " " + std::to_string(mu));
  s.cmd("comm_modify vel yes cutoff 2.0");
  s.cmd("fix 2d all enforce2d");
}

// the rest length as the bond_coeff commands give it
const double kL0 = std::stod(std::to_string(rest_length()));

// Bonds at the rest length of a 4 um ring, constant pressures, the three computes, and
// compute group/group for the forces between cells 1 and 2.
void bonds_and_pressure(LammpsSession &s, double K1, double K2, double P1, double P2)
{
  s.cmd("bond_coeff 1 " + std::to_string(K1) + " " + std::to_string(kL0));
  s.cmd("bond_coeff 2 " + std::to_string(K2) + " " + std::to_string(kL0));
  s.cmd("fix p all epicell/pressure type 1 " + std::to_string(P1) + " type 2 " +
        std::to_string(P2));
  s.cmd("compute cell all epicell/cell pressure p");
  s.cmd("compute contact all epicell/contact");
  s.cmd("compute strain all epicell/strain");
  s.cmd("group one molecule 1");
  s.cmd("group two molecule 2");
  s.cmd("compute on_one one group/group two");
  s.cmd("compute on_two two group/group one");
}

// Two cells of types 1 and 2 along x, `gap` between their rest rings.
void two_cells(LammpsSession &s, double gap)
{
  const double cx = kRadius + 0.5 * gap;
  add_cell(s, 1, -cx, 0.0);
  add_cell(s, 2, cx, 0.0);
}

// Sum of the forces on the beads of one cell.
std::array<double, 2> cell_force(LammpsSession &s, int molecule)
{
  auto *atom = s.lmp()->atom;
  std::array<double, 2> f{0.0, 0.0};
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->molecule[i] == molecule) {
      f[0] += atom->f[i][0];
      f[1] += atom->f[i][1];
    }
  return f;
}

}    // namespace

// Regular rings of radius R: area (N/2) R^2 sin(2 pi/N), perimeter 2 N R sin(pi/N), strain
// 2 R sin(pi/N) / l0 - 1 on every bond; the areas add up to the pressure fix's total; a cell moved
// across the periodic boundary keeps its unwrapped centroid and wraps the other.
TEST(CellCompute, RegularRingsGiveThePolygonValuesAndThePressureFixTotal)
{
  LammpsSession s;
  scene(s, 30.0, true);
  const double radius[3] = {4.0, 4.5, 3.6};
  const double cx[3] = {-15.0, 0.0, 15.0};
  add_cell(s, 1, cx[0], 5.0, radius[0]);
  add_cell(s, 2, cx[1], -5.0, radius[1]);
  add_cell(s, 1, cx[2], 0.0, radius[2]);
  bonds_and_pressure(s, 4000, 1000, 60.0, 20.0);
  // cell 3 now straddles x = +-30: unwrapped centroid at 32, wrapped at -28
  s.cmd("group three molecule 3");
  s.cmd("displace_atoms three move 17.0 0.0 0.0 units box");
  s.cmd("run 0 post no");

  const auto cells = rows_by_cell(s, "cell");
  ASSERT_EQ(cells.size(), 3u);
  double total = 0.0;
  for (int c = 1; c <= 3; c++) {
    const auto &row = cells.at(c);
    const double R = radius[c - 1];
    const double area = EpiCell::Ring::regular_area(kBeads, R);
    EXPECT_NEAR(row[Cell::AREA], area, 1e-10 * area) << "cell " << c;
    EXPECT_NEAR(row[Cell::PERIMETER], 2 * kBeads * R * sin(M_PI / kBeads), 1e-10 * R);
    EXPECT_NEAR(row[Cell::STRAIN], rest_length(R) / kL0 - 1.0, 1e-12);
    EXPECT_EQ(row[Cell::TYPE], c == 2 ? 2 : 1);
    EXPECT_EQ(row[Cell::PRESSURE], c == 2 ? 20.0 : 60.0);
    EXPECT_EQ(row[Cell::ALIVE], 1.0);
    EXPECT_NEAR(row[Cell::ASPECT], 1.0, 1e-9);
    EXPECT_EQ(row[Cell::CONTACTS], 0.0);
    EXPECT_EQ(row[Cell::FTOTAL], 0.0);
    total += row[Cell::AREA];
  }
  EXPECT_NEAR(total, s.fix_value("p", 4), 1e-10 * total);
  EXPECT_NEAR(cells.at(1)[Cell::XU], -15.0, 1e-10);
  EXPECT_NEAR(cells.at(1)[Cell::YU], 5.0, 1e-10);
  EXPECT_NEAR(cells.at(3)[Cell::XU], 32.0, 1e-10);
  EXPECT_NEAR(cells.at(3)[Cell::X], -28.0, 1e-10);
  EXPECT_NEAR(cells.at(3)[Cell::Y], 0.0, 1e-10);

  // every bead carries its cell's row; each bead and bond has the cell's strain
  auto *atom = s.lmp()->atom;
  double **per_bead = peratom_array(s, "cell");
  auto *strain = compute(s, "strain");
  strain->compute_peratom();
  for (int i = 0; i < atom->nlocal; i++) {
    const auto &row = cells.at(atom->molecule[i]);
    for (int k = 1; k <= Cell::NCOLUMNS; k++)
      ASSERT_EQ(per_bead[i][k - 1], row[k]) << "atom " << atom->tag[i] << " column " << k;
    EXPECT_NEAR(strain->vector_atom[i], rest_length(radius[atom->molecule[i] - 1]) / kL0 - 1.0,
                1e-12);
  }
  const auto bonds = local_rows(s, "strain");
  EXPECT_EQ(bonds.size(), 3u * kBeads);
  for (const auto &b : bonds) {
    const int cell = atom->molecule[atom->map(static_cast<int>(b[1]))];
    EXPECT_NEAR(b[3], rest_length(radius[cell - 1]) / kL0 - 1.0, 1e-12);
  }
}

// Beads on an ellipse (semi-axes a, b) rotated by theta: the polygon is the affine image
// of a regular one, so its second-moment tensor has the ellipse's axes exactly.
TEST(CellCompute, EllipticalRingGivesItsLongAxisAndAspectRatio)
{
  const double a = 6.0, b = 3.0;
  for (double theta : {0.0, 0.3, 1.0, 1.5, M_PI / 2, -0.7, -1.4}) {
    LammpsSession s;
    scene(s, 30.0, false);
    add_cell(s, 1, 2.0, -1.0);
    bonds_and_pressure(s, 4000, 1000, 0.0, 0.0);
    auto *atom = s.lmp()->atom;
    for (int i = 0; i < atom->nlocal; i++) {
      const double t = 2 * M_PI * (atom->tag[i] - 1) / kBeads;
      const double ex = a * cos(t), ey = b * sin(t);
      atom->x[i][0] = 2.0 + ex * cos(theta) - ey * sin(theta);
      atom->x[i][1] = -1.0 + ex * sin(theta) + ey * cos(theta);
    }
    s.cmd("run 0 post no");
    const auto row = rows_by_cell(s, "cell").at(1);
    double diff = std::remainder(row[Cell::ANGLE] - theta, M_PI);
    EXPECT_LT(std::fabs(diff), 0.5 * M_PI / 180) << "theta " << theta << ": " << row[Cell::ANGLE];
    EXPECT_LT(std::fabs(diff), 1e-9) << "theta " << theta;
    EXPECT_GT(row[Cell::ANGLE], -M_PI / 2);
    EXPECT_LE(row[Cell::ANGLE], M_PI / 2);
    EXPECT_NEAR(row[Cell::ASPECT], a / b, 1e-9);
    const double area = 0.5 * kBeads * a * b * sin(2 * M_PI / kBeads);
    EXPECT_NEAR(row[Cell::AREA], area, 1e-10 * area);
    EXPECT_NEAR(row[Cell::XU], 2.0, 1e-10);
    EXPECT_NEAR(row[Cell::YU], -1.0, 1e-10);
  }
}

// Alive follows the pressure fix's per-bead state; mother and generation are read from
// columns 1 and 2 of the lineage fix's per-atom array (here fix store/state of mol, type).
TEST(CellCompute, AliveAndLineageComeFromTheNamedFixes)
{
  LammpsSession s;
  scene(s, 30.0, false);
  two_cells(s, 3.0);
  add_cell(s, 2, 0.0, 12.0, 3.9);
  bonds_and_pressure(s, 4000, 1000, 0.0, 0.0);
  s.cmd("fix lineage all store/state 0 mol type");
  s.cmd("compute plain all epicell/cell");
  s.cmd("compute family all epicell/cell pressure p lineage lineage");
  // cell 2 dead (no pressure, not growing), cell 3 frozen at a pressure > 0
  auto *p = EpiCell::find_fix(s.lmp()->modify, "p");
  auto *atom = s.lmp()->atom;
  for (int i = 0; i < atom->nlocal; i++) {
    if (atom->molecule[i] == 2) p->array_atom[i][0] = p->array_atom[i][1] = 0.0;
    if (atom->molecule[i] == 3) {
      p->array_atom[i][0] = 7.0;
      p->array_atom[i][1] = 0.0;
    }
  }
  s.cmd("run 0 post no");
  const auto family = rows_by_cell(s, "family");
  EXPECT_EQ(family.at(1)[Cell::ALIVE], 1.0);
  EXPECT_EQ(family.at(2)[Cell::ALIVE], 0.0);
  EXPECT_EQ(family.at(3)[Cell::ALIVE], 1.0);
  EXPECT_EQ(family.at(3)[Cell::PRESSURE], 7.0);
  for (int c = 1; c <= 3; c++) {
    EXPECT_EQ(family.at(c)[Cell::MOTHER], c);
    EXPECT_EQ(family.at(c)[Cell::GENERATION], c == 1 ? 1 : 2);
  }
  const auto plain = rows_by_cell(s, "plain");
  for (int c = 1; c <= 3; c++) {
    EXPECT_EQ(plain.at(c)[Cell::ALIVE], 1.0);
    EXPECT_EQ(plain.at(c)[Cell::PRESSURE], 0.0);
    EXPECT_EQ(plain.at(c)[Cell::MOTHER], 0.0);
    EXPECT_EQ(plain.at(c)[Cell::GENERATION], 0.0);
  }
}

namespace {
struct WallCase {
  double K1, K2, P1, P2, mu;
};
void PrintTo(const WallCase &c, std::ostream *os)
{
  *os << "K=" << c.K1 << "," << c.K2 << " P=" << c.P1 << "," << c.P2 << " mu=" << c.mu;
}
}    // namespace

class WallSqueeze : public ::testing::TestWithParam<WallCase> {};

// Two cells pressed between walls at x = +-10 settle where the contact force on each
// balances its wall: F_12 = -F_21 = the wall's force on its cell (f_walls[1], [2] are the
// forces on the walls, minus those on the cells).
TEST_P(WallSqueeze, ContactForceBalancesTheWallOnEachCell)
{
  const auto c = GetParam();
  LammpsSession s;
  scene(s, 30.0, false, c.mu);
  two_cells(s, 0.6);
  bonds_and_pressure(s, c.K1, c.K2, c.P1, c.P2);
  s.cmd("fix walls all wall/harmonic xlo -10.0 1.0e4 0.0 1.0 xhi 10.0 1.0e4 0.0 1.0 units box");
  s.cmd("fix nve all nve");
  s.cmd("fix medium all viscous 100.0");
  s.cmd("run 80000 post no");
  // nothing asked for the contacts at step 80000, so they were not tallied: 'run 0' makes
  // the computes current, as for any LAMMPS compute used between runs
  s.cmd("run 0 post no");

  const auto rows = local_rows(s, "contact");
  ASSERT_EQ(rows.size(), 1u);
  const auto &row = rows[0];
  EXPECT_EQ(row[Contact::A], 1.0);
  EXPECT_EQ(row[Contact::B], 2.0);
  const double F = row[Contact::FMAG];
  ASSERT_GT(F, 50.0) << "the cells should be pressed together";
  EXPECT_NEAR(F, std::hypot(row[Contact::FX], row[Contact::FY]), 1e-12 * F);
  // the conservative force is exactly what compute group/group sums with pair->single()
  EXPECT_NEAR(row[Contact::FX], s.compute_value("on_one", 1), 1e-10 * F);
  EXPECT_NEAR(row[Contact::FY], s.compute_value("on_one", 2), 1e-10 * F);
  EXPECT_NEAR(-row[Contact::FX], s.compute_value("on_two", 1), 1e-10 * F);
  EXPECT_NEAR(-row[Contact::FY], s.compute_value("on_two", 2), 1e-10 * F);

  const double wall1 = s.fix_value("walls", 1), wall2 = s.fix_value("walls", 2);
  EXPECT_LT(row[Contact::FX], 0.0) << "cell 2 pushes cell 1 towards -x";
  EXPECT_NEAR(row[Contact::FX], wall1, 0.02 * std::fabs(wall1));
  EXPECT_NEAR(-row[Contact::FX], wall2, 0.02 * std::fabs(wall2));
  EXPECT_LT(std::fabs(row[Contact::FY]), 0.02 * F);
  // at rest friction has nothing left to resist
  EXPECT_LT(std::hypot(row[Contact::FFX], row[Contact::FFY]), 1e-3 * F);
  EXPECT_GT(row[Contact::CONTACTS], 5.0);

  const auto cells = rows_by_cell(s, "cell");
  for (int cell : {1, 2}) {
    EXPECT_EQ(cells.at(cell)[Cell::CONTACTS], 1.0);
    EXPECT_EQ(cells.at(cell)[Cell::FTOTAL], F);
    EXPECT_EQ(cells.at(cell)[Cell::FMEAN], F);
  }
}

INSTANTIATE_TEST_SUITE_P(StiffSoftPairs, WallSqueeze,
                         ::testing::Values(WallCase{4000, 4000, 100, 100, 0.0},
                                           WallCase{1000, 1000, 24.2, 24.2, 0.0},
                                           WallCase{4000, 1000, 100, 24.2, 200.0}),
                         [](const auto &info) {
                           const auto &c = info.param;
                           return std::string(c.K1 > 2000 ? "stiff" : "soft") + "_" +
                               (c.K2 > 2000 ? "stiff" : "soft") + (c.mu > 0 ? "_friction" : "");
                         });

// Without walls, pressure or external forces, everything on cell 1 comes from cell 2:
// the conservative plus the friction columns are the total force on its beads.
TEST(ContactCompute, ConservativeAndFrictionColumnsAddUpToTheForceBetweenSlidingCells)
{
  LammpsSession s;
  scene(s, 30.0, false, 200.0);
  two_cells(s, 0.3);
  bonds_and_pressure(s, 4000, 1000, 30.0, 10.0);
  jiggle(s, 0.05, 17);
  auto *atom = s.lmp()->atom;
  for (int i = 0; i < atom->nlocal; i++) {
    atom->v[i][0] = atom->molecule[i] == 1 ? 0.02 : -0.03;
    atom->v[i][1] = (atom->molecule[i] == 1 ? 0.3 : -0.2) + 0.01 * sin(1.0 * atom->tag[i]);
  }
  s.cmd("run 0 post no");
  const auto rows = local_rows(s, "contact");
  ASSERT_EQ(rows.size(), 1u);
  const auto &row = rows[0];
  const auto f1 = cell_force(s, 1), f2 = cell_force(s, 2);
  const double scale = std::hypot(f1[0], f1[1]);
  ASSERT_GT(std::hypot(row[Contact::FFX], row[Contact::FFY]), 10.0) << "friction should act";
  EXPECT_NEAR(row[Contact::FX] + row[Contact::FFX], f1[0], 1e-10 * scale);
  EXPECT_NEAR(row[Contact::FY] + row[Contact::FFY], f1[1], 1e-10 * scale);
  EXPECT_NEAR(row[Contact::FX] + row[Contact::FFX], -f2[0], 1e-10 * scale);
  EXPECT_NEAR(row[Contact::FY] + row[Contact::FFY], -f2[1], 1e-10 * scale);
  EXPECT_NEAR(row[Contact::FX], s.compute_value("on_one", 1), 1e-10 * scale);
  EXPECT_NEAR(row[Contact::FY], s.compute_value("on_one", 2), 1e-10 * scale);
}

// A pair in contact across the periodic boundary: with newton off each bead pair is seen
// from both sides (here both are on this rank, one as a ghost image), yet tallied once.
TEST(ContactCompute, NewtonOffAndPeriodicImagesGiveTheSameRows)
{
  std::map<std::string, std::vector<double>> results;
  for (std::string newton : {"on", "off"}) {
    LammpsSession s;
    scene(s, 12.0, true, 200.0, newton);
    // 0.35 apart through x = +-12, cell 2 beyond the boundary at +x of cell 1
    const double cx = 12.0 - kRadius - 0.175;
    add_cell(s, 1, cx, 0.0);
    add_cell(s, 2, -cx, 0.0);
    bonds_and_pressure(s, 4000, 1000, 60.0, 20.0);
    jiggle(s, 0.05, 5);
    auto *atom = s.lmp()->atom;
    for (int i = 0; i < atom->nlocal; i++) atom->v[i][1] = atom->molecule[i] == 1 ? 0.1 : -0.1;
    s.cmd("run 0 post no");
    const auto rows = local_rows(s, "contact");
    ASSERT_EQ(rows.size(), 1u) << "newton " << newton;
    const auto &row = rows[0];
    EXPECT_NEAR(row[Contact::FX], s.compute_value("on_one", 1), 1e-10 * row[Contact::FMAG]);
    EXPECT_NEAR(row[Contact::FY], s.compute_value("on_one", 2), 1e-10 * row[Contact::FMAG]);
    EXPECT_LT(row[Contact::FX], 0.0) << "repulsion through the boundary pushes cell 1 to -x";
    results[newton] = row;
  }
  for (int k = Contact::A; k <= Contact::NCOLUMNS; k++)
    EXPECT_NEAR(results["on"][k], results["off"][k], 1e-10 * std::fabs(results["on"][k]) + 1e-12)
        << "column " << k;
}

// A pair_style command that replaces the pair style deletes the old one: the computes
// register with whichever pair is current at each run and never touch the deleted one.
TEST(ContactCompute, ReplacingThePairStyleKeepsTheTallyGoing)
{
  LammpsSession s;
  scene(s, 30.0, false);
  two_cells(s, 0.2);
  bonds_and_pressure(s, 4000, 1000, 0.0, 0.0);
  s.cmd("run 0 post no");
  const auto before = local_rows(s, "contact");
  ASSERT_EQ(before.size(), 1u);
  s.cmd("pair_style zero 1.0");
  s.cmd("pair_coeff * *");
  s.cmd("pair_style epicell/contact");
  s.cmd("pair_coeff * * " + std::to_string(kRep) + " " + std::to_string(rR) + " " +
        std::to_string(kAdh) + " " + std::to_string(rA) + " 0.0");
  s.cmd("run 0 post no");
  const auto after = local_rows(s, "contact");
  ASSERT_EQ(after.size(), 1u);
  for (int k = Contact::A; k <= Contact::NCOLUMNS; k++) EXPECT_EQ(after[0][k], before[0][k]);
  EXPECT_EQ(rows_by_cell(s, "cell").at(1)[Cell::FTOTAL], before[0][Contact::FMAG]);
}

// The pair tallies contacts only for force evaluations an output scheduled (a dump
// here, every 50 steps): there the rows are exact; at a step nothing asked for, reading
// them is an error that names the compute and the remedy, never stale numbers.
TEST(ContactCompute, RowsAreCurrentOnTheStepsAnOutputScheduled)
{
  LammpsSession s;
  scene(s, 30.0, false, 200.0);
  two_cells(s, 0.3);
  bonds_and_pressure(s, 4000, 1000, 30.0, 10.0);
  s.cmd("fix nve all nve");
  s.cmd("fix medium all viscous 100.0");
  s.cmd("dump d all local 50 " + scratch_path("scheduled.dump") + " c_contact[1] c_contact[3]");
  s.cmd("run 100 post no");
  auto rows = local_rows(s, "contact");
  ASSERT_EQ(rows.size(), 1u);
  const double F = rows[0][Contact::FMAG];
  ASSERT_GT(F, 1.0) << "the cells should touch";
  EXPECT_NEAR(rows[0][Contact::FX], s.compute_value("on_one", 1), 1e-10 * F);
  EXPECT_NEAR(rows[0][Contact::FY], s.compute_value("on_one", 2), 1e-10 * F);

  s.cmd("run 20 post no");    // ends at step 120: no dump
  for (const std::string id : {"contact", "cell"}) {
    try {
      if (id == "contact")
        compute(s, id)->compute_local();
      else
        compute(s, id)->compute_peratom();
      ADD_FAILURE() << "compute " << id << " read contacts that were not tallied";
    } catch (std::exception &e) {    // LAMMPS's own exception: called outside a command
      const std::string what = e.what();
      EXPECT_NE(what.find("compute epicell/" + id), std::string::npos) << what;
      EXPECT_NE(what.find("step 120"), std::string::npos) << what;
      EXPECT_NE(what.find("run 0"), std::string::npos) << what;
    }
  }
  s.cmd("run 0 post no");
  rows = local_rows(s, "contact");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_NEAR(rows[0][Contact::FX], s.compute_value("on_one", 1), 1e-10 * F);
  s.cmd("undump d");
}

// Contact length: the mean over the two cells of the membrane length (half of each
// bead's two bonds) of the beads within the cutoff rA of a bead of the other cell,
// recomputed here from all bead positions.
TEST(ContactCompute, ContactLengthIsTheMembraneWithinReachOfTheOtherCell)
{
  LammpsSession s;
  scene(s, 30.0, false);
  two_cells(s, 0.2);
  bonds_and_pressure(s, 4000, 1000, 0.0, 0.0);
  jiggle(s, 0.08, 23);
  s.cmd("run 0 post no");
  auto *atom = s.lmp()->atom;
  std::map<int, std::array<double, 3>> bead;    // tag -> x, y, molecule
  for (int i = 0; i < atom->nlocal; i++)
    bead[atom->tag[i]] = {atom->x[i][0], atom->x[i][1], double(atom->molecule[i])};
  double membrane = 0.0;
  for (const auto &b : bead) {
    bool near = false;
    for (const auto &o : bead)
      if (o.second[2] != b.second[2] &&
          std::hypot(o.second[0] - b.second[0], o.second[1] - b.second[1]) < rA)
        near = true;
    if (!near) continue;
    const int first = b.second[2] == 1 ? 1 : kBeads + 1;
    const int k = b.first - first;
    const auto &next = bead[first + (k + 1) % kBeads];
    const auto &prev = bead[first + (k + kBeads - 1) % kBeads];
    membrane += 0.5 * (std::hypot(next[0] - b.second[0], next[1] - b.second[1]) +
                       std::hypot(b.second[0] - prev[0], b.second[1] - prev[1]));
  }
  const auto rows = local_rows(s, "contact");
  ASSERT_EQ(rows.size(), 1u);
  ASSERT_GT(membrane, 1.0);
  EXPECT_NEAR(rows[0][Contact::LENGTH], 0.5 * membrane, 1e-12 * membrane);
}

namespace {

// The contact length of every pair of cells in contact by brute force over all bead pairs
// (minimum image in a periodic box of side `period`, 0: none): per cell pair (a < b), half
// the sum of both cells' membrane (half of each bead's two bonds) within rA of the other
// cell. Cells of kBeads beads with consecutive tags. `most` gets the largest number of
// other cells one bead touches.
std::map<std::pair<int, int>, double> brute_force_lengths(LammpsSession &s, double period,
                                                          int &most)
{
  auto *atom = s.lmp()->atom;
  std::map<int, std::array<double, 3>> bead;    // tag -> x, y, molecule
  for (int i = 0; i < atom->nlocal; i++)
    bead[atom->tag[i]] = {atom->x[i][0], atom->x[i][1], double(atom->molecule[i])};
  const auto dist = [period](const std::array<double, 3> &a, const std::array<double, 3> &b) {
    double dx = a[0] - b[0], dy = a[1] - b[1];
    if (period > 0.0) {
      dx -= period * std::round(dx / period);
      dy -= period * std::round(dy / period);
    }
    return std::hypot(dx, dy);
  };
  std::map<std::pair<int, int>, double> length;
  most = 0;
  for (const auto &b : bead) {
    std::set<int> near;
    for (const auto &o : bead)
      if (o.second[2] != b.second[2] && dist(o.second, b.second) < rA)
        near.insert(static_cast<int>(o.second[2]));
    most = std::max(most, static_cast<int>(near.size()));
    const int first = b.first - (b.first - 1) % kBeads, k = b.first - first;
    const auto &next = bead[first + (k + 1) % kBeads];
    const auto &prev = bead[first + (k + kBeads - 1) % kBeads];
    const double share = 0.5 * (dist(next, b.second) + dist(b.second, prev));
    const int cell = static_cast<int>(b.second[2]);
    for (const int other : near)
      length[{std::min(cell, other), std::max(cell, other)}] += 0.5 * share;
  }
  return length;
}

void expect_brute_force_lengths(LammpsSession &s, double period, int &most)
{
  const auto expected = brute_force_lengths(s, period, most);
  const auto rows = local_rows(s, "contact");
  ASSERT_EQ(rows.size(), expected.size());
  double worst = 0.0;
  for (const auto &row : rows) {
    const std::pair<int, int> key{static_cast<int>(row[Contact::A]),
                                  static_cast<int>(row[Contact::B])};
    ASSERT_EQ(expected.count(key), 1u) << "cells " << key.first << ", " << key.second;
    worst = std::max(worst, std::fabs(row[Contact::LENGTH] - expected.at(key)));
  }
  measured("largest contact-length deviation (um)", worst);
  EXPECT_LT(worst, 1e-12);
}

}    // namespace

// The cells each bead touches come from the pair style's half list, ghosts' entries
// reverse-communicated to their owners: across periodic images with newton on and off
// (a ghost pair seen once or twice) the lengths equal the brute force; and a bead touching
// more than the 4 cells a bead's set holds (5 rings crowded at one bead) makes the
// compute use its full neighbour list, again with the brute-force lengths.
TEST(ContactCompute, ContactLengthsEqualTheBruteForceAcrossImagesAndAtCrowdedBeads)
{
  for (const std::string newton : {"on", "off"}) {
    SCOPED_TRACE("newton " + newton);
    LammpsSession s;
    // three pressed cells (centres 7.2 um apart) meeting near x = 16, the boundary of the
    // periodic box, their rings straddling it; and two cells facing each other across it,
    // so that every bead pair between them has a ghost (and is in one rank's list only)
    const double hw = 16.0, c = hw - 2.5, d = 7.2 / std::sqrt(3.0);
    scene(s, hw, true, 0.0, newton);
    for (int k = 0; k < 3; k++) {
      const double a = M_PI + 2.0 * M_PI * k / 3.0;
      add_cell(s, 1 + k % 2, c + d * std::cos(a), d * std::sin(a));
    }
    add_cell(s, 1, hw - kRadius - 0.05, -11.5);
    add_cell(s, 2, -hw + kRadius + 0.05, -11.5);
    bonds_and_pressure(s, 4000, 1000, 0.0, 0.0);
    jiggle(s, 0.08, 41);
    s.cmd("run 0 post no");
    int most = 0;
    expect_brute_force_lengths(s, 2.0 * hw, most);
    EXPECT_GE(most, 2) << "a bead at the junction touches two cells";
    EXPECT_LE(most, 4) << "the half-list path holds up to 4 cells per bead";
  }
  {
    LammpsSession s;
    scene(s, 30.0, false);
    add_cell(s, 1, 0.0, 0.0);    // its first bead at (kRadius, 0)
    for (int k = 0; k < 5; k++) {
      const double a = 2.0 * M_PI * k / 5.0, d = kRadius + 0.2;
      add_cell(s, 2, kRadius + d * std::cos(a), d * std::sin(a));
    }
    bonds_and_pressure(s, 4000, 1000, 0.0, 0.0);
    s.cmd("run 0 post no");
    int most = 0;
    expect_brute_force_lengths(s, 0.0, most);
    EXPECT_GE(most, 5) << "the first bead touches all five rings";
  }
}

// One row per ring bond, strain = (r - l0)/l0 with r from compute bond/local and l0 the
// bond style's; per bead, the mean of its two bonds.
TEST(StrainCompute, RowsMatchBondLocalDistancesAndBeadsAverageTheirTwoBonds)
{
  LammpsSession s;
  scene(s, 30.0, false);
  two_cells(s, 2.0);
  bonds_and_pressure(s, 4000, 1000, 0.0, 0.0);
  s.cmd("bond_coeff 2 1000 0.4");
  s.cmd("compute dist all bond/local dist");
  s.cmd("compute ends all property/local batom1 batom2");
  jiggle(s, 0.06, 31);
  s.cmd("run 0 post no");

  const auto dist = local_rows(s, "dist");
  const auto ends = local_rows(s, "ends");
  ASSERT_EQ(dist.size(), ends.size());
  std::map<std::pair<int, int>, double> length;
  for (size_t r = 0; r < dist.size(); r++) {
    const int a = static_cast<int>(ends[r][1]), b = static_cast<int>(ends[r][2]);
    length[{std::min(a, b), std::max(a, b)}] = dist[r][1];
  }
  auto *atom = s.lmp()->atom;
  const auto rows = local_rows(s, "strain");
  ASSERT_EQ(rows.size(), 2u * kBeads);
  std::map<int, std::vector<double>> of_bead;
  for (const auto &row : rows) {
    const int a = static_cast<int>(row[1]), b = static_cast<int>(row[2]);
    const int cell = atom->molecule[atom->map(a)];
    EXPECT_TRUE(b == a + 1 || (b == a + 1 - kBeads && (a % kBeads) == 0))
        << "bond " << a << "-" << b << " does not run counter-clockwise";
    const double l0 = cell == 1 ? kL0 : 0.4;
    const double r = length.at({std::min(a, b), std::max(a, b)});
    EXPECT_NEAR(row[3], (r - l0) / l0, 1e-12);
    of_bead[a].push_back(row[3]);
    of_bead[b].push_back(row[3]);
  }
  auto *strain = compute(s, "strain");
  strain->compute_peratom();
  double spread = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    const auto &two = of_bead.at(atom->tag[i]);
    ASSERT_EQ(two.size(), 2u);
    EXPECT_NEAR(strain->vector_atom[i], 0.5 * (two[0] + two[1]), 1e-14);
    spread = std::max(spread, std::fabs(two[0] - two[1]));
  }
  EXPECT_GT(spread, 0.1) << "the jiggle should make neighbouring bonds differ";
}

TEST(Errors, ComputeErrorsNameTheCommandTheArgumentAndTheRemedy)
{
  LammpsSession s;
  scene(s, 30.0, false);
  two_cells(s, 0.5);
  bonds_and_pressure(s, 4000, 1000, 0.0, 0.0);
  expect_error(s, "compute bad all epicell/cell pressure",
               {"compute epicell/cell", "'pressure'", "fix ID"});
  expect_error(s, "compute bad all epicell/cell shape yes",
               {"compute epicell/cell", "'shape'", "lineage"});
  expect_error(s, "compute bad all epicell/contact extra",
               {"compute epicell/contact", "'extra'", "usage"});
  expect_error(s, "compute bad all epicell/strain 1", {"compute epicell/strain", "usage"});

  s.cmd("compute nofix all epicell/cell pressure nosuch");
  expect_error(s, "run 0 post no", {"compute epicell/cell", "'nosuch'", "epicell/pressure"});
  s.cmd("uncompute nofix");
  s.cmd("fix nve all nve");
  s.cmd("compute wrongfix all epicell/cell pressure nve lineage p");
  expect_error(s, "run 0 post no", {"compute epicell/cell", "'nve'", "not epicell/pressure"});
  s.cmd("uncompute wrongfix");
  s.cmd("compute flat all epicell/cell lineage nve");
  expect_error(s, "run 0 post no", {"compute epicell/cell", "'nve'", "epicell/divide"});
  s.cmd("uncompute flat");

  s.cmd("group half id 1:38");
  s.cmd("compute partial half epicell/cell");
  s.cmd("dump d all local 1 /tmp/epicell_test_partial.dump c_partial[1]");
  expect_error(s, "run 0 post no", {"compute epicell/cell", "group half", "part of cell 1",
                                     "whole cells"});
  s.cmd("undump d");
  s.cmd("uncompute partial");

  s.cmd("pair_style none");
  expect_error(s, "run 0 post no", {"compute epicell/contact", "pair_style epicell/contact"});
}
