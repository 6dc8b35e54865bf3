#!/usr/bin/python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The measures the verdict rules name (examples/verdicts/rules.json), one value each per
run, from the run's last frame:

    PYTHONPATH=tools /usr/bin/python3 tools/report/measures.py ENSEMBLE_DIR [...] -o FILE.csv

For every seed folder of each ensemble (tools/report/ensemble.py) it writes one row: the
ensemble, the seed, and each measure. The CSV is small and is committed: it is what the
verdicts are computed from (tools/report/verdicts_report.py), while the dumps stay out of
the repository.

  living        living cells at the end (fix epicell/divide's count)
  soft_living   living soft cells at the end
  stiff_living  living stiff cells at the end
  porosity      1 - (area of the living and dead cells) / (area of the beads' convex hull)
  soft_matrix   share of the living soft cells in the largest connected group of living soft
                cells, connected through contacts between them (dead cells are no bridge)
  stiff_matrix  the same for the living stiff cells
  stiff_clustering  the share of the stiff cells' contacts (between living cells) that are
                stiff-stiff, over the same share with the types shuffled among the same
                living cells, minus 1: above 0, stiff cells touch each other more than chance
  shuffled_stiff_clustering  the same with the types shuffled first (the control: its
                expectation is 0)
  stiff_force_excess  the mean per-cell contact force (compute epicell/cell's fmean) of the
                living stiff cells with contacts over that of the living soft ones, minus 1
  shuffled_force_excess  the same with the types shuffled once among those cells (the
                control: its expectation is 0)

The shuffles are seeded by the run's seed (the chance share averages 200 of them), so each
run's values are reproducible.
"""
import argparse
import csv
import json
import sys
from pathlib import Path

import numpy as np

from epicell2d import columns, dumps
from epicell2d.celltypes import SOFT, STIFF
from epicell2d.contacts import components

MEASURES = ("living", "soft_living", "stiff_living", "porosity", "soft_matrix", "stiff_matrix",
            "stiff_clustering", "shuffled_stiff_clustering", "stiff_force_excess",
            "shuffled_force_excess")
SHUFFLES = 200


def largest_share(ids, a, b):
    """Share of `ids` in their largest group connected by the contact pairs (a, b) between
    two of them; nan without ids."""
    if len(ids) == 0:
        return float("nan")
    return float(components(ids, np.asarray(a), np.asarray(b))[0] / len(set(int(i) for i in ids)))


def stiff_contact_share(stiff, a, b):
    """Share of the contacts with a stiff cell at one end that have stiff cells at both
    (`stiff`: a set of cell IDs); nan without such contacts."""
    sa = np.array([int(x) in stiff for x in a], bool)
    sb = np.array([int(x) in stiff for x in b], bool)
    touching = sa | sb
    return float((sa & sb).sum() / touching.sum()) if touching.any() else float("nan")


def clustering(ids, is_stiff, a, b, rng):
    """stiff_contact_share over its mean with the types shuffled among `ids`, minus 1."""
    share = stiff_contact_share(set(ids[is_stiff].tolist()), a, b)
    chance = np.mean([stiff_contact_share(set(ids[rng.permutation(is_stiff)].tolist()), a, b)
                      for _ in range(SHUFFLES)])
    return share / chance - 1.0 if chance > 0 else float("nan")


def force_excess(force, is_stiff):
    soft = force[~is_stiff]
    return float(force[is_stiff].mean() / soft.mean() - 1.0) if is_stiff.any() and soft.size and \
        soft.mean() > 0 else float("nan")


def hull_area(xy):
    from scipy.spatial import ConvexHull
    return float(ConvexHull(xy).volume)


def measure(folder, seed=0):
    """The measures of one run folder (cells.dump.gz, contacts.dump.gz, beads.dump.gz and
    its log); `seed` seeds the shuffles."""
    folder = Path(folder)
    # the last frame of each (select -1, as the dump readers take it)
    cells = next(dumps.read_local(folder / "cells.dump.gz", -1)).columns
    contacts = next(dumps.read_local(folder / "contacts.dump.gz", -1)).columns
    beads = next(dumps.read_dump(folder / "beads.dump.gz", -1)).columns
    c = columns.named(cells, "cell", columns.CELL)
    ids, types = np.asarray(c["id"], int), np.asarray(c["type"], int)
    alive, area = np.asarray(c["alive"]) > 0, np.asarray(c["area"], float)
    a = np.asarray(contacts[columns.contact("a")], int)
    b = np.asarray(contacts[columns.contact("b")], int)
    xy = np.column_stack([beads["xu"], beads["yu"]])
    out = {
        "living": int(alive.sum()),
        "soft_living": int((alive & (types == SOFT)).sum()),
        "stiff_living": int((alive & (types == STIFF)).sum()),
        "porosity": 1.0 - float(area.sum()) / hull_area(xy),
        "soft_matrix": largest_share(ids[alive & (types == SOFT)], a, b),
        "stiff_matrix": largest_share(ids[alive & (types == STIFF)], a, b),
    }
    # contacts between living cells only, and the living cells' types
    living_ids = set(ids[alive].tolist())
    keep = np.array([int(p) in living_ids and int(q) in living_ids for p, q in zip(a, b)], bool)
    la, lb = a[keep], b[keep]
    lid, lstiff = ids[alive], types[alive] == STIFF
    rng = np.random.default_rng(seed)
    out["stiff_clustering"] = clustering(lid, lstiff, la, lb, rng)
    shuffled = rng.permutation(lstiff)
    out["shuffled_stiff_clustering"] = clustering(lid, shuffled, la, lb, rng)
    fmean = np.asarray(c["fmean"], float)[alive]
    touching = np.asarray(c["contacts"], float)[alive] > 0
    out["stiff_force_excess"] = force_excess(fmean[touching], lstiff[touching])
    # one random labelling, as the observed one is: a draw of the null, with its spread
    out["shuffled_force_excess"] = force_excess(fmean[touching], rng.permutation(lstiff[touching]))
    # the count the run itself printed, as a check on the frame read
    log = folder / "log.log" if (folder / "log.log").exists() else folder / "log.lammps"
    thermo = dumps.read_log(log)[-1]
    printed = int(thermo[columns.divide("living")][-1])
    if printed != out["living"]:
        raise SystemExit(f"measures: {folder}: the last frame has {out['living']} living cells, "
                         f"the log's last thermo line {printed}: the last frame is not the run's end (the dump "
                         f"interval must divide the run's steps: ensemble.py --var every 3500 for "
                         f"the quick and paper scenes)")
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("ensembles", nargs="+", help="ensemble folders of tools/report/ensemble.py")
    ap.add_argument("-o", "--output", required=True, help="the CSV to write")
    args = ap.parse_args(argv)
    rows = []
    for ens in map(Path, args.ensembles):
        index = json.loads((ens / "ensemble.json").read_text())
        name = ens.name
        for seed in index["complete"]:
            row = {"ensemble": name, "seed": seed, **measure(ens / f"seed-{seed}", seed)}
            record = json.loads((ens / f"seed-{seed}" / "run.json").read_text())
            row["cpu_s"] = record["cpu_s"]
            rows.append(row)
    with open(args.output, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["ensemble", "seed", *MEASURES, "cpu_s"])
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})
    print(f"measures: {len(rows)} runs of {len(args.ensembles)} ensembles -> {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
