# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""rerun of a tissue's own dump: LAMMPS's rerun moves the atoms the system has and drops the
frame's others without a word, so after a division the cells it gives are wrong (78 cells
and 120 contacts became 24 and 2). The styles compare each frame's atoms with the system's:
frames with the system's atoms rerun to the run's own numbers, a frame after a division
stops with an error that says what works instead, on 1 and 3 ranks."""
import numpy as np
import pytest

from epicell2d import cells, lammpsio

from test_mpi_division import growth_script
from test_mpi_errors import failing_run


def thermo_rows(log_text):
    """The thermo rows of every table in a log: step -> values (a later row of a step
    replaces an earlier one)."""
    rows, header = {}, None
    for line in log_text.splitlines():
        words = line.split()
        if words[:1] == ["Step"]:
            header = words
        elif header and len(words) == len(header):
            try:
                values = [float(w) for w in words]
            except ValueError:
                header = None
                continue
            rows[int(values[0])] = values
        else:
            header = None if header and words[:1] == ["Loop"] else header
    return rows


@pytest.fixture(scope="module")
def grown(tmp_path_factory):
    """One soft cell that divides a few times, its frames dumped every 1000 steps."""
    import os
    import subprocess
    folder = tmp_path_factory.mktemp("grown")
    data = folder / "cell.data"
    lammpsio.write_data(data, np.array([[7.0, 4.0]]), np.array([cells.SOFT]),
                        box=(-20.0, 20.0, -20.0, 20.0))
    extra = ("dump g all custom 1000 grown.dump id type x y\n"
             "dump_modify g format float %.17g sort id\n")
    script = growth_script(data, 30000, 0.5, 100, extra).replace(
        "thermo_style custom step atoms bonds f_div[1] f_div[3] f_p[4]",
        "thermo_style custom step atoms f_p[1] f_p[4] f_div[3]").replace("thermo 5000", "thermo 1000")
    lmp, plugin = os.environ.get("EPICELL_LMP"), os.environ.get("EPICELL_PLUGIN")
    if not lmp or not plugin:
        pytest.skip("EPICELL_LMP / EPICELL_PLUGIN not set (run through ctest)")
    (folder / "in.grow").write_text(f"plugin load {plugin}\n" + script)
    subprocess.run([lmp, "-in", "in.grow", "-log", "log.lammps", "-screen", "none", "-nocite"],
                   cwd=folder, check=True, timeout=300)
    rows = thermo_rows((folder / "log.lammps").read_text())
    first_division = min(step for step, v in rows.items() if v[4] > 0)
    assert first_division >= 3000, "frames before the first division are needed"
    assert rows[max(rows)][1] > 76, "the cell divided"
    return folder, data, rows, first_division


def rerun_script(data, dump, options=""):
    """The run's own styles on its starting cell, then a rerun of its frames."""
    script = growth_script(data, 0, 0.5, 100)
    script = script[:script.index("thermo_style")]
    return script + ("thermo_style custom step atoms f_p[1] f_p[4]\nthermo 1000\n"
                     f"rerun {dump} {options} dump x y\n")


@pytest.mark.parametrize("nprocs", [1, 3])
def test_frames_with_the_systems_atoms_rerun_to_the_runs_numbers(run_lammps, grown, nprocs):
    folder, data, rows, first_division = grown
    last = first_division - 1000
    out = run_lammps(rerun_script(data, folder / "grown.dump", f"last {last}"), nprocs,
                     f"rerun{nprocs}")
    again = thermo_rows((out / "log.lammps").read_text())
    steps = [s for s in again if s <= last]
    assert len(steps) >= 3, again
    for step in steps:
        assert again[step][1:4] == pytest.approx(rows[step][1:4], rel=1e-9), step


@pytest.mark.parametrize("nprocs", [1, 3])
def test_a_frame_after_a_division_stops_the_rerun_saying_what_works(tmp_path, grown, nprocs):
    folder, data, rows, first_division = grown
    log = failing_run(tmp_path, rerun_script(data, folder / "grown.dump"), nprocs,
                      f"after{nprocs}")
    # the first frame after the division: thermo and dumps share their steps
    assert f"rerun: the dump frame at step {first_division} holds" in log, log[-3000:]
    assert "epicell-analyse" in log and "rerun works on frames with the system's atoms" in log


def test_atoms_that_rerun_adds_are_named_as_such(tmp_path, grown):
    """'add keep': the frame's atom IDs are then the system's, but the added atoms have no
    cell and no bonds; the error says where they came from, not 'was part of a cell
    deleted?'."""
    folder, data, rows, first_division = grown
    script = rerun_script(data, folder / "grown.dump", f"first {first_division}")
    log = failing_run(tmp_path, script.replace("dump x y", "dump x y add keep"), 1,
                      "addkeep")
    assert "has no bonds and no molecule ID" in log and "rerun add" in log, log[-3000:]
    assert "was part of a cell deleted" not in log
