// Base of the EpiCell2D fixes that keep per-cell state on every bead of the cell: a
// per-atom array of `ncols` doubles that migrates with its atom, is saved in restart
// files and is the fix's per-atom output. Derived fixes set new atoms' values in
// set_arrays().
#ifndef EPICELL_FIX_CELL_STATE_H
#define EPICELL_FIX_CELL_STATE_H

#include "fix.h"

namespace LAMMPS_NS {

class FixEpiCellState : public Fix {
 public:
  FixEpiCellState(class LAMMPS *, int, char **, int ncols);
  ~FixEpiCellState() override;

  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

 protected:
  // Derived constructors call this once their settings are parsed, so that
  // set_arrays() can use them for the atoms that exist already.
  void init_state();

  const int ncols;
  double **state;

 private:
  // a derived constructor that stops on an error never registers: nothing to undo
  bool registered;
};

}    // namespace LAMMPS_NS

#endif
