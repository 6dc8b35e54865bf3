# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Computes epicell/cell, epicell/contact and epicell/strain report the same rows on 1
and 4 ranks (newton on and off), each cell and each cell pair exactly once, with cells
cut by processor and periodic boundaries."""
import numpy as np
import pytest

from conftest import grid_tissue, tissue_preamble
from epicell2d import dumps
STEPS = 300
NCELLS = 9
BEADS = 76
# documented columns (0-based here)
CELL = dict(id=0, type=1, alive=2, area=3, perimeter=4, pressure=5, xu=6, yu=7, x=8, y=9,
            angle=10, aspect=11, strain=12, contacts=13, ftotal=14, fmean=15, mother=16,
            generation=17)
CONTACT = dict(a=0, b=1, fx=2, fy=3, fmag=4, ffx=5, ffy=6, contacts=7, length=8)


@pytest.fixture(scope="module")
def tissue(tmp_path_factory):
    return grid_tissue(tmp_path_factory.mktemp("tissue"))


def script(data_file, newton):
    return tissue_preamble(data_file, newton) + f"""
compute cell all epicell/cell pressure p
compute contact all epicell/contact
compute strain all epicell/strain
dump cells all local {STEPS} cells.dump c_cell[*]
dump contacts all local {STEPS} contacts.dump c_contact[*]
dump bonds all local {STEPS} bonds.dump c_strain[*]
dump beads all custom {STEPS} beads.dump id mol proc x y xu yu c_cell[*] c_strain
dump_modify cells format float %.17g
dump_modify contacts format float %.17g
dump_modify bonds format float %.17g
dump_modify beads format float %.17g sort id
run {STEPS}
"""


def table(path):
    """Every frame of a dump as a 2D array (rows x columns)."""
    frames = []
    for frame in dumps.read_frames(path):
        frames.append(np.column_stack([np.asarray(v, float) for v in frame.columns.values()]))
    return frames


def sort_rows(rows, keys):
    return rows[np.lexsort([rows[:, k] for k in reversed(keys)])]


def outputs(folder):
    return {
        "cells": [sort_rows(t, [CELL["id"]]) for t in table(folder / "cells.dump")],
        "contacts": [sort_rows(t, [CONTACT["a"], CONTACT["b"]])
                     for t in table(folder / "contacts.dump")],
        "bonds": [sort_rows(t, [0]) for t in table(folder / "bonds.dump")],
        "beads": table(folder / "beads.dump"),
    }


def check_once_and_consistent(out, ncells=NCELLS):
    """Each cell and cell pair reported once; the per-cell contact columns agree with
    the pair rows; every bead carries its cell's row."""
    for cell_rows, pair_rows, bond_rows, beads in zip(out["cells"], out["contacts"],
                                                      out["bonds"], out["beads"]):
        assert sorted(cell_rows[:, CELL["id"]]) == list(range(1, ncells + 1))
        a, b = pair_rows[:, CONTACT["a"]], pair_rows[:, CONTACT["b"]]
        assert np.all(a < b)
        assert len(set(zip(a, b))) == len(a), "a cell pair reported twice"
        assert len(a) >= 2 * ncells, "every cell touches its four neighbours"
        for row in cell_rows:
            mine = (a == row[CELL["id"]]) | (b == row[CELL["id"]])
            assert row[CELL["contacts"]] == mine.sum()
            assert row[CELL["ftotal"]] == pytest.approx(pair_rows[mine, CONTACT["fmag"]].sum(),
                                                        rel=1e-12)
        assert np.all(pair_rows[:, CONTACT["contacts"]] > 0)
        assert np.all(pair_rows[:, CONTACT["length"]] > 0)
        np.testing.assert_allclose(pair_rows[:, CONTACT["fmag"]],
                                   np.hypot(pair_rows[:, CONTACT["fx"]], pair_rows[:, CONTACT["fy"]]),
                                   rtol=1e-12)
        assert len(bond_rows) == ncells * BEADS
        assert len(np.unique(bond_rows[:, 0])) == ncells * BEADS, "a bond reported twice"
        # beads: id mol proc x y xu yu c_cell[1..18] c_strain
        by_cell = {int(r[CELL["id"]]): r for r in cell_rows}
        per_bead = beads[:, 7:7 + len(CELL)]
        expected = np.array([by_cell[int(m)] for m in beads[:, 1]])
        np.testing.assert_array_equal(per_bead, expected)


