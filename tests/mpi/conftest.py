"""Runs LAMMPS with the plugin under mpirun; paths come from CTest's environment."""
import os
import subprocess
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))


def _need(var):
    value = os.environ.get(var)
    if not value:
        pytest.skip(f"{var} not set (run through ctest)")
    return value


@pytest.fixture
def run_lammps(tmp_path):
    """run_lammps(script_text, nprocs, name) -> folder with the run's outputs."""
    lmp = _need("EPICELL_LMP")
    plugin = _need("EPICELL_PLUGIN")
    mpirun = os.environ.get("EPICELL_MPIRUN", "mpirun")

    def run(script, nprocs, name):
        folder = tmp_path / name
        folder.mkdir()
        (folder / "in.test").write_text(f"plugin load {plugin}\n" + script)
        cmd = [mpirun, "--allow-run-as-root", "--oversubscribe", "-np", str(nprocs),
               lmp, "-in", "in.test", "-log", "log.lammps", "-screen", "none", "-nocite"]
        res = subprocess.run(cmd, cwd=folder, capture_output=True, text=True, timeout=600)
        if res.returncode != 0:
            log = (folder / "log.lammps").read_text() if (folder / "log.lammps").exists() else ""
            raise AssertionError(f"LAMMPS failed on {nprocs} ranks:\n{res.stdout}\n{res.stderr}\n"
                                 f"{log[-3000:]}")
        return folder

    return run
