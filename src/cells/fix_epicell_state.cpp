/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "cells/fix_epicell_state.h"

#include "compat/epicell_compat.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "memory.h"
#include "modify.h"
#include "tokenizer.h"
#include "utils.h"

#include <algorithm>
#include <cstring>

using namespace LAMMPS_NS;

namespace {
// The fixes whose per-atom state shares the data file's section, in definition order.
std::vector<FixEpiCellState *> state_fixes(Modify *modify)
{
  std::vector<FixEpiCellState *> out;
  for (Fix *fix : EpiCell::all_fixes(modify))
    if (auto *f = dynamic_cast<FixEpiCellState *>(fix)) out.push_back(f);
  return out;
}

int total_columns(const std::vector<FixEpiCellState *> &fixes)
{
  int n = 0;
  for (auto *f : fixes) n += f->size_peratom_cols;
  return n;
}

std::string layout(const std::vector<FixEpiCellState *> &fixes)
{
  std::string out;
  for (auto *f : fixes)
    out += fmt::format("{}fix {} ({}, {} values)", out.empty() ? "" : ", ", f->id, f->style,
                       f->size_peratom_cols);
  return out;
}
}    // namespace

FixEpiCellState::FixEpiCellState(LAMMPS *lmp, int narg, char **arg, int ncols_) :
    Fix(lmp, narg, arg), ncols(ncols_), state(nullptr), registered(false), data_order(-1)
{
  peratom_flag = 1;
  size_peratom_cols = ncols;
  peratom_freq = 1;
  create_attribute = 1;
  restart_peratom = 1;
  maxexchange = ncols;
  wd_header = 1;
  // this fix is not in Modify's list yet: it writes the section if no other such fix does
  wd_section = state_fixes(modify).empty() ? 1 : 0;
}

void FixEpiCellState::init_state()
{
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  registered = true;
  for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
}

void FixEpiCellState::set_arrays(int i)
{
  const auto it = from_data.find(atom->tag[i]);
  if (it == from_data.end()) {
    initial_state(i);
    return;
  }
  for (int k = 0; k < ncols; k++) state[i][k] = it->second[k];
  from_data.erase(it);
}

FixEpiCellState::~FixEpiCellState()
{
  if (registered) {
    atom->delete_callback(id, Atom::GROW);
    atom->delete_callback(id, Atom::RESTART);
  }
  memory->destroy(state);
}

double FixEpiCellState::memory_usage()
{
  return (double) atom->nmax * ncols * sizeof(double);
}

void FixEpiCellState::grow_arrays(int nmax)
{
  memory->grow(state, nmax, ncols, "fix_epicell:state");
  array_atom = state;
}

void FixEpiCellState::copy_arrays(int i, int j, int)
{
  for (int k = 0; k < ncols; k++) state[j][k] = state[i][k];
}

int FixEpiCellState::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < ncols; k++) buf[k] = state[i][k];
  return ncols;
}

int FixEpiCellState::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < ncols; k++) state[nlocal][k] = buf[k];
  return ncols;
}

int FixEpiCellState::pack_restart(int i, double *buf)
{
  buf[0] = ncols + 1;
  for (int k = 0; k < ncols; k++) buf[k + 1] = state[i][k];
  return ncols + 1;
}

void FixEpiCellState::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  for (int k = 0; k < ncols; k++) state[nlocal][k] = extra[nlocal][m++];
}

int FixEpiCellState::size_restart(int)
{
  return ncols + 1;
}

int FixEpiCellState::maxsize_restart()
{
  return ncols + 1;
}

void FixEpiCellState::require_restart_id()
{
  const auto check = [this](const EpiCell::RestartFixList &list, const char *what) {
    const int n = list.n;
    char **ids = list.ids, **styles = list.styles;
    bool mine = false, other = false;
    std::string others;
    for (int k = 0; k < n; k++) {
      if (strcmp(styles[k], style) != 0) continue;
      if (strcmp(ids[k], id) == 0)
        mine = true;
      else {
        other = true;
        others += std::string(others.empty() ? "" : ", ") + ids[k];
      }
    }
    if (other && !mine)
      error->all(FLERR,
                 "fix {}: the restart file holds the {} state of fix {} with ID {}, not {}; "
                 "define the fix with that ID to continue the run (or 'unfix' it first to start "
                 "afresh)",
                 style, what, style, others, id);
  };
  check(EpiCell::restart_fixes_peratom(modify), "per-cell");
  check(EpiCell::restart_fixes_global(modify), "global");
}

void FixEpiCellState::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  const std::vector<double> list = global_state();
  const int size = static_cast<int>(list.size() * sizeof(double));
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list.data(), sizeof(double), list.size(), fp);
}

void FixEpiCellState::restart(char *buf)
{
  const auto *list = reinterpret_cast<const double *>(buf);
  set_global_state(std::vector<double>(list, list + global_state().size()));
}

void FixEpiCellState::choose_data_section()
{
  const auto fixes = state_fixes(modify);
  wd_section = (fixes.empty() || fixes.front() == this) ? 1 : 0;
}

void FixEpiCellState::write_data_header(FILE *fp, int)
{
  std::string line;
  for (double v : global_state()) line += fmt::format("{:.17g} ", v);
  // The words after the keyword are what a plain read_data shows of the line when it stops
  // at it ("Unknown identifier in data file: ..."): they say how to read the file. They
  // name no other fix's keyword, which read_data would match in this line.
  fmt::print(fp,
             "{}EpiCellGlobal-{} (EpiCell2D state of fix {} {}: define the EpiCell2D fixes, then "
             "read_data FILE ... fix {} EpiCellGlobal-{} EpiCellState, with NULL instead of "
             "EpiCellState for all such fixes but one; write_data FILE nofix writes no state)\n",
             line, id, id, style, id, id);
}

