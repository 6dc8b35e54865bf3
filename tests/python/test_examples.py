# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The examples' sizes: examples/data/make.sh rewrites the committed starting
cells exactly, and each tissue scene's `-var size quick|paper` starts from the
cell counts and runs for the division cycles its README gives (the paper's
figures at paper size). The LAMMPS part needs EPICELL_LMP and EPICELL_PLUGIN;
it is skipped without them."""

import gzip
import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from test_lammps_dump import lammps_env

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
CYCLE_STEPS = 14000  # one division cycle, 70 us at dt = 0.005 us (examples/README.md)


def test_make_script_rewrites_the_committed_data(tmp_path):
    subprocess.run(["bash", str(EXAMPLES / "data" / "make.sh"), str(tmp_path)], check=True, timeout=600)
    made = sorted(p.name for p in tmp_path.glob("*.data.gz"))
    committed = sorted(p.name for p in (EXAMPLES / "data").glob("*.data.gz"))
    assert made == committed and len(made) == 8
    for name in made:
        assert gzip.decompress((tmp_path / name).read_bytes()) == \
            gzip.decompress((EXAMPLES / "data" / name).read_bytes()), name


def run_scene(tmp_path, script, *args):
    lmp, plugin = os.environ.get("EPICELL_LMP"), os.environ.get("EPICELL_PLUGIN")
    if not lmp or not plugin or not Path(lmp).exists() or not Path(plugin).exists():
        pytest.skip("EPICELL_LMP and EPICELL_PLUGIN name no lmp binary and plugin")
    # the repository's layout, with the scene folders as copies so that the dumps land in
    # tmp_path: the scripts run as a user runs them, from their folder, with their defaults
    tree = tmp_path / "repo"
    if not tree.exists():
        (tree / "examples").mkdir(parents=True)
        (tree / "potentials").symlink_to(ROOT / "potentials")
        for shared in ("common", "data"):
            (tree / "examples" / shared).symlink_to(EXAMPLES / shared)
        for folder in ("mixture", "friction", "tumour", "interface"):
            (tree / "examples" / folder).mkdir()
            for source in (EXAMPLES / folder).glob("in.*"):
                shutil.copy(source, tree / "examples" / folder / source.name)
    scene = tree / "examples" / script
    log = tmp_path / "log.lammps"
    result = subprocess.run([lmp, "-in", scene.name, "-var", "plugin", plugin, "-log", str(log),
                             "-screen", "none", *args], cwd=scene.parent, env=lammps_env(lmp),
                            capture_output=True, text=True, timeout=600)
    return result, log.read_text() if log.exists() else ""


def first_thermo_row(log):
    lines = log.splitlines()
    head = next(i for i, line in enumerate(lines) if line.split()[:1] == ["Step"])
    return dict(zip(lines[head].split(), map(float, lines[head + 1].split())))


# script, extra -var, size, cycles, living stiff, living soft at the start
SCENES = [
    ("mixture/in.mixture", [], "quick", 5, 12, 12),
    ("mixture/in.mixture", [], "paper", 6, 50, 50),
    ("friction/in.friction", ["-var", "mu", "200"], "quick", 5, 12, 12),
    ("friction/in.friction", ["-var", "mu", "200"], "paper", 10, 50, 50),
    ("friction/in.friction", ["-var", "tissue", "soft", "-var", "mu", "0"], "paper", 10, 0, 100),
    ("tumour/in.tumour", ["-var", "mu", "0"], "quick", 15, 57, 4),
    ("tumour/in.tumour", ["-var", "mu", "200"], "paper", 70, 324, 7),
    ("interface/in.interface", ["-var", "mu", "0"], "quick", 15, 54, 18),
    ("interface/in.interface", ["-var", "mu", "200"], "paper", 30, 216, 72),
]


@pytest.mark.parametrize("script, extra, size, cycles, stiff, soft", SCENES,
                         ids=[f"{s.split('/')[0]}-{z}-{'-'.join(e[1::2])}" for s, e, z, *_ in SCENES])
def test_scene_size_sets_cells_and_length(tmp_path, script, extra, size, cycles, stiff, soft):
    # the run's length at this size, without running it
    result, log = run_scene(tmp_path, script, "-var", "size", size, *extra, "-skiprun")
    assert result.returncode == 0, result.stdout + result.stderr + log
    runs = re.findall(r"^run\s+(\d+)\s*$", log, re.M)
    assert runs == [str(cycles * CYCLE_STEPS)]
    # and its cells: a few steps of the real thing
    result, log = run_scene(tmp_path, script, "-var", "size", size, *extra, "-var", "cycles", "0.0002")
    assert result.returncode == 0, result.stdout + result.stderr + log
    row = first_thermo_row(log)
    assert (row["f_div[6]"], row["f_div[8]"]) == (stiff, soft)
    assert row["Atoms"] == 76 * (stiff + soft)
    assert f"data/{'soft' if 'soft' in extra else script.split('/')[0].replace('friction', 'mixture')}-{size}.data.gz" in log


def test_unknown_size_is_refused(tmp_path):
    result, log = run_scene(tmp_path, "tumour/in.tumour", "-var", "size", "huge")
    assert result.returncode != 0
    assert "in.tumour: -var size huge is not a scene size (use -var size quick or -var size paper)" in log
    assert "read_data" not in log.split("is not a scene size")[1]   # stopped before reading cells


def test_interface_ends_other_than_periodic_or_open_are_refused(tmp_path):
    result, log = run_scene(tmp_path, "interface/in.interface", "-var", "ends", "closed")
    assert result.returncode != 0
    assert "in.interface: -var ends closed: use periodic or open" in log
    assert "read_data" not in log.split("use periodic or open")[1]


@pytest.mark.parametrize("fidelity, dt, check", [("paper", 0.005, 200), ("fast", 0.01, 100),
                                                 ("faster", 0.02, 50)])
def test_fidelity_presets_set_the_time_step_and_keep_the_checks_every_microsecond(
        tmp_path, fidelity, dt, check):
    result, log = run_scene(tmp_path, "mixture/in.mixture", "-var", "fidelity", fidelity, "-skiprun")
    assert result.returncode == 0, result.stdout + result.stderr + log
    assert re.search(rf"^timestep\s+{dt}\s*$", log, re.M), log[-2000:]
    assert re.search(rf"^fix\s+div all epicell/divide {check} ", log, re.M)
    assert check * dt == pytest.approx(1.0)
    assert re.findall(r"^run\s+(\d+)\s*$", log, re.M) == [str(round(5 * 70.0 / dt))]


@pytest.mark.parametrize("extra, message", [
    (["-var", "fidelity", "faster", "-var", "mu", "200"],
     "-var fidelity faster (dt 0.02 us) at mu = 200 ug/s: friction limits the time step"),
    (["-var", "fidelity", "faster", "-var", "mu", "98"], "more than half of that above mu = 97"),
    (["-var", "fidelity", "fastest"], "-var fidelity fastest: use paper, fast or faster"),
])
def test_a_preset_that_does_not_fit_the_scene_is_refused_before_the_cells_are_read(tmp_path, extra, message):
    result, log = run_scene(tmp_path, "friction/in.friction", *extra)
    assert result.returncode != 0
    assert message in log, log[-2000:]
    assert "read_data" not in log.split(message)[1]


def test_the_faster_preset_is_refused_by_the_friction_limit_not_by_any_friction(tmp_path):
    """mu = 0.001 was refused (the test was mu != 0); within half the friction limit the
    preset runs, saying that its accuracy was measured at mu = 0 only."""
    result, log = run_scene(tmp_path, "friction/in.friction", "-var", "fidelity", "faster",
                            "-var", "mu", "0.001", "-skiprun")
    assert result.returncode == 0, log[-2000:]
    assert re.search(r"^timestep\s+0.02\s*$", log, re.M)
    assert "faster was compared with the default at mu = 0 only" in log


def test_bend_needs_the_cells_ring_angles(tmp_path):
    """-var bend K: cells without angles (the committed data) are refused with the remedy;
    cells written with --angles are read with one angle per bead under angle_style cosine
    (its energy is tested in test_divide.cpp, RingAnglesFollowTheDaughters)."""
    result, log = run_scene(tmp_path, "friction/in.friction", "-var", "bend", "100", "-skiprun")
    assert result.returncode != 0
    assert "-var bend 100:" in log and "has 0 ring angles for 1824 beads" in log, log[-2000:]
    assert "epicell-cells data --angles" in log
    data = tmp_path / "cells.data"
    subprocess.run(["/usr/bin/python3", str(ROOT / "tools" / "epicell-cells"), "data", "--layout", "random",
                    "--count", "4", "--region", "disc:20", "--box", "-60", "60", "-60", "60", "--seed", "3",
                    "--angles", "-o", str(data)], check=True, capture_output=True)
    result, log = run_scene(tmp_path, "friction/in.friction", "-var", "bend", "100", "-var", "data", str(data),
                            "-var", "mu", "0", "-skiprun")
    assert result.returncode == 0, log[-2000:]
    assert re.search(r"^\s*304 angles\s*$", log, re.M), log[-3000:]
    assert re.search(r"^angle_coeff \* 100\s*$", log, re.M)
    assert "ERROR" not in log.split("angle_coeff * 100")[1]


def test_mincycle_adds_the_cycle_keyword_and_keeps_the_scenes_length(tmp_path):
    """-var mincycle T gives fix epicell/divide 'cycle T' and leaves the scene's division
    cycle (${cycle}, which sets the run's length) at 70 us; without it the fix has no
    'cycle' keyword. (A first version named the variable 'cycle': the scenes' own cycle then
    reached the fix in every run, and -var cycle T stretched the runs.)"""
    for args, keyword in (((), None), (("-var", "mincycle", "115"), "cycle 115")):
        result, log = run_scene(tmp_path, "friction/in.friction", *args, "-skiprun")
        assert result.returncode == 0, log[-2000:]
        fix = [line for line in log.splitlines() if line.startswith("fix         div all epicell/divide")
               and "${" not in line]
        assert len(fix) == 1, fix
        if keyword:
            assert fix[0].rstrip().endswith(keyword), fix[0]
        else:
            assert " cycle " not in fix[0] + " ", fix[0]
        assert "division cycle: 70.0 us" in log
        assert re.search(r"^run\s+70000\s*$", log, re.M), log[-1500:]


def last_frame(dump):
    """id -> (xu, yu) text of the last frame of a gzipped LAMMPS custom dump."""
    lines = gzip.decompress(dump.read_bytes()).decode().splitlines()
    start = max(i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS"))
    cols = lines[start].split()[2:]
    ix, iy, iid = cols.index("xu"), cols.index("yu"), cols.index("id")
    return {row.split()[iid]: (row.split()[ix], row.split()[iy]) for row in lines[start + 1:]}


def test_tumour_wall_on_its_rim_group_equals_the_wall_on_all_beads(tmp_path):
    """in.tumour applies the wall only to the beads within ${rim} um of it (a dynamic group):
    with the wall pressed onto the outer cells, the beads move exactly as with the wall on
    every bead, and the wall does push (they move otherwise with it out of reach)."""
    frames = {}
    for name, arena, rim in (("rim", "37.6", "3.0"), ("all", "37.6", "0"), ("far", "60.0", "3.0")):
        result, log = run_scene(tmp_path, "tumour/in.tumour", "-var", "arena", arena, "-var", "rim", rim,
                                "-var", "cycles", "0.3", "-var", "every", "1000")
        assert result.returncode == 0, result.stdout + result.stderr + log
        frames[name] = last_frame(tmp_path / "repo" / "examples" / "tumour" / "beads.dump.gz")
    assert len(frames["rim"]) == 76 * 61
    assert frames["rim"] == frames["all"], "the rim group missed a bead the wall pushes"
    moved = sum(frames["rim"][k] != frames["far"][k] for k in frames["rim"])
    assert moved > 100, f"the wall at 37.6 um should push the outer cells ({moved} beads moved)"


def test_an_error_lammps_raises_on_one_rank_reaches_the_user_of_run_sh(tmp_path):
    """A wall region smaller than the tumour: LAMMPS's fix wall/region stops on the rank
    that owns a bead outside it (error->one), which prints to the screen only. run.sh keeps
    the screen in a file and shows its end; with -screen none the message was lost."""
    lmp, plugin = os.environ.get("EPICELL_LMP"), os.environ.get("EPICELL_PLUGIN")
    if not lmp or not plugin or not Path(lmp).exists() or not Path(plugin).exists():
        pytest.skip("EPICELL_LMP and EPICELL_PLUGIN name no lmp binary and plugin")
    env = dict(lammps_env(lmp), EPICELL_LMP=lmp, EPICELL_PLUGIN=plugin, EPICELL_OUT=str(tmp_path),
               EPICELL_VARS="-var arena 20.0 -var cycles 0.01")
    result = subprocess.run(["bash", str(EXAMPLES / "run.sh"), "tumour", "quick", "2"], env=env,
                            capture_output=True, text=True, timeout=300)
    assert result.returncode != 0
    assert "Particle outside surface of region" in result.stderr, result.stderr[-2000:]
    assert "Particle outside surface of region" in (tmp_path / "mu0" / "log.lammps.screen").read_text()


@pytest.mark.parametrize("scene, closeup, touching", [("tumour", True, True), ("interface", False, False)])
def test_run_sh_draws_the_stiff_soft_scenes_pictures(tmp_path, scene, closeup, touching):
    """examples/run.sh on a few steps of each scene of soft cells against stiff ones: every
    picture of both friction values, the strain close-up for the tumour only. The interface's
    cells start 2.9 um apart, so after these few steps no contact has a force distribution to
    draw, which run.sh says and goes on."""
    lmp, plugin = os.environ.get("EPICELL_LMP"), os.environ.get("EPICELL_PLUGIN")
    if not lmp or not plugin or not Path(lmp).exists() or not Path(plugin).exists():
        pytest.skip("EPICELL_LMP and EPICELL_PLUGIN name no lmp binary and plugin")
    env = dict(lammps_env(lmp), EPICELL_LMP=lmp, EPICELL_PLUGIN=plugin, EPICELL_OUT=str(tmp_path),
               EPICELL_VARS="-var cycles 0.03 -var every 140")
    result = subprocess.run(["bash", str(EXAMPLES / "run.sh"), scene, "quick", "2"], env=env,
                            capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr[-3000:]
    kinds = {"initial", "types", "force", "areas", "forces", "growth", "strain", "orientation"}
    kinds |= {"strain-closeup"} if closeup else set()
    if not touching:
        kinds -= {"forces"}
        assert result.stderr.count("contacts.dump.gz: no contact rows in the selected frames") == 2
    for mu in ("mu0", "mu200"):
        made = {p.name[len(mu) + 1:-4] for p in (tmp_path / mu).glob("*.png")}
        assert made == kinds, (mu, made ^ kinds)
