/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// IdIndex (src/cells/id_index.h): the open-addressing ID -> slot table of the per-cell
// loops. It must agree with std::unordered_map on any sequence of IDs, through growth.
#include "cells/id_index.h"

#include <gtest/gtest.h>

#include <random>
#include <unordered_map>

using EpiCell::IdIndex;

TEST(IdIndex, AgreesWithAnUnorderedMapThroughGrowth)
{
  std::mt19937_64 gen(7);
  // IDs as LAMMPS makes them (1..), clustered (consecutive molecule IDs) and scattered
  std::uniform_int_distribution<LAMMPS_NS::tagint> scattered(1, 2000000000);
  IdIndex index(4);    // far too small: grows many times
  std::unordered_map<LAMMPS_NS::tagint, int> reference;
  for (int k = 0; k < 50000; k++) {
    const LAMMPS_NS::tagint id = k % 3 ? 1 + k / 3 : scattered(gen);
    bool added;
    const int fresh = static_cast<int>(reference.size());
    const int slot = index.find_or_add(id, fresh, added);
    const auto it = reference.find(id);
    if (it == reference.end()) {
      EXPECT_TRUE(added) << id;
      EXPECT_EQ(slot, fresh);
      reference[id] = fresh;
    } else {
      EXPECT_FALSE(added) << id;
      EXPECT_EQ(slot, it->second);
    }
  }
  for (const auto &kv : reference) EXPECT_EQ(index.find(kv.first), kv.second);
  for (int k = 0; k < 1000; k++) {
    const LAMMPS_NS::tagint id = scattered(gen);
    EXPECT_EQ(index.find(id), reference.count(id) ? reference[id] : -1);
  }
}

TEST(IdIndex, AnEmptyIndexFindsNothing)
{
  const IdIndex index;
  EXPECT_EQ(index.find(1), -1);
  EXPECT_EQ(index.find(123456789), -1);
}
