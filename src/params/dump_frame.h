/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// Which atoms a frame of a LAMMPS text dump ("native" format, as dump atom or custom
// write it) holds: their count, largest ID and a checksum of the ID set, read without
// keeping the IDs. LAMMPS's rerun replaces the coordinates of the atoms that exist and
// drops the others without a word (read_dump gives added atoms neither a molecule ID nor
// bonds), so the styles compare a frame's atoms with the system's (cells/rerun_frame).
//
// Pure C++: the lines come from a callback, so it is testable without LAMMPS or files.
#ifndef EPICELL_DUMP_FRAME_H
#define EPICELL_DUMP_FRAME_H

#include <cstdint>
#include <deque>
#include <functional>
#include <string>

namespace EpiCell {

// The ID set's summary. Two sets agree when all four agree; the checksum is the sum of a
// 64-bit mix of each ID, kept as two 31-bit halves so that a sum over up to 2^32 atoms
// never overflows a signed 64-bit integer (and sums over ranks need no unsigned MPI type).
struct AtomSet {
  std::int64_t atoms = 0;
  std::int64_t max_id = 0;
  std::int64_t hash_lo = 0, hash_hi = 0;
  void add(std::int64_t id);
  bool operator==(const AtomSet &o) const
  {
    return atoms == o.atoms && max_id == o.max_id && hash_lo == o.hash_lo && hash_hi == o.hash_hi;
  }
};

// Reads the frames of one dump in order. `next_line` gives the next line without its end
// of line and returns false at the end of the input.
class DumpFrameScanner {
 public:
  using LineSource = std::function<bool(std::string &)>;
  explicit DumpFrameScanner(LineSource next_line) : next_line_(std::move(next_line)) {}

  enum Result { FOUND, NOT_HERE, END };
  // Skips the frames before `step` and reads the atoms of the frame at `step` into `set`:
  // FOUND; NOT_HERE when the next frame has a later step (it stays unread, for a later
  // call); END at the end of the input. Throws std::runtime_error on a malformed frame or
  // one without an 'id' column.
  Result seek(std::int64_t step, AtomSet &set);
  // the step of the last frame header read, -1 before any
  std::int64_t last_step() const { return last_step_; }

 private:
  bool line(std::string &out);
  std::int64_t read_number(const char *what);
  LineSource next_line_;
  std::deque<std::string> pending_;    // lines read ahead, given again first
  std::int64_t last_step_ = -1;
};

}    // namespace EpiCell

#endif
