/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// KeyTable<T>: a value per cell pair, keyed by PairEpiCellContact::contact_key, in one
// flat table (open addressing, linear probing) over a vector of entries. ContactTally is
// pair style epicell/contact's per-cell-pair contact sums: refilled on every step somebody
// reads it; clear() keeps the storage, so refilling allocates nothing (a
// std::unordered_map allocated and freed one node per cell pair on every tallied step).
// compute epicell/contact keeps its membrane lengths per cell pair in a KeyTable<double>.
#ifndef EPICELL_CONTACT_TALLY_H
#define EPICELL_CONTACT_TALLY_H

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace EpiCell {

// Conservative (repulsion + adhesion) and friction force on the lower-ID cell of a pair
// from the other, summed over their bead contacts, and the number of those contacts.
struct ContactSum {
  double fc[2] = {0.0, 0.0};
  double ff[2] = {0.0, 0.0};
  int contacts = 0;
};

template <class T> class KeyTable {
 public:
  using Entry = std::pair<std::uint64_t, T>;

  // The index of `key`'s entry, a zeroed one added if absent. Indices stay valid until
  // clear(); references to entries only until the next addition.
  size_t index(std::uint64_t key)
  {
    if (2 * (entries_.size() + 1) > slots_.size()) grow();
    Slot &s = slots_[probe(key)];
    if (s.key != key) {
      s.key = key;
      s.entry = entries_.size();
      entries_.push_back({key, T()});
    }
    return s.entry;
  }
  T &at(size_t k) { return entries_[k].second; }
  T &operator[](std::uint64_t key) { return at(index(key)); }
  // The entry of `key`, nullptr if absent.
  const T *find(std::uint64_t key) const
  {
    if (slots_.empty()) return nullptr;
    const Slot &s = slots_[probe(key)];
    return s.key == key ? &entries_[s.entry].second : nullptr;
  }

  void clear()
  {
    std::fill(slots_.begin(), slots_.end(), Slot());
    entries_.clear();
  }
  size_t size() const { return entries_.size(); }
  bool empty() const { return entries_.empty(); }
  // the entries in order of first addition, as (key, value)
  typename std::vector<Entry>::const_iterator begin() const { return entries_.begin(); }
  typename std::vector<Entry>::const_iterator end() const { return entries_.end(); }
  double memory_bytes() const
  {
    return static_cast<double>(slots_.capacity() * sizeof(Slot) +
                               entries_.capacity() * sizeof(Entry));
  }

 private:
  // No cell pair has this key: contact_key(a, b) puts the lower ID in the high half and
  // the higher in the low one, so both would be 2^32 - 1, a = b (a cell's contacts with
  // itself, never tallied) within the 32 bits the key keeps of each ID.
  static constexpr std::uint64_t EMPTY = ~std::uint64_t(0);

  // a key and its entry's index side by side: a probe reads one cache line
  struct Slot {
    std::uint64_t key = EMPTY;
    size_t entry = 0;
  };

  size_t probe(std::uint64_t key) const
  {
    const size_t mask = slots_.size() - 1;
    size_t h = (key * 0x9E3779B97F4A7C15ULL) >> 32 & mask;
    while (slots_[h].key != EMPTY && slots_[h].key != key) h = (h + 1) & mask;
    return h;
  }

  void grow()
  {
    const size_t size = std::max<size_t>(64, 2 * slots_.size());
    slots_.assign(size, Slot());
    for (size_t k = 0; k < entries_.size(); k++) {
      Slot &s = slots_[probe(entries_[k].first)];
      s.key = entries_[k].first;
      s.entry = k;
    }
  }

  std::vector<Slot> slots_;
  std::vector<Entry> entries_;
};

using ContactTally = KeyTable<ContactSum>;

// The key of a pair of cells (molecule IDs a != b): the lower ID in the high half, the
// higher in the low one, exact for IDs up to 2^32 - 1 (pair epicell/contact refuses larger
// ones); first_cell() and second_cell() invert it.
inline std::uint64_t contact_key(std::int64_t a, std::int64_t b)
{
  const std::uint64_t lo = static_cast<std::uint64_t>(a < b ? a : b);
  const std::uint64_t hi = static_cast<std::uint64_t>(a < b ? b : a);
  return (lo << 32) | (hi & 0xffffffffu);
}
inline std::int64_t first_cell(std::uint64_t key)
{
  return static_cast<std::int64_t>(key >> 32);
}
inline std::int64_t second_cell(std::uint64_t key)
{
  return static_cast<std::int64_t>(key & 0xffffffffu);
}

}    // namespace EpiCell

#endif
