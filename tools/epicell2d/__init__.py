"""EpiCell2D tools: ring-cell geometry, LAMMPS input files, and (later) analysis.

Modules:
  cells     ring geometry and placement of cells (centres and types)
  lammpsio  LAMMPS molecule templates and data files, and parsers for them

Bead-order convention, followed by every file these tools write: within a
cell, bead tags are consecutive and increase counter-clockwise around the
ring, with one wrap-around from the last bead back to the first.
"""

from . import cells, lammpsio

__all__ = ["cells", "lammpsio"]
