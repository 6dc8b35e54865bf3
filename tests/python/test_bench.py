# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The benchmarks' runner (epicell2d.bench): a scene's input with absolute paths, one
LAMMPS run with its wall time and peak memory, and the runs of its log parsed."""
import os
import subprocess
from pathlib import Path

import pytest

from epicell2d import bench

ROOT = Path(__file__).resolve().parents[2]


def test_a_scene_input_names_its_files_by_absolute_paths():
    script, switches = bench.scene("mixture", "/p/plugin.so", size="paper", cycles=4.0, mu=200)
    assert script == f"include {ROOT / 'examples' / 'mixture' / 'in.mixture'}\n"
    values = dict(zip(switches[1::3], switches[2::3]))
    assert switches[0::3] == ("-var",) * len(values)
    assert values["plugin"] == "/p/plugin.so" and values["size"] == "paper"
    assert values["cycles"] == "4" and values["mu"] == "200"
    for key in ("params", "common", "data_dir"):
        assert Path(values[key]).is_absolute() and Path(values[key]).exists(), key


def test_a_run_is_timed_and_its_log_parsed(tmp_path):
    lmp = os.environ.get("EPICELL_LMP")
    if not lmp:
        pytest.skip("EPICELL_LMP not set (run through ctest)")
    script = """units micro
dimension 2
boundary p p p
region box block 0 10 0 10 -0.5 0.5
create_box 1 box
create_atoms 1 random 20 4711 box
mass 1 1.0
pair_style zero 1.0
pair_coeff * *
fix 2d all enforce2d
thermo 5
run 10
run 20
"""
    r = bench.run(lmp, script, ranks=2, folder=tmp_path, name="tiny", rss=True)
    assert r.returncode == 0 and r.wall > 0 and len(r.peaks) == 2 and len(r.cpu) == 2
    assert all(0.0 <= c <= 2 * r.wall + 1.0 for c in r.cpu), (r.cpu, r.wall)
    assert all(p > 1.0 for p in r.peaks), r.peaks    # MB per rank
    runs = bench.parse_runs(r.log)
    assert [x["steps"] for x in runs] == [10, 20]
    assert runs[0]["procs"] == 2 and runs[0]["atoms"] == 20
    assert list(runs[1]["thermo"]["Step"]) == [10, 15, 20, 25, 30]
    assert set(bench.SECTIONS) <= set(runs[0])
    with pytest.raises(bench.BenchError, match="Unknown command"):
        bench.run(lmp, "no_such_command\n", folder=tmp_path, name="bad")


def test_a_one_rank_run_may_use_every_core():
    """Runs started side by side (an ensemble's) must not all be bound to core 0, as
    OpenMPI's default binding puts the first rank of every mpirun: a one-rank run's affinity
    is the whole machine. Several ranks, one per core, keep OpenMPI's binding."""
    probe = ["/usr/bin/python3", "-c", "import os; print(len(os.sched_getaffinity(0)))"]
    res = subprocess.run(bench.mpirun_command(1) + probe, capture_output=True, text=True, check=True)
    assert int(res.stdout.split()[-1]) == len(os.sched_getaffinity(0))
    assert "--bind-to" not in bench.mpirun_command(2, cores=2)
    assert bench.mpirun_command(4, cores=2)[-2:] == ["--bind-to", "none"]
