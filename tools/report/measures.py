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
"""
import argparse
import csv
import json
import sys
from pathlib import Path

import numpy as np

from epicell2d import columns, dumps
from epicell2d.celltypes import SOFT, STIFF

MEASURES = ("living", "soft_living", "stiff_living", "porosity", "soft_matrix", "stiff_matrix")


def last(frames):
    out = None
    for out in frames:
        pass
    return out


def largest_share(ids, a, b):
    """Share of `ids` in their largest group connected by the contact pairs (a, b) between
    two of them; nan without ids."""
    if len(ids) == 0:
        return float("nan")
    parent = {int(i): int(i) for i in ids}

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    for p, q in zip(np.asarray(a, int), np.asarray(b, int)):
        if p in parent and q in parent:
            parent[find(p)] = find(q)
    sizes = np.unique([find(i) for i in parent], return_counts=True)[1]
    return float(sizes.max() / len(parent))


def hull_area(xy):
    from scipy.spatial import ConvexHull
    return float(ConvexHull(xy).volume)


def measure(folder):
    """The measures of one run folder (cells.dump.gz, contacts.dump.gz, beads.dump.gz and
    its log)."""
    folder = Path(folder)
    cells = last(dumps.read_local(folder / "cells.dump.gz")).columns
    contacts = last(dumps.read_local(folder / "contacts.dump.gz")).columns
    beads = last(dumps.read_dump(folder / "beads.dump.gz")).columns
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
            row = {"ensemble": name, "seed": seed, **measure(ens / f"seed-{seed}")}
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
