# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The dump reader on files LAMMPS writes itself: a data file of two ring
cells from epicell2d.lammpsio, one across the periodic boundary, is read by
LAMMPS and dumped (plain and gzip) at run 0; the rings and areas read back
must be those of the data file. Needs EPICELL_LMP (an lmp binary); skipped
without it. No plugin is needed."""

import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

from epicell2d import cells, dumps, lammpsio, tissue

N, R0 = 40, 4.0
BOX = (0.0, 50.0, 0.0, 40.0)
SCRIPT = """units micro
dimension 2
atom_style bond
boundary p p p
read_data cells.data
bond_style harmonic
bond_coeff * 500 0.33
mass * 13.16
dump plain all custom 1 cells.dump id mol type x y xu yu ix iy
dump packed all custom 1 cells.dump.gz id mol type x y xu yu ix iy
dump_modify packed format float %.12g
run 0
"""


def lammps_env(lmp):
    """LD_LIBRARY_PATH gets the lib/ beside the binary's bin/, where a
    LAMMPS install keeps liblammps."""
    env = dict(os.environ)
    lib = Path(lmp).resolve().parent.parent / "lib"
    env["LD_LIBRARY_PATH"] = os.pathsep.join(p for p in (str(lib), env.get("LD_LIBRARY_PATH")) if p)
    return env


@pytest.fixture(scope="module")
def lammps_dumps(tmp_path_factory):
    lmp = os.environ.get("EPICELL_LMP")
    if not lmp or not Path(lmp).exists():
        pytest.skip("EPICELL_LMP does not name an lmp binary")
    where = tmp_path_factory.mktemp("lammps")
    centres = np.array([[15.0, 20.0], [48.5, 38.0]])  # the second crosses both periodic boundaries
    lammpsio.write_data(where / "cells.data", centres, [1, 2], n=N, radius=R0, box=BOX, wrap=True,
                        phases=[0.0, 0.1])
    (where / "in.dump").write_text(SCRIPT)
    result = subprocess.run([lmp, "-in", "in.dump", "-log", "log.lammps", "-screen", "none"], cwd=where,
                            env=lammps_env(lmp), capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stdout + result.stderr + (where / "log.lammps").read_text()
    return where, lammpsio.read_data(where / "cells.data")


@pytest.mark.parametrize("name, rtol", [("cells.dump", 1e-4), ("cells.dump.gz", 1e-9)])
@pytest.mark.parametrize("drop", [(), ("xu", "yu"), ("xu", "yu", "ix", "iy")])
def test_lammps_dump_gives_the_data_file_rings(lammps_dumps, name, rtol, drop):
    """LAMMPS prints 6 significant digits by default, hence the looser
    tolerance for the plain dump; the gzip one asks for 12."""
    where, data = lammps_dumps
    frames = list(dumps.read_dump(where / name))
    assert len(frames) == 1 and frames[0].timestep == 0
    frame = frames[0]
    np.testing.assert_allclose(frame.box.lo[:2], BOX[0::2])
    np.testing.assert_allclose(frame.box.hi[:2], BOX[1::2])
    # the test means something only if LAMMPS really wrapped the second cell
    assert np.any(frame.columns["ix"][frame.columns["mol"] == 2] != 0)
    assert np.any(frame.columns["iy"][frame.columns["mol"] == 2] != 0)
    frame = frame._replace(columns={k: v for k, v in frame.columns.items() if k not in drop})
    built = tissue.build_cells(frame)

    unwrapped = data["x"][:, :2] + data["image"][:, :2] * (np.array(BOX[1::2]) - np.array(BOX[0::2]))
    rings = [unwrapped[data["molecule"] == m] for m in (1, 2)]
    np.testing.assert_array_equal(built.mol, [1, 2])
    np.testing.assert_array_equal(built.type, [1, 2])
    np.testing.assert_allclose(built.area, [cells.signed_area(r) for r in rings], rtol=rtol)
    np.testing.assert_allclose(built.area, 0.5 * N * R0 ** 2 * np.sin(2 * np.pi / N), rtol=max(rtol, 1e-7))
    period = np.array(BOX[1::2]) - np.array(BOX[0::2])
    for polygon, ring in zip(built.polygons, rings):
        # the same ring, bead for bead, moved by whole periods at most
        shift = polygon[0] - ring[0]
        np.testing.assert_allclose(shift / period, np.round(shift / period), atol=1e-6)
        np.testing.assert_allclose(polygon - shift, ring, atol=1e-3 if rtol > 1e-6 else 1e-8)
