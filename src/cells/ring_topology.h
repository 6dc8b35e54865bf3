// Ring neighbours of every local bead, from LAMMPS's own special (1-2) lists.
//
// Cell molecule convention (see README): the beads of one cell have consecutive atom
// tags that increase counter-clockwise around the ring, with one wrap-around from the
// largest tag back to the smallest. So of a bead's two 1-2 partners the one with tag+1,
// or else the one that is not tag-1, comes next. This needs no global information and
// stays true through division (fix epicell/divide re-tags daughters in ring order).
#ifndef EPICELL_RING_TOPOLOGY_H
#define EPICELL_RING_TOPOLOGY_H

#include "pointers.h"

#include <vector>

namespace EpiCell {

class RingTopology : protected LAMMPS_NS::Pointers {
 public:
  RingTopology(LAMMPS_NS::LAMMPS *lmp, const char *style) : Pointers(lmp), style_(style) {}

  // (Re)builds the local indices of the closest images of each owned bead's ring
  // neighbours. Ghosts carry no special lists in LAMMPS, so styles that need ghost ring
  // data (tangents) compute it on the owner and forward-communicate it. Cheap to call
  // every step: rebuilds only after reneighbouring, during the setup of a run (which
  // sorts the atoms) and after a change in the atom count.
  void update();

  int prev(int i) const { return prev_[i]; }
  int next(int i) const { return next_[i]; }
  // True for the one bead per cell whose previous neighbour has a larger tag (the
  // first bead of the cell's tag block): counting these counts cells without a reduction.
  bool is_anchor(int i) const;

 private:
  void neighbours_by_tag(int i, LAMMPS_NS::tagint &prev_tag, LAMMPS_NS::tagint &next_tag) const;

  const char *style_;
  LAMMPS_NS::bigint built_at_ = -1;
  int built_nlocal_ = -1, built_nall_ = -1;
  std::vector<int> prev_, next_;
};

}    // namespace EpiCell

#endif
