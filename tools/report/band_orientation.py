#!/usr/bin/env python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Orientation of cells in a band scene (examples/tumour/in.interface): the experiment behind
the orientation claim's reason in examples/STUDY-growth-law.md, section 8 (the paper's soft cells
oriented perpendicular to a stiff/soft interface; ours random at the tumour's).

    PYTHONPATH=tools /usr/bin/python3 tools/report/band_orientation.py RUN [RUN ...] \\
        [--frames -5:] [--width 10] [--markdown]

RUN: a folder with the beads.dump.gz of an in.interface run (a band of cells between two
flat walls at the box's y edges, periodic along x, so every interface the band has with
other cells runs along x). For the living cells of each type, pooled over --frames, by the
distance of the cell's centroid from the tissue's mid-plane y = 0 in bins of --width um, it
prints the cells, the mean angle of the long axis to the y axis (0 = along y, perpendicular
to the band's interfaces; 45 = random; 90 = along the interfaces), its standard error, the
order parameter <cos 2 angle> (1 all along y, 0 isotropic) and the mean aspect ratio. The
angle is taken against the fixed y axis, not against a normal estimated from the nearest
bead of another type, so a one-type tissue in the same box (the control) is measured the
same way as the band.
"""
import argparse
import sys
from pathlib import Path

import numpy as np

from epicell2d import columns, dumps, orientation, tissue

ALIVE = columns.cell("alive")    # tissue.lmp's per-bead dump: compute epicell/cell's alive flag


def cell_rows(frame):
    """Per living cell of one frame: type, |y| of the centroid from the mid-plane, the long
    axis's angle to the y axis (deg, in [0, 90]) and the aspect ratio sqrt(l1 / l2)."""
    cells = tissue.build_cells(frame, average=(ALIVE,) if ALIVE in frame.columns else ())
    alive = tissue.alive_mask(cells, ALIVE if ALIVE in cells.values else None)
    axis, anisotropy = orientation.long_axes(cells)
    # long axis at angle a from +x: its angle to the y axis is 90 - |a| (a in (-90, 90])
    to_y = 90.0 - np.abs(np.degrees(axis))
    aspect = np.sqrt((1.0 + anisotropy) / np.maximum(1.0 - anisotropy, 1e-12))
    y = np.abs(cells.centroid[:, 1] - 0.5 * (cells.box.lo[1] + cells.box.hi[1]))
    return {"type": cells.type[alive], "y": y[alive], "angle": to_y[alive], "aspect": aspect[alive]}


def pooled(run, frames):
    rows = [cell_rows(f) for f in dumps.read_dump(Path(run) / "beads.dump.gz", dumps.parse_selection(frames))]
    if not rows:
        raise SystemExit(f"band_orientation: no frame {frames} in {run}/beads.dump.gz")
    return {k: np.concatenate([r[k] for r in rows]) for k in rows[0]}, len(rows)


def table(cells, width):
    """Per type and mid-plane distance bin: the measures the module docstring lists."""
    out = []
    for t in np.unique(cells["type"]):
        pick = cells["type"] == t
        y, angle, aspect = cells["y"][pick], cells["angle"][pick], cells["aspect"][pick]
        for lo in width * np.arange(int(np.floor(y.max() / width)) + 1):
            inside = (y >= lo) & (y < lo + width)
            n = int(inside.sum())
            if n == 0:
                continue
            a = angle[inside]
            out.append({"type": int(t), "lo": lo, "hi": lo + width, "n": n, "angle": a.mean(),
                        "sem": a.std(ddof=1) / np.sqrt(n) if n > 1 else float("nan"),
                        "order": np.mean(np.cos(2.0 * np.radians(a))), "aspect": aspect[inside].mean()})
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--frames", default="-5:", help="frames pooled (dumps' selection; default the last 5)")
    ap.add_argument("--width", type=float, default=10.0, help="bin width in um (default 10, about a cell row)")
    ap.add_argument("--markdown", action="store_true", help="a Markdown table instead of text")
    args = ap.parse_args(argv)
    if args.markdown:
        print("| run | type | distance from the mid-plane (um) | cells | angle to y (deg) | "
              "order <cos 2a> | aspect ratio |")
        print("| --- | --- | --- | --- | --- | --- | --- |")
    for run in args.runs:
        cells, nframes = pooled(run, args.frames)
        if not args.markdown:
            print(f"{run}: {nframes} frames, living cells pooled")
        for r in table(cells, args.width):
            kind = {1: "stiff", 2: "soft"}.get(r["type"], f"type {r['type']}")
            where = f"{r['lo']:g}-{r['hi']:g}"
            if args.markdown:
                print(f"| {run} | {kind} | {where} | {r['n']} | {r['angle']:.0f} +- {r['sem']:.0f} | "
                      f"{r['order']:+.2f} | {r['aspect']:.2f} |")
            else:
                print(f"  {kind:6s} |y| {where:>7s} um: n={r['n']:4d}  angle to y {r['angle']:5.1f} "
                      f"+- {r['sem']:4.1f} deg  order {r['order']:+.2f}  aspect {r['aspect']:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
