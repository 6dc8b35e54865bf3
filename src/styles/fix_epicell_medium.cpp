/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "styles/fix_epicell_medium.h"

#include "cells/cell_convention.h"
#include "cells/epicell_error.h"
#include "cells/epicell_params.h"
#include "compat/epicell_compat.h"
#include "params/param_file.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "modify.h"
#include "utils.h"

#include <string>

using namespace LAMMPS_NS;

static const char cmd[] = "fix epicell/medium";

/* fix ID group epicell/medium keyword values ...
     type T gamma                    per type (or range of types): drag per bead, ug/s
     file PARAMS name1 ... nameNt    the same from a parameter file (key gamma_m)
   Units: gamma mass/time (ug/s in units micro); the force on a bead is -gamma v. */
FixEpiCellMedium::FixEpiCellMedium(LAMMPS *lmp, int narg, char **arg) :
    FixViscous(lmp, 4, EpiCell::ViscousArgs(arg).data())
{
  if (narg < 5)
    error->all(FLERR,
               "{}: expected 'fix ID group epicell/medium type T gamma ...' or "
               "'... file PARAMS name1 ... nameN'",
               cmd);
  const int ntypes = atom->ntypes;
  typeset.assign(ntypes + 1, 0);
  int iarg = 3;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "type") {
      if (iarg + 3 > narg) error->all(FLERR, "{}: expected 'type T gamma'", cmd);
      int ilo, ihi;
      utils::bounds(FLERR, arg[iarg + 1], 1, ntypes, ilo, ihi, error);
      set_type(ilo, ihi, utils::numeric(FLERR, arg[iarg + 2], false, lmp));
      iarg += 3;
    } else if (key == "file") {
      iarg += EpiCell::parse_file_keyword(
          lmp, narg, arg, iarg, cmd,
          [this](int t, const EpiCell::ParamFile &params, const std::string &name) {
            set_type(t, t, params.cell(name, "gamma_m"));
          });
    } else {
      error->all(FLERR, "{}: unknown keyword '{}' (type or file)", cmd, key);
    }
  }
}

void FixEpiCellMedium::set_type(int ilo, int ihi, double value)
{
  if (!(value >= 0.0))
    error->all(FLERR, "{}: the medium drag gamma must be >= 0 (got {})", cmd, value);
  for (int t = ilo; t <= ihi; t++) {
    gamma[t] = value;
    typeset[t] = 1;
  }
}

void FixEpiCellMedium::init()
{
  EpiCell::require_2d(lmp, cmd);
  FixViscous::init();
  if (const int any = EpiCell::first_unset_type(lmp, groupbit, typeset))
    error->all(FLERR,
               "{}: atom type {} is in the group but has no drag; add 'type {} gamma' "
               "or name it in 'file'",
               cmd, any, any);
  const std::string who = fmt::format("fix {} {}", id, style);
  EpiCell::check_no_other_fix_on_its_cells(
      lmp, who, igroup, "epicell/medium", "their drag would add up (gamma_m twice)",
      "give each bead one epicell/medium fix (its 'type' keyword sets each type's gamma_m) or "
      "make the groups disjoint",
      this);
  // fix viscous on the same beads may be meant (extra damping while relaxing): a warning
  for (const Fix *other : EpiCell::all_fixes(modify)) {
    if (other == this || !utils::strmatch(other->style, "^viscous")) continue;
    const bigint shared = EpiCell::shared_beads(lmp, groupbit, other);
    if (shared > 0 && comm->me == 0)
      error->warning(FLERR,
                     "{}: {} beads of its group are also under fix {} {}: their drag adds up "
                     "(gamma_m + gamma); unfix one unless that is meant",
                     who, shared, other->id, other->style);
  }
}
