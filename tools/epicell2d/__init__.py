# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""EpiCell2D tools: ring-cell geometry, LAMMPS input files, and analysis of LAMMPS output.

Modules:
  celltypes    the cell types (1 stiff, 2 soft) and their names
  cells        ring geometry and placement of cells (centres and types)
  lammpsio     LAMMPS molecule templates and data files, and parsers for them
  dumps        readers of LAMMPS dumps (custom, local; plain or gzip) and log thermo tables
  columns      every EpiCell2D output's columns by name (the one place that knows their numbers)
  tissue       cells rebuilt from a dump frame: unwrapped rings, areas, centroids, types
  contacts     cell-cell contact rows of a dump local: neighbour counts, contact classes
  stats        histograms, Gaussian-core + exponential-tail fit of P(F), growth rates
  orientation  long axes of cells and their angle to an interface with another type
  draw         snapshots, movies and distribution plots (matplotlib, off-screen)
  report       CSV and JSON numbers written next to a picture
  verdicts     a claim decided over seeds: intervals, the verdict rule, seeds needed, controls
  bench        the benchmarks' LAMMPS runner: a scene's input, a run, its log's runs
  cli          the command lines epicell-analyse (cli.analyse) and epicell-cells (cli.cells)

Bead-order convention, followed by every file these tools write: within a
cell, bead tags are consecutive and increase counter-clockwise around the
ring, with one wrap-around from the last bead back to the first.
"""

__version__ = "0.1"

from . import cells, celltypes, contacts, dumps, lammpsio, report, tissue

# stats and orientation need scipy, draw matplotlib, which writing input files does
# not: they load only when imported by name (from epicell2d import draw)
__all__ = ["cells", "celltypes", "contacts", "dumps", "lammpsio", "report", "tissue",
           "stats", "orientation", "draw", "cli"]
