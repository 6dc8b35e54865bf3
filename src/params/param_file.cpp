/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "params/param_file.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>

namespace EpiCell {

namespace {

  std::vector<std::string> split_words(const std::string &line)
  {
    std::istringstream in(line);
    std::vector<std::string> words;
    std::string w;
    while (in >> w) words.push_back(w);
    return words;
  }

  double parse_number(const std::string &word, const std::string &where)
  {
    errno = 0;
    char *end = nullptr;
    const double v = std::strtod(word.c_str(), &end);
    if (end == word.c_str() || *end != '\0' || errno == ERANGE)
      throw ParamError(where + ": '" + word + "' is not a number");
    if (!std::isfinite(v)) throw ParamError(where + ": '" + word + "' is not a finite number");
    return v;
  }

  // The keys the styles read: a misspelt key would otherwise be ignored without a word.
  const std::set<std::string> cell_keys = {
      "beads", "radius", "K",    "modulus", "l0",     "mass",  "P",      "P0",
      "Pmax",  "rate",   "Aref", "alpha",   "Adiv",   "Adeath", "Pdeath", "dwell",
      "Xdeath", "gamma_m"};
  const std::set<std::string> pair_keys = {"kR", "rR", "kA", "rA", "mu"};

  void require_known(const std::set<std::string> &known, const std::string &key,
                     const std::string &where, const char *what)
  {
    if (known.count(key)) return;
    std::string list;
    for (const auto &k : known) list += (list.empty() ? "" : " ") + k;
    throw ParamError(where + ": unknown " + what + " key '" + key + "' (known: " + list + ")");
  }

}    // namespace

ParamFile::ParamFile(const std::string &text, const std::string &source) : source_(source)
{
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string where = source_ + ":" + std::to_string(lineno);
    const auto hash = line.find('#');
    if (lineno == 1 && hash != std::string::npos) {
      const auto u = line.find("UNITS:", hash);
      if (u != std::string::npos) {
        const auto w = split_words(line.substr(u + 6));
        if (!w.empty()) units_ = w.front();
      }
    }
    const auto words = split_words(line.substr(0, hash));
    if (words.empty()) continue;
    if (words[0] == "cell") {
      if (words.size() != 4) throw ParamError(where + ": expected 'cell <name> <key> <value>'");
      require_known(cell_keys, words[2], where, "cell");
      auto &values = cells_[words[1]];
      if (values.count(words[2]))
        throw ParamError(where + ": cell '" + words[1] + "' key '" + words[2] + "' given twice");
      values[words[2]] = parse_number(words[3], where);
    } else if (words[0] == "pair") {
      if (words.size() != 5)
        throw ParamError(where + ": expected 'pair <name1> <name2> <key> <value>'");
      require_known(pair_keys, words[3], where, "pair");
      auto &values = pairs_[pair_key(words[1], words[2])];
      if (values.count(words[3]))
        throw ParamError(where + ": pair '" + words[1] + " " + words[2] + "' key '" + words[3] +
                         "' given twice");
      values[words[3]] = parse_number(words[4], where);
    } else {
      throw ParamError(where + ": unknown entry '" + words[0] + "' (expected 'cell' or 'pair')");
    }
  }
}

std::pair<std::string, std::string> ParamFile::pair_key(const std::string &a, const std::string &b)
{
  return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
}

const ParamFile::Values *ParamFile::find_cell(const std::string &name) const
{
  const auto it = cells_.find(name);
  return it == cells_.end() ? nullptr : &it->second;
}

const ParamFile::Values *ParamFile::find_pair(const std::string &a, const std::string &b) const
{
  const auto it = pairs_.find(pair_key(a, b));
  return it == pairs_.end() ? nullptr : &it->second;
}

bool ParamFile::has_cell(const std::string &name) const
{
  return find_cell(name) != nullptr;
}

bool ParamFile::cell_has(const std::string &name, const std::string &key) const
{
  const Values *v = find_cell(name);
  return v && v->count(key);
}

double ParamFile::cell(const std::string &name, const std::string &key) const
{
  const Values *v = find_cell(name);
  if (!v) throw ParamError(source_ + ": no cell type '" + name + "'");
  const auto it = v->find(key);
  if (it == v->end())
    throw ParamError(source_ + ": cell type '" + name + "' has no '" + key + "' value");
  return it->second;
}

double ParamFile::cell_or(const std::string &name, const std::string &key, double fallback) const
{
  return cell_has(name, key) ? cell(name, key) : fallback;
}

bool ParamFile::pair_has(const std::string &a, const std::string &b, const std::string &key) const
{
  const Values *v = find_pair(a, b);
  return v && v->count(key);
}

double ParamFile::pair(const std::string &a, const std::string &b, const std::string &key) const
{
  const Values *v = find_pair(a, b);
  if (!v) throw ParamError(source_ + ": no pair entry for cell types '" + a + "' and '" + b + "'");
  const auto it = v->find(key);
  if (it == v->end())
    throw ParamError(source_ + ": pair '" + a + " " + b + "' has no '" + key + "' value");
  return it->second;
}

double ParamFile::pair_or(const std::string &a, const std::string &b, const std::string &key,
                          double fallback) const
{
  return pair_has(a, b, key) ? pair(a, b, key) : fallback;
}

}    // namespace EpiCell