def compare(ref, other, label):
    for name in ("cells", "contacts", "bonds", "beads"):
        for step, (r, o) in enumerate(zip(ref[name], other[name])):
            assert r.shape == o.shape, (label, name, step)
            if name == "beads":    # all but the owning rank
                r, o = np.delete(r, 2, axis=1), np.delete(o, 2, axis=1)
            scale = np.maximum(np.abs(r).max(axis=0), 1e-12)
            worst = (np.abs(o - r) / scale).max()
            assert worst <= 1e-10, (label, name, step, worst)


def test_rows_match_between_one_and_four_ranks(run_lammps, tissue):
    runs = {"np1": outputs(run_lammps(script(tissue, "on"), 1, "np1")),
            "np4": outputs(run_lammps(script(tissue, "on"), 4, "np4")),
            "np4_newton_off": outputs(run_lammps(script(tissue, "off"), 4, "np4off"))}
    ref = runs["np1"]
    assert len(ref["cells"]) == 2, "frames at step 0 and at the end"
    for label, out in runs.items():
        check_once_and_consistent(out)
        if label != "np1":
            compare(ref, out, label)

    # the scene really cuts cells: by ranks and by the periodic boundary
    beads = runs["np4"]["beads"][-1]
    mol, proc = beads[:, 1], beads[:, 2]
    cut_by_ranks = sum(len(np.unique(proc[mol == m])) > 1 for m in range(1, NCELLS + 1))
    assert cut_by_ranks >= 4
    shift = np.round(beads[:, 5:7] - beads[:, 3:5], 6)
    cut_by_box = sum(len(np.unique(shift[mol == m], axis=0)) > 1 for m in range(1, NCELLS + 1))
    assert cut_by_box == 5, "the first row and column of cells straddle the box edges"

    # the forces are real, and the cells are pressed (repulsion wins over adhesion)
    pairs = ref["contacts"][-1]
    assert pairs[:, CONTACT["fmag"]].max() > 10.0
    cells_end = ref["cells"][-1]
    assert np.all(cells_end[:, CELL["area"]] > 40.0)
    assert np.all(cells_end[:, CELL["alive"]] == 1)


def test_cells_inside_a_rank_are_summed_there_as_on_one_rank(run_lammps, tmp_path_factory):
    """A 6 x 6 grid on a 2 x 2 grid of ranks: the middle cell of each rank's 3 x 3 block
    lies wholly on that rank, far from its faces, so its contact sums skip the reduction
    over ranks (cell_contacts: complete cells). Rows as on one rank."""
    tissue6 = grid_tissue(tmp_path_factory.mktemp("tissue6"), 6)
    runs = {"np1": outputs(run_lammps(script(tissue6, "on"), 1, "g6np1")),
            "np4": outputs(run_lammps(script(tissue6, "on"), 4, "g6np4"))}
    for out in runs.values():
        check_once_and_consistent(out, 36)
    # the principal-axis angle of a nearly round ring is ill-conditioned (sums taken in
    # another order move it by up to 1e-8 of its range): compared apart, loosely
    for out in runs.values():
        out["angles"] = [c[:, CELL["angle"]] for c in out["cells"]]
        out["cells"] = [np.delete(c, CELL["angle"], axis=1) for c in out["cells"]]
        out["beads"] = [np.delete(b, 7 + CELL["angle"], axis=1) for b in out["beads"]]
    compare(runs["np1"], runs["np4"], "6x6 np4")
    for a, b in zip(runs["np1"]["angles"], runs["np4"]["angles"]):
        np.testing.assert_allclose(b, a, atol=1e-6)
    beads = runs["np4"]["beads"][-1]
    mol, proc, x, y = beads[:, 1], beads[:, 2], beads[:, 3], beads[:, 4]
    half = 3 * (2 * 4.0 + 0.3)
    inside = 0
    for m in range(1, 37):
        mine = mol == m
        if len(np.unique(proc[mine])) != 1:
            continue
        # distance of its beads from the subdomain faces (the box is [0, 2 half]^2)
        fx, fy = np.mod(x[mine], half), np.mod(y[mine], half)
        if min(fx.min(), half - fx.max(), fy.min(), half - fy.max()) > 0.75 + 2 * 0.3:
            inside += 1
    assert inside >= 4, "one cell inside each rank's subdomain"
