#!/usr/bin/env python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The area distribution of a tissue's living cells by their age: the experiment behind the
area claim's reason in examples/STUDY-growth-law.md, section 7 (the paper's peak just below A_div
against ours well below it, because most living cells are young).

    PYTHONPATH=tools /usr/bin/python3 tools/report/area_by_age.py LINEAGE_DUMP \\
        [--dt 0.005] [--cycle 70] [--adiv 100] [--markdown]

LINEAGE_DUMP: a `dump custom` frame with the columns id mol type, fix epicell/divide's
per-atom birth step and alive flag and compute epicell/cell's per-atom area
(epicell2d.columns: divide("birth", per_atom=True), divide("alive", per_atom=True),
cell("area", ID)), e.g. written after a scene by

    compute agecell all epicell/cell pressure p lineage div
    dump lineage all custom 1 lineage.dump id mol type <those three columns>
    run 0

Per age class (in division cycles since the cell's birth; cells of the starting tissue
count from step 0) it prints the living cells, their share, the mode of their areas (5 um^2
bins), the median and the share above 0.8 A_div; then the same for all living cells.
"""
import argparse
import sys

import numpy as np

from epicell2d import columns, dumps

CLASSES = [(0.0, 0.25), (0.25, 0.5), (0.5, 1.0), (1.0, 2.0), (2.0, np.inf)]


def column(frame, prefix, table, name):
    """The one column of ``table`` named ``name`` under any fix (prefix f_) or compute (c_)
    ID: whichever prefix_ID[k] the dump holds, k from the schema."""
    k = columns.index(table, name)
    names = [n for n in frame.columns if n.startswith(prefix) and n.endswith(f"[{k}]")]
    if len(names) != 1:
        raise SystemExit(f"area_by_age: want one column {prefix}*[{k}] ({name}), the dump has "
                         f"{sorted(frame.columns)}")
    return frame.columns[names[0]]


def cells_of(frame):
    """Per cell (one row per molecule ID): type, birth step, alive, area."""
    mol = frame.columns["mol"]
    _, first = np.unique(mol, return_index=True)
    return {"type": frame.columns["type"][first],
            "birth": column(frame, "f_", columns.DIVIDE_ATOM, "birth")[first],
            "alive": column(frame, "f_", columns.DIVIDE_ATOM, "alive")[first] > 0.5,
            "area": column(frame, "c_", columns.CELL, "area")[first]}


def mode(areas, width=5.0):
    if len(areas) == 0:
        return float("nan")
    bins = np.floor(areas / width)
    values, counts = np.unique(bins, return_counts=True)
    return float(values[np.argmax(counts)] * width)


def rows(cells, step, dt, cycle, adiv):
    alive = cells["alive"]
    age = (step - cells["birth"][alive]) * dt / cycle
    area = cells["area"][alive]
    out = []
    for lo, hi in CLASSES + [(0.0, np.inf)]:
        pick = (age >= lo) & (age < hi)
        a = area[pick]
        label = "all living cells" if (lo, hi) == (0.0, np.inf) else \
            (f"{lo:g}-{hi:g} cycles" if np.isfinite(hi) else f"over {lo:g} cycles")
        out.append({"class": label, "cells": int(pick.sum()), "share": pick.mean() if len(pick) else 0.0,
                    "mode": mode(a), "median": float(np.median(a)) if len(a) else float("nan"),
                    "above": float(np.mean(a > 0.8 * adiv)) if len(a) else float("nan")})
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dump")
    ap.add_argument("--dt", type=float, default=0.005, help="time step (us)")
    ap.add_argument("--cycle", type=float, default=70.0, help="the division cycle (us)")
    ap.add_argument("--adiv", type=float, default=100.0, help="the division area (um^2)")
    args = ap.parse_args(argv)
    frame = list(dumps.read_dump(args.dump))[-1]
    cells = cells_of(frame)
    table = rows(cells, frame.timestep, args.dt, args.cycle, args.adiv)
    print(f"{args.dump}: step {frame.timestep}, {int(cells['alive'].sum())} living cells "
          f"({len(cells['alive'])} in all); ages in cycles of {args.cycle:g} us")
    print("| age since birth | living cells | share | area mode (um^2) | median | above 0.8 A_div |")
    print("| --- | --- | --- | --- | --- | --- |")
    for r in table:
        print(f"| {r['class']} | {r['cells']} | {100 * r['share']:.0f}% | {r['mode']:g}-{r['mode'] + 5:g} "
              f"| {r['median']:.1f} | {100 * r['above']:.0f}% |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
