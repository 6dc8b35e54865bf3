# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The per-cell-type values of an EpiCell2D parameter file (doc/epicell_parameter_file.rst),
as the analysis tools need them: the styles themselves read the file in C++."""
from pathlib import Path


def cell_values(path):
    """{(cell-type name, key): value} of the `cell NAME KEY VALUE` lines (comments dropped)."""
    out = {}
    for line in Path(path).read_text().splitlines():
        words = line.split("#")[0].split()
        if len(words) == 4 and words[0] == "cell":
            out[(words[1], words[2])] = float(words[3])
    return out
