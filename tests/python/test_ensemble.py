# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""tools/report/ensemble.py: a scene over seeds, each seed its own placement and division
planes, resumable, with the CPU time of each run."""
import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

import reporttools

ROOT = Path(__file__).resolve().parents[2]
ensemble = reporttools.load("ensemble")
measures = reporttools.load("measures")


def test_seeds_differ_resume_and_are_timed(tmp_path, capsys):
    if not (os.environ.get("EPICELL_LMP") and os.environ.get("EPICELL_PLUGIN")):
        pytest.skip("EPICELL_LMP / EPICELL_PLUGIN not set (run through ctest)")
    out = tmp_path / "ens"
    # 4200 steps with a frame every 2100: the last frame is the run's end
    argv = ["mixture", "--seeds", "2", "--var", "cycles", "0.3", "--var", "every", "2100",
            "--out", str(out), "--jobs", "2"]
    assert ensemble.main(argv) == 0
    runs = [json.loads((out / f"seed-{s}" / "run.json").read_text()) for s in (1, 2)]
    for r in runs:
        assert r["complete"] and r["steps"] == 4200 and r["cpu_s"] > 0 and r["peak_rss_mb"] > 1
        assert r["placement"] == "seeded"
    cells = [(out / f"seed-{s}" / "cells.data").read_text().split("Atoms", 1)[1] for s in (1, 2)]
    assert cells[0] != cells[1], "each seed places its own cells"
    assert (runs[0]["living"], runs[0]["divisions"]) != (runs[1]["living"], runs[1]["divisions"]) \
        or runs[0]["wall_s"] != runs[1]["wall_s"]
    index = json.loads((out / "ensemble.json").read_text())
    assert index["complete"] == [1, 2]
    # resumable: a third seed runs, the first two are taken as done
    capsys.readouterr()
    assert ensemble.main(argv[:2] + ["3"] + argv[3:]) == 0
    said = capsys.readouterr().out
    assert said.count("done before") == 2 and "seed 3: complete" in said
    # the per-seed measures of the verdict rules, one row per seed, from the last frames
    table = tmp_path / "m.csv"
    assert measures.main([str(out), "-o", str(table)]) == 0
    import csv
    rows = list(csv.DictReader(open(table)))
    assert [int(r["seed"]) for r in rows] == [1, 2, 3]
    for r in rows:
        record = json.loads((out / f"seed-{r['seed']}" / "run.json").read_text())
        assert int(r["living"]) == record["living"]
        assert int(r["soft_living"]) + int(r["stiff_living"]) == record["living"]
        assert 0.0 < float(r["soft_matrix"]) <= 1.0 and 0.0 < float(r["stiff_matrix"]) <= 1.0
        assert -0.5 < float(r["porosity"]) < 1.0
    # a later run of more seeds joins the folder's index; other settings are refused
    assert ensemble.main(["mixture", "--first-seed", "4", "--seeds", "1"] + argv[3:]) == 0
    assert json.loads((out / "ensemble.json").read_text())["complete"] == [1, 2, 3, 4]
    with pytest.raises(SystemExit, match="other settings"):
        ensemble.main(argv + ["--mu", "200"])
    # the twin of seed 1 (--stream 1): its placement, other division planes
    twin = tmp_path / "twin"
    assert ensemble.main(["mixture", "--seeds", "1", "--stream", "1"] + argv[3:-4] + ["--out", str(twin)]) == 0
    record = json.loads((twin / "seed-1" / "run.json").read_text())
    assert record["stream"] == 1 and record["variables"]["seed"] == str(1 + ensemble.STREAM_STRIDE)
    body = lambda d: (d / "seed-1" / "cells.data").read_text().split("\n", 1)[1]    # the title names the file
    assert body(twin) == body(out)
    import gzip
    last = lambda d: gzip.decompress((d / "seed-1" / "beads.dump.gz").read_bytes()).decode().rsplit("ITEM: TIMESTEP", 1)[1]
    assert last(twin) != last(out), "the twin divides along other planes"
    assert json.loads((twin / "ensemble.json").read_text())["stream"] == 1
    with pytest.raises(SystemExit, match="other settings"):       # a stream's folder is its own
        ensemble.main(["mixture", "--seeds", "1"] + argv[3:-4] + ["--out", str(twin)])
    assert ensemble.folder_name("friction", "paper", 0.0, "paper", stream=1) == "friction-paper-mu0-stream1"


def test_a_seeds_placement_is_the_scenes_own_with_that_seed(tmp_path):
    """ensemble.PLACED repeats examples/data/make.sh's arguments: with make.sh's seed (4) it
    writes the committed starting cells, bead for bead."""
    import gzip
    for size in ("quick", "paper"):
        made = ensemble.placement("mixture", size, 4, tmp_path).read_text()
        committed = gzip.decompress((ROOT / "examples" / "data" / f"mixture-{size}.data.gz")
                                    .read_bytes()).decode()
        assert made.split("\n", 1)[1] == committed.split("\n", 1)[1], size


def test_the_tumours_one_type_tissues_are_its_committed_cells_of_one_type(tmp_path):
    """ensemble.COMMITTED repeats make.sh's tumour arguments: they write the committed cells
    bead for bead; --tissue soft / stiff writes the same beads, bonds and molecules with every
    atom and bond of one type; the mixture keeps the committed file (no data written)."""
    import gzip
    def sections(text):
        """(the header after its first line, the atom rows, the bond rows): the numeric rows only"""
        body = text.split("\n", 1)[1]
        head, atoms = body.split("Atoms", 1)
        atoms, bonds = atoms.split("Bonds", 1)
        rows = lambda part: [line.split() for line in part.splitlines() if line.strip() and line.split()[0].isdigit()]
        return head, rows(atoms), rows(bonds)
    for size in ("quick", "paper"):
        committed = gzip.decompress((ROOT / "examples" / "data" / f"tumour-{size}.data.gz").read_bytes()).decode()
        assert ensemble.placement("tumour", size, 3, tmp_path) is None
        args = ensemble.COMMITTED[("tumour", size)]
        subprocess.run(["/usr/bin/python3", str(ROOT / "tools" / "epicell-cells"), "data", *args,
                        "-o", str(tmp_path / "made.data")], check=True, capture_output=True)
        assert (tmp_path / "made.data").read_text().split("\n", 1)[1] == committed.split("\n", 1)[1], size
        head, atoms, bonds = sections(committed)
        assert len(atoms) == len(bonds) == int(head.split(" atoms")[0].split()[-1])
        for tissue, kind in (("soft", "2"), ("stiff", "1")):
            folder = tmp_path / f"{size}-{tissue}"
            folder.mkdir()
            # the seed does not move the committed cells' beads
            one_head, one_atoms, one_bonds = sections(ensemble.placement("tumour", size, 3, folder, tissue).read_text())
            assert one_head == head, (size, tissue)
            assert {a[2] for a in one_atoms} == {b[1] for b in one_bonds} == {kind}, (size, tissue)
            strip = lambda rows, k: [r[:k] + r[k + 1:] for r in rows]
            assert strip(one_atoms, 2) == strip(atoms, 2) and strip(one_bonds, 1) == strip(bonds, 1)
    assert ensemble.folder_name("tumour", "paper", 0.0, "paper", "stiff") == "tumour-paper-mu0-stiff"


def test_soft_tissue_and_set_parameters(tmp_path):
    """--tissue soft places the same cells all soft; --set writes a parameter file with the
    value for both types and refuses a key the file lacks."""
    mixed = ensemble.placement("friction", "quick", 3, tmp_path)
    (tmp_path / "soft").mkdir()
    soft = ensemble.placement("friction", "quick", 3, tmp_path / "soft", "soft")

    def types(path):
        body = path.read_text().split("Atoms", 1)[1].split("Bonds", 1)[0]
        return {int(line.split()[2]) for line in body.strip().splitlines()[1:] if line.strip()}
    assert types(mixed) == {1, 2} and types(soft) == {2}
    (tmp_path / "stiff").mkdir()
    assert types(ensemble.placement("friction", "quick", 3, tmp_path / "stiff", "stiff")) == {1}
    # a scene whose cells are committed and have no one-type layout
    with pytest.raises(SystemExit, match="keeps its committed cells"):
        ensemble.placement("interface", "quick", 3, tmp_path, "soft")
    path = ensemble.parameter_file([("Adiv", "150")], tmp_path)
    values = [line.split()[:4] for line in path.read_text().splitlines() if line.startswith("cell")]
    assert sorted(v[1] for v in values if v[2] == "Adiv") == ["soft", "stiff"]
    assert all(v[3] == "150" for v in values if v[2] == "Adiv")
    # every other value unchanged
    before = [line for line in ensemble.PARAMS.read_text().splitlines() if line.startswith("cell") and " Adiv " not in line]
    assert all(line in path.read_text().splitlines() for line in before)
    with pytest.raises(SystemExit, match="no cell value 'Advi'"):
        ensemble.parameter_file([("Advi", "150")], tmp_path)
    assert ensemble.folder_name("friction", "quick", 0.0, "paper", "soft", [("Adiv", "150")]) == \
        "friction-quick-mu0-soft-adiv150"


def test_set_radius_places_the_cells_at_that_radius(tmp_path):
    """--set radius R: the starting cells are rings of rest radius R, placed in a disc scaled
    by R / 4 um (the same packing as the scene's), so that they start at rest."""
    path = ensemble.placement("mixture", "quick", 3, tmp_path, radius=5.0)
    body = path.read_text().split("Atoms", 1)[1].split("\n", 1)[1].split("Bonds", 1)[0]
    rows = np.array([[float(v) for v in line.split()[:6]] for line in body.strip().splitlines() if line.strip()])
    mol, x, y = rows[:, 1].astype(int), rows[:, 3], rows[:, 4]
    for m in np.unique(mol):
        k = mol == m
        r = np.hypot(x[k] - x[k].mean(), y[k] - y[k].mean())
        assert np.allclose(r, 5.0, rtol=1e-6), m
    centres = np.array([[x[mol == m].mean(), y[mol == m].mean()] for m in np.unique(mol)])
    assert np.hypot(*centres.T).max() <= 34.0 * 5.0 / 4.0
