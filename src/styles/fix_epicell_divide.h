/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

/* EpiCell2D growth by division and death by local stress.
   Every `nevery` steps each living cell with area >= A_div divides through its area
   centroid: both daughters are rings of exactly N beads and N bonds (its arc of the
   mother's outline plus the chord, re-sampled; the two new membranes `gap` apart), so a
   division inserts N beads and N bonds. Daughter A keeps the mother's tags and molecule
   ID; daughter B gets N new tags and a new molecule ID, numbered deterministically in
   the order of the mothers' IDs. A cell dies when its area falls below A_death, or when
   the contact force on it per unit perimeter stays above P_death, or its aspect ratio
   above X_death, for a dwell time: it
   loses its pressure, stops growing and collapses (or is removed, `remove yes`).
   The work and messages of a division step grow with the cells that divide or straddle
   processor boundaries, not with the size of the tissue. */
#ifdef FIX_CLASS
// clang-format off
FixStyle(epicell/divide,FixEpiCellDivide);
// clang-format on
#else

#ifndef EPICELL_FIX_DIVIDE_H
#define EPICELL_FIX_DIVIDE_H

#include "cells/fix_epicell_state.h"
#include "cells/id_index.h"

#include <functional>
#include <unordered_map>
#include <vector>

namespace EpiCell {
class RingTopology;
}

namespace LAMMPS_NS {

class FixEpiCellDivide : public FixEpiCellState {
 public:
  FixEpiCellDivide(class LAMMPS *, int, char **);
  ~FixEpiCellDivide() override;
  int setmask() override;
  void init() override;
  void setup_pre_exchange() override;
  void setup(int) override;
  void post_integrate() override;
  void pre_exchange() override;
  double compute_vector(int) override;

  // per-atom columns (each bead carries its cell's values)
  enum { MOTHER, GENERATION, BIRTH, DWELL, ALIVE, NLINEAGE };
  enum Plane { RANDOM, LONG, SHORT, FIXED };

  // the rendezvous messages of a division step (defined in the .cpp)
  struct MotherBead;
  struct DaughterBead;

  struct Settings {
    int plane;
    double angle;    // radians, for FIXED
    double gap;
    bigint seed;
    double round;    // radians: the daughters' corners rounded to this turning angle; 0 = off
  };

 protected:
  void initial_state(int) override;
  std::vector<double> global_state() const override
  {
    return {(double) ndivisions, (double) ndeaths, (double) nfailed};
  }
  void set_global_state(const std::vector<double> &) override;

 private:
  std::vector<double> adiv, adeath, pdeath, xdeath, dwell;
  std::vector<int> typeset;
  Settings settings;
  int remove_dead;
  double min_cycle;    // 'cycle T': the least age at which a cell divides (0: off)
  char *pressure_id;
  class FixEpiCellPressure *pressure;
  class PairEpiCellContact *contact_pair;
  EpiCell::RingTopology *ring;

  // decided by the check (post_integrate), carried out in pre_exchange of the same step
  std::vector<tagint> pending_removal;
  std::unordered_map<tagint, int> pending_division;

  // running totals, identical on every rank
  bigint ndivisions, ndeaths, nfailed;
  bigint vector_step;
  std::vector<double> vector_values;

  void parse_keywords(int narg, char **arg);
  int parse_plane(int narg, char **arg, int iarg);
  void parse_type(int ilo, int ihi, double a_div, double a_death, double p_death, double t_dwell);
  void parse_aspect(int ilo, int ihi, double x_death);
  void check_cells();
  void kill(const std::vector<tagint> &cells);
  void remove_cells(const std::vector<tagint> &cells);
  void divide(const std::unordered_map<tagint, int> &beads);
  // `mine`: (cell, bead count) of each dividing cell whose anchor bead is owned here;
  // `maxes`: this rank's largest atom and molecule IDs
  int number_divisions(std::vector<tagint> &mine, tagint maxes[2], std::vector<tagint> &order,
                       std::vector<tagint> &first_tag, tagint &cell_base);
  void take_out_mothers(const std::vector<int> &beads, std::vector<MotherBead> &out,
                        std::vector<int> &procs);
  void insert_bead(DaughterBead &b);
  int centred_angle_type(int i) const;
  void insert_angles(int j, const DaughterBead &b);
  void delete_local(const std::vector<int> &del, const std::function<void(int)> &save = nullptr);
  void recount();
  bool any_pressure_death() const;
  bool old_enough(double birth) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
