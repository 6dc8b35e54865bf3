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

// `width` values per key; the partials' vectors must all have that size.
PartialSums reduce_by_key(LAMMPS_NS::LAMMPS *lmp, const PartialSums &partials, int width);

}    // namespace EpiCell

#endif
