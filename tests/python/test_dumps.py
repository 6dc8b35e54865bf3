# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Readers of tools/epicell2d: LAMMPS dumps (custom and local, plain and gzip,
streamed over frames), the rebuilding and unwrapping of cell rings from them,
and the thermo tables of log files. Synthetic files are written in LAMMPS's
own layout, rings known exactly, so what is read back can be compared."""

import gzip
import zlib

import numpy as np
import pytest

import synthetic
from epicell2d import cells, contacts, dumps, tissue

BOX = (0.0, 50.0, 0.0, 40.0)
PERIOD = np.array([50.0, 40.0])
N = 36


def known_rings(shift=0.0):
    """Three CCW rings: one in the middle, one across the x and y boundaries
    (centre on the box corner), one ellipse; ``shift`` moves them all in x."""
    return [cells.ring(N, 4.0, (12.0 + shift, 10.0), phase=0.3),
            cells.ring(N, 4.0, (49.5 + shift, 39.0), phase=0.1),
            synthetic.ellipse(N + 4, 6.0, 3.0, 0.5, (30.0 + shift, 22.0))]


def frames(shuffle_seed=None):
    """Three frames of the known rings, drifting in x across the boundary,
    with a per-cell value column c_cell[8] = 10 * mol. LAMMPS prints atoms
    in no particular order unless asked, so rows are shuffled on request."""
    rng = np.random.default_rng(shuffle_seed)
    out = []
    for k, step in enumerate((0, 500, 1000)):
        columns = synthetic.bead_columns(known_rings(3.0 * k), [1, 2, 2], BOX, extra={"c_cell[8]": [10, 20, 30]})
        if shuffle_seed is not None:
            order = rng.permutation(len(columns["id"]))
            columns = {name: values[order] for name, values in columns.items()}
        out.append((step, {"bounds": BOX}, columns))
    return out


@pytest.fixture(params=["dump.txt", "dump.txt.gz"])
def dump_path(request, tmp_path):
    path = tmp_path / request.param
    synthetic.write_dump(path, frames(shuffle_seed=7))
    return path


def test_frames_round_trip(dump_path):
    written = frames(shuffle_seed=7)
    read = list(dumps.read_dump(dump_path))
    assert [f.timestep for f in read] == [0, 500, 1000]
    assert [f.index for f in read] == [0, 1, 2]
    for frame, (step, box, columns) in zip(read, written):
        assert frame.kind == "atoms"
        assert list(frame.columns) == list(columns)
        np.testing.assert_allclose(frame.box.lo[:2], BOX[0::2])
        np.testing.assert_allclose(frame.box.hi[:2], BOX[1::2])
        assert frame.box.periodic.tolist() == [True, True, True]
        for name, values in columns.items():
            np.testing.assert_array_equal(frame.columns[name], values)
        assert frame.columns["id"].dtype.kind == "i" and frame.columns["c_cell[8]"].dtype.kind == "f"


@pytest.mark.parametrize("drop", [(), ("xu", "yu"), ("xu", "yu", "ix", "iy")],
                         ids=["xu-yu", "x-y-images", "x-y-closest-image"])
def test_rings_unwrapped_restore_the_cells(dump_path, drop):
    """Every way of unwrapping gives back each ring whole: its area, its
    polygon (up to whole periods) and its bead order, counter-clockwise."""
    for k, frame in enumerate(dumps.read_dump(dump_path)):
        frame = frame._replace(columns={n: v for n, v in frame.columns.items() if n not in drop})
        built = tissue.build_cells(frame, average=["c_cell[8]"])
        originals = known_rings(3.0 * k)
        np.testing.assert_array_equal(built.mol, [1, 2, 3])
        np.testing.assert_array_equal(built.type, [1, 2, 2])
        np.testing.assert_array_equal(built.nbeads, [N, N, N + 4])
        np.testing.assert_allclose(built.values["c_cell[8]"], [10, 20, 30])
        np.testing.assert_allclose(built.area, [cells.signed_area(r) for r in originals], rtol=1e-12)
        assert np.all(built.area > 0)
        for polygon, original, centroid in zip(built.polygons, originals, built.centroid):
            offset = polygon - original
            np.testing.assert_allclose(offset, offset[:1].repeat(len(offset), 0), atol=1e-9)
            periods = offset[0] / PERIOD
            np.testing.assert_allclose(periods, np.round(periods), atol=1e-9)
            # folded: every centroid inside the box
            assert np.all(centroid >= np.array(BOX[0::2])) and np.all(centroid < np.array(BOX[1::2]))
            np.testing.assert_allclose(centroid, polygon.mean(axis=0), atol=1e-9)


def test_ring_order_follows_tags_not_file_order(tmp_path):
    """Sorting by id restores the CCW ring even when the first tag of a cell is
    not bead 0 of the geometry (tags wrap around once)."""
    ring = cells.ring(N, 4.0, (25.0, 20.0))
    tags = (np.arange(N) + 11) % N + 100  # ring position p has tag 100 + (p + 11) % N
    order = np.random.default_rng(3).permutation(N)
    columns = {"id": tags[order], "mol": np.ones(N, int), "type": np.full(N, 2),
               "x": ring[order, 0], "y": ring[order, 1]}
    synthetic.write_dump(tmp_path / "d", [(0, {"bounds": BOX}, columns)])
    built = tissue.build_cells(next(dumps.read_dump(tmp_path / "d")))
    assert built.area[0] == pytest.approx(cells.signed_area(ring), rel=1e-12)
    # sorted by tag, the ring starts at the position holding tag 100, N - 11
    np.testing.assert_allclose(built.xy, np.roll(ring, 11, axis=0), atol=1e-12)


def test_gzip_is_recognised_by_content(tmp_path):
    plain = tmp_path / "a.dump"
    synthetic.write_dump(plain, frames())
    hidden = tmp_path / "b.dump"  # gzip without a .gz name
    hidden.write_bytes(gzip.compress(plain.read_bytes()))
    assert [f.timestep for f in dumps.read_dump(hidden)] == [0, 500, 1000]


@pytest.mark.parametrize("text, steps", [("all", [0, 500, 1000]), ("last", [1000]), ("0", [0]), ("-2", [500]),
                                         ("1:", [500, 1000]), ("-2:", [500, 1000]), (":-1", [0, 500]),
                                         ("::2", [0, 1000]), ("-3:-1", [0, 500]), ("5", [])])
def test_frame_selection(dump_path, text, steps):
    selected = dumps.read_dump(dump_path, dumps.parse_selection(text))
    assert [f.timestep for f in selected] == steps


def test_bad_selection_is_refused():
    with pytest.raises(ValueError, match="frame selection"):
        dumps.parse_selection("first")


@pytest.mark.parametrize("cut", ["rows", "header", "gzip"])
def test_truncated_last_frame_is_dropped(tmp_path, capsys, cut):
    """A simulation still writing its last frame: cut among its rows, or
    right after its TIMESTEP line."""
    if cut == "gzip":  # a run stopped by an error: the gzip stream has no end
        path = tmp_path / "stopped.dump.gz"
        synthetic.write_dump(path, frames())
        whole = gzip.decompress(path.read_bytes())
        last = whole.rindex(b"ITEM: TIMESTEP")
        packed = gzip.compress(whole, mtime=0)
        # the shortest prefix of the stream that unpacks into the last frame's rows
        cut = next(k for k in range(len(packed))
                   if len(zlib.decompressobj(31).decompress(packed[:k])) > last + 200)
        assert last + 200 < len(whole)
        path.write_bytes(packed[:cut])
        assert [f.timestep for f in dumps.read_dump(path)] == [0, 500]
        assert "incomplete; dropped" in capsys.readouterr().err
        return
    path = tmp_path / "running.dump"
    synthetic.write_dump(path, frames())
    text = path.read_text()
    last = text.rindex("ITEM: TIMESTEP")
    path.write_text(text[:len(text) - 200] if cut == "rows" else text[:last + len("ITEM: TIMESTEP\n")])
    assert [f.timestep for f in dumps.read_dump(path)] == [0, 500]
    assert "incomplete; dropped" in capsys.readouterr().err


def test_progress_bar_goes_to_stderr(dump_path, capsys):
    assert len(list(dumps.read_dump(dump_path, progress=True))) == 3
    captured = capsys.readouterr()
    assert captured.out == ""
    assert "100.0%" in captured.err and "3 frames" in captured.err


def test_local_dump_and_contact_columns(tmp_path):
    rows = {"c_contact[1]": np.array([1, 2, 1]), "c_contact[2]": np.array([2, 3, 3]),
            "c_contact[3]": np.zeros(3), "c_contact[4]": np.zeros(3), "c_contact[5]": np.array([5.0, 6.0, 7.0])}
    path = tmp_path / "contacts.dump.gz"
    synthetic.write_local(path, [(10, {"bounds": BOX, "flags": "ff ff pp"}, rows)])
    frame = next(dumps.read_local(path))
    assert frame.kind == "entries" and frame.timestep == 10
    assert frame.box.periodic.tolist() == [False, False, True]
    found = contacts.contact_rows(frame)
    assert found["columns"] == ("c_contact[1]", "c_contact[2]", "c_contact[5]")
    np.testing.assert_array_equal(found["force"], [5.0, 6.0, 7.0])
    named = {"c_c[1]": rows["c_contact[1]"], "c_c[2]": rows["c_contact[2]"], "c_fmag": rows["c_contact[5]"]}
    assert contacts.contact_columns(named) == ("c_c[1]", "c_c[2]", "c_fmag")
    with pytest.raises(ValueError, match="per-atom dump"):
        next(dumps.read_dump(path))


def test_neighbour_counts_and_classes():
    i, j = np.array([1, 2, 2, 3, 4]), np.array([2, 1, 3, 3, 1])  # 1-2 twice, a self-contact 3-3
    mols, n = contacts.neighbour_counts(i, j)
    assert mols.tolist() == [1, 2, 3, 4] and n.tolist() == [2, 2, 1, 1]
    mols, n = contacts.neighbour_counts(i, j, mols=[1, 2, 3, 4, 5])
    assert n.tolist() == [2, 2, 1, 1, 0]
    labels = contacts.contact_classes(np.array([1, 2, 1, 9]), np.array([3, 1, 2, 1]), {1: 1, 2: 2, 3: 1})
    assert labels.tolist() == ["stiff-stiff", "stiff-soft", "stiff-soft", "unknown"]


LOG = """LAMMPS (29 Sep 2021 - Update 2)
units micro
Per MPI rank memory allocation (min/avg/max) = 7.265 | 7.265 | 7.265 Mbytes
Step Atoms v_n1 v_n2 PotEng
       0       40           10  12   1189499.7
     100       40           11  13   1.5e+05
