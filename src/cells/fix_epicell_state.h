/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// Base of the EpiCell2D fixes that keep per-cell state on every bead of the cell: a
// per-atom array of `ncols` doubles that migrates with its atom, is saved in restart
// files and is the fix's per-atom output. Derived fixes set new atoms' values in
// initial_state().
#ifndef EPICELL_FIX_EPICELL_STATE_H
#define EPICELL_FIX_EPICELL_STATE_H

#include "fix.h"

#include <string>
#include <unordered_map>
#include <vector>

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
  // The global state (global_state()) in restart files, for fixes that set restart_global.
  void write_restart(FILE *) override;
  void restart(char *) override;
  // New atoms: the values a data file's section gave them, else initial_state().
  void set_arrays(int) final;

  // write_data keeps the per-cell state: each fix writes a header line
  // "<values> EpiCellGlobal-<ID>" with its global state, and the first of these fixes
  // writes one section "EpiCellState" of rows "tag, then the values of every such fix in
  // the order they were defined" (one section for all: LAMMPS 29 Sep 2021, Debian 12's,
  // misread a data file with two fix sections in a row). read_data puts them back with
  //   fix <ID1> EpiCellGlobal-<ID1> EpiCellState  fix <ID2> EpiCellGlobal-<ID2> NULL
  // the fixes defined in either order: the section's columns follow the order of the
  // header lines in the file, which is the writing run's order. A plain read_data of such
  // a file stops at the unknown header line, whose text says how to read it, instead of
  // resetting every cell.
  void write_data_header(FILE *, int) override;
  void read_data_header(char *) override;
  void write_data_section_size(int, int &, int &) override;
  void write_data_section_pack(int, double **) override;
  void write_data_section_keyword(int, FILE *) override;
  void write_data_section(int, FILE *, int, double **, int) override;
  void read_data_section(char *, int, char *, tagint) override;
  bigint read_data_skip_lines(char *) override;

 protected:
  virtual void initial_state(int) = 0;
  // Which of these fixes writes the data file's section: the first defined, decided alike
  // on every rank (write_data's header, written on rank 0 only, is too late for that).
  // Derived init() calls it; write_data runs init() first.
  void choose_data_section();
  // Global (not per-atom) state that restart and data files must carry too; derived fixes
  // with such state override both (and set restart_global).
  virtual std::vector<double> global_state() const { return {}; }
  virtual void set_global_state(const std::vector<double> &) {}
  // Stops with an error when a restart file holds this style's state under another fix
  // ID (it would be dropped without a word). Call in the constructor.
  void require_restart_id();

  // Derived constructors call this once their settings are parsed, so that
  // initial_state() can use them for the atoms that exist already.
  void init_state();

  const int ncols;
  double **state;

 private:
  // values read from a data file section, by atom tag, until read_data's set_arrays()
  // calls for the new atoms (which come after the sections are read)
  std::unordered_map<tagint, std::vector<double>> from_data;
  // a derived constructor that stops on an error never registers: nothing to undo
  bool registered;
  // the position of this fix's header line among those read_data has read so far
  // (-1: none since the last section was read): the order of the section's columns
  int data_order;
};

}    // namespace LAMMPS_NS

#endif
