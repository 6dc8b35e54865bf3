#!/usr/bin/python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Distances between finished scene runs on what the paper reports, as tools/bench/fidelity.py
measures them: living cells against time (largest relative gap), and the areas of living
cells and the contact forces of the last frame (two-sample Kolmogorov-Smirnov statistics),
with the KS value that sampling alone exceeds 5% of the time for those sample sizes.

    PYTHONPATH=tools tools/bench/compare_runs.py A B [C D ...] [--label NAME ...]

Each of A, B, ... is a run folder of examples/run.sh (log.lammps, cells.dump.gz,
contacts.dump.gz); the runs are compared in pairs (A with B, C with D, ...). Used for the
paper-size friction scene at two time steps (doc/performance.md).
"""
import argparse
import sys
from pathlib import Path

import numpy as np

from epicell2d import columns, dumps
from fidelity import distances


def load(folder):
    folder = Path(folder)
    thermo = dumps.read_log(folder / "log.lammps")[-1]
    cells = list(dumps.read_local(folder / "cells.dump.gz", -1))[0].columns
    contacts = list(dumps.read_local(folder / "contacts.dump.gz", -1))[0].columns
    alive = np.asarray(cells[columns.cell("alive")]) > 0
    return {"time": thermo["v_time"].tolist(), "living": thermo[columns.divide("living")].tolist(),
            "areas": np.asarray(cells[columns.cell("area")])[alive].tolist(),
            "forces": np.asarray(contacts[columns.contact("fmag")]).tolist()}


def ks_critical(n, m, alpha=0.05):
    """Two-sample KS statistic that equal distributions exceed with probability alpha."""
    c = np.sqrt(-0.5 * np.log(alpha / 2.0))
    return float(c * np.sqrt((n + m) / (n * m)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="+", help="run folders, compared in pairs")
    ap.add_argument("--label", nargs="*", default=None, help="a name per pair")
    args = ap.parse_args()
    if len(args.runs) % 2:
        sys.exit("compare_runs: give the run folders in pairs (A B [C D ...])")
    pairs = [(args.runs[k], args.runs[k + 1]) for k in range(0, len(args.runs), 2)]
    labels = args.label or [f"{Path(a).name} vs {Path(b).name}" for a, b in pairs]
    print("| pair | living at the end | count gap | areas KS (5% by chance) | forces KS (5% by chance) |")
    print("| --- | --- | --- | --- | --- |")
    for label, (a, b) in zip(labels, pairs):
        ra, rb = load(a), load(b)
        d = distances(ra, rb)
        na, nb = len(ra["areas"]), len(rb["areas"])
        fa, fb = len(ra["forces"]), len(rb["forces"])
        print(f"| {label} | {ra['living'][-1]:.0f} / {rb['living'][-1]:.0f} | {d['count']:.3f} | "
              f"{d['areas']:.3f} ({ks_critical(na, nb):.3f}) | "
              f"{d['forces']:.3f} ({ks_critical(fa, fb):.3f}) |")


if __name__ == "__main__":
    main()
