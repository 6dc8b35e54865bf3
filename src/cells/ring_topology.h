/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// Ring neighbours of every local bead, from LAMMPS's own special (1-2) lists.
//
// Cell molecule convention (doc/epicell_cell_molecule.rst): the beads of one cell have consecutive atom
// tags that increase counter-clockwise around the ring, with one wrap-around from the
// largest tag back to the smallest. So of a bead's two 1-2 partners the one with tag+1,
// or else the one that is not tag-1, comes next. This needs no global information and
// stays true through division (fix epicell/divide re-tags daughters in ring order).
#ifndef EPICELL_RING_TOPOLOGY_H
#define EPICELL_RING_TOPOLOGY_H

#include "pointers.h"

#include <memory>
#include <vector>

namespace EpiCell {

class RingTopology : protected LAMMPS_NS::Pointers {
 public:
  // Every style of one LAMMPS instance shares one table (the first style to need it after
  // a neighbour-list build fills it for all); `style` names the command in errors.
  RingTopology(LAMMPS_NS::LAMMPS *lmp, const char *style);

  // (Re)builds the local indices of the closest images of each owned bead's ring
  // neighbours. Ghosts carry no special lists in LAMMPS, so styles that need ghost ring
  // data (tangents) compute it on the owner and forward-communicate it. Cheap to call
  // every step: rebuilds only after reneighbouring, during the setup of a run (which
  // sorts the atoms) and after a change in the atom count.
  void update();

  int prev(int i) const { return table_->prev[i]; }
  int next(int i) const { return table_->next[i]; }
  // True for the one bead per cell whose previous neighbour has a larger tag (the
  // first bead of the cell's tag block): counting these counts cells without a reduction.
  bool is_anchor(int i) const;

  // The cells of the owned beads, numbered 0..ncells-1 on this rank (in order of first
  // bead): slot[i] for owned bead i, id[slot] the cell's molecule ID. Built on first use
  // after a neighbour-list build (as the ring neighbours), so that per-cell sums index
  // arrays instead of looking up molecule IDs bead by bead. Call update() first.
  struct Cells {
    std::vector<int> slot;
    std::vector<LAMMPS_NS::tagint> id;
  };
  const Cells &cells();

  struct Table {
    LAMMPS_NS::bigint built_at = -1;
    int built_nlocal = -1, built_nall = -1;
    std::vector<int> prev, next;
    bool cells_built = false;
    Cells cells;
  };

 private:
  void neighbours_by_tag(int i, LAMMPS_NS::tagint &prev_tag, LAMMPS_NS::tagint &next_tag) const;
  int closest(int i, LAMMPS_NS::tagint tag) const;

  const char *style_;
  std::shared_ptr<Table> table_;
};

}    // namespace EpiCell

#endif
