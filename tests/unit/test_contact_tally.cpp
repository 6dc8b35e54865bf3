/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// ContactTally (src/cells/contact_tally.h): the flat per-cell-pair table of the pair style's
// contact tally. It must sum as a std::unordered_map does on any sequence of cell-pair keys,
// through growth and through clear() (which keeps its storage for the next tallied step).
#include "cells/contact_tally.h"

#include <gtest/gtest.h>

#include <map>
#include <vector>
#include <random>

using EpiCell::ContactSum;
using EpiCell::ContactTally;

namespace {

// PairEpiCellContact::contact_key: the lower molecule ID in the high half
std::uint64_t key_of(std::uint64_t a, std::uint64_t b)
{
  const std::uint64_t lo = a < b ? a : b, hi = a < b ? b : a;
  return (lo << 32) | (hi & 0xffffffffu);
}

// One tallied step: bead contacts between neighbouring cells, each adding its force to
// the pair's sums, keys in runs (a bead's contacts with one cell) as the pair loop makes them.
void tally_step(std::mt19937_64 &gen, int contacts, ContactTally &tally,
                std::map<std::uint64_t, ContactSum> &reference)
{
  std::uniform_int_distribution<std::uint64_t> cell(1, 3000);
  std::uniform_int_distribution<int> run(1, 4), neighbour(1, 60);
  std::normal_distribution<double> force(0.0, 10.0);
  size_t index = 0;
  std::uint64_t last = ~std::uint64_t(0);
  for (int k = 0; k < contacts;) {
    const std::uint64_t a = cell(gen), b = a + neighbour(gen);
    const std::uint64_t key = key_of(a, b);
    for (int r = run(gen); r > 0 && k < contacts; r--, k++) {
      if (key != last) {
        index = tally.index(key);    // as the pair loop: an index held across additions
        last = key;
      }
      const double f[4] = {force(gen), force(gen), force(gen), force(gen)};
      ContactSum &c = tally.at(index), &ref = reference[key];
      for (int d = 0; d < 2; d++) {
        c.fc[d] += f[d];
        c.ff[d] += f[2 + d];
        ref.fc[d] += f[d];
        ref.ff[d] += f[2 + d];
      }
      c.contacts++;
      ref.contacts++;
    }
  }
}

void expect_same(const ContactTally &tally, const std::map<std::uint64_t, ContactSum> &reference)
{
  ASSERT_EQ(tally.size(), reference.size());
  std::map<std::uint64_t, int> seen;
  for (const auto &kv : tally) {
    seen[kv.first]++;
    const auto it = reference.find(kv.first);
    ASSERT_NE(it, reference.end()) << kv.first;
    for (int d = 0; d < 2; d++) {
      // the same additions in the same order: equal to the bit
      EXPECT_EQ(kv.second.fc[d], it->second.fc[d]);
      EXPECT_EQ(kv.second.ff[d], it->second.ff[d]);
    }
    EXPECT_EQ(kv.second.contacts, it->second.contacts);
    const ContactSum *found = tally.find(kv.first);
    ASSERT_NE(found, nullptr);
    EXPECT_EQ(found->contacts, it->second.contacts);
  }
  for (const auto &kv : seen) EXPECT_EQ(kv.second, 1) << "each key once: " << kv.first;
}

}    // namespace

TEST(ContactTally, SumsAsAMapDoesThroughGrowthAndClear)
{
  std::mt19937_64 gen(11);
  ContactTally tally;
  EXPECT_EQ(tally.find(key_of(1, 2)), nullptr) << "an empty table finds nothing";
  // a first step far larger than the table (it grows many times), then smaller and larger
  // steps into the kept storage
  for (int contacts : {40000, 3000, 0, 60000, 17}) {
    std::map<std::uint64_t, ContactSum> reference;
    tally.clear();
    tally_step(gen, contacts, tally, reference);
    expect_same(tally, reference);
    // keys the step never saw are absent, also after clear() of a larger step
    EXPECT_EQ(tally.find(key_of(5000, 5001)), nullptr);
  }
}

TEST(ContactTally, ClearForgetsEveryKeyAndKeepsTheStorage)
{
  ContactTally tally;
  for (std::uint64_t a = 1; a <= 1000; a++) tally[key_of(a, a + 1)].contacts = 1;
  const double bytes = tally.memory_bytes();
  tally.clear();
  EXPECT_TRUE(tally.empty());
  EXPECT_EQ(tally.find(key_of(1, 2)), nullptr);
  EXPECT_EQ(tally.memory_bytes(), bytes) << "refilling allocates nothing";
  // a re-added key starts from zero
  EXPECT_EQ(tally[key_of(1, 2)].contacts, 0);
  EXPECT_EQ(tally.size(), 1u);
}

// The key holds two cell IDs exactly up to 2^32 - 1 each (pair epicell/contact refuses
// larger IDs under LAMMPS_SIZES=bigbig): distinct pairs give distinct keys, in either
// order the same one, and first_cell/second_cell give the IDs back.
TEST(ContactKey, IsExactAndInvertibleUpToTheLargestCellIdItHolds)
{
  const std::int64_t top = 0xffffffffLL;
  const std::vector<std::pair<std::int64_t, std::int64_t>> pairs = {
      {1, 2}, {1, top}, {top - 1, top}, {2, top}, {1LL << 31, (1LL << 31) + 1}, {7, top}};
  std::map<std::uint64_t, std::pair<std::int64_t, std::int64_t>> seen;
  for (const auto &p : pairs) {
    const std::uint64_t key = EpiCell::contact_key(p.first, p.second);
    EXPECT_EQ(key, EpiCell::contact_key(p.second, p.first));
    EXPECT_EQ(EpiCell::first_cell(key), std::min(p.first, p.second));
    EXPECT_EQ(EpiCell::second_cell(key), std::max(p.first, p.second));
    EXPECT_TRUE(seen.emplace(key, p).second) << p.first << " " << p.second;
  }
}
