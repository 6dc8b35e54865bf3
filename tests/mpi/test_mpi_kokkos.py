# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""pair_style epicell/contact/kk (LAMMPS run with -k on -sf kk: the KOKKOS atom style,
integrator and enforce2d next to the plugin's host styles) on 1, 2 and 4 MPI ranks
against the plain styles on 1 rank: forces, energies, pressures and trajectories to
1e-10, with the kokkos package's half list (newton on and off) and full list, and the
cell-pair contact tally across ranks (a full list counts each bead pair once, where the
lower bead ID is owned) through death by contact pressure."""
import os

import pytest

from conftest import grid_tissue
from test_mpi_consistency import (expect_same_forces_positions_and_thermo, last_frame,
                                  tissue_script)
from test_mpi_division import expect_the_same_deaths_on_1_and_4_ranks

KOKKOS = ("-k", "on", "-sf", "kk")
# the kokkos package's neighbour lists: half (its default on one host thread: the pair's
# half-list loop) and full (the loop a GPU runs)
LISTS = {"half": KOKKOS, "full": KOKKOS + ("-pk", "kokkos", "neigh", "full")}

pytestmark = pytest.mark.skipif(os.environ.get("EPICELL_KOKKOS") != "1",
                                reason="built without the /kk styles (EPICELL_KOKKOS off)")


@pytest.fixture(scope="module")
def tissue(tmp_path_factory):
    return grid_tissue(tmp_path_factory.mktemp("tissue"))


@pytest.mark.parametrize("neigh,newton", [("half", "on"), ("full", "on"), ("half", "off")])
def test_kk_forces_energies_and_trajectories_match_the_plain_styles(run_lammps, tissue, neigh,
                                                                    newton):
    """newton off: the half list holds the pairs with ghosts on both ranks, each writing
    only its own bead's force and counting half of the pair's energy and virial."""
    plain = last_frame(run_lammps(tissue_script(tissue, 200), 1, "plain"))
    for np_ in (1, 2, 4):
        folder = run_lammps(tissue_script(tissue, 200, newton), np_, f"kk{np_}", LISTS[neigh])
        # LAMMPS's neighbour-list summary names the styles that requested lists
        assert "pair epicell/contact/kk" in (folder / "log.lammps").read_text()
        expect_same_forces_positions_and_thermo(plain, last_frame(folder),
                                                f"kk {neigh}, newton {newton}, {np_} ranks")


@pytest.mark.parametrize("neigh", sorted(LISTS))
def test_kk_death_by_contact_pressure_kills_the_cells_the_plain_styles_kill(run_lammps, tmp_path,
                                                                           neigh):
    """The rule reads each cell's contact forces from the tally: under KOKKOS on 4 ranks the
    same cells die at the same checks, with the same dwell clocks, as with the plain pair
    style on 1 rank."""
    expect_the_same_deaths_on_1_and_4_ranks(
        run_lammps, tmp_path,
        "fix div all epicell/divide 100 pressure p type * 100.0 0 10.0 2.0 seed 17",
        f"kkpressure{neigh}", switches_4=LISTS[neigh])
