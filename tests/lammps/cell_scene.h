// Small scenes shared by the in-process tests: one or a few ring cells in a box.
#ifndef EPICELL_TEST_CELL_SCENE_H
#define EPICELL_TEST_CELL_SCENE_H

#include "lammps_session.h"

#include "atom.h"

#include <cmath>
#include <random>
#include <string>

namespace EpiCell::Test {

constexpr int kBeads = 76;
constexpr double kRadius = 4.0;
constexpr double kCellMass = 1000.0;
inline double rest_length(double radius = kRadius, int beads = kBeads)
{
  return 2.0 * radius * std::sin(M_PI / beads);
}

// Adds one ring cell of `type` (bond type = type) centred at (x, y).
inline void add_cell(LammpsSession &s, int type, double x, double y, double radius = kRadius)
{
  const std::string mol = "ring" + std::to_string(type) + "_" + std::to_string(int(radius * 1000));
  s.cmd("molecule " + mol + " " +
        write_ring_molecule(mol, kBeads, radius, type, kCellMass));
  s.cmd("create_atoms 0 single " + std::to_string(x) + " " + std::to_string(y) + " 0 mol " + mol +
        " 4321 rotate 0 0 0 1 units box");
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

}    // namespace EpiCell::Test

#endif
