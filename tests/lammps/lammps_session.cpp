/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "lammps_session.h"

#include "compat/epicell_compat.h"

#include "atom.h"
#include "compute.h"
#include "fix.h"
#include "input.h"
#include "library.h"
#include "modify.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace EpiCell::Test {

LammpsSession::LammpsSession() : LammpsSession(std::vector<std::string>()) {}

LammpsSession::LammpsSession(const std::vector<std::string> &switches)
{
  std::vector<std::string> words = {"epicell_test", "-log", "none", "-echo", "none",
                                    "-screen", "none", "-nocite"};
  words.insert(words.end(), switches.begin(), switches.end());
  std::vector<char *> args;
  for (auto &w : words) args.push_back(&w[0]);
  lmp_ = new LAMMPS_NS::LAMMPS(static_cast<int>(args.size()), args.data(), MPI_COMM_WORLD);
  cmd(std::string("plugin load ") + EPICELL_PLUGIN);
}

LammpsSession::~LammpsSession()
{
  delete lmp_;
}

void LammpsSession::cmd(const std::string &line)
{
  lammps_command(lmp_, line.c_str());
  if (lammps_has_error(lmp_)) {
    char msg[2048];
    lammps_get_last_error_message(lmp_, msg, sizeof(msg));
    throw std::runtime_error("LAMMPS command '" + line + "' failed: " + msg);
  }
}

void LammpsSession::cmds(const std::vector<std::string> &lines)
{
  for (const auto &l : lines) cmd(l);
}

double LammpsSession::thermo(const std::string &keyword)
{
  return lammps_get_thermo(lmp_, keyword.c_str());
}

double LammpsSession::fix_value(const std::string &id, int index)
{
  auto *fix = EpiCell::find_fix(lmp_->modify, id);
  if (!fix) throw std::runtime_error("no fix " + id);
  return index == 0 ? fix->compute_scalar() : fix->compute_vector(index - 1);
}

double LammpsSession::compute_value(const std::string &id, int index)
{
  auto *c = EpiCell::find_compute(lmp_->modify, id);
  if (!c) throw std::runtime_error("no compute " + id);
  if (index == 0) return c->compute_scalar();
  c->compute_vector();
  return c->vector[index - 1];
}

double LammpsSession::energy()
{
  cmd("run 0 post no");
  return thermo("pe");
}

int LammpsSession::local(LAMMPS_NS::tagint tag) const
{
  const int i = lmp_->atom->map(tag);
  return (i >= 0 && i < lmp_->atom->nlocal) ? i : -1;
}

// CTest runs test cases in parallel processes: each needs its own files.
std::string scratch_path(const std::string &name)
{
  return "/tmp/epicell_test_" + std::to_string(getpid()) + "_" + name;
}

std::string write_ring_molecule(const std::string &name, int beads, double radius, int type,
                                double cell_mass, bool angles)
{
  const std::string path = scratch_path(name + ".mol");
  std::ofstream out(path);
  out << "# ring cell for tests: " << beads << " beads, radius " << radius << "\n\n";
  out << beads << " atoms\n" << beads << " bonds\n";
  if (angles) out << beads << " angles\n";
  out << "\nCoords\n\n";
  for (int i = 0; i < beads; i++) {
    const double a = 2.0 * M_PI * i / beads;
    char line[128];
    snprintf(line, sizeof(line), "%d %.17g %.17g 0.0\n", i + 1, radius * cos(a), radius * sin(a));
    out << line;
  }
  out << "\nTypes\n\n";
  for (int i = 0; i < beads; i++) out << i + 1 << " " << type << "\n";
  out << "\nMolecules\n\n";
  for (int i = 0; i < beads; i++) out << i + 1 << " 1\n";
  out << "\nMasses\n\n";
  for (int i = 0; i < beads; i++) out << i + 1 << " " << cell_mass / beads << "\n";
  out << "\nBonds\n\n";
  for (int i = 0; i < beads; i++)
    out << i + 1 << " " << type << " " << i + 1 << " " << (i + 1) % beads + 1 << "\n";
  if (angles) {
    out << "\nAngles\n\n";
    for (int i = 0; i < beads; i++)
      out << i + 1 << " " << type << " " << (i + beads - 1) % beads + 1 << " " << i + 1 << " "
          << (i + 1) % beads + 1 << "\n";
  }
  return path;
}

std::vector<std::string> box_commands(double half_width, int ntypes, bool periodic,
                                      double bead_mass, bool angles)
{
  const std::string h = std::to_string(half_width);
  const std::string n = std::to_string(ntypes);
  return {"units micro",
          "dimension 2",
          angles ? "atom_style angle" : "atom_style bond",
          std::string("boundary ") + (periodic ? "p p p" : "f f p"),
          "atom_modify map array",
          "region box block -" + h + " " + h + " -" + h + " " + h + " -0.5 0.5",
          "create_box " + n + " box bond/types " + n + " extra/bond/per/atom 2" +
              (angles ? " angle/types " + n + " extra/angle/per/atom 3" : "") +
              " extra/special/per/atom 6",
          "mass * " + std::to_string(bead_mass),
          "special_bonds lj 0.0 1.0 1.0",
          "bond_style epicell/membrane",
          "neighbor 0.3 bin",
          "comm_modify cutoff 2.0",
          "timestep 0.005"};
}

}    // namespace EpiCell::Test
