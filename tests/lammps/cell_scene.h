/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// Small scenes shared by the in-process tests: one or a few ring cells in a box.
#ifndef EPICELL_TEST_CELL_SCENE_H
#define EPICELL_TEST_CELL_SCENE_H

#include "lammps_session.h"

#include "atom.h"
#include "atom_vec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <vector>
#include <string>

namespace EpiCell::Test {

constexpr int kBeads = 76;
constexpr double kRadius = 4.0;
constexpr double kCellMass = 1000.0;
inline double rest_length(double radius = kRadius, int beads = kBeads)
{
  return 2.0 * radius * std::sin(M_PI / beads);
}

// Prints a measured number with the test's output (and records it in the XML report),
// so that logs show how far inside its tolerance a test passed.
inline double measured(const std::string &name, double value)
{
  ::testing::Test::RecordProperty(name, std::to_string(value));
  std::printf("[ measured ] %s = %.3e\n", name.c_str(), value);
  return value;
}

// Adds one ring cell of `type` (bond type = type) centred at (x, y); in a box of
// atom_style angle (box_commands with angles) with its ring angles, angle type = type.
inline void add_cell(LammpsSession &s, int type, double x, double y, double radius = kRadius)
{
  const std::string mol = "ring" + std::to_string(type) + "_" + std::to_string(int(radius * 1000));
  // one template per type and radius, defined with the first such cell
  if (s.lmp()->atom->find_molecule(const_cast<char *>(mol.c_str())) < 0)
    s.cmd("molecule " + mol + " " +
          write_ring_molecule(mol, kBeads, radius, type, kCellMass,
                              s.lmp()->atom->avec->angles_allow != 0));
  s.cmd("create_atoms 0 single " + std::to_string(x) + " " + std::to_string(y) + " 0 mol " + mol +
        " 4321 rotate 0 0 0 1 units box");
}

// Runs `command`, which must fail with an error that mentions every one of `needles`.
inline void expect_error(LammpsSession &s, const std::string &command,
                         const std::vector<std::string> &needles)
{
  try {
    s.cmd(command);
    ADD_FAILURE() << "no error for: " << command;
  } catch (std::runtime_error &e) {
    for (const auto &needle : needles)
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
          << "error for '" << command << "' does not mention '" << needle << "': " << e.what();
  }
}

// One needle (a string literal: a braced list goes to the overload above).
inline void expect_error(LammpsSession &s, const std::string &command, const char *needle)
{
  expect_error(s, command, std::vector<std::string>{needle});
}

// A number out of double range (1e400) in a command: LAMMPS 29 Sep 2021 passes it on as inf
// and the style refuses it (`needle`); newer LAMMPS (4 Feb 2025) refuses it itself, "...
// is out of range", a clear error too. Either is a pass.
inline void expect_number_refused(LammpsSession &s, const std::string &command,
                                  const std::string &needle)
{
  try {
    s.cmd(command);
    ADD_FAILURE() << "no error for: " << command;
  } catch (std::runtime_error &e) {
    const std::string what = e.what();
    EXPECT_TRUE(what.find(needle) != std::string::npos ||
                what.find("out of range") != std::string::npos)
        << "error for '" << command << "' mentions neither '" << needle
        << "' nor LAMMPS's 'out of range': " << what;
  }
}

// Gives every local bead a velocity of 0.3 um/us that varies with its tag: a moving scene
// whose friction and medium forces are not zero.
inline void stir(LammpsSession &s)
{
  auto *atom = s.lmp()->atom;
  for (int i = 0; i < atom->nlocal; i++) {
    atom->v[i][0] = 0.3 * std::sin(0.7 * atom->tag[i]);
    atom->v[i][1] = 0.3 * std::cos(1.3 * atom->tag[i]);
  }
}

// Displaces every local bead by a uniform random amount in [-amp, amp] in x and y.
inline void jiggle(LammpsSession &s, double amp, unsigned seed)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-amp, amp);
  auto *atom = s.lmp()->atom;
  for (int i = 0; i < atom->nlocal; i++) {
    atom->x[i][0] += u(gen);
    atom->x[i][1] += u(gen);
  }
}

// Largest deviation between LAMMPS's forces and minus the central-difference gradient of
// the total energy, relative to the largest force component.
inline double gradient_error(LammpsSession &s, double h)
{
  auto *atom = s.lmp()->atom;
  s.energy();
  const int n = atom->nlocal;
  std::vector<double> f(2 * n);
  double fmax = 0.0;
  for (int i = 0; i < n; i++)
    for (int d = 0; d < 2; d++) {
      f[2 * i + d] = atom->f[i][d];
      fmax = std::max(fmax, std::fabs(atom->f[i][d]));
    }
  double worst = 0.0;
  for (int k = 0; k < n; k++) {
    const auto tag = atom->tag[k];
    for (int d = 0; d < 2; d++) {
      int i = s.local(tag);
      const double x0 = atom->x[i][d];
      atom->x[i][d] = x0 + h;
      const double ep = s.energy();
      i = s.local(tag);
      atom->x[i][d] = x0 - h;
      const double em = s.energy();
      i = s.local(tag);
      atom->x[i][d] = x0;
      const double fd = -(ep - em) / (2.0 * h);
      worst = std::max(worst, std::fabs(fd - f[2 * k + d]) / fmax);
    }
  }
  return worst;
}

}    // namespace EpiCell::Test

#endif
