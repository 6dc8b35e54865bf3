/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// The native-dump frame scanner that rerun's frame check reads dumps with: frames found by
// step, skipped, left for later, and their atom sets compared.
#include "params/dump_frame.h"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using EpiCell::AtomSet;
using EpiCell::DumpFrameScanner;

namespace {

std::string frame(long step, const std::vector<long> &ids, const std::string &columns = "id type x y")
{
  std::ostringstream out;
  out << "ITEM: TIMESTEP\n" << step << "\nITEM: NUMBER OF ATOMS\n" << ids.size()
      << "\nITEM: BOX BOUNDS pp pp pp\n-20 20\n-20 20\n-0.5 0.5\nITEM: ATOMS " << columns << "\n";
  for (long id : ids) {
    if (columns.rfind("id", 0) == 0)
      out << id << " 1 0.5 0.25\n";
    else
      out << "2 " << id << " 0.5 0.25\n";
  }
  return out.str();
}

DumpFrameScanner scanner(std::istringstream &in)
{
  return DumpFrameScanner([&in](std::string &line) { return bool(std::getline(in, line)); });
}

AtomSet set_of(const std::vector<long> &ids)
{
  AtomSet s;
  for (long id : ids) s.add(id);
  return s;
}

}    // namespace

TEST(DumpFrame, FindsFramesByStepSkipsOthersAndLeavesLaterOnesForTheNextCall)
{
  std::istringstream in(frame(0, {1, 2, 3}) + frame(1000, {1, 2, 3, 4}) +
                        frame(2000, {1, 2, 5, 6, 7}, "type id x y"));
  auto s = scanner(in);
  AtomSet got;
  EXPECT_EQ(s.seek(500, got), DumpFrameScanner::NOT_HERE);    // frame 0 skipped, 1000 kept
  EXPECT_EQ(got.atoms, 0);
  ASSERT_EQ(s.seek(1000, got), DumpFrameScanner::FOUND);
  EXPECT_TRUE(got == set_of({4, 3, 2, 1}));    // a set: order does not matter
  EXPECT_EQ(got.max_id, 4);
  AtomSet later;
  ASSERT_EQ(s.seek(2000, later), DumpFrameScanner::FOUND);    // id not the first column
  EXPECT_TRUE(later == set_of({1, 2, 5, 6, 7}));
  EXPECT_EQ(s.seek(3000, later), DumpFrameScanner::END);
}

TEST(DumpFrame, SetsOfEqualSizeAndLargestIdStillDiffer)
{
  // a division and a death between two frames: the same count and largest ID, other atoms
  EXPECT_FALSE(set_of({1, 2, 3, 9}) == set_of({1, 2, 4, 9}));
  EXPECT_TRUE(set_of({1, 2, 3, 9}) == set_of({9, 3, 2, 1}));
  // IDs beyond 32 bits (LAMMPS_SIZES=bigbig) are told apart too
  const long big = 1L << 40;
  EXPECT_FALSE(set_of({big + 1, 5}) == set_of({1, 5 + big}));
  EXPECT_FALSE(set_of({big + 1}) == set_of({1}));
}

TEST(DumpFrame, MalformedFramesAndFramesWithoutIdsAreErrors)
{
  {
    std::istringstream in(frame(0, {1, 2}, "type x y"));
    auto s = scanner(in);
    AtomSet got;
    EXPECT_THROW(s.seek(0, got), std::runtime_error);
  }
  {
    std::string text = frame(0, {1, 2, 3});
    text.erase(text.rfind('\n', text.size() - 2) + 1);    // the last row cut off
    std::istringstream in(text);
    auto s = scanner(in);
    AtomSet got;
    EXPECT_THROW(s.seek(0, got), std::runtime_error);
  }
}
