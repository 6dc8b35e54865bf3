// ContactTally: pair style epicell/contact's per-cell-pair contact sums, keyed by
// PairEpiCellContact::contact_key, in one flat table (open addressing, linear probing)
// over a vector of entries. The tally is refilled on every step somebody reads it;
// clear() keeps the storage, so refilling allocates nothing (a std::unordered_map
// allocated and freed one node per cell pair on every tallied step).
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

class ContactTally {
 public:
  using Entry = std::pair<std::uint64_t, ContactSum>;

  // The index of `key`'s entry, a zeroed one added if absent. Indices stay valid until
  // clear(); references to entries only until the next addition.
  size_t index(std::uint64_t key)
  {
    if (2 * (entries_.size() + 1) > keys_.size()) grow();
    size_t h = probe(key);
    if (keys_[h] != key) {
      keys_[h] = key;
      slots_[h] = entries_.size();
      entries_.push_back({key, ContactSum()});
    }
    return slots_[h];
  }
  ContactSum &at(size_t k) { return entries_[k].second; }
  ContactSum &operator[](std::uint64_t key) { return at(index(key)); }
  // The entry of `key`, nullptr if absent.
  const ContactSum *find(std::uint64_t key) const
  {
    if (keys_.empty()) return nullptr;
    const size_t h = probe(key);
    return keys_[h] == key ? &entries_[slots_[h]].second : nullptr;
  }

  void clear()
  {
    std::fill(keys_.begin(), keys_.end(), EMPTY);
    entries_.clear();
  }
  size_t size() const { return entries_.size(); }
  bool empty() const { return entries_.empty(); }
  // the entries in order of first addition, as (key, sums)
  std::vector<Entry>::const_iterator begin() const { return entries_.begin(); }
  std::vector<Entry>::const_iterator end() const { return entries_.end(); }
  double memory_bytes() const
  {
    return static_cast<double>(keys_.capacity() * (sizeof(std::uint64_t) + sizeof(size_t)) +
                               entries_.capacity() * sizeof(Entry));
  }

 private:
  // No cell pair has this key: contact_key(a, b) puts the lower ID in the high half and
  // the higher in the low one, so both would be 2^32 - 1, a = b (a cell's contacts with
  // itself, never tallied) within the 32 bits the key keeps of each ID.
  static constexpr std::uint64_t EMPTY = ~std::uint64_t(0);

  size_t probe(std::uint64_t key) const
  {
    const size_t mask = keys_.size() - 1;
    size_t h = (key * 0x9E3779B97F4A7C15ULL) >> 32 & mask;
    while (keys_[h] != EMPTY && keys_[h] != key) h = (h + 1) & mask;
    return h;
  }

  void grow()
  {
    const size_t size = std::max<size_t>(64, 2 * keys_.size());
    keys_.assign(size, EMPTY);
    slots_.assign(size, 0);
    for (size_t k = 0; k < entries_.size(); k++) {
      const size_t h = probe(entries_[k].first);
      keys_[h] = entries_[k].first;
      slots_[h] = k;
    }
  }

  std::vector<std::uint64_t> keys_;
  std::vector<size_t> slots_;
  std::vector<Entry> entries_;
};

}    // namespace EpiCell

#endif