void FixEpiCellState::read_data_header(char *line)
{
  const std::string keyword = std::string("EpiCellGlobal-") + id;
  std::vector<double> values;
  bool mine = false;
  try {
    ValueTokenizer words(line);
    while (words.has_next()) {
      const std::string word = words.next_string();
      if (word == keyword) {
        mine = true;
        break;
      }
      values.push_back(utils::numeric(FLERR, word.c_str(), false, lmp));
    }
  } catch (TokenizerException &e) {
    error->all(FLERR, "fix {} {}: cannot read the data file's header line '{}': {}", style, id,
               utils::trim(line), e.what());
  }
  // read_data matches the keyword anywhere in the line: EpiCellGlobal-p also matches the
  // line of a fix p2
  if (!mine)
    error->all(FLERR,
               "fix {} {}: read_data gave it the data file's header line '{}', which is not "
               "its own ({}): when one fix ID starts another, list the longer one first in "
               "read_data's fix keywords",
               style, id, utils::trim(line), keyword);
  const size_t expected = global_state().size();
  if (values.size() != expected)
    error->all(FLERR, "fix {} {}: header line '{}' has {} values, expected {}", style, id,
               utils::trim(line), values.size(), expected);
  set_global_state(values);
  int order = 0;
  for (auto *f : state_fixes(modify)) order = std::max(order, f->data_order + 1);
  data_order = order;
}

void FixEpiCellState::write_data_section_size(int, int &rows, int &cols)
{
  rows = atom->nlocal;
  cols = 1 + total_columns(state_fixes(modify));
}

void FixEpiCellState::write_data_section_pack(int, double **buf)
{
  const auto fixes = state_fixes(modify);
  for (int i = 0; i < atom->nlocal; i++) {
    buf[i][0] = ubuf(atom->tag[i]).d;
    int c = 1;
    for (auto *f : fixes)
      for (int k = 0; k < f->ncols; k++) buf[i][c++] = f->state[i][k];
  }
}

void FixEpiCellState::write_data_section_keyword(int, FILE *fp)
{
  fmt::print(fp, "\nEpiCellState  # atom-ID, then {}\n\n", layout(state_fixes(modify)));
}

void FixEpiCellState::write_data_section(int, FILE *fp, int n, double **buf, int)
{
  const int cols = total_columns(state_fixes(modify));
  for (int i = 0; i < n; i++) {
    std::string line = fmt::format("{}", (tagint) ubuf(buf[i][0]).i);
    for (int k = 0; k < cols; k++) line += fmt::format(" {:.17g}", buf[i][k + 1]);
    fmt::print(fp, "{}\n", line);
  }
}

void FixEpiCellState::read_data_section(char *keyword, int n, char *buf, tagint id_offset)
{
  // the columns come in the order of the writing run's fixes, which is the order of their
  // header lines in the file (read before any section); without header lines, the order
  // the fixes are defined in
  auto fixes = state_fixes(modify);
  std::vector<FixEpiCellState *> by_file;
  for (auto *f : fixes)
    if (f->data_order >= 0) by_file.push_back(f);
  if (!by_file.empty()) {
    std::stable_sort(by_file.begin(), by_file.end(),
                     [](const FixEpiCellState *a, const FixEpiCellState *b) {
                       return a->data_order < b->data_order;
                     });
    fixes = by_file;
  }
  const int cols = total_columns(fixes);
  const bool mapped = atom->map_style != Atom::MAP_NONE;
  if (!mapped) {
    atom->map_init();
    atom->map_set();
  }
  for (int r = 0; r < n; r++) {
    char *next = strchr(buf, '\n');
    *next = '\0';
    try {
      ValueTokenizer values(buf);
      if (static_cast<int>(values.count()) != cols + 1)
        error->all(FLERR,
                   "fix {} {}: section {} of the data file has {} values per line, but "
                   "this input reads atom-ID and {}: define the same EpiCell2D fixes as the "
                   "run that wrote it and give read_data a fix keyword for each of its "
                   "EpiCellGlobal header lines (line '{}')",
                   style, id, keyword, values.count(), layout(fixes), utils::trim(buf));
      const tagint tag = values.next_tagint() + id_offset;
      const int m = tag > 0 && tag <= atom->map_tag_max ? atom->map(tag) : -1;
      if (m >= 0 && m < atom->nlocal) {
        for (auto *f : fixes) {
          auto &v = f->from_data[tag];
          v.resize(f->ncols);
          for (int k = 0; k < f->ncols; k++) f->state[m][k] = v[k] = values.next_double();
        }
      }
    } catch (TokenizerException &e) {
      error->all(FLERR, "fix {} {}: section {} of the data file: bad line '{}': {}", style, id,
                 keyword, utils::trim(buf), e.what());
    }
    buf = next + 1;
  }
  if (!mapped) {
    atom->map_delete();
    atom->map_style = Atom::MAP_NONE;
  }
  // the next read_data counts its header lines afresh
  for (auto *f : state_fixes(modify)) f->data_order = -1;
}

bigint FixEpiCellState::read_data_skip_lines(char *)
{
  return atom->natoms;
}
