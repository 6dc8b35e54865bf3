/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// Loading an EpiCell2D parameter file inside LAMMPS: rank 0 opens it the way LAMMPS
// opens potential files (LAMMPS_POTENTIALS search path, UNITS: check), the text is
// broadcast, every rank parses it.
#ifndef EPICELL_LAMMPS_PARAMS_H
#define EPICELL_LAMMPS_PARAMS_H

#include "params/param_file.h"
#include "pointers.h"

#include <functional>
#include <string>
#include <vector>

namespace EpiCell {

ParamFile load_param_file(LAMMPS_NS::LAMMPS *lmp, const std::string &path,
                          const std::string &command);

// Maps LAMMPS types 1..ntypes to the cell-type names given after the file name (one per
// type, "NULL" for a type the command leaves alone). Errors name `command`.
std::vector<std::string> map_type_names(LAMMPS_NS::LAMMPS *lmp, const ParamFile &params, int ntypes,
                                        int narg, char **arg, const std::string &command,
                                        const char *what);

// The `file <params> <name per atom type>` keyword of the fixes, at arg[iarg]: calls
// set(type, params, name) for every type given a name (not NULL), turning a missing value
// into an error that names `command`. Returns the number of arguments it used.
int parse_file_keyword(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg, int iarg,
                       const std::string &command,
                       const std::function<void(int, const ParamFile &, const std::string &)> &set);

// The first atom type of a bead in `groupbit` whose `typeset` entry is 0 (0 if none),
// over all ranks: a type the command was given no values for. Collective.
int first_unset_type(LAMMPS_NS::LAMMPS *lmp, int groupbit, const std::vector<int> &typeset);

}    // namespace EpiCell

#endif
