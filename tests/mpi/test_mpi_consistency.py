# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Forces, energies and short trajectories agree between 1, 2 and 4 MPI ranks, with
rings cut by periodic and processor boundaries, for every EpiCell2D force term."""
from pathlib import Path

import numpy as np
import pytest

from conftest import grid_tissue, tissue_preamble


def read_sorted_dump(path):
    """Last frame of a `dump custom` file as an array sorted by atom id."""
    lines = Path(path).read_text().splitlines()
    start = max(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    columns = lines[start].split()[2:]
    data = np.array([[float(v) for v in l.split()] for l in lines[start + 1:]])
    data = data[np.argsort(data[:, columns.index("id")])]
    return {c: data[:, k] for k, c in enumerate(columns)}


def tissue_script(data_file, steps, newton="on"):
    return tissue_preamble(data_file, newton) + f"""
thermo_style custom step pe ebond epair f_p press pxx pyy pxy
thermo_modify format float %.17g
thermo {max(steps, 1)}
run {steps}
dump d all custom 1 forces.dump id mol xu yu vx vy fx fy
dump_modify d format float %.17g sort id
run 0
"""


@pytest.fixture(scope="module")
def tissue(tmp_path_factory):
    return grid_tissue(tmp_path_factory.mktemp("tissue"))


def thermo_last(folder):
    lines = (folder / "log.lammps").read_text().splitlines()
    header = max(i for i, l in enumerate(lines) if l.split()[:2] == ["Step", "PotEng"])
    values = [float(v) for v in lines[header + 1].split()]
    # the last thermo block is the `run 0` one: its single row
    return dict(zip(lines[header].split(), values))


def expect_same_forces_positions_and_thermo(ref, other, label):
    """Two runs' last frames (read_sorted_dump, thermo_last) agree to 1e-10: forces
    against the largest force, positions against the tissue's 30 um, every energy and
    pressure column against its own size."""
    (ref_dump, ref_thermo), (dump, thermo) = ref, other
    fscale = np.abs(np.concatenate([ref_dump["fx"], ref_dump["fy"]])).max()
    assert fscale > 1.0, "contacts and pressure should produce real forces"
    assert abs(ref_thermo["E_pair"]) > 1e-3, "cells should be in contact"
    for c in ("fx", "fy"):
        assert np.abs(dump[c] - ref_dump[c]).max() <= 1e-10 * fscale, (label, c)
    for c in ("xu", "yu"):
        assert np.abs(dump[c] - ref_dump[c]).max() <= 1e-10 * 30.0, (label, c)
    for key in ("PotEng", "E_bond", "E_pair", "f_p", "Press", "Pxx", "Pyy", "Pxy"):
        scale = max(abs(ref_thermo[key]), 1e-12)
        assert abs(thermo[key] - ref_thermo[key]) <= 1e-10 * scale, (label, key)


def last_frame(folder):
    return read_sorted_dump(folder / "forces.dump"), thermo_last(folder)


@pytest.mark.parametrize("steps", [0, 200])
def test_forces_energies_and_trajectories_match_across_rank_counts(run_lammps, tissue, steps):
    results = {np_: last_frame(run_lammps(tissue_script(tissue, steps), np_, f"np{np_}"))
               for np_ in (1, 2, 4)}
    for np_ in (2, 4):
        expect_same_forces_positions_and_thermo(results[1], results[np_], np_)


def test_newton_off_matches_newton_on_in_parallel(run_lammps, tissue):
    on = read_sorted_dump(run_lammps(tissue_script(tissue, 50, "on"), 2, "on") / "forces.dump")
    off = read_sorted_dump(run_lammps(tissue_script(tissue, 50, "off"), 2, "off") / "forces.dump")
    fscale = np.abs(np.concatenate([on["fx"], on["fy"]])).max()
    for c in ("fx", "fy"):
        assert np.abs(on[c] - off[c]).max() <= 1e-10 * fscale


def test_law_area_matches_across_rank_counts(run_lammps, tissue):
    """Law area's pressures come from whole-cell areas summed across the ranks that hold a
    cell (cells cut by processor boundaries): 1, 2 and 4 ranks give the same forces, energy
    (the per-cell energy on the anchor's rank) and trajectory."""
    script = tissue_script(tissue, 200).replace(
        "fix p all epicell/pressure law ramp type 1 100.0 100.0 0.0 type 2 24.2 40.0 0.01",
        "fix p all epicell/pressure law area type 1 143.3 50.21 0.5 type 2 60.0 50.21 1.0")
    assert "law area" in script
    results = {np_: last_frame(run_lammps(script, np_, f"area-np{np_}")) for np_ in (1, 2, 4)}
    for np_ in (2, 4):
        expect_same_forces_positions_and_thermo(results[1], results[np_], f"law area, {np_} ranks")
