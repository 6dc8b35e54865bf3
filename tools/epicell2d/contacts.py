# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Cell-cell contacts from ``dump local`` rows: one row per pair of cells in
contact, two columns with the cells' molecule IDs and one with the contact
force magnitude (nN).

Default columns: the first two columns are the cell IDs; the force is the
column whose name contains "fmag", else the fifth column.
"""

import numpy as np

from .celltypes import type_name


def contact_columns(names, cells=None, force=None):
    """(first cell, second cell, force) column names of a dump local header."""
    names = list(names)
    cells = list(cells) if cells else names[:2]
    if force is None:
        force = next((n for n in names if "fmag" in n.lower()), names[4] if len(names) >= 5 else None)
        if force is None:
            raise ValueError(f"no force column: none is named *fmag* and there is no fifth column "
                             f"in {' '.join(names)}; name it with --force")
    missing = [c for c in (*cells, force) if c not in names]
    if len(cells) != 2 or missing:
        raise ValueError(f"contact columns {cells} / {force} not all in {' '.join(names)}")
    return cells[0], cells[1], force


def contact_rows(frame, cells=None, force=None):
    """Dict ``i``, ``j`` (cell IDs, int) and ``force`` arrays of a dump local
    frame, with the column names used under ``columns``."""
    ci, cj, cf = contact_columns(frame.columns, cells, force)
    return {"i": np.rint(frame.columns[ci]).astype(np.int64),
            "j": np.rint(frame.columns[cj]).astype(np.int64),
            "force": np.asarray(frame.columns[cf], float),
            "columns": (ci, cj, cf)}


def neighbour_counts(i, j, mols=None):
    """Number of distinct other cells each cell touches.

    Rows are counted once per unordered pair (a dump may list a pair twice,
    once from each side) and self-contacts are dropped. Returns (mols,
    counts): the cells seen in the rows, or ``mols`` when given, in which case
    cells without any contact get 0 and rows naming other IDs are ignored.
    """
    pairs = np.unique(np.sort(np.column_stack([i, j]), axis=1), axis=0)
    pairs = pairs[pairs[:, 0] != pairs[:, 1]]
    seen, counts = np.unique(pairs.ravel(), return_counts=True)
    if mols is None:
        return seen, counts
    mols = np.asarray(mols)
    return mols, lookup(seen, counts, mols, 0)


def lookup(keys, values, query, default):
    """values[k] for each query equal to keys[k] (``keys`` sorted), else ``default``."""
    query = np.asarray(query)
    at = np.searchsorted(keys, query)
    hit = at < len(keys)
    hit[hit] = keys[at[hit]] == query[hit]
    out = np.full(len(query), default, dtype=np.result_type(values, type(default)))
    out[hit] = values[at[hit]]
    return out


def contact_classes(i, j, types):
    """Class label per contact from the two cells' types (``types``: dict
    mol -> type), e.g. "stiff-soft", lower type first; "unknown" when a cell
    is missing from ``types``."""
    keys = np.array(sorted(types), dtype=np.int64)
    values = np.array([types[k] for k in keys.tolist()], dtype=np.int64)
    ti, tj = lookup(keys, values, i, -1), lookup(keys, values, j, -1)
    lo, hi = np.minimum(ti, tj), np.maximum(ti, tj)
    # few distinct pairs: name each once
    pairs, inverse = np.unique(np.column_stack([lo, hi]), axis=0, return_inverse=True)
    names = np.array(["unknown" if a < 0 else f"{type_name(a)}-{type_name(b)}" for a, b in pairs], dtype=object)
    return names[inverse.reshape(-1)] if len(pairs) else np.array([], dtype=object)


def interior_cells(mols, centroids, i, j, max_gap_deg=115.0, box=None):
    """Which of ``mols`` are interior cells of the tissue: cells whose contacting
    neighbours surround them, i.e. the largest angle between the directions from
    the cell's centroid to its neighbours' centroids is below ``max_gap_deg``.

    A cell on the tissue's edge (open boundary, a wall, a pore) has no neighbour
    across the edge, so its largest gap is 120 degrees (one missing neighbour of a
    hexagon, on a zigzag edge) or more (180 on a straight edge); a cell inside a
    confluent tissue has gaps of about 360/n for n neighbours (60 degrees for a
    hexagon, 72 for a pentagon, 90 for a square). The default 115 degrees keeps
    irregular pentagons and drops every cell that misses one hexagonal neighbour.
    Cells with fewer than three neighbours are never interior.
    ``centroids`` is (m, 2) in the order of ``mols``; ``box`` (lx, ly, or None
    per axis) takes the nearest periodic image. Returns a boolean mask over ``mols``.
    """
    mols = np.asarray(mols, dtype=np.int64)
    centroids = np.asarray(centroids, dtype=float)
    index = {int(m): k for k, m in enumerate(mols.tolist())}
    pairs = np.unique(np.sort(np.column_stack([i, j]).astype(np.int64), axis=1), axis=0)
    pairs = pairs[pairs[:, 0] != pairs[:, 1]]
    neighbours = {k: [] for k in range(len(mols))}
    for a, b in pairs.tolist():
        if a in index and b in index:
            neighbours[index[a]].append(index[b])
            neighbours[index[b]].append(index[a])
    interior = np.zeros(len(mols), dtype=bool)
    for k, others in neighbours.items():
        if len(others) < 3:
            continue
        d = centroids[others] - centroids[k]
        if box is not None:
            for axis, length in enumerate(box):
                if length:
                    d[:, axis] -= length * np.round(d[:, axis] / length)
        angles = np.sort(np.arctan2(d[:, 1], d[:, 0]))
        gaps = np.diff(np.concatenate([angles, [angles[0] + 2 * np.pi]]))
        interior[k] = np.degrees(gaps.max()) < max_gap_deg
    return interior


def components(ids, a, b, count=None):
    """Connected components of the contact graph restricted to `ids`, as their sizes
    (largest first); with `count`, a component's size is how many of `count` it holds."""
    parent = {int(i): int(i) for i in ids}

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    for p, q in zip(a.astype(int), b.astype(int)):
        if p in parent and q in parent:
            parent[find(p)] = find(q)
    counted = set(int(i) for i in (ids if count is None else count))
    roots = [find(i) for i in parent if i in counted]
    return np.sort(np.unique(roots, return_counts=True)[1])[::-1] if roots else np.array([])
