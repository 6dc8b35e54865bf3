# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Runs LAMMPS with the plugin under mpirun; paths come from CTest's environment, also
PYTHONPATH=<checkout>/tools for this checkout's epicell2d (never a copy installed
elsewhere, which may be older than the code under test)."""
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

try:
    from epicell2d import cells, lammpsio
except ImportError:
    cells = lammpsio = None

PACKAGE = Path(__file__).resolve().parents[2] / "tools" / "epicell2d"


def pytest_configure(config):
    found = Path(cells.__file__).resolve().parent if cells else None
    if found != PACKAGE:
        raise pytest.UsageError(
            f"these tests need the checkout's package {PACKAGE}, but import epicell2d finds "
            f"{found or 'nothing'}: run them with PYTHONPATH={PACKAGE.parent} (as CTest does)")


POTENTIALS = Path(os.environ.get("EPICELL_POTENTIALS",
                                 Path(__file__).resolve().parents[2] / "potentials"))


def grid_tissue(folder, n=3):
    """An n x n grid of cells, stiff and soft alternating, with rest gaps of 0.3 um (inside
    the adhesion range) in a periodic box; shifted so that rows and columns of cells
    straddle the box edges. Returns the data file."""
    spacing = 2 * 4.0 + 0.3
    grid = np.arange(n) * spacing + 1.0
    centres = np.array([(x, y) for x in grid for y in grid])
    types = np.array([cells.STIFF if k % 2 == 0 else cells.SOFT for k in range(n * n)])
    path = Path(folder) / "tissue.data"
    lammpsio.write_data(path, centres, types, box=(0.0, n * spacing, 0.0, n * spacing), wrap=True)
    return path


def tissue_preamble(data_file, newton="on"):
    """Every EpiCell2D force term on the grid tissue, deformed and moving, with friction
    between unlike and soft cells: the input up to the first run."""
    params = POTENTIALS / "epicell2d.params"
    return f"""
units micro
dimension 2
atom_style bond
boundary p p p
newton {newton}
processors * * 1
atom_modify map array
read_data {data_file}
special_bonds lj 0.0 0.0 0.0
bond_style epicell/membrane
bond_coeff * file {params} stiff soft
pair_style epicell/contact self yes
pair_coeff * * file {params} stiff soft
pair_coeff 1 2 1.0e4 0.5 100.0 0.75 200.0
pair_coeff 2 2 1.0e4 0.5 100.0 0.75 200.0
comm_modify vel yes cutoff 2.0
neighbor 0.3 bin
mass * {cells.bead_mass(1000.0, 76)}
displace_atoms all random 0.06 0.06 0.0 8713 units box
velocity all create 1.0e-3 4928 loop geom
fix p all epicell/pressure law ramp type 1 100.0 100.0 0.0 type 2 24.2 40.0 0.01
fix nve all nve
fix medium all viscous 100.0
fix 2d all enforce2d
timestep 0.005
"""


def _need(var):
    value = os.environ.get(var)
    if not value:
        pytest.skip(f"{var} not set (run through ctest)")
    return value



def mpirun_words(nprocs):
    """mpirun and its options for `nprocs` ranks. Unbound (--bind-to none): CTest runs two
    tests at once, and OpenMPI would bind the first rank of each to core 0."""
    return [os.environ.get("EPICELL_MPIRUN", "mpirun"), "--allow-run-as-root", "--oversubscribe",
            "--bind-to", "none", "-np", str(nprocs)]

@pytest.fixture
def run_lammps(tmp_path):
    """run_lammps(script_text, nprocs, name, switches=()) -> folder with the run's outputs;
    switches: more lmp command-line switches (e.g. KOKKOS's -k on -sf kk)."""
    lmp = _need("EPICELL_LMP")
    plugin = _need("EPICELL_PLUGIN")

    def run(script, nprocs, name, switches=()):
        folder = tmp_path / name
        folder.mkdir()
        (folder / "in.test").write_text(f"plugin load {plugin}\n" + script)
        cmd = [*mpirun_words(nprocs),
               lmp, "-in", "in.test", "-log", "log.lammps", "-screen", "none", "-nocite",
               *switches]
        res = subprocess.run(cmd, cwd=folder, capture_output=True, text=True, timeout=600)
        if res.returncode != 0:
            log = (folder / "log.lammps").read_text() if (folder / "log.lammps").exists() else ""
            raise AssertionError(f"LAMMPS failed on {nprocs} ranks:\n{res.stdout}\n{res.stderr}\n"
                                 f"{log[-3000:]}")
        return folder

    return run
