/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// The checks that an accelerated variant of the styles (/omp threads, /kk KOKKOS) gives the
// plain styles' numbers: one evaluation of a pressed, sliding seven-cell cluster (forces,
// energy, pressure, contact tallies to round-off) and a growing run (the same divisions,
// positions to round-off growth). Used by test_omp.cpp and test_kokkos.cpp.
#ifndef EPICELL_TEST_VARIANT_COMPARE_H
#define EPICELL_TEST_VARIANT_COMPARE_H

#include "cell_scene.h"

#include "compat/epicell_compat.h"

#include "compute.h"
#include "modify.h"
#include "update.h"

#include <array>
#include <functional>
#include <map>
#include <utility>

namespace EpiCell::Test {

inline std::string variant_params()
{
  return std::string(EPICELL_POTENTIALS) + "/epicell2d.params";
}

// Seven cells (a soft one inside a hexagon of stiff and soft ones), pressed, sliding, with
// friction and self-repulsion on. A variant's switches (package, suffix) come before.
inline void sliding_cluster(LammpsSession &s)
{
  const std::string params = variant_params();
  s.cmds(box_commands(40.0, 2, true));
  s.cmd("special_bonds lj 0.0 0.0 0.0");
  add_cell(s, 2, 0.0, 0.0);
  for (int k = 0; k < 6; k++)
    add_cell(s, 1 + k % 2, 8.3 * std::cos(k * M_PI / 3), 8.3 * std::sin(k * M_PI / 3));
  s.cmd("bond_coeff * file " + params + " stiff soft");
  s.cmd("pair_style epicell/contact self yes");
  s.cmd("pair_coeff * * file " + params + " stiff soft mu 200.0");
  s.cmd("comm_modify vel yes cutoff 2.0");
  s.cmd("fix p all epicell/pressure file " + params + " stiff soft");
  s.cmd("fix_modify p virial yes");
  s.cmd("fix 2d all enforce2d");
  s.cmd("thermo_style custom step pe press");
  jiggle(s, 0.12, 7);
  stir(s);
}

using AtomState = std::map<LAMMPS_NS::tagint, std::array<double, 4>>;    // fx fy x y

inline AtomState state_by_tag(LammpsSession &s)
{
  auto *atom = s.lmp()->atom;
  AtomState out;
  for (int i = 0; i < atom->nlocal; i++)
    out[atom->tag[i]] = {atom->f[i][0], atom->f[i][1], atom->x[i][0], atom->x[i][1]};
  return out;
}

struct Evaluation {
  AtomState atoms;
  // per bead: the pair style's energy and virial xx, yy, xy (compute pe/atom, stress/atom)
  std::map<LAMMPS_NS::tagint, std::array<double, 4>> per_atom;
  double pe = 0.0, press = 0.0;
  // compute epicell/contact rows: (cell1, cell2) -> contacts, F_conservative x y, F_friction x y
  std::map<std::pair<int, int>, std::vector<double>> contacts;
};

// The evaluation at step 0 of sliding_cluster, with its contact tally.
inline Evaluation evaluate_cluster(LammpsSession &s, const std::string &name)
{
  Evaluation e;
  s.cmd("compute contact all epicell/contact");
  s.cmd("compute pe_atom all pe/atom pair");
  s.cmd("compute stress_atom all stress/atom NULL pair");
  // a dump schedules the tally of the evaluation at step 0
  s.cmd("dump d all local 100 " + scratch_path(name + ".dump") + " c_contact[1] c_contact[2]");
  // a dump of the per-atom computes schedules their energy and virial tallies
  s.cmd("dump a all custom 100 " + scratch_path(name + ".atoms") +
        " id c_pe_atom c_stress_atom[1] c_stress_atom[2] c_stress_atom[4]");
  s.cmd("run 0 post no");
  auto *c = EpiCell::find_compute(s.lmp()->modify, "contact");
  if (!c) throw std::runtime_error("no compute contact");
  if (c->invoked_local != s.lmp()->update->ntimestep) c->compute_local();
  for (int r = 0; r < c->size_local_rows; r++) {
    const double *row = c->array_local[r];
    e.contacts[{int(row[0]), int(row[1])}] = std::vector<double>(row + 2, row + c->size_local_cols);
  }
  s.cmd("undump d");
  s.cmd("undump a");
  auto *pe = EpiCell::find_compute(s.lmp()->modify, "pe_atom");
  auto *stress = EpiCell::find_compute(s.lmp()->modify, "stress_atom");
  if (!pe || !stress) throw std::runtime_error("no per-atom computes");
  for (int i = 0; i < s.lmp()->atom->nlocal; i++)
    e.per_atom[s.lmp()->atom->tag[i]] = {pe->vector_atom[i], stress->array_atom[i][0],
                                         stress->array_atom[i][1], stress->array_atom[i][3]};
  e.atoms = state_by_tag(s);
  e.pe = s.thermo("pe");
  e.press = s.thermo("press");
  return e;
}

inline void expect_same_evaluation(const Evaluation &plain, const Evaluation &variant,
                                   const std::string &name)
{
  double fmax = 0.0, worst = 0.0;
  for (const auto &kv : plain.atoms)
    for (int d = 0; d < 2; d++) {
      fmax = std::max(fmax, std::fabs(kv.second[d]));
      worst = std::max(worst, std::fabs(kv.second[d] - variant.atoms.at(kv.first)[d]));
    }
  ASSERT_GT(fmax, 100.0) << "the cells press and slide";
  EXPECT_LT(measured(name + "_force_difference", worst / fmax), 1e-12);
  EXPECT_NEAR(variant.pe, plain.pe, 1e-10 * std::fabs(plain.pe));
  EXPECT_NEAR(variant.press, plain.press, 1e-10 * std::fabs(plain.press));
  // per bead: the energy and virial shares (ghost shares summed back to their owners)
  double emax = 0.0, vmax = 0.0, eworst = 0.0, vworst = 0.0;
  for (const auto &kv : plain.per_atom) {
    const auto &mine = variant.per_atom.at(kv.first);
    emax = std::max(emax, std::fabs(kv.second[0]));
    eworst = std::max(eworst, std::fabs(mine[0] - kv.second[0]));
    for (int k = 1; k < 4; k++) {
      vmax = std::max(vmax, std::fabs(kv.second[k]));
      vworst = std::max(vworst, std::fabs(mine[k] - kv.second[k]));
    }
  }
  ASSERT_GT(emax, 0.0);
  ASSERT_GT(vmax, 0.0);
  EXPECT_LT(measured(name + "_per_atom_energy_difference", eworst / emax), 1e-10);
  EXPECT_LT(measured(name + "_per_atom_virial_difference", vworst / vmax), 1e-10);
  // the same cell pairs in contact, each with the same bead contacts and force sums
  ASSERT_GE(plain.contacts.size(), 6u) << "the ring of six touches the centre cell";
  ASSERT_EQ(variant.contacts.size(), plain.contacts.size());
  double tally_worst = 0.0;
  for (const auto &kv : plain.contacts) {
    const auto &mine = variant.contacts.at(kv.first);
    for (size_t d = 0; d < mine.size(); d++)
      tally_worst = std::max(tally_worst, std::fabs(mine[d] - kv.second[d]));
  }
  EXPECT_LT(measured(name + "_contact_sum_difference_nN", tally_worst), 1e-9 * fmax);
}

struct Growth {
  double divisions = 0.0;
  AtomState atoms;
};

// sliding_cluster grown for 3000 steps with divisions every 100 and the medium's drag;
// with `between`, the run is split at step 1537 (not a check, sort or output step) and
// `between` runs there.
inline Growth grow_cluster(LammpsSession &s,
                           const std::function<void(LammpsSession &)> &between = nullptr)
{
  const std::string params = variant_params();
  s.cmd("fix div all epicell/divide 100 pressure p file " + params + " stiff soft");
  s.cmds({"fix nve all nve", "fix medium all epicell/medium file " + params + " stiff soft"});
  if (between) {
    s.cmd("run 1537 post no");
    between(s);
    s.cmd("run 3000 upto post no");
  } else {
    s.cmd("run 3000 post no");
  }
  return {s.fix_value("div", 3), state_by_tag(s)};
}

inline void expect_same_growth(const Growth &plain, const Growth &variant, const std::string &name,
                               double tolerance_um = 1e-8)
{
  EXPECT_GT(plain.divisions, 0.0) << "soft cells divided";
  EXPECT_EQ(variant.divisions, plain.divisions);
  ASSERT_EQ(variant.atoms.size(), plain.atoms.size());
  double worst = 0.0;
  for (const auto &kv : plain.atoms)
    for (int d = 2; d < 4; d++)
      worst = std::max(worst, std::fabs(kv.second[d] - variant.atoms.at(kv.first)[d]));
  EXPECT_LT(measured(name + "_position_difference_um", worst), tolerance_um);
}

}    // namespace EpiCell::Test

#endif
