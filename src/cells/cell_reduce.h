/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// Sums per-cell (or per cell pair) contributions over the ranks that hold them.
//
// Each rank passes its partial sums keyed by an integer (a molecule ID, or a cell-pair
// key); every rank gets back the totals of the keys it passed. The partials travel by
// LAMMPS's rendezvous communication to rank key % nprocs and back, so the messages grow
// with the keys a rank holds, not with the size of the whole system. Collective: every
// rank must call it, with or without keys.
#ifndef EPICELL_CELL_REDUCE_H
#define EPICELL_CELL_REDUCE_H

#include "pointers.h"

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace EpiCell {

using PartialSums = std::unordered_map<std::uint64_t, std::vector<double>>;

// How the partials of one column combine. `min` picks one of the contributors of a key
// (a column holding each contributor's rank: the lowest wins), so that a job done on the
// totals, such as reporting a cell pair once, falls to exactly one rank.
enum class Combine { sum, min };

// `width` values per key; the partials' vectors must all have that size. `combine` gives
// one entry per column; empty: every column is summed.
PartialSums reduce_by_key(LAMMPS_NS::LAMMPS *lmp, const PartialSums &partials, int width,
                          const std::vector<Combine> &combine = {});

}    // namespace EpiCell

#endif
