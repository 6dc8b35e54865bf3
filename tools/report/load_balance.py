#!/usr/bin/python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Why a cell type carries the contact load it does: the load per membrane length q (the sum of
a cell's contact forces over its perimeter, nN/um) against what the cell's own balance
gives when its whole membrane is in contact,

    q = P - 2 pi T / L,   T = K l0 eps   (the membrane tension, eps its mean bond strain)

(the contact pressure is P - T kappa along the membrane, and the curvature of any closed
ring integrates to 2 pi). A stiff membrane of the same strain holds four times the tension,
so at one P the stiff cells carry less, unless they are compressed (eps < 0).

    PYTHONPATH=tools /usr/bin/python3 tools/report/load_balance.py RUN_DIR [...] [-o FILE.csv]

Each run folder needs cells.dump.gz and its parameter file (epicell2d.params in the run's
ensemble folder, else potentials/epicell2d.params). Per run and type: the living cells with
contacts, the medians of q and of the balance's q, of P, of T, of the strain, of the
perimeter and of the area.
"""
import argparse
import math
import sys
from pathlib import Path

import numpy as np

from epicell2d import columns, dumps
from epicell2d.paramfile import cell_values
from epicell2d.report import write_rows
from epicell2d.celltypes import SOFT, STIFF

ROOT = Path(__file__).resolve().parents[2]
NAMES = {STIFF: "stiff", SOFT: "soft"}


def rest_length(values, name):
    if (name, "l0") in values:
        return values[(name, "l0")]
    return 2.0 * values[(name, "radius")] * math.sin(math.pi / values[(name, "beads")])


def balance(folder):
    folder = Path(folder)
    params = folder.parent / "epicell2d.params"
    values = cell_values(params if params.exists() else ROOT / "potentials" / "epicell2d.params")
    c = columns.named(next(dumps.read_local(folder / "cells.dump.gz", -1)).columns, "cell", columns.CELL)
    types = np.asarray(c["type"], int)
    keep = (np.asarray(c["alive"]) > 0) & (np.asarray(c["contacts"], float) > 0)
    rows = []
    for t, name in NAMES.items():
        m = keep & (types == t)
        if not m.any():
            continue
        L = np.asarray(c["perimeter"], float)[m]
        eps = np.asarray(c["strain"], float)[m]
        P = np.asarray(c["pressure"], float)[m]
        tension = values[(name, "K")] * rest_length(values, name) * eps
        q = np.asarray(c["ftotal"], float)[m] / L
        rows.append({"run": str(folder), "type": name, "cells": int(m.sum()),
                     "q": float(np.median(q)), "q_balance": float(np.median(P - 2 * math.pi * tension / L)),
                     "P": float(np.median(P)), "T": float(np.median(tension)), "strain": float(np.median(eps)),
                     "perimeter": float(np.median(L)),
                     "area": float(np.median(np.asarray(c["area"], float)[m]))})
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("-o", "--output")
    args = ap.parse_args(argv)
    rows = [r for run in args.runs for r in balance(run)]
    print("run type cells | q (nN/um) | P - 2 pi T / L | P | T (nN) | strain   (medians)")
    for r in rows:
        print(f"{r['run']} {r['type']} {r['cells']} | {r['q']:.1f} | {r['q_balance']:.1f} | {r['P']:.1f} | "
              f"{r['T']:.1f} | {r['strain']:.3f}")
    if args.output:
        write_rows(args.output, rows)
        print(f"load_balance: {len(rows)} rows -> {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
