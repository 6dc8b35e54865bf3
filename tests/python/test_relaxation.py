# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The paper's S4 measured (tools/epicell2d/relaxation.py): the median contact force from the
stop of proliferation on, on a synthetic scene log with a growth run and a relaxation run and
a contact dump whose medians are known; and the refusal of a log with one run only."""
import numpy as np
import pytest

import synthetic
from epicell2d import columns, relaxation


def thermo(steps, dt):
    rows = "\n".join(f"{s} {s * dt:g} 10" for s in steps)
    return ("Per MPI rank memory allocation (min/avg/max) = 1 | 1 | 1 Mbytes\n"
            f"Step v_time f_div[1]\n{rows}\nLoop time of 1.0 on 1 procs for 1 steps\n")


def write_run(folder, runs):
    text = "division cycle: 70.0 us\n" + "".join(thermo(s, 0.005) for s in runs)
    (folder / "log.log").write_text(text)
    frames = []
    for step, median in ((0, 5.0), (100, 20.0), (200, 10.0), (300, 1.0)):
        force = median + np.array([-1.0, 0.0, 1.0])       # median = the middle value
        frames.append((step, {"bounds": (0, 10, 0, 10)},
                       {columns.contact("a"): np.array([1, 1, 2]), columns.contact("b"): np.array([2, 3, 3]),
                        columns.contact("fmag"): force}))
    synthetic.write_local(folder / "contacts.dump.gz", frames)


def test_medians_from_the_stop_on(tmp_path):
    write_run(tmp_path, [range(0, 101, 50), range(100, 301, 50)])
    rows = relaxation.series(tmp_path)
    assert [r[0] for r in rows] == [100, 200, 300]
    assert [r[3] for r in rows] == [20.0, 10.0, 1.0]
    assert [r[4] for r in rows] == pytest.approx([1.0, 0.5, 0.05])
    # 100 steps of 0.005 us = 0.5 us = 0.5/70 cycles
    assert rows[1][1] == pytest.approx(100 * 0.005 / 70.0)


def test_one_run_is_refused(tmp_path):
    write_run(tmp_path, [range(0, 301, 50)])
    with pytest.raises(SystemExit, match="relax C"):
        relaxation.series(tmp_path)


def test_the_ending_names_the_error_step(tmp_path):
    write_run(tmp_path, [range(0, 101, 50), range(100, 301, 50)])
    assert relaxation.ending(tmp_path) == "complete"
    log = tmp_path / "log.log"
    log.write_text(log.read_text() + "ERROR on proc 0: bond style epicell/membrane: the bond ... at step 250: near\n")
    assert relaxation.ending(tmp_path) == "error at step 250"
