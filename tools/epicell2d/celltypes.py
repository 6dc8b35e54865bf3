# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The cell types of the examples, the one place the Python tools define them: atom
type = bond type = cell type, type 1 the stiff cells and type 2 the soft ones, the
order in which the scenes name the sections of the parameter file
(``pair_coeff * * file epicell2d.params stiff soft``). Other types are named typeN.
"""

STIFF = 1
SOFT = 2
TYPE_NAMES = {STIFF: "stiff", SOFT: "soft"}


def type_name(cell_type):
    """'stiff', 'soft', or 'typeN' for any other type N."""
    return TYPE_NAMES.get(int(cell_type), f"type{int(cell_type)}")
