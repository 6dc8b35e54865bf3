# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""tools/report/band_orientation.py on dumps whose cells' axes are known."""

import numpy as np
import pytest

from synthetic import bead_columns, ellipse, write_dump

import reporttools

band_orientation = reporttools.load("band_orientation")

BOX = (-50.0, 50.0, -60.0, 60.0)


def band_run(tmp_path, angles_deg, ys, types, alive=None, frames=2):
    """A run folder whose beads.dump.gz holds ellipses (semi-axes 6 and 3 um, aspect 2) with
    long axes at angles_deg from +x, centred at x = 10 i, y = ys[i]; the same cells in every
    frame."""
    rings = [ellipse(60, 6.0, 3.0, np.radians(a), (-40.0 + 10.0 * i, y))
             for i, (a, y) in enumerate(zip(angles_deg, ys))]
    alive = np.ones(len(rings)) if alive is None else np.asarray(alive, float)
    cols = bead_columns(rings, types, box=BOX, extra={"c_cell[3]": alive})
    del cols["x"], cols["y"], cols["ix"], cols["iy"]    # xu yu only, as tissue.lmp dumps them
    box = {"bounds": BOX, "flags": "pp ff pp"}
    folder = tmp_path / "run"
    folder.mkdir()
    write_dump(folder / "beads.dump.gz", [(1000 * k, box, cols) for k in range(frames)])
    return folder


def test_angles_to_the_y_axis_by_distance_from_the_mid_plane(tmp_path):
    # soft cells near the mid-plane along y (90 deg from +x), soft ones farther out at 60
    # deg from +x (30 from y), stiff ones along x; a dead soft cell along x that must not count
    angles = [90.0, -90.0, 60.0, -60.0, 0.0, 0.0, 0.0]
    ys = [2.0, -4.0, 15.0, -12.0, 30.0, -30.0, 5.0]
    types = [2, 2, 2, 2, 1, 1, 2]
    run = band_run(tmp_path, angles, ys, types, alive=[1, 1, 1, 1, 1, 1, 0])
    cells, nframes = band_orientation.pooled(run, "all")
    assert nframes == 2
    rows = {(r["type"], r["lo"]): r for r in band_orientation.table(cells, 10.0)}
    assert rows[(2, 0.0)]["n"] == 4 and rows[(2, 0.0)]["angle"] == pytest.approx(0.0, abs=1e-6)
    assert rows[(2, 0.0)]["order"] == pytest.approx(1.0)
    assert rows[(2, 10.0)]["angle"] == pytest.approx(30.0, abs=1e-6)
    assert rows[(2, 10.0)]["order"] == pytest.approx(0.5)
    assert rows[(1, 30.0)]["angle"] == pytest.approx(90.0, abs=1e-6)
    assert rows[(1, 30.0)]["order"] == pytest.approx(-1.0)
    # the ring polygon's moments: sqrt(l1 / l2) of an ellipse is its axis ratio, 2
    assert rows[(2, 0.0)]["aspect"] == pytest.approx(2.0, rel=1e-3)
    assert (2, 20.0) not in rows and (1, 0.0) not in rows


def test_isotropic_axes_average_to_45_degrees(tmp_path):
    angles = np.linspace(-90.0, 90.0, 9)[:-1] + 5.0    # evenly spread over the half turn
    run = band_run(tmp_path, angles, np.zeros(8), [2] * 8, frames=1)
    cells, _ = band_orientation.pooled(run, "last")
    (row,) = band_orientation.table(cells, 10.0)
    assert row["angle"] == pytest.approx(45.0, abs=1e-6)
    assert row["order"] == pytest.approx(0.0, abs=1e-9)


def test_the_command_line_prints_a_markdown_row_per_type_and_bin(tmp_path, capsys):
    run = band_run(tmp_path, [90.0, 0.0], [1.0, 25.0], [2, 1], frames=1)
    band_orientation.main([str(run), "--markdown"])
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith("| run | type |") and len(out) == 4
    assert f"| {run} | stiff | 20-30 | 1 | 90 +- nan | -1.00 | 2.00 |" in out
