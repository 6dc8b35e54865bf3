/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// EpiCell2D parameter files: one value per line, so that every number can carry
// its unit and its source in a trailing comment (LAMMPS potential-file habit).
//
//   # DATE: ... UNITS: micro ...            first line: units the values are in
//   cell <name> <key> <value>               per cell type
//   pair <name1> <name2> <key> <value>      per pair of cell types (symmetric)
//
// Pure C++: parsed from text so it is testable without LAMMPS; the LAMMPS styles read
// the file on rank 0 and broadcast the text.
#ifndef EPICELL_PARAM_FILE_H
#define EPICELL_PARAM_FILE_H

#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace EpiCell {

class ParamError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ParamFile {
 public:
  // Parses `text`; `source` names the file in error messages.
  ParamFile(const std::string &text, const std::string &source);

  const std::string &units() const { return units_; }
  const std::string &source() const { return source_; }

  bool has_cell(const std::string &name) const;
  // Value of `key` for cell type `name`; throws ParamError naming file, cell and key.
  double cell(const std::string &name, const std::string &key) const;
  // Same, but `fallback` when the key is absent.
  double cell_or(const std::string &name, const std::string &key, double fallback) const;
  bool cell_has(const std::string &name, const std::string &key) const;

  double pair(const std::string &a, const std::string &b, const std::string &key) const;
  double pair_or(const std::string &a, const std::string &b, const std::string &key,
                 double fallback) const;
  bool pair_has(const std::string &a, const std::string &b, const std::string &key) const;

 private:
  using Values = std::map<std::string, double>;
  static std::pair<std::string, std::string> pair_key(const std::string &a, const std::string &b);
  const Values *find_cell(const std::string &name) const;
  const Values *find_pair(const std::string &a, const std::string &b) const;

  std::string source_;
  std::string units_;
  std::map<std::string, Values> cells_;
  std::map<std::pair<std::string, std::string>, Values> pairs_;
};

}    // namespace EpiCell

#endif
