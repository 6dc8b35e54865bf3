# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The command lines of the package, each a module with ``main(argv=None)``:

  analyse  epicell-analyse: pictures and numbers from LAMMPS dumps and logs
  cells    epicell-cells: molecule templates and data files of ring cells

Installed, they are the console scripts ``epicell-analyse`` and ``epicell-cells``;
from a checkout, ``tools/epicell-analyse`` and ``tools/epicell-cells`` run them, or
``python3 -m epicell2d.cli.analyse`` with the package on the import path.
"""
