/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "cells/rerun_frame.h"

#include "cells/epicell_error.h"
#include "compat/epicell_compat.h"
#include "params/dump_frame.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "input.h"
#include "update.h"
#include "utils.h"

#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

namespace EpiCell {

namespace {

  // rerun's dump files, read forward frame by frame on rank 0
  struct FrameReader {
    std::vector<std::string> files;
    std::size_t file = 0;
    FILE *fp = nullptr;
    bool pipe = false;
    std::unique_ptr<DumpFrameScanner> scanner;
    bigint consumed_below = -1;    // frames before this step are behind the reader
    bigint cached_step = -1;       // the last frame found, and its atoms
    AtomSet cached;
    bool warned = false;

    ~FrameReader() { close(); }
    void close()
    {
      if (fp) pipe ? pclose(fp) : fclose(fp);
      fp = nullptr;
      scanner.reset();
    }
    bool open(std::size_t k)
    {
      close();
      file = k;
      const std::string &name = files[k];
      pipe = utils::strmatch(name, "\\.gz$");
      fp = pipe ? popen(("gzip -c -d '" + name + "'").c_str(), "r") : fopen(name.c_str(), "r");
      if (!fp) return false;
      scanner = std::make_unique<DumpFrameScanner>([this](std::string &line) {
        line.clear();
        char buf[4096];
        bool any = false;
        while (fgets(buf, sizeof(buf), fp)) {
          any = true;
          line += buf;
          if (!line.empty() && line.back() == '\n') {
            line.pop_back();
            return true;
          }
        }
        return any;
      });
      return true;
    }
    void restart()
    {
      close();
      consumed_below = -1;
      cached_step = -1;
    }
  };

  // one reader per LAMMPS instance (rerun is a command of one instance at a time)
  std::map<LAMMPS *, std::unique_ptr<FrameReader>> &readers()
  {
    static std::map<LAMMPS *, std::unique_ptr<FrameReader>> all;
    return all;
  }

  enum Status { NO_CHECK, CHECKED, NOT_IN_DUMP };

  // Rank 0: the atoms of the frame at `step`; `why` says why there is no check.
  Status read_frame(FrameReader &r, bigint step, AtomSet &set, std::string &why)
  {
    if (step == r.cached_step) {
      set = r.cached;
      return CHECKED;
    }
    if (step < r.consumed_below || !r.scanner) {
      r.restart();
      if (!r.open(0)) {
        why = "cannot open the dump file " + r.files[0];
        return NO_CHECK;
      }
    }
    try {
      while (true) {
        AtomSet found;
        const auto result = r.scanner->seek(step, found);
        r.consumed_below = step;
        if (result == DumpFrameScanner::FOUND) {
          r.cached_step = step;
          r.cached = set = found;
          r.consumed_below = step + 1;
          return CHECKED;
        }
        if (result == DumpFrameScanner::NOT_HERE) return NOT_IN_DUMP;
        if (r.file + 1 >= r.files.size()) return NOT_IN_DUMP;
        if (!r.open(r.file + 1)) {
          why = "cannot open the dump file " + r.files[r.file];
          return NO_CHECK;
        }
      }
    } catch (std::exception &e) {
      why = "dump file " + r.files[r.file] + ": " + e.what();
      r.restart();
      return NO_CHECK;
    }
  }

}    // namespace

bool in_rerun(LAMMPS *lmp)
{
  const char *command = current_command(lmp);
  return command && strcmp(command, "rerun") == 0;
}

void check_rerun_frame(LAMMPS *lmp, const char *style)
{
  if (!in_rerun(lmp)) return;
  Input *input = lmp->input;
  const bigint step = lmp->update->ntimestep;

  // rerun file1 file2 ... keyword values ... dump fields ... [format native]
  static const std::set<std::string> keywords = {"first", "last", "every", "skip",
                                                 "start", "stop", "post",  "dump"};
  std::vector<std::string> files;
  int k = 0;
  for (; k < input->narg && !keywords.count(input->arg[k]); k++) files.push_back(input->arg[k]);
  std::string format = "native";
  for (int j = k; j + 1 < input->narg; j++)
    if (strcmp(input->arg[j], "format") == 0) format = input->arg[j + 1];

  auto &slot = readers()[lmp];
  if (!slot) slot = std::make_unique<FrameReader>();
  FrameReader &r = *slot;
  if (r.files != files) {
    r.restart();
    r.files = files;
    r.warned = false;
  }

  int status = NO_CHECK;
  AtomSet frame;
  std::string why;
  if (lmp->comm->me == 0) {
    if (format != "native")
      why = "rerun's dump format is " + format + ", and only text dumps (native) are read";
    else if (files.empty())
      why = "rerun names no dump file";
    else {
      bool multi = false;
      for (const auto &f : files) multi = multi || f.find('%') != std::string::npos;
      if (multi)
        why = "a dump written as one file per processor group ('%' in its name) is not read";
      else
        status = read_frame(r, step, frame, why);
    }
  }
  bigint values[5] = {status, frame.atoms, frame.max_id, frame.hash_lo, frame.hash_hi};
  MPI_Bcast(values, 5, MPI_LMP_BIGINT, 0, lmp->world);
  status = static_cast<int>(values[0]);
  if (status == NO_CHECK) {
    if (lmp->comm->me == 0 && !r.warned)
      lmp->error->warning(FLERR,
                          "{}: cannot check that rerun's frames hold the system's atoms ({}); "
                          "a frame of a tissue that divided or lost cells since the system's "
                          "state would give wrong cells",
                          style, why);
    r.warned = true;
    return;
  }
  if (status == NOT_IN_DUMP) return;    // rerun's setup before its first frame
  frame.atoms = values[1];
  frame.max_id = values[2];
  frame.hash_lo = values[3];
  frame.hash_hi = values[4];

  AtomSet mine, system;
  for (int i = 0; i < lmp->atom->nlocal; i++) mine.add(lmp->atom->tag[i]);
  bigint sums[3] = {mine.atoms, mine.hash_lo, mine.hash_hi}, totals[3];
  MPI_Allreduce(sums, totals, 3, MPI_LMP_BIGINT, MPI_SUM, lmp->world);
  bigint largest = mine.max_id;
  MPI_Allreduce(&largest, &system.max_id, 1, MPI_LMP_BIGINT, MPI_MAX, lmp->world);
  system.atoms = totals[0];
  system.hash_lo = totals[1];
  system.hash_hi = totals[2];
  if (system == frame) return;
  stop_all(lmp, FLERR,
           fmt::format(
               "{}: rerun: the dump frame at step {} holds {} atoms with IDs up to {}, but the "
               "system has {} atoms with IDs up to {}{}. rerun moves only the atoms the system "
               "has and drops or keeps the others without a word (read_dump's 'add' makes "
               "atoms without cell or bonds), so the frames of a tissue that divided or lost "
               "cells since the system's state cannot be rerun: define the computes in the run "
               "itself, or analyse the dump with the Python tools (tools/epicell-analyse, "
               "epicell2d.dumps); rerun works on frames with the system's atoms",
               style, step, frame.atoms, frame.max_id, system.atoms, system.max_id,
               system.atoms == frame.atoms && system.max_id == frame.max_id ? " (other IDs)" : ""));
}

}    // namespace EpiCell
