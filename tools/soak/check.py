#!/usr/bin/env python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Invariants of a grown tissue in a LAMMPS data file written by write_data with the
EpiCell2D fixes (atom_style bond, newton_bond on), for tools/soak/soak.sh:

  check.py FILE.data [--counts COUNTS.txt] [--same-as OTHER.data] [--beads 76]

- atom IDs unique, as many as the header says; every cell (molecule ID > 0) has N beads
  with one consecutive block of tags and N bonds, bead t bonded to its ring successor;
- every cell counter-clockwise (positive area);
- living and dead cells (the EpiCellState alive column) equal the fix's own counts
  (COUNTS.txt: "living dead" printed by the run at the same step);
- no bead of a living cell lies inside another living cell;
- with --same-as: the same atoms at the same places and the same per-cell state (a
  restart or a read_data round trip lost nothing).
Prints what it checked and exits 1 on the first broken invariant."""
import argparse
import sys
from collections import defaultdict

import numpy as np
from matplotlib.path import Path


def read(path):
    sections, header, current = defaultdict(list), {}, None
    with open(path) as f:
        lines = f.read().splitlines()
    for line in lines[1:]:
        text = line.split("#")[0].strip()
        if not text:
            continue
        words = text.split()
        if current is None and len(words) >= 2 and words[-1] in ("atoms", "bonds"):
            header[words[-1]] = int(words[0])
            continue
        if current is None and len(words) == 4 and words[2:] == ["xlo", "xhi"]:
            continue
        if not words[0].lstrip("-").isdigit():
            current = text
            continue
        if current:
            sections[current].append(words)
    return header, sections


def fail(message):
    print(f"BROKEN: {message}")
    sys.exit(1)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("data")
    ap.add_argument("--counts")
    ap.add_argument("--same-as")
    ap.add_argument("--beads", type=int, default=76)
    a = ap.parse_args()
    header, s = read(a.data)
    atoms = np.array(s["Atoms"], dtype=float)
    tags = atoms[:, 0].astype(int)
    mol = atoms[:, 1].astype(int)
    xy = atoms[:, 3:5]
    if len(set(tags)) != len(tags) or len(tags) != header["atoms"]:
        fail(f"{len(tags)} atom rows, {len(set(tags))} unique IDs, header {header['atoms']}")
    bonds = np.array(s["Bonds"], dtype=int)
    if len(bonds) != header["bonds"]:
        fail(f"{len(bonds)} bond rows, header {header['bonds']}")
    bonded = defaultdict(list)
    for _, _, i, j in bonds:
        bonded[i].append(j)
    state = {int(r[0]): [float(v) for v in r[1:]] for r in s["EpiCellState"]}
    if len(state) != len(tags):
        fail(f"EpiCellState has {len(state)} rows for {len(tags)} atoms")
    order = np.argsort(tags)
    tags, mol, xy = tags[order], mol[order], xy[order]
    cells = {}
    alive = {}
    for m in np.unique(mol):
        idx = np.flatnonzero(mol == m)
        t = tags[idx]
        if m <= 0:
            fail(f"molecule ID {m}")
        if len(t) != a.beads or t[-1] - t[0] != a.beads - 1:
            fail(f"cell {m}: {len(t)} beads, tags {t[0]}..{t[-1]}")
        for k, tag in enumerate(t):
            nxt = t[(k + 1) % len(t)]
            if bonded.get(tag) != [nxt]:
                fail(f"cell {m}: atom {tag} bonded to {bonded.get(tag)}, not to {nxt}")
        ring = xy[idx]
        area = 0.5 * np.sum(ring[:, 0] * np.roll(ring[:, 1], -1) - np.roll(ring[:, 0], -1) * ring[:, 1])
        if not area > 0:
            fail(f"cell {m}: area {area} (clockwise)")
        cells[m] = ring
        alive[m] = state[t[0]][-1] != 0.0
        if any((state[x][-1] != 0.0) != alive[m] for x in t):
            fail(f"cell {m}: beads disagree on alive")
    living = sum(alive.values())
    dead = len(cells) - living
    print(f"{a.data}: {len(tags)} atoms, {len(bonds)} bonds, {len(cells)} cells "
          f"({living} living, {dead} dead): IDs unique, one CCW ring of {a.beads} beads and "
          f"{a.beads} bonds per cell")
    if a.counts:
        want = [int(float(v)) for v in open(a.counts).read().split()[:2]]
        if want != [living, dead]:
            fail(f"fix epicell/divide counts {want}, data file {[living, dead]}")
        print(f"  counts equal fix epicell/divide's: {want}")
    # beads of living cells inside other living cells, on a grid of cell boxes
    bins = defaultdict(list)
    size = 12.0
    for m, ring in cells.items():
        if alive[m]:
            for bx, by in {(int(np.floor(x / size)), int(np.floor(y / size))) for x, y in ring}:
                bins[(bx, by)].append(m)
    inside = 0
    for m, ring in cells.items():
        if not alive[m]:
            continue
        lo, hi = ring.min(axis=0), ring.max(axis=0)
        near = set()
        for bx in range(int(np.floor(lo[0] / size)), int(np.floor(hi[0] / size)) + 1):
            for by in range(int(np.floor(lo[1] / size)), int(np.floor(hi[1] / size)) + 1):
                near.update(bins.get((bx, by), []))
        near.discard(m)
        if not near:
            continue
        pts = np.concatenate([cells[o] for o in near])
        box = np.all((pts >= lo) & (pts <= hi), axis=1)
        if box.any():
            inside += int(Path(ring).contains_points(pts[box]).sum())
    if inside:
        fail(f"{inside} beads of living cells lie inside other living cells")
    print("  no bead of a living cell inside another living cell")
    if a.same_as:
        h2, s2 = read(a.same_as)
        other = {int(r[0]): r for r in s2["Atoms"]}
        state2 = {int(r[0]): [float(v) for v in r[1:]] for r in s2["EpiCellState"]}
        if set(other) != set(state) or state2 != state:
            fail(f"per-cell state differs from {a.same_as}")
        worst = max(abs(float(other[int(r[0])][k]) - float(r[k])) for r in s["Atoms"] for k in (3, 4))
        if worst > 1e-9:
            fail(f"positions differ from {a.same_as} by {worst} um")
        print(f"  same atoms, places (to {worst:.1e} um) and per-cell state as {a.same_as}")


if __name__ == "__main__":
    main()
