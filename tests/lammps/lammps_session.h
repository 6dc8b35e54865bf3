/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// A LAMMPS instance with the EpiCell2D plugin loaded, for in-process tests.
#ifndef EPICELL_TEST_LAMMPS_SESSION_H
#define EPICELL_TEST_LAMMPS_SESSION_H

#include "lammps.h"
#include "lmptype.h"

#include <string>
#include <vector>

namespace EpiCell::Test {

class LammpsSession {
 public:
  LammpsSession();
  // With more command-line switches, e.g. {"-k", "on", "-sf", "kk"} (KOKKOS is enabled only
  // from the command line).
  explicit LammpsSession(const std::vector<std::string> &switches);
  ~LammpsSession();
  LammpsSession(const LammpsSession &) = delete;
  LammpsSession &operator=(const LammpsSession &) = delete;

  void cmd(const std::string &line);
  void cmds(const std::vector<std::string> &lines);
  double thermo(const std::string &keyword);
  // Global scalar (index 0) or vector element (index >= 1) of a fix or compute.
  double fix_value(const std::string &id, int index);
  double compute_value(const std::string &id, int index);
  // Total potential energy after a `run 0` at the current coordinates.
  double energy();

  LAMMPS_NS::LAMMPS *lmp() { return lmp_; }
  // Local index of the atom with `tag`, -1 if not owned here.
  int local(LAMMPS_NS::tagint tag) const;

 private:
  LAMMPS_NS::LAMMPS *lmp_;
};

// A file name in /tmp private to this test process.
std::string scratch_path(const std::string &name);

// Writes a LAMMPS molecule template of a regular CCW ring cell (bead tags increase
// counter-clockwise: the cell molecule convention) and returns its path. With `angles`,
// also one ring angle per bead, prev-bead-next, of angle type `type` (a bending term).
std::string write_ring_molecule(const std::string &name, int beads, double radius, int type,
                                double cell_mass, bool angles = false);

// The commands that set up an empty 2D micro-units box for ring cells, with bond style
// epicell/membrane and one bond type per cell type. With `angles`: atom_style angle and
// one angle type per cell type, for a bending term of LAMMPS's angle styles.
std::vector<std::string> box_commands(double half_width, int ntypes, bool periodic,
                                      double bead_mass = 1000.0 / 76, bool angles = false);

}    // namespace EpiCell::Test

#endif