WARNING: something happened (src/fix.cpp:1)
     200       40           12  15   1.2e+05
Loop time of 4.4e-06 on 1 procs for 200 steps with 40 atoms

Per MPI rank memory allocation (min/avg/max) = 7.265 | 7.265 | 7.265 Mbytes
Step v_n1 v_n2
     200  12  15
     300  14  18
Loop time of 4.4e-06 on 1 procs for 100 steps with 40 atoms
Per MPI rank memory allocation (min/avg/max) = 7.265 | 7.265 | 7.265 Mbytes
Step v_n1 v_n2
     300  14  18
     400  15  21
"""


def test_log_thermo_tables(tmp_path):
    path = tmp_path / "log.lammps"
    path.write_text(LOG)
    tables = dumps.read_log(path)
    assert len(tables) == 3  # the last run, still going, has no "Loop time" line
    assert list(tables[0]) == ["Step", "Atoms", "v_n1", "v_n2", "PotEng"]
    np.testing.assert_array_equal(tables[0]["Step"], [0, 100, 200])
    np.testing.assert_allclose(tables[0]["PotEng"], [1189499.7, 1.5e5, 1.2e5])
    joined = dumps.join_runs(tables, ["Step", "v_n1", "v_n2"])
    np.testing.assert_array_equal(joined["Step"], [0, 100, 200, 300, 400])
    np.testing.assert_array_equal(joined["v_n2"], [12, 13, 15, 18, 21])
    with pytest.raises(ValueError, match="no thermo table"):
        dumps.join_runs(tables, ["v_missing"])


def test_roles_can_be_named(dump_path):
    frame = next(dumps.read_dump(dump_path))
    roles = tissue.resolve_roles(list(frame.columns))
    assert (roles["x"], roles["y"]) == ("xu", "yu")
    roles = tissue.resolve_roles(list(frame.columns), {"x": "x", "y": "y", "type": "c_cell[8]"})
    assert (roles["x"], roles["type"]) == ("x", "c_cell[8]")
    with pytest.raises(ValueError, match="not in the dump"):
        tissue.resolve_roles(list(frame.columns), {"mol": "c_cluster"})
    with pytest.raises(ValueError, match="lacks a column for mol"):
        tissue.resolve_roles(["id", "type", "x", "y"])


def hexagonal_patch(rows=7, cols=7, spacing=10.0):
    """Centroids of a triangular lattice (each site six nearest neighbours) and
    its nearest-neighbour pairs, as the contacts of a confluent hexagonal tissue."""
    xy = np.array([[spacing * (c + 0.5 * (r % 2)), spacing * np.sqrt(3) / 2 * r]
                   for r in range(rows) for c in range(cols)])
    d = np.linalg.norm(xy[:, None] - xy[None], axis=2)
    i, j = np.nonzero(np.triu((d > 0) & (d < 1.1 * spacing)))
    return xy, i + 1, j + 1


def test_interior_cells_are_those_surrounded_by_their_neighbours():
    xy, i, j = hexagonal_patch()
    mols = np.arange(1, len(xy) + 1)
    interior = contacts.interior_cells(mols, xy, i, j)
    _, n = contacts.neighbour_counts(i, j, mols)
    # the sites off the patch's rim are interior, each a hexagon; rim sites are not, even
    # those of the zigzag edges that miss one neighbour only (odd rows shift right: column 0
    # of an odd row and column 6 of an even row have five neighbours and a 120 deg gap)
    on_rim = np.array([r in (0, 6) or c in (0, 6) for r in range(7) for c in range(7)])
    np.testing.assert_array_equal(interior, ~on_rim)
    assert set(n[interior].tolist()) == {6}
    # one interior cell's neighbour taken away: a 120 deg gap, an edge at the default
    # 115 deg; kept at a laxer 130 deg
    centre = 3 * 7 + 3
    keep = ~((i == centre + 1) & (j == centre + 2)) & ~((j == centre + 1) & (i == centre + 2))
    assert not contacts.interior_cells(mols, xy, i[keep], j[keep])[centre]
    assert contacts.interior_cells(mols, xy, i[keep], j[keep], max_gap_deg=130.0)[centre]
    # a pore of two missing neighbours side by side opens a 180 deg gap: an edge cell
    gone = {centre + 2, centre + 8}
    pore = ~(((i == centre + 1) & np.isin(j, list(gone))) | ((j == centre + 1) & np.isin(i, list(gone))))
    assert not contacts.interior_cells(mols, xy, i[pore], j[pore])[centre]
    # periodic: a strip wrapped in x has no rim in x
    box = (70.0, None)
    xy_wrapped = xy.copy()
    d = np.abs(xy_wrapped[:, None, 0] - xy_wrapped[None, :, 0])
    d = np.minimum(d, 70.0 - d)
    dist = np.hypot(d, xy_wrapped[:, None, 1] - xy_wrapped[None, :, 1])
    wi, wj = np.nonzero(np.triu((dist > 0) & (dist < 11.0)))
    wrapped = contacts.interior_cells(mols, xy_wrapped, wi + 1, wj + 1, box=box)
    rows = np.repeat(np.arange(7), 7)
    np.testing.assert_array_equal(wrapped, (rows > 0) & (rows < 6))
