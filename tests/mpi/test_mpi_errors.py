"""Input errors on several ranks: the message reaches the log (with the output redirected,
as long runs have it) and names the cell and the remedy, the same on 1 and 4 ranks."""
import os
import subprocess

import pytest

from conftest import POTENTIALS, _need, grid_tissue, tissue_preamble


def failing_run(tmp_path, script, nprocs, name):
    """Runs a script that must stop with an error; returns its log text."""
    lmp = _need("EPICELL_LMP")
    plugin = _need("EPICELL_PLUGIN")
    mpirun = os.environ.get("EPICELL_MPIRUN", "mpirun")
    folder = tmp_path / name
    folder.mkdir()
    (folder / "in.test").write_text(f"plugin load {plugin}\n" + script)
    cmd = [mpirun, "--allow-run-as-root", "--oversubscribe", "-np", str(nprocs), lmp, "-in",
           "in.test", "-log", "log.lammps", "-screen", "none", "-nocite"]
    res = subprocess.run(cmd, cwd=folder, capture_output=True, text=True, timeout=300)
    assert res.returncode != 0, f"no error on {nprocs} ranks"
    return (folder / "log.lammps").read_text()


@pytest.mark.parametrize("nprocs", [1, 4])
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
def test_error_of_one_rank_reaches_stderr_and_names_the_remedy(tmp_path, nprocs):
    """A rank-local error (a cell cut by delete_atoms) with the output redirected: LAMMPS
    prints error->one to the screen only; the plugin also writes it to standard error."""
    data = grid_tissue(tmp_path)
    script = tissue_preamble(data) + "group cut id 1:30\ndelete_atoms group cut bond yes\nrun 0\n"
    lmp = _need("EPICELL_LMP")
    plugin = _need("EPICELL_PLUGIN")
    mpirun = os.environ.get("EPICELL_MPIRUN", "mpirun")
    folder = tmp_path / f"cut{nprocs}"
    folder.mkdir()
    (folder / "in.test").write_text(f"plugin load {plugin}\n" + script)
    res = subprocess.run([mpirun, "--allow-run-as-root", "--oversubscribe", "-np", str(nprocs),
                          lmp, "-in", "in.test", "-log", "log.lammps", "-screen", "none",
                          "-nocite"], cwd=folder, capture_output=True, text=True, timeout=300)
    assert res.returncode != 0
    assert "delete whole cells" in res.stderr and "mol yes" in res.stderr, res.stderr[-2000:]
