# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Division in parallel: the same division events and positions on 1, 2 and 4 ranks
for a cell that starts across the periodic and processor boundaries, and a tissue grown
past 256 cells with every atom and bond accounted for."""
import os
from pathlib import Path

import numpy as np
import pytest

from epicell2d import cells, lammpsio

from test_mpi_consistency import read_sorted_dump

POTENTIALS = Path(os.environ.get("EPICELL_POTENTIALS",
                                 Path(__file__).resolve().parents[2] / "potentials"))
PARAMS = POTENTIALS / "epicell2d.params"


def growth_script(data_file, steps, rate, nevery, extra="", law="ramp", reserve=True, bend=None, cycle=0):
    """reserve=False leaves out read_data's extra/.../per/atom room, which LAMMPS 29 Sep 2021 update 2
    cannot allocate under KOKKOS (-k on; doc/kokkos.md); the ring data files already hold
    the 1 bond and 6 special neighbours per bead that divisions need. bend=K: a bending term
    (atom_style angle, angle_style cosine K; the data file's ring angles) and daughters
    rounded to 15 degrees. cycle=T: fix epicell/divide's shortest cell cycle."""
    room = " extra/bond/per/atom 2 extra/special/per/atom 6" if reserve else ""
    bending = f"angle_style cosine\nangle_coeff * {bend}" if bend else ""
    return f"""
units micro
dimension 2
atom_style {"angle" if bend else "bond"}
boundary p p p
processors * * 1
atom_modify map array
read_data {data_file}{room}
special_bonds lj 0.0 0.0 0.0
mass * {cells.bead_mass(1000.0, 76)}
bond_style epicell/membrane
bond_coeff * file {PARAMS} stiff soft
pair_style epicell/contact self yes
pair_coeff * * file {PARAMS} stiff soft
comm_modify vel yes cutoff 2.0
neighbor 0.3 bin
{bending}
fix p all epicell/pressure law {law} type * 0.0 100.0 {rate}
fix div all epicell/divide {nevery} pressure p type * 100.0 0 0 0 seed 17{" round 15" if bend else ""}{f" cycle {cycle}" if cycle else ""}
fix nve all nve
fix medium all viscous 100.0
fix 2d all enforce2d
timestep 0.005
{extra}
thermo_style custom step atoms bonds f_div[1] f_div[3] f_p[4]
thermo_modify lost error
thermo 5000
run {steps}
print "FINAL $(atoms) $(bonds) $(f_div[1]) $(f_div[2]) $(f_div[3]) $(f_div[5])"
{"print 'BALANCE ${imbalance}'" if "balance" in extra else ""}
dump d all custom 1 final.dump id mol type xu yu f_div[1] f_div[2] f_div[3]
dump_modify d format float %.17g sort id
run 0
"""


def final_counts(folder):
    line = [l for l in (folder / "log.lammps").read_text().splitlines() if l.startswith("FINAL")][-1]
    return [float(v) for v in line.split()[1:]]


def test_same_divisions_and_positions_on_1_2_and_4_ranks(run_lammps, tmp_path):
    data = tmp_path / "corner.data"
    # the cell's centre sits on the box corner: four periodic images, four ranks
    lammpsio.write_data(data, np.array([[20.0, 20.0]]), np.array([cells.SOFT]),
                        box=(-20.0, 20.0, -20.0, 20.0), wrap=True)
    runs = {}
    for np_ in (1, 2, 4):
        folder = run_lammps(growth_script(data, 56000, 0.5, 100), np_, f"np{np_}")
        runs[np_] = (read_sorted_dump(folder / "final.dump"), final_counts(folder))
    ref, counts = runs[1]
    assert counts[2] >= 8, f"grew only to {counts[2]} cells"
    assert counts[0] == 76 * counts[2] and counts[1] == counts[0]
    events = lambda d: sorted(set(zip(d["mol"], d["f_div[1]"], d["f_div[2]"], d["f_div[3]"])))
    for np_ in (2, 4):
        other, c = runs[np_]
        assert c == counts, (np_, c, counts)
        assert np.array_equal(other["id"], ref["id"])
        assert np.array_equal(other["mol"], ref["mol"]), "the same daughters got the same IDs"
        assert events(other) == events(ref), "the same cells divided at the same steps"
        for col in ("xu", "yu"):
            assert np.abs(other[col] - ref[col]).max() < 1e-6, (np_, col)


def same_growth_on_1_and_4_ranks(run_lammps, script, tag):
    """Runs `script` on 1 and 4 ranks and asserts the same growth (at least 4 cells), the same
    counts, daughters' IDs and positions; returns ({ranks: folder}, the 1-rank counts)."""
    runs = {n: run_lammps(script, n, f"{tag}{n}") for n in (1, 4)}
    (ref, counts), (other, c) = [(read_sorted_dump(f / "final.dump"), final_counts(f))
                                 for f in runs.values()]
    assert counts[2] >= 4, f"grew only to {counts[2]} cells"
    assert c == counts and np.array_equal(other["mol"], ref["mol"])
    for col in ("xu", "yu"):
        assert np.abs(other[col] - ref[col]).max() < 1e-6, col
    return runs, counts


@pytest.mark.parametrize("law", ["tissue", "inherit"])
def test_daughters_pressure_law_gives_the_same_tissue_on_1_and_4_ranks(run_lammps, tmp_path, law):
    """The laws whose newborn pressure is not a constant (the tissue clock, the mother's
    pressure) give the same divisions, pressures and positions on any number of ranks."""
    data = tmp_path / "corner.data"
    lammpsio.write_data(data, np.array([[20.0, 20.0]]), np.array([cells.SOFT]),
                        box=(-20.0, 20.0, -20.0, 20.0), wrap=True)
    extra = "dump s all custom 40000 state.dump id f_p[1]\ndump_modify s sort id format float %.17g"
    runs, _ = same_growth_on_1_and_4_ranks(run_lammps, growth_script(data, 40000, 0.5, 100, extra, law), law)
    p1, p4 = [read_sorted_dump(f / "state.dump")["f_p[1]"] for f in runs.values()]
    assert np.abs(p1 - p4).max() < 1e-12


def test_ring_angles_follow_the_divisions_on_1_and_4_ranks(run_lammps, tmp_path):
    """A bending term (fix epicell/divide gives each daughter bead its ring angle): the same
    divisions and positions on 1 and 4 ranks, one angle per bead, and the same angle
    energy."""
    data = tmp_path / "corner.data"
    lammpsio.write_data(data, np.array([[20.0, 20.0]]), np.array([cells.SOFT]),
                        box=(-20.0, 20.0, -20.0, 20.0), wrap=True, angles=True)
    extra = ('thermo_style custom step eangle\nrun 0 post no\n'
             'print "ANGLES $(angles) $(eangle:%.12g)"')
    runs, counts = same_growth_on_1_and_4_ranks(
        run_lammps, growth_script(data, 40000, 0.5, 100, bend=50.0) + extra, "bend")
    angles = {}
    for n, f in runs.items():
        line = [l for l in (f / "log.lammps").read_text().splitlines() if l.startswith("ANGLES")][-1]
        angles[n] = [float(v) for v in line.split()[1:]]
    assert angles[1][0] == counts[0], "one ring angle per bead"
    assert angles[1][1] > 0
    assert angles[4][0] == angles[1][0] and abs(angles[4][1] - angles[1][1]) < 1e-8 * angles[1][1]


def test_a_shortest_cycle_gives_the_same_tissue_on_1_and_4_ranks(run_lammps, tmp_path):
    """fix epicell/divide cycle T (each cell's birth step, per-atom state read from one bead
    of the cell on whichever rank holds it): the same divisions and positions on 1 and 4
    ranks, and fewer divisions than without the cycle, so that the cycle held some back."""
    data = tmp_path / "corner.data"
    lammpsio.write_data(data, np.array([[20.0, 20.0]]), np.array([cells.SOFT]),
                        box=(-20.0, 20.0, -20.0, 20.0), wrap=True)
    _, free = same_growth_on_1_and_4_ranks(run_lammps, growth_script(data, 60000, 0.5, 100), "nocycle")
    _, held = same_growth_on_1_and_4_ranks(run_lammps, growth_script(data, 60000, 0.5, 100, cycle=100.0), "cycle")
    assert held[4] < free[4], (held, free)


def test_load_balancing_moves_the_cuts_and_changes_no_division(run_lammps, tmp_path):
    """fix balance (as the example scenes use it) shifts the processor cuts while the
    cells divide: new beads still go to the rank that owns their position (a nonuniform
    grid), so divisions and positions are those of the serial run, and the atoms end up
    spread evenly where the uniform grid would leave most of them on one rank."""
    data = tmp_path / "offcentre.data"
    lammpsio.write_data(data, np.array([[7.0, 4.0]]), np.array([cells.SOFT]),
                        box=(-20.0, 20.0, -20.0, 20.0))
    serial = run_lammps(growth_script(data, 56000, 0.5, 100), 1, "serial")
    ref = read_sorted_dump(serial / "final.dump")
    counts = final_counts(serial)
    assert counts[2] >= 8, f"grew only to {counts[2]} cells"
    balance = ("fix bal all balance 1000 1.0 shift xy 10 1.0\n"
               "variable imbalance equal f_bal")
    x, y = ref["xu"], ref["yu"]
    # the uniform grids of 2 ranks (cut at x = 0) and 4 ranks (cuts at x = 0 and y = 0)
    uniform = {2: np.bincount((x >= 0).astype(int), minlength=2),
               4: np.bincount((x >= 0).astype(int) * 2 + (y >= 0).astype(int), minlength=4)}
    for np_ in (2, 4):
        folder = run_lammps(growth_script(data, 56000, 0.5, 100, extra=balance), np_, f"bal{np_}")
        assert final_counts(folder) == counts, np_
        other = read_sorted_dump(folder / "final.dump")
        assert np.array_equal(other["mol"], ref["mol"]), "the same daughters got the same IDs"
        for col in ("xu", "yu"):
            assert np.abs(other[col] - ref[col]).max() < 1e-6, (np_, col)
        log = (folder / "log.lammps").read_text()
        imbalance = float([l for l in log.splitlines() if l.startswith("BALANCE")][-1].split()[1])
        before = uniform[np_].max() / uniform[np_].mean()
        assert before > 1.3, f"the test's cell should sit off the uniform cuts ({before})"
        assert imbalance < 1.2, f"{np_} ranks: max atoms per rank {imbalance} x the mean " \
                                 f"(uniform grid: {before:.2f})"


def test_a_tissue_grows_past_256_cells_without_losing_atoms_or_bonds(run_lammps, tmp_path):
    data = tmp_path / "seed.data"
    centres, types = cells.place_random(100, 4.0, disc=(0.0, 0.0, 72.0), fraction_soft=1.0,
                                        min_gap=0.6, seed=11)
    lammpsio.write_data(data, centres, types, box=(-130.0, 130.0, -130.0, 130.0))
    for np_ in (1, 4):
        folder = run_lammps(growth_script(data, 24000, 2.0, 50), np_, f"grow{np_}")
        atoms, bonds, living, dead, divisions, failed = final_counts(folder)
        assert living >= 256, f"{np_} ranks: only {living} cells"
        assert atoms == 76 * (living + dead) and bonds == atoms, (np_, atoms, bonds, living)
        assert divisions == living + dead - 100
        final = read_sorted_dump(folder / "final.dump")
        assert np.all(np.isfinite(final["xu"])) and np.all(np.isfinite(final["yu"]))
        assert len(np.unique(final["id"])) == atoms
        _, per_cell = np.unique(final["mol"], return_counts=True)
        assert np.all(per_cell == 76), "every cell keeps exactly 76 beads"


def expect_the_same_deaths_on_1_and_4_ranks(run_lammps, tmp_path, divide, rule, switches_4=()):
    """A soft cell grown from the box corner (four periodic images, four ranks) under the
    death rule of `divide` (a fix epicell/divide line): some cells die and some live, the
    same at the same steps, with the same positions, dwell clocks and alive flags, on 1
    and 4 ranks (the 4-rank run with the lmp switches `switches_4`, e.g. KOKKOS's)."""
    data = tmp_path / "corner.data"
    lammpsio.write_data(data, np.array([[20.0, 20.0]]), np.array([cells.SOFT]),
                        box=(-20.0, 20.0, -20.0, 20.0), wrap=True)
    extra = (f"{divide}\n"
             "dump s all custom 40000 state.dump id f_div[4] f_div[5]\n"
             "dump_modify s sort id format float %.17g")
    runs = {n: run_lammps(growth_script(data, 40000, 0.5, 100, extra,
                                        reserve=not (n == 4 and switches_4)),
                          n, f"{rule}{n}", switches_4 if n == 4 else ())
            for n in (1, 4)}
    (ref, counts), (other, c) = [(read_sorted_dump(f / "final.dump"), final_counts(f))
                                 for f in runs.values()]
    assert counts[3] >= 1 and counts[2] >= 2, f"want deaths by {rule} and survivors ({counts})"
    assert c == counts and np.array_equal(other["mol"], ref["mol"])
    for col in ("xu", "yu"):
        assert np.abs(other[col] - ref[col]).max() < 1e-6, col
    s1, s4 = [read_sorted_dump(f / "state.dump") for f in runs.values()]
    for col in ("f_div[4]", "f_div[5]"):    # dwell clocks and alive flags
        assert np.array_equal(s1[col], s4[col]), col


def test_death_by_shape_kills_the_same_cells_on_1_and_4_ranks(run_lammps, tmp_path):
    """The shape rule (aspect above 2 for 1 us: newborn daughters are about that long)
    reads each cell's second moments summed across ranks and keeps its dwell clock in
    per-bead state that migrates."""
    expect_the_same_deaths_on_1_and_4_ranks(
        run_lammps, tmp_path,
        "fix div all epicell/divide 100 pressure p type * 100.0 0 0 1.0 aspect * 2.0 seed 17",
        "shape")


def test_death_by_contact_pressure_kills_the_same_cells_on_1_and_4_ranks(run_lammps, tmp_path):
    """The pressure rule (above 10 nN/um for 2 us: the daughters pressed together at the
    corner) reads each cell's contact forces from the pair style's tally of the step before
    the check, for cells cut by processor and periodic boundaries through the reduction
    over ranks."""
    expect_the_same_deaths_on_1_and_4_ranks(
        run_lammps, tmp_path,
        "fix div all epicell/divide 100 pressure p type * 100.0 0 10.0 2.0 seed 17",
        "pressure")


def test_a_removal_and_a_division_on_one_check_agree_on_1_2_and_4_ranks(run_lammps, tmp_path):
    """With `remove yes`, the cells that die at a check are deleted before those that divide
    at it are cut (both in the check's pre_exchange, after the ghosts left the atom map):
    a lattice of cells across the periodic and processor boundaries where at the first check
    every soft cell dies (below Adeath) and every stiff one divides (above Adiv) ends with
    the same cells, IDs and positions on 1, 2 and 4 ranks."""
    data = tmp_path / "lattice.data"
    j, i = np.mgrid[0:4, 0:4]
    # centres on the periodic boundary (-18) and on the processor cuts of 2 and 4 ranks (0)
    centres = np.column_stack([(9.0 * i - 18.0).ravel(), (9.0 * j - 18.0).ravel()])
    types = np.where((i + j).ravel() % 2 == 0, cells.STIFF, cells.SOFT)
    lammpsio.write_data(data, centres, types, box=(-18.0, 18.0, -18.0, 18.0), wrap=True)
    extra = ("fix div all epicell/divide 100 pressure p type 1 45.0 0 0 0 type 2 1000.0 60.0 0 0 "
             "seed 17 remove yes")
    runs = {n: run_lammps(growth_script(data, 1000, 0.5, 100, extra), n, f"remove{n}")
            for n in (1, 2, 4)}
    ref, counts = read_sorted_dump(runs[1] / "final.dump"), final_counts(runs[1])
    # 8 stiff cells, each divided once at least; the 8 soft cells dead and removed
    assert counts[2] >= 16 and counts[3] == 0, counts
    assert counts[0] == 76 * counts[2] and counts[1] == counts[0]
    assert np.all(ref["type"] == cells.STIFF), "only the stiff cells' daughters are left"
    for n in (2, 4):
        other, c = read_sorted_dump(runs[n] / "final.dump"), final_counts(runs[n])
        assert c == counts, (n, c, counts)
        assert np.array_equal(other["id"], ref["id"]) and np.array_equal(other["mol"], ref["mol"])
        for col in ("xu", "yu"):
            assert np.abs(other[col] - ref[col]).max() < 1e-6, (n, col)
