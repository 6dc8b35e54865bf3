// Loading an EpiCell2D parameter file inside LAMMPS: rank 0 opens it the way LAMMPS
// opens potential files (LAMMPS_POTENTIALS search path, UNITS: check), the text is
// broadcast, every rank parses it.
#ifndef EPICELL_LAMMPS_PARAMS_H
#define EPICELL_LAMMPS_PARAMS_H

#include "params/param_file.h"
#include "pointers.h"

#include <string>
#include <vector>

namespace EpiCell {

ParamFile load_param_file(LAMMPS_NS::LAMMPS *lmp, const std::string &path,
                          const std::string &command);

// Maps LAMMPS types 1..ntypes to the cell-type names given after the file name (one per
// type, "NULL" for a type the command leaves alone). Errors name `command`.
std::vector<std::string> map_type_names(LAMMPS_NS::LAMMPS *lmp, const ParamFile &params,
                                        int ntypes, int narg, char **arg,
                                        const std::string &command, const char *what);

}    // namespace EpiCell

#endif
