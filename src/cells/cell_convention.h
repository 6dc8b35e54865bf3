/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// The cell molecule convention (doc/epicell_cell_molecule.rst), checked: every ring geometry in the plugin
// (pressure forces, friction tangents, areas, divisions) relies on it, and a file that
// breaks it gives wrong numbers rather than a crash. So the styles check it at the setup
// of every run and stop with an error that names the cell and the remedy.
//
// For every cell (molecule) with a bead in the group:
//   - molecule ID > 0, one ring: the tags are one consecutive block, increasing along the
//     ring (each bead's next ring neighbour has tag + 1, one wrap-around per cell);
//   - counter-clockwise: positive shoelace area;
//   - one cell type: every bead has the cell's atom type, and every bond the same type;
//   - N beads equal to the beads per ring that the bond type's rest length was made for
//     (when the bond style knows it: the parameter file's `beads`);
//   - wholly inside or outside the group.
#ifndef EPICELL_CELL_CONVENTION_H
#define EPICELL_CELL_CONVENTION_H

#include "pointers.h"

#include <string>

namespace LAMMPS_NS {
class Fix;
}

namespace EpiCell {

class RingTopology;

// Collective. `style` names the command in the error.
void check_cell_convention(LAMMPS_NS::LAMMPS *lmp, RingTopology &ring, int igroup,
                           const char *style);

// Collective. Stops the run when an atom's bond partners (its 1-2 special list) include
// atoms that no longer exist: part of a cell deleted (delete_atoms updates no special
// list, and without 'bond yes' no bond list), which LAMMPS reports later as "Bond atoms
// ... missing", naming no cause. `style` names the command.
void check_bond_partners_exist(LAMMPS_NS::LAMMPS *lmp, const char *style);

// Collective. The number of beads in both `groupbit` and the group of fix `other`.
LAMMPS_NS::bigint shared_beads(LAMMPS_NS::LAMMPS *lmp, int groupbit, const LAMMPS_NS::Fix *other);

// Collective. Stops the run when a bead of group `igroup` of the command `who` (e.g. "fix
// p epicell/pressure") is also in the group of another fix whose style starts with
// `family` (its /omp variant included), other than `self` and `allowed`: two
// epicell/pressure fixes on one cell add their pressures, and the divide fix and compute
// epicell/cell see only the pressure fix they name (`allowed`). `why` and `remedy`
// complete the message.
void check_no_other_fix_on_its_cells(LAMMPS_NS::LAMMPS *lmp, const std::string &who, int igroup,
                                     const char *family, const std::string &why, const char *remedy,
                                     const LAMMPS_NS::Fix *self,
                                     const LAMMPS_NS::Fix *allowed = nullptr);

}    // namespace EpiCell

#endif
