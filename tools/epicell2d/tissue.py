# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Cells rebuilt from a per-bead dump frame: rings, areas, centroids, types.

Each cell is one LAMMPS molecule (``mol``). Bead tags of a cell increase
counter-clockwise with one wrap-around from the largest tag to the smallest,
so sorting a cell's beads by ``id`` gives its ring in counter-clockwise order,
starting at its smallest tag (a rotation of the ring, which no polygon
quantity depends on). Beads with molecule ID 0 belong to no cell and are left
out.

Coordinates are unwrapped so that each ring is contiguous: from ``xu``/``yu``
when the dump has them, else ``x``/``y`` plus the image flags ``ix``/``iy``,
else by the closest periodic image from bead to bead along the ring (exact
while bonds are shorter than half the box). Each unwrapped cell is then
shifted by whole box periods so that its centroid lies in the box, as a
picture of the periodic tissue wants it.
"""

from typing import NamedTuple

import numpy as np

# Column roles: the first candidate present in the dump wins; options can name
# any column instead (--col-ROLE). Scaled coordinates (xs, xsu) are converted.
ROLES = {
    "id": ("id",),
    "mol": ("mol",),
    "type": ("type",),
    "x": ("xu", "x", "xsu", "xs"),
    "y": ("yu", "y", "ysu", "ys"),
    "ix": ("ix",),
    "iy": ("iy",),
}
REQUIRED = ("id", "mol", "type", "x", "y")
UNWRAPPED = frozenset({"xu", "yu", "xsu", "ysu"})
SCALED = frozenset({"xs", "ys", "xsu", "ysu"})


def resolve_roles(names, overrides=None):
    """Role -> column name (or None) for a dump with columns ``names``.

    ``overrides`` maps roles to the column to use instead of the defaults;
    a missing required column raises ValueError naming the columns present.
    """
    overrides = {k: v for k, v in (overrides or {}).items() if v}
    unknown = set(overrides) - set(ROLES)
    if unknown:
        raise ValueError(f"unknown column roles {sorted(unknown)}; roles are {list(ROLES)}")
    roles = {}
    for role, candidates in ROLES.items():
        if role in overrides:
            if overrides[role] not in names:
                raise ValueError(f"column {overrides[role]!r} (for {role}) is not in the dump; "
                                 f"columns: {' '.join(names)}")
            roles[role] = overrides[role]
        else:
            roles[role] = next((c for c in candidates if c in names), None)
    missing = [r for r in REQUIRED if roles[r] is None]
    if missing:
        raise ValueError(f"dump lacks a column for {', '.join(missing)}; columns: {' '.join(names)} "
                         "(name one with --col-ROLE)")
    return roles


class Cells(NamedTuple):
    """Cells of one frame. Per cell (m,): ``mol``, ``type`` (mode of its bead
    types), ``nbeads``, ``area`` (signed shoelace, positive for CCW rings),
    ``centroid`` (m, 2), ``start`` (index of its first bead), ``values``
    (dict column -> per-cell mean). Per bead in ring order (N,): ``xy`` (N, 2)
    unwrapped positions, ``cell`` (index of its cell), ``beads`` (dict of the
    dump's columns, reordered). And the frame's ``timestep``, ``box`` and
    ``time`` (None unless the dump prints it)."""
    mol: np.ndarray
    type: np.ndarray
    nbeads: np.ndarray
    area: np.ndarray
    centroid: np.ndarray
    start: np.ndarray
    values: dict
    xy: np.ndarray
    cell: np.ndarray
    beads: dict
    timestep: int
    box: object
    time: object = None

    @property
    def polygons(self):
        """List of (n, 2) ring polygons, views into ``xy``."""
        return np.split(self.xy, self.start[1:])


def cell_matrix(box):
    """2x2 matrix whose columns are the periodic cell vectors a, b in xy."""
    lengths = box.lengths
    return np.array([[lengths[0], box.tilt[0]], [0.0, lengths[1]]])


def minimum_image(delta, box):
    """Reduce (..., 2) separations to the closest image along the periodic
    dimensions of ``box`` (triclinic xy tilt included)."""
    if box is None or not box.periodic[:2].any():
        return delta
    h = cell_matrix(box)
    fractional = np.linalg.solve(h, delta.reshape(-1, 2).T).T
    fractional -= np.where(box.periodic[:2], np.round(fractional), 0.0)
    return (fractional @ h.T).reshape(delta.shape)


def bead_positions(columns, roles, box):
    """(N, 2) bead positions, unwrapped by image flags where the dump gives
    them; also whether they still need unwrapping along the rings."""
    xy = np.column_stack([np.asarray(columns[roles["x"]], float), np.asarray(columns[roles["y"]], float)])
    h = cell_matrix(box) if box is not None else np.eye(2)
    if roles["x"] in SCALED:
        xy = box.lo[:2] + xy @ h.T
    if roles["x"] in UNWRAPPED:
        return xy, False
    if roles["ix"] and roles["iy"] and box is not None:
        image = np.column_stack([columns[roles["ix"]], columns[roles["iy"]]]).astype(float)
        return xy + image @ h.T, False
    return xy, box is not None and bool(box.periodic[:2].any())


def ring_next(start, nbeads):
    """Index of each bead's successor along its ring (last bead -> first)."""
    nxt = np.arange(nbeads.sum()) + 1
    nxt[start + nbeads - 1] = start
    return nxt


def build_cells(frame, roles=None, average=(), fold=True):
    """``Cells`` of a per-bead ``Frame``.

    ``roles``: as ``resolve_roles`` returns (default: resolved from the
    frame's columns). ``average``: column names to average over each cell's
    beads into ``values``. ``fold``: shift cells by whole periods so their
    centroids lie in the box.
    """
    columns, box = frame.columns, frame.box
    roles = resolve_roles(list(columns)) if roles is None else roles
    missing = [c for c in average if c not in columns]
    if missing:
        raise ValueError(f"no column {', '.join(missing)} in the dump; columns: {' '.join(columns)}")
    mol = np.asarray(columns[roles["mol"]]).astype(np.int64)
    ids = np.asarray(columns[roles["id"]]).astype(np.int64)
    in_cell = mol > 0
    order = np.flatnonzero(in_cell)[np.lexsort((ids[in_cell], mol[in_cell]))]
    if not len(order):
        raise ValueError(f"timestep {frame.timestep}: no bead belongs to a cell (molecule ID > 0)")
    mols, start, nbeads = np.unique(mol[order], return_index=True, return_counts=True)
    cell = np.repeat(np.arange(len(mols)), nbeads)
    beads = {name: np.asarray(values)[order] for name, values in columns.items()}

    xy, along_ring = bead_positions(beads, roles, box)
    if along_ring:
        # bead k of a cell = its first bead + the closest-image steps between them;
        # steps from one cell into the next cancel in the difference of walks
        step = minimum_image(np.diff(xy, axis=0), box)
        walk = np.vstack([np.zeros((1, 2)), np.cumsum(step, axis=0)])
        xy = xy[start][cell] + walk - walk[start][cell]

    area, centroid = ring_area_centroid(xy, start, nbeads)
    if fold and box is not None and box.periodic[:2].any():
        h = cell_matrix(box)
        fractional = np.linalg.solve(h, (centroid - box.lo[:2]).T).T
        shift = np.where(box.periodic[:2], np.floor(fractional), 0.0) @ h.T
        xy = xy - shift[cell]
        centroid = centroid - shift

    bead_type = np.asarray(beads[roles["type"]]).astype(np.int64)
    values = {name: np.add.reduceat(np.asarray(beads[name], float), start) / nbeads for name in average}
    return Cells(mols, mode_per_cell(bead_type, cell, len(mols)), nbeads, area, centroid, start,
                 values, xy, cell, beads, frame.timestep, box, frame.time)


def mode_per_cell(labels, cell, ncells):
    """Most frequent non-negative integer label per cell (ties: smallest)."""
    counts = np.zeros((ncells, labels.max() + 1 if len(labels) else 1), int)
    np.add.at(counts, (cell, labels), 1)
    return counts.argmax(axis=1)


def ring_area_centroid(xy, start, nbeads):
    """Signed shoelace area (m,) and area centroid (m, 2) of rings stored one
    after the other in ``xy``. Taken about each ring's first bead, so that
    cells far from the origin lose no precision; a ring of (near) zero area
    gets the mean of its beads as centroid."""
    cell = np.repeat(np.arange(len(start)), nbeads)
    local = xy - xy[start][cell]
    nxt = local[ring_next(start, nbeads)]
    cross = local[:, 0] * nxt[:, 1] - nxt[:, 0] * local[:, 1]
    area = 0.5 * np.add.reduceat(cross, start)
    moment = np.add.reduceat((local + nxt) * cross[:, None], start) / 6.0
    mean = np.add.reduceat(local, start) / nbeads[:, None]
    scale = np.add.reduceat(np.einsum("ij,ij->i", local, local), start) / nbeads
    flat = np.abs(area) <= 1e-12 * np.maximum(scale, 1e-300)
    centroid = np.where(flat[:, None], mean, moment / np.where(flat, 1.0, area)[:, None])
    return area, centroid + xy[start]


def second_moments(cells):
    """Central second moments of area per cell, (m, 3): Ixx = ∫(x-cx)² dA,
    Iyy = ∫(y-cy)² dA, Ixy = ∫(x-cx)(y-cy) dA, from the polygon formulas
    (exact for the ring polygon, not a bead-cloud approximation)."""
    start, nbeads = cells.start, cells.nbeads
    local = cells.xy - cells.centroid[cells.cell]
    nxt = local[ring_next(start, nbeads)]
    x0, y0, x1, y1 = local[:, 0], local[:, 1], nxt[:, 0], nxt[:, 1]
    cross = x0 * y1 - x1 * y0
    ixx = np.add.reduceat((x0 * x0 + x0 * x1 + x1 * x1) * cross, start) / 12.0
    iyy = np.add.reduceat((y0 * y0 + y0 * y1 + y1 * y1) * cross, start) / 12.0
    ixy = np.add.reduceat((x0 * y1 + 2 * x0 * y0 + 2 * x1 * y1 + x1 * y0) * cross, start) / 24.0
    return np.column_stack([ixx, iyy, ixy])


def type_map(cells):
    """Dict molecule ID -> cell type."""
    return dict(zip(cells.mol.tolist(), cells.type.tolist()))


def alive_mask(cells, column):
    """Per-cell bool: alive when the cell's mean of ``column`` is at least 0.5
    (a per-bead flag, 0 = dead); all True without a column."""
    if column is None:
        return np.ones(len(cells.mol), bool)
    if column not in cells.values:
        raise ValueError(f"alive column {column!r} was not averaged per cell")
    return cells.values[column] >= 0.5
