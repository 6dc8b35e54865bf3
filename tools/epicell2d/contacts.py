"""Cell-cell contacts from ``dump local`` rows: one row per pair of cells in
contact, two columns with the cells' molecule IDs and one with the contact
force magnitude (nN).

Default columns: the first two columns are the cell IDs; the force is the
column whose name contains "fmag", else the fifth column.
"""

import numpy as np

TYPE_NAMES = {1: "stiff", 2: "soft"}


def type_name(cell_type):
    return TYPE_NAMES.get(int(cell_type), f"type{int(cell_type)}")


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
