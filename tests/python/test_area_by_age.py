# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""tools/report/area_by_age.py on a dump whose cells' ages and areas are known."""

import numpy as np

from synthetic import write_dump

import reporttools

area_by_age = reporttools.load("area_by_age")


def test_cells_fall_into_their_age_classes_with_their_areas(tmp_path, capsys):
    # six cells of 3 beads at step 28000 (dt 0.005 us: 140 us = 2 cycles of 70 us): born at
    # 0.1, 0.3, 0.7, 0.7 and 1.5 cycles ago, and one dead cell that must not count
    step = 28000
    ages = np.array([0.1, 0.3, 0.7, 0.7, 1.5, 0.2])      # cycles
    birth = (step - ages * 70.0 / 0.005).round().astype(int)
    area = np.array([51.0, 63.0, 88.0, 92.0, 97.0, 5.0])
    alive = np.array([1, 1, 1, 1, 1, 0])
    mol = np.repeat(np.arange(1, 7), 3)
    cols = {"id": np.arange(1, 19), "mol": mol, "type": np.full(18, 2),
            "f_div[3]": np.repeat(birth, 3).astype(float), "f_div[5]": np.repeat(alive, 3).astype(float),
            "c_agecell[4]": np.repeat(area, 3)}
    path = tmp_path / "lineage.dump"
    write_dump(path, [(step, {"bounds": (0.0, 50.0, 0.0, 50.0)}, cols)])
    frame = list(area_by_age.dumps.read_dump(path))[-1]
    table = {r["class"]: r for r in area_by_age.rows(area_by_age.cells_of(frame), step, 0.005, 70.0, 100.0)}
    assert table["0-0.25 cycles"]["cells"] == 1 and table["0-0.25 cycles"]["median"] == 51.0
    assert table["0.25-0.5 cycles"]["cells"] == 1
    assert table["0.5-1 cycles"]["cells"] == 2 and table["0.5-1 cycles"]["median"] == 90.0
    assert table["0.5-1 cycles"]["above"] == 1.0        # both above 0.8 A_div
    assert table["1-2 cycles"]["mode"] == 95.0           # 97 falls in the 95-100 bin
    assert table["all living cells"]["cells"] == 5       # the dead cell left out
    assert abs(table["all living cells"]["above"] - 0.6) < 1e-12
    area_by_age.main([str(path)])
    assert "5 living cells (6 in all)" in capsys.readouterr().out
