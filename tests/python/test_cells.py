# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Ring geometry, cell placement and LAMMPS file writing of tools/epicell2d and
epicell-cells (epicell2d.cli.cells.main, called in this process; the last tests run
tools/epicell-cells as a program). Files are written, parsed back and checked for the
properties the plugin relies on, above all the bead-order convention: tags
consecutive and counter-clockwise within each cell."""

import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

from epicell2d import cells, lammpsio
from epicell2d.cli import cells as cells_cli
from inprocess import run_main

CLI = Path(__file__).resolve().parents[2] / "tools" / "epicell-cells"
N, R0, GAP = 76, 4.0, 0.5
L0 = 2 * R0 * np.sin(np.pi / N)
# coordinates are printed with lammpsio.DECIMALS decimals
TOL = 1e-6


def graph_distances(bonds, n):
    """All-pairs hop counts on the bond graph (beads 1..n), by breadth-first
    search: an independent model of how LAMMPS derives 1-2/1-3/1-4 lists."""
    adjacency = np.zeros((n, n), bool)
    adjacency[bonds[:, 0] - 1, bonds[:, 1] - 1] = adjacency[bonds[:, 1] - 1, bonds[:, 0] - 1] = True
    dist = np.full((n, n), -1)
    np.fill_diagonal(dist, 0)
    frontier = np.eye(n, dtype=bool)
    for hops in range(1, n):
        frontier = (frontier.astype(int) @ adjacency.astype(int) > 0) & (dist < 0)
        dist[frontier] = hops
    return dist


def assert_closed_ccw_cycle(bonds, n, first_tag=1):
    """Bonds of one ring: each joins tag t to the next tag counter-clockwise,
    the last one back to the first, and following them visits every bead once."""
    tags = first_tag + np.arange(n)
    assert len(bonds) == n
    assert np.array_equal(np.sort(bonds[:, 0]), tags)
    successor = dict(zip(bonds[:, 0], bonds[:, 1]))
    assert np.array_equal([successor[t] for t in tags], np.roll(tags, -1))
    visited, tag = [], first_tag
    for _ in range(n):
        visited.append(tag)
        tag = successor[tag]
    assert tag == first_tag and sorted(visited) == list(tags)


def assert_ccw_ring(xy, n, radius=R0):
    """xy (n, 2) in tag order is a regular ring traversed counter-clockwise once."""
    assert cells.signed_area(xy) == pytest.approx(0.5 * n * radius**2 * np.sin(2 * np.pi / n), rel=1e-6)
    centre = xy.mean(axis=0)
    step = np.diff(np.unwrap(np.arctan2(*(xy - centre).T[::-1])))
    assert np.allclose(step, 2 * np.pi / n, atol=TOL)
    bond = np.linalg.norm(np.roll(xy, -1, axis=0) - xy, axis=1)
    assert np.allclose(bond, cells.rest_length(radius, n), atol=TOL)


def unwrapped(data):
    box = np.array(data["box"])
    return data["x"][:, :2] + data["image"][:, :2] * (box[1::2] - box[0::2])[:2]


def assert_data_consistent(data, n=N, radius=R0):
    """Header counts match sections; each cell is molecule c with tags
    (c-1)n+1 .. cn, counter-clockwise, bonded in one closed cycle; returns the
    unwrapped (m, n, 2) bead positions."""
    assert data["natoms"] == len(data["tag"]) and data["nbonds"] == len(data["bonds"])
    assert data["ntypes"] == len(data["masses"])
    assert np.array_equal(data["tag"], np.arange(1, data["natoms"] + 1))
    m = data["natoms"] // n
    assert m * n == data["natoms"] == data["nbonds"]
    assert np.array_equal(data["molecule"], np.repeat(np.arange(1, m + 1), n))
    assert np.all(data["type"].reshape(m, n) == data["type"].reshape(m, n)[:, :1])
    assert data["type"].max() <= data["ntypes"]
    assert np.all(data["x"][:, 2] == 0) and np.all(data["image"][:, 2] == 0)
    bonds = data["bonds"]
    assert np.array_equal(bonds[:, 0], np.arange(1, m * n + 1))
    assert np.array_equal(bonds[:, 1], data["type"][bonds[:, 2] - 1])
    xy = unwrapped(data).reshape(m, n, 2)
    for c in range(m):
        assert_closed_ccw_cycle(bonds[c * n:(c + 1) * n, 2:], n, first_tag=c * n + 1)
        assert_ccw_ring(xy[c], n, radius)
    return xy


def closest_image_distance(centres, period):
    """Smallest centre distance over the 3x3 periodic images, independent of cells.min_distance."""
    shifts = np.array([(i, j) for i in (-1, 0, 1) for j in (-1, 0, 1)]) * np.asarray(period)
    delta = centres[:, None, None, :] - centres[None, :, None, :] + shifts[None, None]
    dist = np.linalg.norm(delta, axis=-1)
    dist[np.arange(len(centres)), np.arange(len(centres)), 4] = np.inf
    return dist.min()


def cell_centres(xy):
    return xy.mean(axis=1)


@pytest.mark.parametrize("n", [3, 6, 76])
def test_ring_is_ccw_with_equal_bonds(n):
    center, phase = (3.0, -2.0), 0.3
    xy = cells.ring(n, R0, center, phase)
    assert xy.shape == (n, 2)
    assert cells.signed_area(xy) > 0
    assert_ccw_ring(xy, n)
    angle = np.arctan2(xy[:, 1] - center[1], xy[:, 0] - center[0])
    assert np.allclose(np.exp(1j * angle), np.exp(1j * (phase + 2 * np.pi * np.arange(n) / n)))
    assert np.allclose(np.hypot(*(xy - center).T), R0)


def test_rest_length_and_bead_mass():
    assert cells.rest_length(R0, N) == pytest.approx(0.3306, abs=5e-5)  # doc/model.rst's l0
    assert cells.rest_length(R0, N) == pytest.approx(np.linalg.norm(np.diff(cells.ring(N, R0)[:2], axis=0)))
    assert cells.bead_mass(1000.0, N) * N == pytest.approx(1000.0)


def test_rings_match_ring():
    centres, phases = np.array([[0.0, 0.0], [10.0, 5.0]]), np.array([0.0, 0.05])
    many = cells.rings(N, R0, centres, phases)
    assert many.shape == (2, N, 2)
    for c in range(2):
        assert np.allclose(many[c], cells.ring(N, R0, centres[c], phases[c]))


def test_molecule_round_trip(tmp_path):
    path = tmp_path / "cell.mol"
    lammpsio.write_molecule(path, cell_type=2, cell_mass=500.0)
    mol = lammpsio.read_molecule(path)
    assert mol["natoms"] == N and mol["nbonds"] == N
    assert np.allclose(mol["coords"][:, :2], cells.ring(N, R0), atol=TOL)
    assert np.all(mol["coords"][:, 2] == 0)
    assert_ccw_ring(mol["coords"][:, :2], N)
    assert np.all(mol["types"] == 2) and np.all(mol["molecules"] == 1)
    assert np.allclose(mol["masses"], 500.0 / N) and mol["masses"].sum() == pytest.approx(500.0)
    assert np.array_equal(mol["bonds"][:, 0], np.arange(1, N + 1))
    assert np.all(mol["bonds"][:, 1] == 2)  # bond type follows the cell type
    assert_closed_ccw_cycle(mol["bonds"][:, 2:], N)
    assert "special" not in mol and "special_counts" not in mol
    text = path.read_text()
    assert f"l0 = 2 R0 sin(pi/N) = {L0:.6f}" in text and "N = 76" in text
    assert max(len(line) for line in text.splitlines()) < 256  # LAMMPS's molecule line buffer


def test_molecule_bond_type_option(tmp_path):
    path = tmp_path / "cell.mol"
    lammpsio.write_molecule(path, n=40, radius=5.0, cell_type=1, bond_type=3)
    mol = lammpsio.read_molecule(path)
    assert np.all(mol["types"] == 1) and np.all(mol["bonds"][:, 1] == 3)
    assert_ccw_ring(mol["coords"][:, :2], 40, radius=5.0)


@pytest.mark.parametrize("n", [4, 5, 6, 7, 76])
def test_molecule_special_lists_match_bond_graph(tmp_path, n):
    path = tmp_path / "cell.mol"
    lammpsio.write_molecule(path, n=n, special=True)
    mol = lammpsio.read_molecule(path)
    dist = graph_distances(mol["bonds"][:, 2:], n)
    for i in range(n):
        counts = mol["special_counts"][i]
        assert np.array_equal(counts, [np.count_nonzero(dist[i] == d) for d in (1, 2, 3)])
        partners = mol["special"][i] - 1
        assert len(partners) == counts.sum()
        bounds = np.cumsum(np.concatenate([[0], counts]))
        for d in (1, 2, 3):
            shell = partners[bounds[d - 1]:bounds[d]]
            assert sorted(shell) == list(np.flatnonzero(dist[i] == d))
    if n == 76:
        assert np.all(mol["special_counts"] == [2, 2, 2])


def test_data_single_cell(tmp_path):
    path = tmp_path / "one.data"
    lammpsio.write_data(path, [[1.0, 2.0]], [1], phases=[0.02])
    data = lammpsio.read_data(path)
    xy = assert_data_consistent(data)
    assert np.allclose(cell_centres(xy), [[1.0, 2.0]], atol=TOL)
    assert data["natoms"] == N and data["ntypes"] == 2 and data["nbondtypes"] == 2
    assert np.allclose(data["masses"], 1000.0 / N)
    assert np.all(data["image"] == 0)
    xlo, xhi, ylo, yhi, zlo, zhi = data["box"]
    assert (zlo, zhi) == (-0.5, 0.5)
    assert xhi - xlo == pytest.approx(yhi - ylo)  # square
    assert xhi - xy[0, :, 0].max() == pytest.approx(20.0, abs=1e-3)  # tight plus margin
    text = path.read_text()
    assert "extra bond per atom" not in text and "extra special per atom" not in text


def test_data_ring_angles(tmp_path):
    # one angle per bead, centred on it, between its ring neighbours, of the cell's type;
    # without angles=True the file has none
    path = tmp_path / "two.data"
    lammpsio.write_data(path, [[0.0, 0.0], [20.0, 0.0]], [1, 2], angles=True)
    data = lammpsio.read_data(path)
    angles = data["angles"]
    assert data["angles"].shape == (2 * N, 5) and data["angle types"] == 2
    assert np.all(angles[:, 0] == np.arange(1, 2 * N + 1))
    centre = angles[:, 3]
    first = (centre - 1) // N * N + 1
    assert np.all(angles[:, 2] == first + (centre - first - 1) % N)
    assert np.all(angles[:, 4] == first + (centre - first + 1) % N)
    assert np.all(angles[:, 1] == data["type"][centre - 1])
    plain = tmp_path / "plain.data"
    lammpsio.write_data(plain, [[0.0, 0.0]], [1])
    assert lammpsio.read_data(plain)["angles"].shape == (0, 5)
    assert "angle" not in plain.read_text()


def test_data_types_must_fit_type_counts(tmp_path):
    with pytest.raises(ValueError, match="ntypes"):
        lammpsio.write_data(tmp_path / "x.data", [[0.0, 0.0]], [3], ntypes=2)
    with pytest.raises(ValueError, match="nbondtypes"):
        lammpsio.write_data(tmp_path / "x.data", [[0.0, 0.0]], [2], ntypes=2, nbondtypes=1)


@pytest.mark.parametrize("fraction", [0.0, 0.25, 0.5, 0.7, 1.0])
def test_random_disc_placement(tmp_path, fraction):
    # dense enough (area fraction ~0.45) that many neighbours sit near the minimum distance
    count, disc = 50, (5.0, -3.0, 45.0)
    centres, types = cells.place_random(count, R0, disc=disc, fraction_soft=fraction, seed=7)
    assert centres.shape == (count, 2)
    assert cells.min_distance(centres) >= 2 * R0 + GAP
    assert np.count_nonzero(types == cells.SOFT) == round(fraction * count)
    assert set(types) <= {cells.STIFF, cells.SOFT}
    assert np.all(np.hypot(*(centres - disc[:2]).T) <= disc[2] - R0 - GAP / 2)

    phases = cells.random_phases(count, N, seed=7)
    path = tmp_path / "random.data"
    lammpsio.write_data(path, centres, types, phases=phases)
    data = lammpsio.read_data(path)
    xy = assert_data_consistent(data)
    assert np.allclose(cell_centres(xy), centres, atol=TOL)
    assert np.array_equal(data["type"][::N], types)
    # rings are not all rotated alike, so beads of neighbours do not line up
    first = np.arctan2(*(xy[:, 0] - centres).T[::-1])
    assert np.ptp(first) > 0.1 * 2 * np.pi / N


def test_random_placement_is_seeded():
    a = cells.place_random(20, R0, disc=(0, 0, 50), seed=3)
    b = cells.place_random(20, R0, disc=(0, 0, 50), seed=3)
    c = cells.place_random(20, R0, disc=(0, 0, 50), seed=4)
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])
    assert not np.allclose(a[0], c[0])


def test_random_box_placement_inside_and_periodic():
    box = (0.0, 80.0, -40.0, 40.0)
    centres, _ = cells.place_random(30, R0, box=box, seed=2)
    assert cells.min_distance(centres) >= 2 * R0 + GAP
    assert np.all((centres >= np.array(box[0::2]) + R0) & (centres <= np.array(box[1::2]) - R0))
    centres, _ = cells.place_random(60, R0, box=box, seed=2, periodic=True)
    assert closest_image_distance(centres, (80.0, 80.0)) >= 2 * R0 + GAP
    assert cells.min_distance(centres, period=(80.0, 80.0)) == pytest.approx(
        closest_image_distance(centres, (80.0, 80.0)))
    assert np.all((centres >= np.array(box[0::2])) & (centres < np.array(box[1::2])))


def test_random_placement_reports_overcrowding():
    with pytest.raises(ValueError, match="placed only"):
        cells.place_random(300, R0, disc=(0, 0, 30), seed=1, max_attempts=5000)


@pytest.mark.parametrize("count,tumour", [(61, 7), (50, 10), (19, 0), (12, 12)])
def test_cluster_tumour_is_nearest_the_centre(tmp_path, count, tumour):
    center = np.array([2.0, 1.0])
    centres, types = cells.place_cluster(count, R0, tumour, min_gap=GAP, center=center)
    spacing = 2 * R0 + GAP
    assert len(centres) == count
    assert cells.min_distance(centres) == pytest.approx(spacing)
    dist = np.hypot(*(centres - center).T)
    soft = types == cells.SOFT
    assert np.count_nonzero(soft) == tumour and np.count_nonzero(types == cells.STIFF) == count - tumour
    if 0 < tumour < count:
        assert dist[soft].max() <= dist[~soft].min() + 1e-9
    # the patch fills a disc: no lattice site inside its outer radius is left empty
    lattice, _ = cells.place_cluster(4 * count, R0, 0, min_gap=GAP, center=center)
    inside = np.hypot(*(lattice - center).T) < dist.max() - 1e-9
    assert np.count_nonzero(inside) <= count

    swapped, swapped_types = cells.place_cluster(count, R0, tumour, min_gap=GAP, center=center, swap_types=True)
    assert np.array_equal(swapped, centres) and np.array_equal(swapped_types, 3 - types)

    path = tmp_path / "cluster.data"
    lammpsio.write_data(path, centres, types, phases=cells.random_phases(count, N, seed=1))
    assert np.array_equal(lammpsio.read_data(path)["type"][::N], types)
    assert_data_consistent(lammpsio.read_data(path))


@pytest.mark.parametrize("columns,rows,band", [(12, 8, 2), (5, 6, 6), (4, 3, 1)])
def test_band_is_the_middle_rows_and_closes_across_the_period(columns, rows, band):
    center = np.array([1.0, -2.0])
    centres, types = cells.place_band(columns, rows, band, R0, min_gap=GAP, center=center)
    spacing = 2 * R0 + GAP
    assert len(centres) == columns * rows
    assert np.allclose(centres.mean(axis=0), center) or rows % 2
    # nearest neighbours one spacing apart, also across the period along x (width
    # columns spacings): the lattice closes on itself, no gap and no overlap at the seam
    period = (columns * spacing, 1e6)
    assert cells.min_distance(centres, period) == pytest.approx(spacing)
    dx = np.abs(centres[:, None, 0] - centres[None, :, 0])
    seam = np.minimum(dx, period[0] - dx)
    dist = np.hypot(seam, centres[:, None, 1] - centres[None, :, 1])
    touching = np.isclose(dist, spacing)
    same_row = np.isclose(centres[:, None, 1], centres[None, :, 1])
    if columns >= 3:    # every cell, the ones at the seam too, has both row neighbours
        assert np.all(np.sum(touching & same_row, axis=1) == 2)
    if rows >= 3:       # and, inside the patch, six neighbours in all
        middle = np.abs(centres[:, 1] - center[1]) < 0.5 * (rows - 2) * 0.5 * np.sqrt(3.0) * spacing
        assert np.all(np.sum(touching[middle], axis=1) == 6)
    soft = types == cells.SOFT
    assert np.count_nonzero(soft) == columns * band
    y = np.round(centres[:, 1] - center[1], 9)
    if 0 < band < rows:    # the soft rows are the middle ones: |y| below every stiff row's
        assert np.abs(y[soft]).max() < np.abs(y[~soft]).min()
        assert np.count_nonzero(~soft & (y > 0)) == np.count_nonzero(~soft & (y < 0))


def test_band_that_leaves_uneven_sides_is_refused():
    with pytest.raises(ValueError, match="rows - band even"):
        cells.place_band(6, 8, 3, R0)


def test_pair_separation():
    centres = cells.place_pair(8.3, center=(1.0, 1.0))
    assert np.allclose(centres, [[-3.15, 1.0], [5.15, 1.0]])


def test_wrap_keeps_cells_contiguous(tmp_path):
    box = (0.0, 30.0, -10.0, 20.0)
    # centres on a corner, an edge and inside: beads fall on all sides of the box
    centres = np.array([[0.0, -10.0], [15.0, 20.0], [29.0, 5.0], [15.0, 5.0]])
    path = tmp_path / "wrap.data"
    lammpsio.write_data(path, centres, [1, 2, 1, 2], box=box, wrap=True,
                        phases=cells.random_phases(4, N, seed=5))
    data = lammpsio.read_data(path)
    x = data["x"][:, :2]
    lo, hi = np.array(box[0::2]), np.array(box[1::2])
    assert np.all((x >= lo) & (x < hi))
    assert set(data["image"][:, 0]) == set(data["image"][:, 1]) == {-1, 0, 1}
    xy = assert_data_consistent(data)  # checks every unwrapped bond has length l0
    assert np.allclose(cell_centres(xy), centres, atol=TOL)
    unwrapped_bonds = np.linalg.norm(np.roll(xy, -1, axis=1) - xy, axis=2)
    assert unwrapped_bonds.max() == pytest.approx(L0, abs=TOL)
    wrapped = x.reshape(4, N, 2)
    assert np.linalg.norm(np.roll(wrapped, -1, axis=1) - wrapped, axis=2).max() > 10 * L0


@pytest.mark.parametrize("cx,phase", [(10.0, 0.0), (4.0 - 1e-10, np.pi)])
def test_beads_on_the_box_edges_wrap_into_the_half_open_box(tmp_path, cx, phase):
    # bead 1 lands exactly on hi, or below lo by less than the printed precision,
    # where naive wrapping would print it as hi
    path = tmp_path / "edge.data"
    lammpsio.write_data(path, [[cx, 10.0]], [1], box=(0.0, 14.0, 0.0, 20.0), wrap=True, phases=[phase])
    data = lammpsio.read_data(path)
    assert np.all((data["x"][:, 0] >= 0.0) & (data["x"][:, 0] < 14.0))
    assert data["x"][0, 0] == 0.0
    assert_data_consistent(data)


def test_without_wrap_beads_outside_the_box_are_an_error(tmp_path):
    with pytest.raises(ValueError, match="outside the box"):
        lammpsio.write_data(tmp_path / "x.data", [[0.0, 0.0]], [1], box=(-3.0, 10.0, -10.0, 10.0))


def run_cli(*args):
    return run_main(cells_cli.main, args)


@pytest.mark.parametrize("command", [[], ["molecule"], ["data"]])
def test_cli_help(command):
    result = run_cli(*command, "--help")
    assert result.returncode == 0 and "usage: epicell-cells" in result.stdout


def test_cli_uses_debian_python():
    assert CLI.read_text().splitlines()[0] == "#!/usr/bin/python3"


def test_cli_runs_as_a_program_from_another_directory(tmp_path):
    """tools/epicell-cells finds its package beside itself, with no PYTHONPATH, and
    writes the command line it ran into the file's title."""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    result = subprocess.run([str(CLI), "molecule", "--type", "2", "-o", "cell.mol"], cwd=tmp_path, env=env,
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 0, result.stderr
    title = (tmp_path / "cell.mol").read_text().splitlines()[0]
    assert title.endswith("| epicell-cells molecule --type 2 -o cell.mol")
    result = subprocess.run([str(CLI), "data", "--box", "0", "5", "0", "5"], cwd=tmp_path, env=env,
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 1 and "outside the box" in result.stderr


def test_cli_molecule(tmp_path):
    path = tmp_path / "cell.mol"
    result = run_cli("molecule", "--n", "40", "--radius", "5", "--type", "2", "--special", "-o", str(path))
    assert result.returncode == 0, result.stderr
    mol = lammpsio.read_molecule(path)
    assert mol["natoms"] == 40 and np.all(mol["types"] == 2) and np.all(mol["bonds"][:, 1] == 2)
    assert np.all(mol["special_counts"] == [2, 2, 2])
    assert_ccw_ring(mol["coords"][:, :2], 40, radius=5.0)


@pytest.mark.parametrize("layout", [
    ["--layout", "single", "--center", "3", "4"],
    ["--layout", "pair", "--separation", "8.5", "--types", "1", "2"],
    ["--layout", "random", "--count", "25", "--region", "disc:50", "--fraction-soft", "0.3"],
    ["--layout", "random", "--count", "25", "--region", "box", "--box", "0", "70", "0", "70", "--wrap"],
    ["--layout", "cluster", "--count", "37", "--cluster", "7"],
    ["--layout", "cluster", "--count", "37", "--cluster", "7", "--swap-types", "--box", "-30", "30", "-30", "30",
     "--center", "25", "25", "--wrap"],
])
def test_cli_data(tmp_path, layout):
    path = tmp_path / "cells.data"
    result = run_cli("data", *layout, "--seed", "11", "-o", str(path))
    assert result.returncode == 0, result.stderr
    data = lammpsio.read_data(path)
    xy = assert_data_consistent(data)
    centres, types = cell_centres(xy), data["type"][::N]
    x, box = data["x"][:, :2], np.array(data["box"][:4])
    assert np.all((x >= box[0::2]) & (x < box[1::2]))
    if "--wrap" not in layout:
        assert np.all(data["image"] == 0)
    if "pair" in layout:
        assert np.linalg.norm(centres[1] - centres[0]) == pytest.approx(8.5, abs=TOL)
        assert list(types) == [1, 2]
    if "single" in layout:
        assert np.allclose(centres, [[3.0, 4.0]], atol=TOL)
    if "random" in layout:
        if "--wrap" in layout:
            assert closest_image_distance(centres, box[1::2] - box[0::2]) >= 2 * R0 + GAP - TOL
        assert cells.min_distance(centres) >= 2 * R0 + GAP - TOL
        assert np.count_nonzero(types == 2) == round((0.3 if "disc:50" in layout else 0.5) * 25)
    if "cluster" in layout:
        tumour_type = 1 if "--swap-types" in layout else 2
        dist = np.hypot(*(centres - centres[0]).T)
        assert np.count_nonzero(types == tumour_type) == 7
        assert dist[types == tumour_type].max() < dist[types != tumour_type].min()
    assert "1 bond" in result.stderr


def test_cli_reports_bad_options():
    assert "needs --count" in run_cli("data", "--layout", "random", "--region", "disc:30").stderr
    assert "needs --box" in run_cli("data", "--layout", "random", "--count", "3", "--region", "box").stderr
    assert "disc:R" in run_cli("data", "--layout", "random", "--count", "3", "--region", "ring").stderr
    result = run_cli("data", "--box", "0", "5", "0", "5")
    assert result.returncode != 0 and "outside the box" in result.stderr
    result = run_cli("data", "--layout", "cluster", "--count", "37", "--cluster", "7",
                     "--box", "-20", "20", "-20", "20", "--wrap")
    assert result.returncode != 0 and "periodic images" in result.stderr
