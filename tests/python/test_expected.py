# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""tools/report/expected.py on a made-up examples tree: a scene's finished runs are copied
into expected/ (quick) or expected/paper/ with their logs named per run, a picture another
expected/ folder holds byte for byte is not copied twice, and a missing or unfinished run is
refused with the command that makes it, copying nothing."""

import pytest

import reporttools

expected = reporttools.load("expected")

DONE = "Loop time of 1 on 1 procs\nTotal wall time: 0:00:01\n"


def run(folder, log=DONE, pictures=()):
    folder.mkdir(parents=True)
    (folder / "log.lammps").write_text(log)
    for name, data in pictures:
        (folder / name).write_bytes(data)


def test_runs_are_copied_per_name_and_size(tmp_path):
    ex = tmp_path / "examples"
    run(ex / "mixture" / "out" / "quick", pictures=[("mixture-types.png", b"mixture")])
    run(ex / "friction" / "out" / "quick" / "mu0", pictures=[("mu0-types.png", b"mixture"),
                                                          ("mu0-areas.png", b"areas0")])
    run(ex / "friction" / "out" / "quick" / "mu200", pictures=[("mu200-types.png", b"t200")])
    run(ex / "friction" / "out" / "paper" / "mu0", pictures=[("mu0-types.png", b"paper0")])
    assert {p.name for p in expected.keep("mixture", "quick", ex)} == {"log.lammps", "mixture-types.png"}
    got = expected.keep("friction", "quick", ex)
    names = {p.relative_to(ex).as_posix() for p in got}
    # mu0-types.png is the mixture's picture byte for byte: kept once, in mixture/expected
    assert names == {"friction/expected/mu0.log", "friction/expected/mu0-areas.png",
                     "friction/expected/mu200.log", "friction/expected/mu200-types.png"}
    assert (ex / "friction" / "expected" / "mu0.log").read_text() == DONE
    assert {p.relative_to(ex).as_posix() for p in expected.keep("friction", "paper", ex)} == {
        "friction/expected/paper/mu0.log", "friction/expected/paper/mu0-types.png"}


def test_a_missing_or_unfinished_run_is_refused(tmp_path):
    ex = tmp_path / "examples"
    with pytest.raises(SystemExit, match=r"bash examples/run.sh tumour paper"):
        expected.keep("tumour", "paper", ex)
    run(ex / "tumour" / "out" / "quick" / "mu0", log="step 1000\nERROR: a bond ...\n",
        pictures=[("mu0-types.png", b"x")])
    with pytest.raises(SystemExit, match="no 'Total wall time'"):
        expected.keep("tumour", "quick", ex)
    assert not list((ex / "tumour" / "expected").glob("*"))
