/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "cells/epicell_params.h"

#include "cells/epicell_error.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "update.h"
#include "utils.h"

#include <cerrno>
#include <cstdio>

using namespace LAMMPS_NS;

namespace EpiCell {

ParamFile load_param_file(LAMMPS *lmp, const std::string &path, const std::string &command)
{
  std::string text, why;
  int len = 0;
  if (lmp->comm->me == 0) {
    // found as LAMMPS finds potential files; opened here, so that a units mismatch is
    // one collective error below (utils::open_potential stops rank 0 alone, and only for
    // a first line in its own DATE:/UNITS: form)
    const std::string found = utils::get_potential_file_path(path);
    FILE *fp = found.empty() ? nullptr : fopen(found.c_str(), "r");
    if (!fp && found.empty()) errno = ENOENT;
    if (!fp) {
      why = utils::getsyserror();
      len = -1;
    }
    char buf[4096];
    size_t n;
    if (fp) {
      while ((n = fread(buf, 1, sizeof(buf), fp)) > 0) text.append(buf, n);
      fclose(fp);
      len = static_cast<int>(text.size());
    }
  }
  MPI_Bcast(&len, 1, MPI_INT, 0, lmp->world);
  // every rank stops together: an error on rank 0 alone would leave only MPI's abort
  // banner when the output is redirected
  if (len < 0)
    stop_all(lmp, FLERR,
             fmt::format("{}: cannot open parameter file {}: {} (give a path, or "
                         "put it in the LAMMPS_POTENTIALS folder)",
                         command, path, why));
  text.resize(len);
  MPI_Bcast(&text[0], len, MPI_CHAR, 0, lmp->world);
  try {
    ParamFile params(text, path);
    // as LAMMPS refuses a potential file whose UNITS: line is not the units in use
    const std::string units = lmp->update->unit_style ? lmp->update->unit_style : "";
    if (!params.units().empty() && params.units() != units)
      lmp->error->all(FLERR,
                      "{}: parameter file {} has its values in units {} (its UNITS: line), but "
                      "the input uses 'units {}'; use 'units {}' before the box, or a file "
                      "with values in units {}",
                      command, path, params.units(), units, params.units(), units);
    return params;
  } catch (ParamError &e) {
    lmp->error->all(FLERR, "{}: {}", command, e.what());
  }
  return ParamFile("", path);
}

std::vector<std::string> map_type_names(LAMMPS *lmp, const ParamFile &params, int ntypes, int narg,
                                        char **arg, const std::string &command, const char *what)
{
  if (narg != ntypes)
    lmp->error->all(FLERR,
                    "{}: the parameter file needs one cell-type name per {} type "
                    "({} expected, {} given); use NULL for a type it does not set",
                    command, what, ntypes, narg);
  std::vector<std::string> names(ntypes + 1);
  for (int t = 1; t <= ntypes; t++) {
    names[t] = arg[t - 1];
    if (names[t] != "NULL" && !params.has_cell(names[t]))
      lmp->error->all(FLERR, "{}: cell type '{}' (for {} type {}) is not in {}", command, names[t],
                      what, t, params.source());
  }
  return names;
}

int parse_file_keyword(LAMMPS *lmp, int narg, char **arg, int iarg, const std::string &command,
                       const std::function<void(int, const ParamFile &, const std::string &)> &set)
{
  const int ntypes = lmp->atom->ntypes;
  if (iarg + 2 + ntypes > narg)
    lmp->error->all(FLERR, "{}: 'file' needs a file name and one cell-type name per atom type ({})",
                    command, ntypes);
  const auto params = load_param_file(lmp, arg[iarg + 1], command);
  const auto names = map_type_names(lmp, params, ntypes, ntypes, &arg[iarg + 2], command, "atom");
  for (int t = 1; t <= ntypes; t++) {
    if (names[t] == "NULL") continue;
    try {
      set(t, params, names[t]);
    } catch (ParamError &e) {
      lmp->error->all(FLERR, "{}: {}", command, e.what());
    }
  }
  return 2 + ntypes;
}

int first_unset_type(LAMMPS *lmp, int groupbit, const std::vector<int> &typeset)
{
  int missing = 0;
  for (int i = 0; i < lmp->atom->nlocal; i++)
    if ((lmp->atom->mask[i] & groupbit) && !typeset[lmp->atom->type[i]])
      missing = lmp->atom->type[i];
  int any;
  MPI_Allreduce(&missing, &any, 1, MPI_INT, MPI_MAX, lmp->world);
  return any;
}

}    // namespace EpiCell
