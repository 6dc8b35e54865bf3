# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The per-run measures of the verdict rules (tools/report/measures.py) on inputs whose
answer is known analytically: the tail share of a Gaussian and of an exponential, the
mode of a kernel density, an exponential growth rate, nearest-neighbour ratios of a
clustered and of a random labelling, the shuffles' null expectations, and the orientation
order of cells drawn as ellipses along and across an interface."""
from pathlib import Path

import numpy as np
import pytest

from epicell2d import columns, dumps
from epicell2d.celltypes import SOFT, STIFF

import reporttools

ROOT = Path(__file__).resolve().parents[2]
measures = reporttools.load("measures")


def test_tail_share_tells_a_gaussian_from_an_exponential():
    rng = np.random.default_rng(1)
    gauss = measures.tail_share(rng.normal(100.0, 20.0, 200_000))
    expo = measures.tail_share(rng.exponential(100.0, 200_000))
    # P(X > mean + 2 sd): 1 - Phi(2) = 2.28% and exp(-3) = 4.98%
    assert abs(gauss - 0.02275) < 0.001
    assert abs(expo - np.exp(-3.0)) < 0.001
    # the rules' threshold 3.5% separates them; the control samples fall on their sides
    g = measures.gaussian_sample(5000, 30.0, 20.0, rng)
    assert g.min() >= 0.0 and g.size == 5000
    assert measures.tail_share(g) < 0.035 < measures.tail_share(rng.exponential(30.0, 5000))


def test_area_peak_is_the_mode_of_the_large_areas():
    rng = np.random.default_rng(2)
    # a large-area peak at 92 um^2 and a collapsed peak at 20 um^2 (below the 35 um^2 floor)
    areas = np.concatenate([rng.normal(92.0, 8.0, 3000), rng.normal(20.0, 3.0, 2000)])
    assert abs(measures.area_peak(areas) - 92.0) < 2.0
    assert np.isnan(measures.area_peak([10.0, 20.0]))


def test_growth_rate_of_an_exponential_series():
    t = np.arange(0.0, 350.1, 17.5)
    n = np.round(24 * np.exp(0.01 * t))
    rate = measures.growth_rate(t, n, 175.0)
    assert abs(rate - 0.01) < 2e-4
    # no row at the half time: refused as nan, not interpolated
    assert np.isnan(measures.growth_rate(t, n, 170.0))


def test_nearest_neighbour_ratio_finds_clusters_and_not_chance():
    rng = np.random.default_rng(3)
    xy = rng.uniform(0.0, 100.0, (400, 2))
    clustered = np.hypot(xy[:, 0] - 50.0, xy[:, 1] - 50.0) < 15.0       # one patch: ~28 cells
    assert measures.nn_ratio(xy, clustered, rng) < 0.8
    # a random labelling of as many cells: its expectation is 1
    ratios = [measures.nn_ratio(xy, clustered, rng, labels=rng.permutation(clustered)) for _ in range(20)]
    assert abs(np.mean(ratios) - 1.0) < 0.1


def test_place_excess_and_its_shuffle():
    rng = np.random.default_rng(4)
    values = np.concatenate([np.full(50, 130.0), np.full(150, 100.0)]) + rng.normal(0, 5, 200)
    group = np.arange(200) < 50
    assert abs(measures.ratio_excess(values, group, ~group) - 0.3) < 0.03
    shuffled = [measures.shuffled_excess(values, group, ~group, rng) for _ in range(300)]
    assert abs(np.mean(shuffled)) < 0.01
    assert np.isnan(measures.ratio_excess(values, np.zeros(200, bool), ~group))
    # two places of different types (the tumour's inside soft and far stiff cells): the mean
    # of the shuffles is the null, near 0 whatever the gap, as the control needs
    soft_far = np.concatenate([np.full(40, 180.0), np.full(160, 100.0)]) + rng.normal(0, 5, 200)
    inside = np.arange(200) < 40
    assert abs(measures.ratio_excess(soft_far, inside, ~inside) - 0.8) < 0.03
    null = np.mean([measures.shuffled_excess(soft_far, inside, ~inside, rng) for _ in range(200)])
    assert abs(null) < 0.01
    alive = np.ones(200, bool)
    alive[:10] = False                  # 10 of the 50 first cells dead, none of the others
    assert abs(measures.dead_share_gap(alive, group, ~group) - 0.2) < 1e-12


def ellipse_frame(tmp_path, angle_deg, rows=2):
    """A per-bead dump of a stiff layer along y = 0 and `rows` rows of elliptical soft cells
    above it, their long axes at `angle_deg` from the interface normal (+y); the matching
    cells and contacts frames (each cell touching its neighbours below and above)."""
    beads, cells, contacts = [], [], []
    nb, mol, atom = 40, 0, 0
    stiff_ids, soft_rows = [], []
    phi = np.linspace(0.0, 2 * np.pi, nb, endpoint=False)
    for layer in range(rows + 1):
        ids = []
        for k in range(6):
            mol += 1
            cx, cy = 12.0 * k, 12.0 * layer
            if layer == 0:
                x, y, t = cx + 5.0 * np.cos(phi), cy + 5.0 * np.sin(phi), STIFF
            else:
                a = np.radians(90.0 - angle_deg)             # axis angle from +x
                u, v = 5.0 * np.cos(phi), 2.5 * np.sin(phi)
                x = cx + u * np.cos(a) - v * np.sin(a)
                y = cy + u * np.sin(a) + v * np.cos(a)
                t = SOFT
            for xx, yy in zip(x, y):
                atom += 1
                beads.append(f"{atom} {mol} {t} {xx:.6f} {yy:.6f}")
            cells.append((mol, t))
            ids.append(mol)
        (stiff_ids if layer == 0 else soft_rows).append(ids)
    layers = [stiff_ids[0]] + soft_rows
    for lower, upper in zip(layers[:-1], layers[1:]):
        for p, q in zip(lower, upper):
            contacts.append((p, q))
    head = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n{n}\nITEM: BOX BOUNDS ff ff pp\n-20 100\n-20 60\n-0.5 0.5\n"
    bead_path = tmp_path / "beads.dump"
    bead_path.write_text(head.format(n=len(beads)) + "ITEM: ATOMS id mol type xu yu\n" + "\n".join(beads) + "\n")
    cell_cols = {columns.cell(k): None for k in ("id", "type", "alive")}
    cell_cols[columns.cell("id")] = np.array([c[0] for c in cells])
    cell_cols[columns.cell("type")] = np.array([c[1] for c in cells])
    cell_cols[columns.cell("alive")] = np.ones(len(cells))
    contact_cols = {columns.contact("a"): np.array([c[0] for c in contacts]),
                    columns.contact("b"): np.array([c[1] for c in contacts])}
    return next(dumps.read_dump(bead_path)), cell_cols, contact_cols


@pytest.mark.parametrize("angle,order", [(0.0, 1.0), (90.0, -1.0)])
def test_orientation_rows_of_cells_across_and_along_the_interface(tmp_path, angle, order):
    frame, cell_cols, contact_cols = ellipse_frame(tmp_path, angle)
    row1, row2, turned1, turned2 = measures.orientation_rows(frame, cell_cols, contact_cols,
                                                             np.random.default_rng(5))
    assert row1.size == 6 and row2.size == 6
    # row 1 faces the stiff layer along +y: perpendicular (0 deg) gives +1, parallel -1
    assert np.allclose(row1, order, atol=0.02)
    # row 2's normal comes from the nearest stiff bead, 12 um below: the same direction
    assert np.allclose(row2, order, atol=0.1)
    # the control: each axis turned at random, whatever the cells' order
    assert np.all(np.abs(turned1) <= 1.0) and not np.allclose(turned1, order, atol=0.2)


def ring(cx, cy, r, n=24, first=1):
    """A counter-clockwise ring of n beads, IDs from `first` (the cell convention)."""
    t = 2 * np.pi * np.arange(n) / n
    return np.arange(first, first + n), cx + r * np.cos(t), cy + r * np.sin(t)


def test_interpenetration_counts_beads_inside_another_ring():
    """Two rings 4 um apart with radius 3 overlap: beads of each lie inside the other, as
    counted analytically (the arc of a ring inside the other's disc); a third ring clear of
    both has none; a pair of kinds with no contact pair is nan."""
    parts = [ring(0.0, 0.0, 3.0, 48, 1), ring(4.0, 0.0, 3.0, 48, 49), ring(20.0, 0.0, 3.0, 48, 97)]
    ids = np.concatenate([p[0] for p in parts])
    beads = {"id": ids, "mol": np.repeat([1, 2, 3], 48),
             "xu": np.concatenate([p[1] for p in parts]), "yu": np.concatenate([p[2] for p in parts])}
    types = {1: SOFT, 2: SOFT, 3: STIFF}
    out = measures.interpenetration(beads, types, [1, 2], [2, 3])
    # a bead at angle t of ring 1 is inside ring 2 when |(3cos t - 4, 3 sin t)| < 3: cos t > 2/3
    t = 2 * np.pi * np.arange(48) / 48
    expected = 2 * int(np.sum(np.hypot(3 * np.cos(t) - 4, 3 * np.sin(t)) < 3.0))
    assert expected > 0
    assert out["inside_beads_soft_soft"] == expected and out["interpenetration_soft_soft"] == 1.0
    assert out["interpenetration_stiff_soft"] == 0.0 and out["inside_beads_stiff_soft"] == 0
    assert np.isnan(out["interpenetration_stiff_stiff"])


def test_stopped_runs_name_the_step_and_the_error(tmp_path):
    """measures.py --stopped: a seed that ran and stopped gives its step and LAMMPS's error
    text (the thermo lines before it dropped); a complete seed and one not yet run give none."""
    import json
    ens = tmp_path / "friction-quick-mu200-fast"
    for seed, record in ((1, {"complete": True}),
                         (2, {"complete": False, "error": "  1750  17.5 / ERROR on proc 0: bond style "
                              "epicell/membrane: the bond between atoms 881 and 882 (cell 12) is 1.6 um "
                              "long, 4.84 times\n its rest length, at step 4530: near the cutoff"}),
                         (3, {"complete": False})):
        (ens / f"seed-{seed}").mkdir(parents=True)
        (ens / f"seed-{seed}" / "run.json").write_text(json.dumps(record))
    got = measures.stopped_runs(ens, {"seeds": [1, 2, 3], "complete": [1]})
    assert [(r["ensemble"], r["seed"], r["step"]) for r in got] == [("friction-quick-mu200-fast", 2, 4530)]
    assert got[0]["error"].startswith("bond style epicell/membrane: the bond between atoms 881 and 882")
    assert "4.84 times its rest length" in got[0]["error"]


def test_jobs_give_the_same_rows_in_the_same_order(tmp_path, monkeypatch):
    """measures.py --jobs N measures the runs in N processes: the CSV is the one of --jobs 1,
    row for row (ensembles in the order given, seeds in the order of their index), and each
    row carries its run's CPU time from run.json. A refused --jobs 0 names the argument."""
    import json
    import sys
    folders = []
    for name, seeds in (("friction-paper-mu0", [13, 11, 12]), ("tumour-paper-mu200", [2])):
        ens = tmp_path / name
        for seed in seeds:
            (ens / f"seed-{seed}").mkdir(parents=True)
            (ens / f"seed-{seed}" / "run.json").write_text(json.dumps({"complete": True, "cpu_s": 10.0 * seed}))
        (ens / "ensemble.json").write_text(json.dumps({"seeds": seeds, "complete": seeds}))
        folders.append(str(ens))

    def fake(folder, seed):     # a measure that depends on the run: its folder and its seed
        return {name: (len(Path(folder).parent.name) + seed) * (k + 1) for k, name in enumerate(measures.MEASURES)}
    monkeypatch.setattr(measures, "measure", fake)
    monkeypatch.setitem(sys.modules, "measures", measures)    # the pool finds measured_row by name
    text = {}
    for jobs in (1, 2):
        measures.main([*folders, "-o", str(tmp_path / f"jobs{jobs}.csv"), "--jobs", str(jobs)])
        text[jobs] = (tmp_path / f"jobs{jobs}.csv").read_text()
    assert text[1] == text[2]
    lines = text[2].splitlines()
    assert [ln.split(",")[:2] for ln in lines[1:]] == [["friction-paper-mu0", "13"], ["friction-paper-mu0", "11"],
                                                       ["friction-paper-mu0", "12"], ["tumour-paper-mu200", "2"]]
    assert lines[1].split(",")[-1] == "130"     # seed 13's cpu_s
    with pytest.raises(SystemExit):
        measures.main([*folders, "-o", str(tmp_path / "x.csv"), "--jobs", "0"])


def test_update_merges_the_runs_measured_now_and_keeps_the_rest_as_written(tmp_path, monkeypatch):
    """measures.py --update: the committed CSV's rows of runs not measured now stay byte for
    byte; a run measured now replaces its row, and a run that stopped before and completes now
    leaves the stopped file; the rows come sorted by ensemble and seed, as a one-call measure of
    the folders in that order gives them. A file of other columns is refused by name."""
    import json
    ens = tmp_path / "friction-paper-mu0"
    def seed_run(seed, complete, error=None):
        (ens / f"seed-{seed}").mkdir(parents=True, exist_ok=True)
        (ens / f"seed-{seed}" / "run.json").write_text(json.dumps(
            {"complete": complete, "cpu_s": 10.0 * seed, **({"error": error} if error else {})}))
    def index(seeds, complete):
        (ens / "ensemble.json").write_text(json.dumps({"seeds": seeds, "complete": complete}))
    monkeypatch.setattr(measures, "measure", lambda folder, seed: {m: float(seed) for m in measures.MEASURES})
    out, stop = tmp_path / "m.csv", tmp_path / "s.csv"
    seed_run(13, True)
    seed_run(14, False, "ERROR: bond too long at step 900")
    index([13, 14], [13])
    measures.main([str(ens), "-o", str(out), "--stopped", str(stop)])
    # a committed row of a run whose folder is gone (another machine): kept as written
    lines = out.read_text().splitlines()
    lines.insert(1, "friction-paper-mu0,2," + ",".join(["0.123456789"] * len(measures.MEASURES)) + ",5")
    out.write_text("\n".join(lines) + "\n")
    seed_run(14, True)
    seed_run(15, True)
    index([13, 14, 15], [13, 14, 15])
    measures.main([str(ens), "-o", str(out), "--stopped", str(stop), "--update"])
    rows = out.read_text().splitlines()
    assert [r.split(",")[1] for r in rows[1:]] == ["2", "13", "14", "15"]
    assert rows[1].split(",")[2] == "0.123456789"          # kept as written, not reformatted
    assert rows[3].split(",")[2] == "14" and rows[3].split(",")[-1] == "140"
    assert stop.read_text().splitlines() == ["ensemble,seed,step,error"]   # 14 completed since
    # the same rows as one measure of the folder, after the kept one
    measures.main([str(ens), "-o", str(tmp_path / "one.csv")])
    assert rows[2:] == (tmp_path / "one.csv").read_text().splitlines()[1:]
    # --seed measures that seed alone: its row is replaced, the others stay as written even
    # when the folder would measure them otherwise now
    before = out.read_text()
    seed_run(16, False, "ERROR: Out of range atoms at step 70")
    index([13, 14, 15, 16], [13, 14, 15])
    monkeypatch.setattr(measures, "measure", lambda folder, seed: {m: 2.0 * seed for m in measures.MEASURES})
    measures.main([str(ens), "--seed", "15", "-o", str(out), "--stopped", str(stop), "--update"])
    after = out.read_text().splitlines()
    assert [r.split(",")[2] for r in after[1:]] == ["0.123456789", "13", "14", "30"]
    assert after[:4] == before.splitlines()[:4]
    assert stop.read_text().splitlines() == ["ensemble,seed,step,error"]    # 16 not named: not measured
    measures.main([str(ens), "--seed", "16", "-o", str(out), "--stopped", str(stop), "--update"])
    assert stop.read_text().splitlines()[1].startswith("friction-paper-mu0,16,70,")
    assert out.read_text().splitlines() == after
    with pytest.raises(SystemExit):     # a seed no folder runs is refused (argparse names it)
        measures.main([str(ens), "--seed", "99", "-o", str(out), "--update"])
    assert out.read_text().splitlines() == after
    bad = tmp_path / "bad.csv"
    bad.write_text("ensemble,seed,living\nfriction-paper-mu0,1,3\n")
    with pytest.raises(SystemExit, match="-o .*bad.csv: its columns are not this version's"):
        measures.main([str(ens), "-o", str(bad), "--update"])
    assert bad.read_text() == "ensemble,seed,living\nfriction-paper-mu0,1,3\n"   # nothing lost
