/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "params/dump_frame.h"

#include <sstream>
#include <stdexcept>
#include <vector>

namespace EpiCell {

namespace {
  std::uint64_t mix(std::uint64_t z)    // splitmix64's finaliser
  {
    z += 0x9E3779B97F4A7C15ULL;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }

  bool starts_with(const std::string &s, const char *prefix)
  {
    return s.rfind(prefix, 0) == 0;
  }
}    // namespace

void AtomSet::add(std::int64_t id)
{
  const std::uint64_t h = mix(static_cast<std::uint64_t>(id));
  atoms++;
  if (id > max_id) max_id = id;
  hash_lo += static_cast<std::int64_t>(h & 0x7fffffffu);
  hash_hi += static_cast<std::int64_t>(h >> 33);
}

bool DumpFrameScanner::line(std::string &out)
{
  if (!pending_.empty()) {
    out = std::move(pending_.front());
    pending_.pop_front();
    return true;
  }
  return next_line_(out);
}

std::int64_t DumpFrameScanner::read_number(const char *what)
{
  std::string text;
  if (!line(text)) throw std::runtime_error(std::string("the dump ends before its ") + what);
  std::istringstream in(text);
  long long v;
  if (!(in >> v)) throw std::runtime_error(std::string("bad ") + what + " line '" + text + "'");
  return v;
}

DumpFrameScanner::Result DumpFrameScanner::seek(std::int64_t step, AtomSet &set)
{
  std::string text;
  while (true) {
    // the next frame's header: ITEM: TIMESTEP (blank lines and other items before it are
    // passed over: LAMMPS's own reader does the same with ITEM: UNITS and ITEM: TIME)
    bool header = false;
    while (line(text)) {
      if (starts_with(text, "ITEM: TIMESTEP")) {
        header = true;
        break;
      }
    }
    if (!header) return END;
    const std::int64_t at = read_number("TIMESTEP");
    last_step_ = at;
    if (at > step) {    // leave this frame, header and step, for a later call
      pending_.push_front(std::to_string(at));
      pending_.push_front("ITEM: TIMESTEP");
      return NOT_HERE;
    }
    // NUMBER OF ATOMS, the box, then the ATOMS header and its rows
    std::int64_t natoms = -1;
    std::vector<std::string> columns;
    while (line(text)) {
      if (starts_with(text, "ITEM: NUMBER OF ATOMS"))
        natoms = read_number("NUMBER OF ATOMS");
      else if (starts_with(text, "ITEM: ATOMS")) {
        std::istringstream words(text.substr(11));
        for (std::string w; words >> w;) columns.push_back(w);
        break;
      } else if (starts_with(text, "ITEM: TIMESTEP"))
        throw std::runtime_error("the frame at step " + std::to_string(at) +
                                 " has no ITEM: ATOMS section");
    }
    if (natoms < 0 || columns.empty())
      throw std::runtime_error("the frame at step " + std::to_string(at) +
                               " lacks its NUMBER OF ATOMS or ATOMS lines");
    int id_column = -1;
    for (std::size_t k = 0; k < columns.size(); k++)
      if (columns[k] == "id") id_column = static_cast<int>(k);
    if (at == step && id_column < 0)
      throw std::runtime_error("the frame at step " + std::to_string(at) +
                               " has no 'id' column, so its atoms cannot be matched");
    for (std::int64_t r = 0; r < natoms; r++) {
      if (!line(text))
        throw std::runtime_error("the frame at step " + std::to_string(at) + " ends after " +
                                 std::to_string(r) + " of its " + std::to_string(natoms) +
                                 " atoms");
      if (at != step) continue;
      std::istringstream row(text);
      std::string word;
      for (int k = 0; k <= id_column; k++) row >> word;
      std::istringstream number(word);
      long long id;
      if (!(number >> id))
        throw std::runtime_error("bad atom row '" + text + "' in the frame at step " +
                                 std::to_string(at));
      set.add(id);
    }
    if (at == step) return FOUND;
  }
}

}    // namespace EpiCell
