#!/usr/bin/env python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Screen death rules on finished runs: which living cells each rule would kill, and where.

    PYTHONPATH=tools /usr/bin/python3 tools/report/death_rules.py RUN_FOLDER [RUN_FOLDER ...] [-o table.md]

A RUN_FOLDER holds a scene's cells.dump.gz and contacts.dump.gz (examples/run.sh). For
every frame after the first and every living cell the script evaluates each rule's
measure from compute epicell/cell's rows: area, contact pressure (the sum of its contact
forces over its perimeter, `ftotal / perimeter`), mean membrane strain and aspect ratio.
A cell is marked when its measure stays beyond the threshold in consecutive frames for
the rule's dwell time (dwell 0: one frame). It prints, per rule and run, the marked stiff
and soft cells and how many of them touched a cell of the other type (the interface
where the paper sees its deaths: overrun stiff cells, Fig. 2b).

A screen, not a simulation: a marked cell lives on in the run, so later marks ignore the
space a death would free. It tells which rules can select which cells at all, which is
what choosing a rule and its threshold needs; the chosen rule then runs in the scenes
(fix epicell/divide: `Adeath`, `Pdeath` and `dwell`).
"""
import argparse
from pathlib import Path

import numpy as np

from epicell2d import columns, dumps
from epicell2d.celltypes import SOFT, STIFF

# rule name -> (measure, comparison, thresholds)
RULES = {
    "area below A (um^2)": ("area", np.less, (30.0, 40.0)),
    "contact pressure above P (nN/um)": ("pressure", np.greater, (80.0, 84.0, 86.0, 88.0)),
    "mean membrane strain below S": ("strain", np.less, (0.0, 0.05)),
    "aspect ratio above X": ("aspect", np.greater, (2.0, 2.5)),
}
DWELLS = (0.0, 100.0, 300.0)    # us


def frames_of(folder, dt=0.005):
    """Per frame after the first: time and per-cell measures of the living cells."""
    out = []
    cells = dumps.read_local(folder / "cells.dump.gz")
    contacts = dumps.read_local(folder / "contacts.dump.gz")
    for k, (c, q) in enumerate(zip(cells, contacts)):
        if k == 0:    # the starting cells: at rest, no contact tally history
            continue
        col = {name: np.asarray(v) for name, v in columns.named(c.columns, "cell", columns.CELL).items()}
        ids = col["id"].astype(int)
        types = col["type"].astype(int)
        type_of = dict(zip(ids.tolist(), types.tolist()))
        a = np.asarray(q.columns[columns.contact("a")]).astype(int)
        b = np.asarray(q.columns[columns.contact("b")]).astype(int)
        mixed = [x != y for x, y in zip((type_of.get(i, 0) for i in a.tolist()),
                                        (type_of.get(j, 0) for j in b.tolist()))]
        interface = set(a[mixed].tolist()) | set(b[mixed].tolist())
        alive = col["alive"] > 0
        out.append({"time": c.timestep * dt, "id": ids[alive], "type": types[alive],
                    "interface": np.array([i in interface for i in ids[alive].tolist()], bool),
                    "area": col["area"][alive], "strain": col["strain"][alive],
                    "aspect": col["aspect"][alive],
                    "pressure": (col["ftotal"] / col["perimeter"])[alive]})
    return out


def screen(frames, measure, compare, threshold, dwell):
    """Marked cells: id -> (type, at the interface when marked)."""
    if len(frames) < 2:
        return {}
    interval = frames[1]["time"] - frames[0]["time"]
    need = int(round(dwell / interval)) + 1
    streak, marked = {}, {}
    for f in frames:
        hit = compare(f[measure], threshold)
        for cell, h, t, at in zip(f["id"].tolist(), hit.tolist(), f["type"].tolist(), f["interface"].tolist()):
            streak[cell] = streak.get(cell, 0) + 1 if h else 0
            if streak[cell] >= need and cell not in marked:
                marked[cell] = (t, at)
    return marked


def describe(marked):
    v = list(marked.values())
    stiff = [at for t, at in v if t == STIFF]
    soft = [at for t, at in v if t == SOFT]
    return f"{len(stiff)} ({sum(stiff)}) / {len(soft)} ({sum(soft)})"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", type=Path)
    ap.add_argument("-o", "--output", help="also write the table (markdown) here")
    args = ap.parse_args(argv)
    runs = {str(r): frames_of(r) for r in args.runs}
    header = ["rule", "threshold", "dwell (us)"] + [
        f"{r}: stiff (at interface) / soft (at interface)" for r in runs]
    lines = ["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
    for rule, (measure, compare, thresholds) in RULES.items():
        for threshold in thresholds:
            for dwell in DWELLS:
                cells = [describe(screen(f, measure, compare, threshold, dwell)) for f in runs.values()]
                lines.append(f"| {rule} | {threshold:g} | {dwell:g} | " + " | ".join(cells) + " |")
    living = [f"{r}: {len(f[-1]['id'])} living cells at {f[-1]['time']:.0f} us, "
              f"{len(f)} frames every {f[1]['time'] - f[0]['time']:g} us" for r, f in runs.items() if len(f) > 1]
    text = "\n".join(lines + [""] + living) + "\n"
    print(text)
    if args.output:
        Path(args.output).write_text(text)


if __name__ == "__main__":
    main()
