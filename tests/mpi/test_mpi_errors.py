# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Input errors on several ranks: the message reaches the log (with the output redirected,
as long runs have it) and names the cell and the remedy, the same on 1 and 4 ranks."""
import subprocess

import pytest

from conftest import POTENTIALS, _need, grid_tissue, mpirun_words, tissue_preamble


# An error on a few small cells takes seconds even on 4 ranks oversubscribed on 2 cores;
# a run still going after this long is hung (a collective that some ranks skip), and the
# test says so well before CTest's own timeout of the file would.
HANG_SECONDS = 60


def failing_run(tmp_path, script, nprocs, name):
    """Runs a script that must stop with an error; returns its log text."""
    lmp = _need("EPICELL_LMP")
    plugin = _need("EPICELL_PLUGIN")
    folder = tmp_path / name
    folder.mkdir()
    (folder / "in.test").write_text(f"plugin load {plugin}\n" + script)
    cmd = [*mpirun_words(str(nprocs)), lmp, "-in",
           "in.test", "-log", "log.lammps", "-screen", "none", "-nocite"]
    try:
        res = subprocess.run(cmd, cwd=folder, capture_output=True, text=True,
                             timeout=HANG_SECONDS)
    except subprocess.TimeoutExpired:
        pytest.fail(f"{name}: hung on {nprocs} ranks (no exit after {HANG_SECONDS} s)")
    assert res.returncode != 0, f"no error on {nprocs} ranks"
    return (folder / "log.lammps").read_text()


def broken_cell(data, how, cell=9, n=76):
    """The grid tissue's data file with one cell's convention broken in its Bonds section:
    'order' swaps two beads along the ring (tags no longer increase along it), 'bond_type'
    gives one of its bonds the other cell type. The cell lies on one rank of 3 or 4."""
    lines = data.read_text().splitlines()
    start = lines.index("Bonds") + 2
    first = (cell - 1) * n + 1
    a, b = first + 1, first + 2
    for k in range(start, len(lines)):
        words = lines[k].split()
        if len(words) != 4:
            break
        bid, btype, i, j = (int(w) for w in words)
        if how == "order":
            swap = {a: b, b: a}
            i, j = swap.get(i, i), swap.get(j, j)
        elif how == "bond_type" and i == first:
            btype = 3 - btype
        lines[k] = f"{bid} {btype} {i} {j}"
    out = data.with_name(f"tissue-{how}.data")
    out.write_text("\n".join(lines) + "\n")
    return out


@pytest.mark.parametrize("nprocs", [1, 3, 4])
@pytest.mark.parametrize("how, says", [
    ("order", "is not numbered along its ring"),
    ("bond_type", "the membrane bonds of a cell have the bond type equal to its cell"),
])
def test_convention_error_of_one_cell_stops_every_rank_without_hanging(tmp_path, nprocs, how,
                                                                       says):
    """A violation that only the ranks holding the cell see: they must still reach every
    collective the others wait in (3 and 4 ranks hung here before)."""
    data = broken_cell(grid_tissue(tmp_path), how)
    log = failing_run(tmp_path, tissue_preamble(data) + "run 0\n", nprocs, f"{how}{nprocs}")
    assert "cell 9" in log and says in log, log[-2000:]


@pytest.mark.parametrize("nprocs", [1, 3, 4])
def test_renumbered_tissue_stops_naming_the_cell(tmp_path, nprocs):
    data = grid_tissue(tmp_path)
    script = tissue_preamble(data) + "reset_atom_ids sort yes\nrun 0\n"
    log = failing_run(tmp_path, script, nprocs, f"renumbered{nprocs}")
    assert "fix epicell/pressure: cell" in log
    assert "is not numbered along its ring" in log and "reset_atom_ids" in log


@pytest.mark.parametrize("nprocs", [1, 4])
def test_missing_parameter_file_is_reported_by_every_rank(tmp_path, nprocs):
    data = grid_tissue(tmp_path)
    script = tissue_preamble(data).replace(
        f"bond_coeff * file {POTENTIALS / 'epicell2d.params'}", "bond_coeff * file nosuch.params")
    log = failing_run(tmp_path, script, nprocs, f"missing{nprocs}")
    assert "bond_coeff for bond style epicell/membrane: cannot open parameter file " \
           "nosuch.params" in log


@pytest.mark.parametrize("nprocs", [1, 4])
def test_part_of_a_cell_deleted_stops_every_rank_naming_the_cell(tmp_path, nprocs):
    """With or without 'bond yes', the survivors still name the deleted beads: found at
    init on every rank, before LAMMPS's 'Bond atoms missing'."""
    data = grid_tissue(tmp_path)
    for bond in ("", " bond yes"):
        script = tissue_preamble(data) + f"group cut id 1:30\ndelete_atoms group cut{bond}\nrun 0\n"
        log = failing_run(tmp_path, script, nprocs, f"cut{nprocs}{bond.strip().replace(' ', '')}")
        assert "cell 1 has ring neighbours that no longer exist" in log, log[-2000:]
        assert "delete_atoms ... mol yes" in log


@pytest.mark.parametrize("nprocs", [1, 4])
def test_error_of_one_rank_reaches_stderr_and_names_the_remedy(tmp_path, nprocs):
    """A rank-local error (a third bond on one bead) with the output redirected: LAMMPS
    prints error->one to the screen only; the plugin also writes it to standard error."""
    data = grid_tissue(tmp_path)
    script = tissue_preamble(data).replace(
        f"read_data {data}", f"read_data {data} extra/bond/per/atom 2 extra/special/per/atom 6")
    # bead 1 to bead 4 of its cell, 1 um apart: within the ghost cutoff on any rank count
    script += "create_bonds single/bond 1 1 4 special yes\nrun 0\n"
    lmp = _need("EPICELL_LMP")
    plugin = _need("EPICELL_PLUGIN")
    folder = tmp_path / f"bond{nprocs}"
    folder.mkdir()
    (folder / "in.test").write_text(f"plugin load {plugin}\n" + script)
    res = subprocess.run([*mpirun_words(str(nprocs)),
                          lmp, "-in", "in.test", "-log", "log.lammps", "-screen", "none",
                          "-nocite"], cwd=folder, capture_output=True, text=True,
                         timeout=HANG_SECONDS)
    assert res.returncode != 0
    assert "has 3 bond partners" in res.stderr and "delete_bonds" in res.stderr, res.stderr[-2000:]
