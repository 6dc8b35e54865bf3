# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Orientation of cells relative to an interface with cells of another type
(the Bischofs-Schwarz analysis of cell orientation near a boundary).

For each cell of the chosen type:
  * long axis: principal axis of the largest central second moment of area of
    its ring polygon; ``anisotropy`` = (l1 - l2) / (l1 + l2) of the two
    moments tells how well that axis is defined (0 for a circle);
  * interface: the beads of the cells of the other type(s); the nearest such
    bead to the cell's centroid (closest periodic image) stands for the
    nearest point of the interface, and the interface normal there is the
    unit vector from it to the centroid;
  * angle: between the long axis and that normal, folded into [0, 90°]:
    0° = long axis perpendicular to the interface, 90° = parallel to it.
"""

import numpy as np
from scipy.spatial import cKDTree

from .tissue import minimum_image, second_moments


def long_axes(cells):
    """Long-axis angle (rad, from +x, in (-pi/2, pi/2]) and anisotropy per cell."""
    ixx, iyy, ixy = second_moments(cells).T
    angle = 0.5 * np.arctan2(2.0 * ixy, ixx - iyy)
    spread = np.hypot(0.5 * (ixx - iyy), ixy)
    total = 0.5 * (ixx + iyy)
    return angle, np.divide(spread, total, out=np.zeros_like(total), where=total > 0)


def _fold(points, origin, size):
    """Points folded into [0, size), as a periodic cKDTree wants them (float
    modulo can round a tiny negative up to ``size`` itself)."""
    folded = np.mod(points - origin, size)
    return np.where(folded >= size, 0.0, folded)


def nearest_points(targets, queries, box=None):
    """Nearest of ``targets`` (k, 2) to each of ``queries`` (m, 2), closest
    periodic image along the periodic dimensions of an orthogonal ``box``.
    Returns the nearest point, as seen from the query, and the separation
    vector query - point, both (m, 2)."""
    targets, queries = np.asarray(targets, float), np.asarray(queries, float)
    if box is None or not box.periodic[:2].any():
        index = cKDTree(targets).query(queries)[1]
    else:
        if np.any(box.tilt != 0):
            raise ValueError("orientation: periodic triclinic boxes are not supported")
        periodic = box.periodic[:2]
        low = np.minimum(np.minimum(targets.min(axis=0), queries.min(axis=0)), box.lo[:2])
        high = np.maximum(np.maximum(targets.max(axis=0), queries.max(axis=0)), box.hi[:2])
        # a non-periodic dimension gets a pseudo-period of twice the span plus
        # one: its images are farther than any real separation, never nearest
        size = np.where(periodic, box.lengths[:2], 2.0 * (high - low) + 1.0)
        origin = np.where(periodic, box.lo[:2], low)
        tree = cKDTree(_fold(targets, origin, size), boxsize=size)
        index = tree.query(_fold(queries, origin, size))[1]
    separation = minimum_image(queries - targets[index], box)
    return queries - separation, separation


def interface_angles(cells, cell_type, other_types=None):
    """Per-cell orientation of the cells of ``cell_type`` relative to the
    interface formed by the beads of ``other_types`` (default: every other
    type). Returns a dict of (m,) arrays: mol, centroid (m, 2), distance
    (µm, centroid to the interface), normal (m, 2), axis (rad), angle (deg,
    in [0, 90]), abs_cos (|cos angle|), anisotropy."""
    chosen = cells.type == cell_type
    other = ~chosen if other_types is None else np.isin(cells.type, other_types)
    if not chosen.any():
        raise ValueError(f"no cells of type {cell_type}")
    if not other.any():
        raise ValueError(f"no interface: no cells of type(s) {other_types or 'other than ' + str(cell_type)}")
    interface = cells.xy[other[cells.cell]]
    centroid = cells.centroid[chosen]
    _, separation = nearest_points(interface, centroid, cells.box)
    distance = np.hypot(*separation.T)
    normal = separation / np.where(distance > 0, distance, 1.0)[:, None]
    axis, anisotropy = long_axes(cells)
    axis, anisotropy = axis[chosen], anisotropy[chosen]
    abs_cos = np.abs(np.cos(axis) * normal[:, 0] + np.sin(axis) * normal[:, 1])
    return {"mol": cells.mol[chosen], "centroid": centroid, "distance": distance, "normal": normal,
            "axis": axis, "angle": np.degrees(np.arccos(np.clip(abs_cos, 0.0, 1.0))),
            "abs_cos": abs_cos, "anisotropy": anisotropy}


def bin_by_distance(distance, angle, width=10.0, max_distance=None):
    """Mean angle per distance bin of ``width`` µm (≈ one cell row), from 0.

    Returns a dict of per-bin arrays: lo, hi, n, mean_angle, sem_angle (deg),
    mean_abs_cos, order (mean cos 2·angle: 1 all perpendicular, -1 all
    parallel, 0 isotropic). Empty bins get NaN.
    """
    distance, angle = np.asarray(distance, float), np.asarray(angle, float)
    top = distance.max() if max_distance is None else max_distance
    edges = width * np.arange(int(np.floor(top / width)) + 2) if len(distance) else np.array([0.0, width])
    keep = distance < edges[-1]
    row = np.floor(distance[keep] / width).astype(int)
    angle = angle[keep]
    nbins = len(edges) - 1
    n = np.bincount(row, minlength=nbins)[:nbins]

    def mean(values):
        return np.bincount(row, values, minlength=nbins)[:nbins] / np.where(n > 0, n, np.nan)

    mean_angle = mean(angle)
    spread = np.sqrt(np.maximum(mean(angle ** 2) - mean_angle ** 2, 0.0))
    radians = np.radians(angle)
    return {"lo": edges[:-1], "hi": edges[1:], "n": n, "mean_angle": mean_angle,
            "sem_angle": spread / np.sqrt(np.where(n > 1, n - 1, np.nan)),
            "mean_abs_cos": mean(np.cos(radians)), "order": mean(np.cos(2.0 * radians))}
