/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

/* EpiCell2D internal (growth) pressure: U = -P_c A_c per cell, with A_c the signed
   shoelace area of the cell's ring. The force on each bead is the exact gradient,
   F_i = (P/2) (y_{i+1} - y_{i-1}, x_{i-1} - x_{i+1}). Every bead carries its cell's
   pressure (a per-atom value that migrates with it), so the force and energy need
   nothing beyond the ghost atoms LAMMPS already has: no per-cell communication. */
#ifdef FIX_CLASS
// clang-format off
FixStyle(epicell/pressure,FixEpiCellPressure);
// clang-format on
#else

#ifndef EPICELL_FIX_PRESSURE_H
#define EPICELL_FIX_PRESSURE_H

#include "cells/fix_epicell_state.h"
#include "geometry/ring_geometry.h"

#include <vector>

namespace EpiCell {
class RingTopology;
}

namespace LAMMPS_NS {

class FixEpiCellPressure : public FixEpiCellState {
 public:
  FixEpiCellPressure(class LAMMPS *, int, char **);
  ~FixEpiCellPressure() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void min_setup(int) override;
  void post_force(int) override;
  void min_post_force(int) override;
  void initial_integrate(int) override;
  double compute_scalar() override;
  double compute_vector(int) override;

  // For fix epicell/divide: the state of local bead i (its cell's pressure and
  // whether that pressure still grows). Set every bead of a cell alike.
  double pressure(int i) const { return state[i][0]; }
  bool growing(int i) const { return state[i][1] != 0.0; }
  void set_state(int i, double pressure, bool growing);
  // The pressure a daughter of a cell of `type` whose mother had `mother` starts with.
  double newborn_pressure(int type, double mother) const;

  enum Law { CONSTANT, RAMP, INHERIT, TISSUE, AREA };

 protected:
  void initial_state(int) override;
  std::vector<double> global_state() const override { return {(double) law, tissue_time}; }
  void set_global_state(const std::vector<double> &) override;

  enum { PRESSURE, GROWING, NSTATE };
  EpiCell::RingTopology *ring;
  bigint vector_step;
  // the pressure forces (and their virial when asked): the /omp style threads them
  virtual void apply_forces(int vflag);
  // the pressure force on local bead i of the group (Ring::pressure_force)
  EpiCell::Ring::Vec2 pressure_force(int i, double **x) const;
  // stops the run: bead i has a non-finite position (a blow-up)
  [[noreturn]] void non_finite(int i);
  void check_first_step();

 private:
  Law law;
  double tissue_time;    // us since the fix was defined (law tissue)
  const char *law_name() const;
  double tissue_pressure(int type) const;
  // law area: P_c = P_T (Aref_T / A_c)^alpha_T (P_T in pmax), its energy per cell
  double area_pressure(int type, double area) const;
  double area_energy(int type, double area) const;
  void update_area_pressures();
  double area_energy_local = 0.0;    // law area: this rank's cells' energy, last force evaluation
  std::vector<double> p0, pmax, rate, aref, alpha;
  std::vector<int> typeset;
  double vector_values[5];

  void read_law(int narg, char **arg);
  void parse_keywords(int narg, char **arg);
  void parse_type(int ilo, int ihi, double p0_one, double pmax_one, double rate_one);
  void parse_area_type(int ilo, int ihi, double p_one, double aref_one, double alpha_one);
  void local_area_energy(double &area, double &energy);
  void reduce_vector();
};

}    // namespace LAMMPS_NS

#endif
#endif
