# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Long runs that survive faults, on 4 ranks: a run killed with SIGKILL continues from
its last restart file exactly as an uninterrupted run that paused there, and a run split
on a reneighbouring step (a setup that re-sorts the atoms on the step of the last
neighbour build) equals the long run."""
import os
import signal
import subprocess
import time

import numpy as np

from conftest import _need, grid_tissue, mpirun_words, tissue_preamble
from test_mpi_consistency import read_sorted_dump

FINAL = """dump d all custom 1 final.dump id xu yu vx vy
dump_modify d format float %.17g sort id
run 0
"""


def positions(folder):
    d = read_sorted_dump(folder / "final.dump")
    return np.column_stack([d["id"], d["xu"], d["yu"], d["vx"], d["vy"]])


def test_killed_run_restarts_from_its_last_restart_file_exactly(run_lammps, tmp_path):
    data = grid_tissue(tmp_path)
    # the uninterrupted run has its second setup at the restart's step too: a setup
    # re-evaluates the velocity-dependent forces (medium, friction) from full-step
    # velocities, so a run split there differs from one long run by 3e-8 um after 1000 steps
    straight = run_lammps(tissue_preamble(data) + "run 2000\nrun 1000\n" + FINAL, 4, "straight")

    lmp, plugin = _need("EPICELL_LMP"), _need("EPICELL_PLUGIN")
    killed = tmp_path / "killed"
    killed.mkdir()
    (killed / "in.test").write_text(f"plugin load {plugin}\n" + tissue_preamble(data) +
                                    "restart 1000 r.*.bin\nrun 1000000\n")
    proc = subprocess.Popen([*mpirun_words("4"), lmp,
                             "-in", "in.test", "-log", "log.lammps", "-screen", "none",
                             "-nocite"], cwd=killed, start_new_session=True)
    deadline = time.time() + 300
    while not (killed / "r.2000.bin").exists() and time.time() < deadline:
        time.sleep(0.2)
    time.sleep(0.5)    # let rank 0 finish writing it
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    assert (killed / "r.2000.bin").exists(), "no restart file before the deadline"

    fixes = tissue_preamble(data).split("comm_modify vel yes cutoff 2.0", 1)[1]
    resumed = run_lammps(f"read_restart {killed}/r.2000.bin\n"
                         "pair_coeff 1 2 1.0e4 0.5 100.0 0.75 200.0\n"
                         "pair_coeff 2 2 1.0e4 0.5 100.0 0.75 200.0\n"
                         "comm_modify vel yes cutoff 2.0\n"
                         + fixes.replace("displace_atoms all random 0.06 0.06 0.0 8713 units box\n", "")
                                .replace("velocity all create 1.0e-3 4928 loop geom\n", "")
                         + "run 1000\n" + FINAL, 4, "resumed")
    a, b = positions(straight), positions(resumed)
    assert np.array_equal(a[:, 0], b[:, 0])
    assert np.abs(a[:, 1:] - b[:, 1:]).max() < 1e-10


def test_run_split_on_a_reneighbouring_step_equals_the_long_run_on_4_ranks(run_lammps, tmp_path):
    data = grid_tissue(tmp_path)
    every = "neigh_modify every 1 delay 0 check no\n"
    # no medium, no friction: the setup of the second run re-evaluates the same forces
    script = tissue_preamble(data).replace("fix medium all viscous 100.0\n", "").replace(
        "pair_coeff 1 2 1.0e4 0.5 100.0 0.75 200.0\npair_coeff 2 2 1.0e4 0.5 100.0 0.75 200.0\n",
        "pair_coeff * * 1.0e4 0.5 100.0 0.75 0.0\n") + every
    long = run_lammps(script + "run 1500\n" + FINAL, 4, "long")
    split = run_lammps(script + "run 700\nrun 1500 upto\n" + FINAL, 4, "split")
    a, b = positions(long), positions(split)
    assert np.abs(a[:, 1:3] - b[:, 1:3]).max() < 1e-9
