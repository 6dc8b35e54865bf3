# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Ring-cell geometry and placement of cells in a 2D tissue.

A cell is a closed ring of ``n`` beads on a circle of rest radius ``radius``
(units micro: µm). Bead ``i`` of a ring sits at angle ``phase + 2*pi*i/n``
about the cell centre.

Bead-order convention (every file written by this package follows it, and the
plugin's pressure force and tangents rely on it): within a cell, bead tags are
consecutive and increase counter-clockwise around the ring, with exactly one
wrap-around, from the last bead back to the first. So the signed (shoelace)
area of a ring taken in tag order is positive, and bond ``i`` joins bead ``i``
to bead ``i+1 (mod n)``.

Placement functions return ``(centres, types)``: an ``(m, 2)`` float array of
cell centres and an ``(m,)`` int array of LAMMPS atom types, ``STIFF`` or
``SOFT``.
"""

import numpy as np

from .celltypes import SOFT, STIFF


def rest_length(radius, n):
    """Rest length l0 = 2 R0 sin(pi/n) of one bond of an n-bead ring of radius R0."""
    return 2.0 * radius * np.sin(np.pi / n)


def bead_mass(cell_mass, n):
    """Mass of one bead when a cell of mass ``cell_mass`` is split over n beads."""
    return cell_mass / n


def ring(n, radius, center=(0.0, 0.0), phase=0.0):
    """(n, 2) bead positions of one ring, counter-clockwise from angle ``phase``."""
    return rings(n, radius, np.asarray(center, float)[None, :], [phase])[0]


def rings(n, radius, centres, phases=None):
    """(m, n, 2) bead positions of m rings, one per row of ``centres``.

    ``phases`` (m,) rotates each ring; None puts bead 0 of every ring on +x.
    """
    centres = np.asarray(centres, float).reshape(-1, 2)
    phases = np.zeros(len(centres)) if phases is None else np.asarray(phases, float)
    angle = phases[:, None] + 2.0 * np.pi * np.arange(n)[None, :] / n
    offsets = radius * np.stack([np.cos(angle), np.sin(angle)], axis=-1)
    return centres[:, None, :] + offsets


def signed_area(xy):
    """Shoelace area of closed polygons (..., n, 2); positive when counter-clockwise."""
    x, y = xy[..., 0], xy[..., 1]
    return 0.5 * np.sum(x * np.roll(y, -1, axis=-1) - np.roll(x, -1, axis=-1) * y, axis=-1)


def random_phases(count, n, seed=None):
    """Ring rotations, uniform over one bead spacing, so that beads of
    neighbouring cells do not line up (a lattice artefact in contacts)."""
    return np.random.default_rng(seed).uniform(0.0, 2.0 * np.pi / n, count)


def _separations(delta, period):
    """Centre-to-centre vectors, reduced to the closest periodic image when
    ``period`` (Lx, Ly) is given."""
    if period is None:
        return delta
    period = np.asarray(period, float)
    return delta - period * np.round(delta / period)


def min_distance(centres, period=None):
    """Smallest centre-to-centre distance (closest image if ``period``); inf for < 2 cells."""
    centres = np.asarray(centres, float).reshape(-1, 2)
    if len(centres) < 2:
        return np.inf
    delta = _separations(centres[:, None, :] - centres[None, :, :], period)
    dist = np.hypot(delta[..., 0], delta[..., 1])
    return dist[np.triu_indices(len(centres), k=1)].min()


def soft_types(count, fraction_soft, seed=None):
    """Types with exactly round(fraction_soft * count) SOFT cells (Python's
    round: halves go to the even count), the rest STIFF, in random order."""
    if not 0.0 <= fraction_soft <= 1.0:
        raise ValueError(f"soft fraction {fraction_soft} is outside [0, 1]")
    n_soft = round(fraction_soft * count)
    rank = np.random.default_rng(seed).permutation(count)
    return np.where(rank < n_soft, SOFT, STIFF)


def place_random(count, radius, *, disc=None, box=None, fraction_soft=0.5,
                 min_gap=0.5, seed=None, periodic=False, max_attempts=None):
    """Random sequential placement of ``count`` non-overlapping cells.

    Exactly one region: ``disc=(cx, cy, R)`` or ``box=(xlo, xhi, ylo, yhi)``.
    Centres end up at least ``2*radius + min_gap`` apart. Each whole cell lies
    inside the region with ``min_gap/2`` to spare, as it would keep from a
    neighbour; with ``periodic=True`` (box only) centres fill the whole box and
    distances are measured to the closest periodic image instead.
    ``seed`` is an int or a numpy Generator (shared with later draws).
    Raises ValueError when the region is too crowded to hold ``count`` cells.
    """
    if (disc is None) == (box is None):
        raise ValueError("place_random: give exactly one of disc=(cx, cy, R) or box=(xlo, xhi, ylo, yhi)")
    if periodic and box is None:
        raise ValueError("place_random: periodic=True needs box=, a disc has no periodic images")
    rng = np.random.default_rng(seed)
    keep_out = radius + 0.5 * min_gap
    if disc is not None:
        cx, cy, disc_radius = disc
        reach = disc_radius - keep_out
        if reach < 0:
            raise ValueError(f"place_random: disc radius {disc_radius} cannot hold a cell of radius {radius}")
        period = None

        def draw(k):
            r = reach * np.sqrt(rng.uniform(size=k))
            theta = rng.uniform(0.0, 2.0 * np.pi, k)
            return np.column_stack([cx + r * np.cos(theta), cy + r * np.sin(theta)])
    else:
        xlo, xhi, ylo, yhi = box
        period = (xhi - xlo, yhi - ylo) if periodic else None
        inset = 0.0 if periodic else keep_out
        lo, hi = np.array([xlo + inset, ylo + inset]), np.array([xhi - inset, yhi - inset])
        if np.any(hi < lo):
            raise ValueError(f"place_random: box {box} cannot hold a cell of radius {radius}")

        def draw(k):
            return rng.uniform(lo, hi, size=(k, 2))

    spacing = 2.0 * radius + min_gap
    max_attempts = 1000 * count if max_attempts is None else max_attempts
    centres = np.empty((count, 2))
    placed = attempts = 0
    # sequential by nature: every accepted cell changes what later candidates must avoid
    while placed < count and attempts < max_attempts:
        for candidate in draw(min(1024, max_attempts - attempts)):
            attempts += 1
            delta = _separations(centres[:placed] - candidate, period)
            if np.all(np.einsum("ij,ij->i", delta, delta) >= spacing * spacing):
                centres[placed] = candidate
                placed += 1
                if placed == count:
                    break
    if placed < count:
        raise ValueError(f"place_random: placed only {placed} of {count} cells in {attempts} attempts; "
                         "enlarge the region or lower the count or the gap")
    return centres, soft_types(count, fraction_soft, rng)


def place_cluster(count, radius, tumour, min_gap=0.5, center=(0.0, 0.0), swap_types=False):
    """Hexagonal patch of ``count`` cells on a triangular lattice of spacing
    ``2*radius + min_gap``, one cell on ``center``, filling a disc.

    Cells are returned in order of distance from ``center`` (ties by angle), so
    the first ``tumour`` cells, the nearest, are SOFT (the tumour) and the rest
    STIFF (the matrix); ``swap_types`` inverts the two.
    """
    if not 0 <= tumour <= count:
        raise ValueError(f"place_cluster: tumour size {tumour} is outside [0, {count}]")
    spacing = 2.0 * radius + min_gap
    # a rhombus of (2m+1)^2 lattice points contains a disc holding ~2.7 m^2 points
    m = int(np.ceil(np.sqrt(count))) + 1
    i, j = np.meshgrid(np.arange(-m, m + 1), np.arange(-m, m + 1))
    lattice = spacing * np.column_stack([(i + 0.5 * j).ravel(), (0.5 * np.sqrt(3.0) * j).ravel()])
    # rounding makes lattice points on one shell tie exactly, so the angle decides
    dist = np.round(np.hypot(lattice[:, 0], lattice[:, 1]) / spacing, 9)
    angle = np.round(np.arctan2(lattice[:, 1], lattice[:, 0]), 9)
    order = np.lexsort((angle, dist))[:count]
    centres = lattice[order] + np.asarray(center, float)
    inner, outer = (STIFF, SOFT) if swap_types else (SOFT, STIFF)
    types = np.where(np.arange(count) < tumour, inner, outer)
    return centres, types


def place_band(columns, rows, band, radius, min_gap=0.5, center=(0.0, 0.0)):
    """Rectangular patch of ``rows`` rows of ``columns`` cells on a triangular
    lattice of spacing ``2*radius + min_gap`` (odd rows shifted by half a
    spacing), centred on ``center``, whose ``band`` middle rows are SOFT and
    the rest STIFF: two straight stiff/soft interfaces along x. The patch is
    ``columns`` spacings wide, so in a box of that width, periodic along x, the
    lattice closes on itself. Returns (centres, types) in row order.
    """
    if columns < 1 or rows < 1:
        raise ValueError(f"place_band: {columns} columns and {rows} rows: both must be at least 1")
    if not 0 <= band <= rows or (rows - band) % 2:
        raise ValueError(f"place_band: a band of {band} rows in {rows}: the band must fit and "
                         "leave as many stiff rows on each side (rows - band even)")
    spacing = 2.0 * radius + min_gap
    j, i = np.divmod(np.arange(columns * rows), columns)
    x = (i + 0.5 * (j % 2) - 0.5 * (columns - 0.5)) * spacing
    y = (j - 0.5 * (rows - 1)) * 0.5 * np.sqrt(3.0) * spacing
    centres = np.column_stack([x, y]) + np.asarray(center, float)
    first = (rows - band) // 2
    types = np.where((j >= first) & (j < first + band), SOFT, STIFF)
    return centres, types


def place_pair(separation, center=(0.0, 0.0)):
    """Centres of two cells side by side along x, ``separation`` apart."""
    center = np.asarray(center, float)
    return center + np.array([[-0.5 * separation, 0.0], [0.5 * separation, 0.0]])


def enclosing_box(centres, radius, margin=20.0, center=None):
    """Square (xlo, xhi, ylo, yhi) centred on ``center`` (default: the middle of
    the cells' bounding box) that holds every cell plus ``margin`` on each side."""
    centres = np.asarray(centres, float).reshape(-1, 2)
    lo, hi = centres.min(axis=0) - radius, centres.max(axis=0) + radius
    center = 0.5 * (lo + hi) if center is None else np.asarray(center, float)
    half = np.max(np.maximum(hi - center, center - lo)) + margin
    return (center[0] - half, center[0] + half, center[1] - half, center[1] + half)
