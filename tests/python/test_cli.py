# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""End to end: epicell-analyse (epicell2d.cli.analyse.main, called in this process)
on synthetic dumps and logs; every subcommand writes its picture and its numbers
(STEM.csv, STEM.json), and the numbers are the ones the synthetic data was built with.
The last tests run it as a program: tools/epicell-analyse and python3 -m."""

import csv
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import synthetic
from epicell2d import cells, dumps
from epicell2d.cli import analyse
from inprocess import run_main

CLI = Path(__file__).resolve().parents[2] / "tools" / "epicell-analyse"
SUBCOMMANDS = ["snapshot", "areas", "forces", "growth", "neighbours", "orientation"]
SPACING, ROWS, COLS = 10.0, 6, 8
R_CELL, R_COLLAPSED = 5.6, 2.5


def run(*args, ok=True):
    result = run_main(analyse.main, args)
    if ok:
        assert result.returncode == 0, result.stderr
    return result


def read_csv(path):
    with open(path, newline="") as src:
        rows = list(csv.DictReader(src))
    return {name: [row[name] for row in rows] for name in rows[0]}


def outputs(png):
    assert png.read_bytes()[:4] == b"\x89PNG"
    return read_csv(png.with_suffix(".csv")), json.loads(png.with_suffix(".json").read_text())


@pytest.fixture(scope="module")
def data(tmp_path_factory):
    """A periodic hexagonal tissue (48 cells; every fifth cell collapsed, one
    dead) over three frames, its contacts, a growing tissue and a log."""
    where = tmp_path_factory.mktemp("cli")
    rng = np.random.default_rng(11)
    centres, types, _ = synthetic.hex_tissue(ROWS, COLS, SPACING, seed=4)
    centres = centres - SPACING  # lattice from the origin: the box holds whole periods of it
    box = (-0.5 * SPACING, (COLS - 0.5) * SPACING, -0.5 * SPACING, (ROWS - 0.5) * SPACING * np.sqrt(3) / 2)
    collapsed = np.arange(len(centres)) % 5 == 0
    radius = np.where(collapsed, R_COLLAPSED, R_CELL)
    rings = [cells.ring(40, r, c, phase=0.05 * k) for k, (r, c) in enumerate(zip(radius, centres))]
    alive = np.ones(len(centres))
    alive[7] = 0
    force_per_cell = 10.0 * np.arange(1, len(centres) + 1)
    frames = []
    for step in (0, 100, 200):
        moved = [r + [0.5 * step / 100, 0.0] for r in rings]  # drifts across the periodic boundary
        columns = synthetic.bead_columns(moved, types, box, extra={"c_cell[8]": force_per_cell, "v_alive": alive})
        columns["c_strain"] = np.concatenate([np.cos(2 * np.linspace(0, 2 * np.pi, 40, endpoint=False))] *
                                             len(rings)) * 0.05
        frames.append((step, {"bounds": box}, columns))
    synthetic.write_dump(where / "tissue.dump.gz", frames)

    # contacts between lattice neighbours; forces from a Gaussian core (40, 10) continued by
    # an exponential tail (25) from 55 nN
    i, j = synthetic.contact_list(centres, 1.1 * SPACING)
    local = []
    for step in (0, 100, 200):
        k = len(i)
        force = synthetic.gauss_exp_samples(rng, k * 40, 40.0, 10.0, 25.0, 55.0)
        # forty contact rows per pair (as if per bead pair): same cells, many forces
        local.append((step, {"bounds": box}, {"c_contact[1]": np.repeat(i, 40), "c_contact[2]": np.repeat(j, 40),
                                              "c_contact[3]": np.zeros(k * 40), "c_contact[4]": np.zeros(k * 40),
                                              "c_contact[5]": force}))
    synthetic.write_local(where / "contacts.dump", local)

    growing = []
    for step, (n1, n2) in zip((0, 1000, 2000, 3000), ((2, 2), (3, 4), (4, 8), (5, 16))):
        m = n1 + n2
        grid = np.column_stack([np.arange(m) % 6 * 12.0 + 6, np.arange(m) // 6 * 12.0 + 6])
        growing.append((step, {"bounds": (0, 80, 0, 80), "flags": "ff ff pp"},
                        synthetic.bead_columns(list(cells.rings(20, 5.0, grid)), [1] * n1 + [2] * n2)))
    synthetic.write_dump(where / "growth.dump", growing)
    (where / "log.lammps").write_text(
        "LAMMPS (29 Sep 2021)\nPer MPI rank memory allocation (min/avg/max) = 7 | 7 | 7 Mbytes\n"
        "Step Time v_n1 v_n2\n0 0 2 2\n1000 500 3 4\n2000 1000 4 8\n3000 1500 5 16\n"
        "Loop time of 1 on 1 procs for 3000 steps with 100 atoms\n")

    squares = [synthetic.rectangle(x, -10.0, 10.0, 10.0, 0.25) for x in np.arange(0, 200, 10.0)]
    tilt = np.pi / 2 - np.radians(30.0)
    ellipses = [synthetic.ellipse(80, 4.5, 2.5, tilt, (x, y)) for y in (8.0, 18.0, 28.0)
                for x in np.arange(40, 161, 12.0)]
    synthetic.write_dump(where / "interface.dump", [(0, {"bounds": (0, 200, -10, 90), "flags": "pp ff pp"},
                                                     synthetic.bead_columns(squares + ellipses,
                                                                            [1] * 20 + [2] * 33))])
    return {"dir": where, "types": types, "collapsed": collapsed, "centres": centres, "contacts": (i, j),
            "force_per_cell": force_per_cell}


def test_help_everywhere():
    assert "snapshot" in run("--help").stdout
    for command in SUBCOMMANDS:
        text = run(command, "--help").stdout
        assert "usage: epicell-analyse " + command in text and "-o OUTPUT" in text


def test_snapshot_by_type(data):
    png = data["dir"] / "snap.png"
    run("snapshot", data["dir"] / "tissue.dump.gz", "-o", png, "--alive", "v_alive")
    table, summary = outputs(png)
    assert len(table["mol"]) == len(data["types"]) == summary["cells"]
    assert summary["timestep"] == 200 and summary["mode"] == "type" and summary["dead"] == 1
    assert [int(t) for t in table["type"]] == data["types"].tolist()
    expected = np.where(data["collapsed"], R_COLLAPSED, R_CELL) ** 2 * 20 * np.sin(2 * np.pi / 40)
    np.testing.assert_allclose([float(a) for a in table["area"]], expected, rtol=1e-9)
    assert table["alive"].count("0") == 1


def test_snapshot_by_value_first_frame_pdf_too(data):
    png = data["dir"] / "force.png"
    run("snapshot", data["dir"] / "tissue.dump.gz", "-o", png, "--frame", "0", "--color-by", "c_cell[8]",
        "--label", "mean contact force (nN)", "--vmin", "0", "--vmax", "150", "--mark-type", "1", "--unit10")
    table, summary = outputs(png)
    assert summary["timestep"] == 0 and summary["length_unit"] == "10 µm"
    np.testing.assert_allclose([float(v) for v in table["c_cell[8]"]], data["force_per_cell"])
    run("snapshot", data["dir"] / "tissue.dump.gz", "-o", data["dir"] / "strain.pdf", "--membrane", "c_strain",
        "--label", "membrane strain")
    assert (data["dir"] / "strain.pdf").read_bytes()[:4] == b"%PDF"


def test_snapshot_movie(data):
    movie = data["dir"] / "tissue.mp4"
    result = run("snapshot", data["dir"] / "tissue.dump.gz", "--movie", movie, "--fps", "2", ok=False)
    if shutil.which("ffmpeg") is None:
        assert result.returncode != 0 and "ffmpeg was not found" in result.stderr
    else:
        assert result.returncode == 0, result.stderr
        assert "3 frames" in result.stderr and movie.stat().st_size > 1000


def test_areas(data):
    png = data["dir"] / "areas.png"
    run("areas", data["dir"] / "tissue.dump.gz", "-o", png, "--frame", "all", "--alive", "v_alive")
    table, summary = outputs(png)
    big, small = (r ** 2 * 20 * np.sin(2 * np.pi / 40) for r in (R_CELL, R_COLLAPSED))
    alive = np.ones(len(data["types"]), bool)
    alive[7] = False
    for t, name in ((1, "type 1 (stiff)"), (2, "type 2 (soft)")):
        mine = (data["types"] == t) & alive
        entry = summary["classes"][name]
        assert entry["n"] == 3 * mine.sum()  # three frames pooled
        assert entry["collapsed_fraction"] == pytest.approx(np.mean(data["collapsed"][mine]))
        assert abs(entry["peak"] - big) <= 1.0 and abs(entry["collapsed_peak"] - small) <= 1.0
    assert summary["classes"]["dead"]["n"] == 3
    assert sum(int(c) for c in table["count type 2 (soft)"]) == summary["classes"]["type 2 (soft)"]["n"]


def test_forces_with_classes(data):
    png = data["dir"] / "forces.png"
    result = run("forces", data["dir"] / "contacts.dump", "--dump", data["dir"] / "tissue.dump.gz",
                 "--frame", "all", "-o", png)
    table, summary = outputs(png)
    fit = summary["classes"]["all"]["fit"]
    assert fit["F0"] == pytest.approx(40, rel=0.05) and fit["s"] == pytest.approx(10, rel=0.05)
    assert fit["F1"] == pytest.approx(25, rel=0.05) and fit["crossover"] == pytest.approx(55, rel=0.05)
    assert summary["columns"] == {"cell1": "c_contact[1]", "cell2": "c_contact[2]", "force": "c_contact[5]"}
    i, j = data["contacts"]
    ti, tj = data["types"][i - 1], data["types"][j - 1]
    for label, mask in (("stiff-stiff", (ti == 1) & (tj == 1)), ("stiff-soft", ti != tj),
                        ("soft-soft", (ti == 2) & (tj == 2))):
        assert summary["classes"][label]["n"] == 3 * 40 * mask.sum()
        assert f"density {label}" in table
    assert "F1=" in result.stdout and "stiff-soft" in result.stdout


def test_forces_cut_at_a_multiple_of_the_median(data):
    png = data["dir"] / "forces-cut.png"
    run("forces", data["dir"] / "contacts.dump", "--frame", "all", "--max-force-median", "2", "-o", png)
    _, summary = outputs(png)
    force = np.concatenate([f.columns["c_contact[5]"] for f in dumps.read_local(data["dir"] / "contacts.dump")])
    cut = 2 * np.median(force)
    assert summary["max_force"] == pytest.approx(cut) and summary["max_force_median"] == 2
    assert summary["left_out"] == int(np.sum(force > cut)) > 0
    assert summary["classes"]["all"]["n"] == int(np.sum(force <= cut))
    result = run("forces", data["dir"] / "contacts.dump", "--max-force", "9", "--max-force-median", "2",
                 "-o", png, ok=False)
    assert result.returncode != 0 and "not allowed with" in result.stderr


def test_forces_leave_out_the_contacts_of_dead_cells(data):
    png = data["dir"] / "forces-living.png"
    run("forces", data["dir"] / "contacts.dump", "--dump", data["dir"] / "tissue.dump.gz", "--frame", "all",
        "--living", "v_alive", "-o", png)
    _, summary = outputs(png)
    i, j = data["contacts"]
    with_dead = int(np.sum((i == 8) | (j == 8)))    # cell 8 (index 7) is the dead one
    assert with_dead > 0
    assert summary["left_out_dead"] == summary["left_out"] == 3 * 40 * with_dead
    assert summary["classes"]["all"]["n"] == 3 * 40 * (len(i) - with_dead)
    result = run("forces", data["dir"] / "contacts.dump", "--living", "v_alive", "-o", png, ok=False)
    assert result.returncode != 0 and "--living needs --dump" in result.stderr


def test_growth_from_dump_and_log(data):
    png = data["dir"] / "growth.png"
    run("growth", data["dir"] / "growth.dump", "--dt", "0.5", "-o", png)
    table, summary = outputs(png)
    assert [int(float(n)) for n in table["n type 2 (soft)"]] == [2, 4, 8, 16]
    assert [float(t) for t in table["time"]] == [0, 500, 1000, 1500]
    soft = summary["classes"]["type 2 (soft)"]
    assert soft["growth_rate"] == pytest.approx(np.log(2) / 500) and soft["doubling"] == pytest.approx(500)
    png = data["dir"] / "growth_log.png"
    run("growth", "--log", data["dir"] / "log.lammps", "--columns", "v_n1", "v_n2", "--labels", "stiff", "soft",
        "--time-column", "Time", "-o", png)
    table, summary = outputs(png)
    assert [int(float(n)) for n in table["n soft"]] == [2, 4, 8, 16]
    assert summary["time_axis"] == "time (µs)"
    assert summary["classes"]["soft"]["doubling"] == pytest.approx(500)
    # any thermo column as the time axis, with its label (run.sh: v_time in us)
    run("growth", "--log", data["dir"] / "log.lammps", "--columns", "v_n2", "--time-column", "Time",
        "--time-label", "time (us)", "-o", png)
    assert outputs(png)[1]["time_axis"] == "time (us)"


def test_neighbours(data):
    png = data["dir"] / "neighbours.png"
    run("neighbours", data["dir"] / "contacts.dump", "--dump", data["dir"] / "tissue.dump.gz", "-o", png)
    table, summary = outputs(png)
    i, j = data["contacts"]
    expected = np.bincount(np.r_[i, j], minlength=len(data["types"]) + 1)[1:]
    assert summary["classes"]["all"]["cells"] == len(data["types"])
    assert summary["classes"]["all"]["mean"] == pytest.approx(expected.mean())
    counts = [int(c) for c in table["count all"]]
    assert counts == np.bincount(expected).tolist()
    assert counts[6] > 0  # interior cells of the hexagonal patch have six neighbours


def test_neighbours_of_interior_cells(data):
    # the contacts join lattice neighbours inside the patch: the cells off its edge are
    # the hexagons, and they alone are interior
    png = data["dir"] / "interior.png"
    run("neighbours", data["dir"] / "contacts.dump", "--dump", data["dir"] / "tissue.dump.gz", "--interior",
        "-o", png)
    table, summary = outputs(png)
    i, j = data["contacts"]
    six = int(np.sum(np.bincount(np.r_[i, j])[1:] == 6))
    assert summary["interior_max_gap_deg"] == 115.0
    assert 0 < six < len(data["types"])
    assert summary["classes"]["all"]["cells"] == six
    assert summary["classes"]["all"]["fraction_hexagons"] == pytest.approx(1.0)
    # a gap limit below the lattice's 60 degrees leaves no cell
    run("neighbours", data["dir"] / "contacts.dump", "--dump", data["dir"] / "tissue.dump.gz", "--interior",
        "50", "-o", png)
    assert outputs(png)[1]["classes"]["all"]["cells"] == 0
    result = run("neighbours", data["dir"] / "contacts.dump", "--interior", "-o", png, ok=False)
    assert result.returncode != 0 and "--interior needs --dump" in result.stderr


def test_orientation(data):
    png = data["dir"] / "orientation.png"
    run("orientation", data["dir"] / "interface.dump", "--type", "2", "-o", png)
    table, summary = outputs(png)
    assert summary["cells"] == 33 and summary["mean_angle"] == pytest.approx(30, abs=2)
    assert [int(n) for n in table["n"][:3]] == [11, 11, 11]
    np.testing.assert_allclose([float(a) for a in table["mean_angle"][:3]], 30, atol=2)


def test_errors_are_reported(data):
    result = run("snapshot", data["dir"] / "tissue.dump.gz", "--color-by", "c_nothing", ok=False)
    assert result.returncode != 0 and "c_nothing" in result.stderr and "Traceback" not in result.stderr
    result = run("areas", data["dir"] / "tissue.dump.gz", "--col-mol", "c_cluster", ok=False)
    assert result.returncode != 0 and "c_cluster" in result.stderr
    result = run("growth", ok=False)
    assert result.returncode != 0 and "--log" in result.stderr


def test_runs_by_its_shebang_from_another_directory(data, tmp_path):
    """tools/epicell-analyse runs as a program and finds its package beside itself,
    with no PYTHONPATH."""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    result = subprocess.run([str(CLI), "areas", str(data["dir"] / "tissue.dump.gz"), "-o", "a.png"],
                            cwd=tmp_path, env=env, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    assert (tmp_path / "a.json").exists() and (tmp_path / "a.csv").exists()
    result = subprocess.run([str(CLI), "growth"], cwd=tmp_path, env=env, capture_output=True, text=True,
                            timeout=300)
    assert result.returncode == 1 and result.stderr.startswith("epicell-analyse growth: give either")


def test_runs_as_a_module(tmp_path):
    result = subprocess.run([sys.executable, "-m", "epicell2d.cli.analyse", "--help"], cwd=tmp_path,
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith("usage: epicell-analyse") and "orientation" in result.stdout
