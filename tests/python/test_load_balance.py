# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""tools/report/load_balance.py: a cell's load per length from its own balance,
q = P - 2 pi K l0 eps / L, on a synthetic cells dump whose numbers are known, with the rest
length from the parameter file's radius and beads (or its l0)."""
import math

import numpy as np
import pytest

import synthetic
from epicell2d import columns

import reporttools

load_balance = reporttools.load("load_balance")


def test_balance_of_known_cells(tmp_path):
    (tmp_path / "epicell2d.params").write_text(
        "cell stiff beads 76\ncell stiff radius 4.0\ncell stiff K 4000.0\n"
        "cell soft beads 76\ncell soft l0 0.5\ncell soft K 1000.0\n")
    run = tmp_path / "seed-1"
    run.mkdir()
    cols = {"id": np.array([1, 2, 3]), "type": np.array([1, 2, 2]), "alive": np.array([1, 1, 0]),
            "area": np.array([50.0, 80.0, 20.0]), "perimeter": np.array([26.0, 33.0, 20.0]),
            "pressure": np.array([100.0, 100.0, 0.0]), "strain": np.array([0.05, 0.2, 0.0]),
            "contacts": np.array([5, 6, 2]), "ftotal": np.array([2000.0, 2700.0, 10.0])}
    synthetic.write_local(run / "cells.dump.gz",
                          [(0, {"bounds": (0, 10, 0, 10)}, {columns.cell(k): v for k, v in cols.items()})])
    rows = {r["type"]: r for r in load_balance.balance(run)}
    l0 = 2 * 4.0 * math.sin(math.pi / 76)
    assert rows["stiff"]["q"] == pytest.approx(2000.0 / 26.0)
    assert rows["stiff"]["q_balance"] == pytest.approx(100.0 - 2 * math.pi * 4000.0 * l0 * 0.05 / 26.0)
    assert rows["soft"]["cells"] == 1, "the dead cell is left out"
    assert rows["soft"]["T"] == pytest.approx(1000.0 * 0.5 * 0.2)
