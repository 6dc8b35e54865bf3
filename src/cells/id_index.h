/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// IdIndex: atom or molecule ID -> small integer (a slot), open addressing with linear
// probing. For per-bead lookups of a cell's ID, where std::unordered_map follows two
// pointers per probe and this array one: the hot loops of the cell sums, the division
// check and the division itself look up every bead.
#ifndef EPICELL_ID_INDEX_H
#define EPICELL_ID_INDEX_H

#include "lmptype.h"

#include <cstdint>
#include <vector>

namespace EpiCell {

class IdIndex {
 public:
  explicit IdIndex(size_t expected = 0)
  {
    size_t size = 16;
    while (size < 2 * expected) size *= 2;
    keys_.assign(size, -1);
    slots_.resize(size);
  }

  // The slot of `key`; an absent key is added with slot `fresh`, and `added` says so.
  int find_or_add(LAMMPS_NS::tagint key, int fresh, bool &added)
  {
    size_t h = probe(key);
    added = keys_[h] != key;
    if (added) {
      if (2 * (count_ + 1) > keys_.size()) {
        grow();
        h = probe(key);
      }
      keys_[h] = key;
      slots_[h] = fresh;
      count_++;
    }
    return slots_[h];
  }

  // The slot of `key`, -1 if absent.
  int find(LAMMPS_NS::tagint key) const
  {
    const size_t h = probe(key);
    return keys_[h] == key ? slots_[h] : -1;
  }

 private:
  size_t probe(LAMMPS_NS::tagint key) const
  {
    const size_t mask = keys_.size() - 1;
    size_t h = (static_cast<std::uint64_t>(key) * 0x9E3779B97F4A7C15ULL >> 32) & mask;
    while (keys_[h] != -1 && keys_[h] != key) h = (h + 1) & mask;
    return h;
  }

  void grow()
  {
    std::vector<LAMMPS_NS::tagint> keys(2 * keys_.size(), -1);
    std::vector<int> slots(2 * keys_.size());
    keys.swap(keys_);
    slots.swap(slots_);
    for (size_t k = 0; k < keys.size(); k++)
      if (keys[k] != -1) {
        const size_t h = probe(keys[k]);
        keys_[h] = keys[k];
        slots_[h] = slots[k];
      }
  }

  std::vector<LAMMPS_NS::tagint> keys_;    // -1: empty (IDs are positive)
  std::vector<int> slots_;
  size_t count_ = 0;
};

}    // namespace EpiCell

#endif
