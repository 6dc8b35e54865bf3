/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

/* EpiCell2D membrane spring: U = (K/2)(r - l0)^2 per bond type.
   The stiffness can be given as K or as the bead-count-independent membrane modulus
   E_m = K*l0 (a force), so a scene can change the beads per cell without changing the
   physics. */
#ifdef BOND_CLASS
// clang-format off
BondStyle(epicell/membrane,BondEpiCellMembrane);
// clang-format on
#else

#ifndef EPICELL_BOND_MEMBRANE_H
#define EPICELL_BOND_MEMBRANE_H

#include "bond.h"

#include <vector>

namespace LAMMPS_NS {

class BondEpiCellMembrane : public Bond {
 public:
  BondEpiCellMembrane(class LAMMPS *);
  ~BondEpiCellMembrane() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double equilibrium_distance(int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_data(FILE *) override;
  double single(int, double, int, int, double &) override;
  void *extract(const char *, int &) override;

 protected:
  double *k, *l0;
  // beads per ring the rest length was made for (parameter file form; 0 = not known),
  // so that the cell convention check can refuse a ring of another N
  double *beads;
  void allocate();
  // stops the run naming bond n of the bond list, its stretch and the remedy
  [[noreturn]] void blow_up(int n);
  int eval(int from, int to, double **f, void *ctx);
  // energy and virial of one bond (Bond::ev_tally; the /omp style: per thread)
  virtual void tally_bond(int i1, int i2, int nlocal, int newton_bond, double ebond, double fbond,
                          double delx, double dely, double delz, void *ctx);
  static constexpr double kMaxStretch = 10.0;
  // a bond may reach this share of the ghost cutoff before the run stops
  static constexpr double kGhostShare = 0.8;
  std::vector<double> rmax;    // per bond type, from set_limits()
  // Fills rmax at a run's setup (and when the bond types changed); every compute()
  // calls it before eval().
  void set_limits();
  void set_type(int type, double k_one, double l0_one, double beads_one = 0.0);
};

}    // namespace LAMMPS_NS

#endif
#endif
