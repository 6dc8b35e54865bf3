# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Synthetic LAMMPS dumps for the analysis tests: per-bead (`dump custom`)
and contact (`dump local`) files written in LAMMPS's own text layout, from
rings whose geometry the tests know exactly."""

import csv
import gzip

import numpy as np

from epicell2d import cells


def _open(path):
    return gzip.open(path, "wt") if str(path).endswith(".gz") else open(path, "w")


def _header(timestep, count, box, what):
    (xlo, xhi, ylo, yhi), flags = box["bounds"], box.get("flags", "pp pp pp")
    return (f"ITEM: TIMESTEP\n{timestep}\nITEM: NUMBER OF {what}\n{count}\nITEM: BOX BOUNDS {flags}\n"
            f"{xlo:.16e} {xhi:.16e}\n{ylo:.16e} {yhi:.16e}\n-5.0e-01 5.0e-01\n")


def _rows(columns):
    names = list(columns)
    table = np.column_stack([np.asarray(columns[n]) for n in names]) if names else np.empty((0, 0))
    integer = [np.issubdtype(np.asarray(columns[n]).dtype, np.integer) for n in names]
    return names, "".join(" ".join(str(int(v)) if i else repr(float(v)) for v, i in zip(row, integer)) + "\n"
                          for row in table)


def write_dump(path, frames):
    """``frames``: list of (timestep, box, columns) with box = {"bounds": (xlo,
    xhi, ylo, yhi), "flags": "pp pp pp"} and columns a dict name -> array."""
    with _open(path) as out:
        for timestep, box, columns in frames:
            names, rows = _rows(columns)
            out.write(_header(timestep, len(next(iter(columns.values()))), box, "ATOMS"))
            out.write("ITEM: ATOMS " + " ".join(names) + "\n" + rows)


def write_local(path, frames):
    """Like ``write_dump`` for `dump local` frames (ITEM: ENTRIES)."""
    with _open(path) as out:
        for timestep, box, columns in frames:
            names, rows = _rows(columns)
            out.write(_header(timestep, len(next(iter(columns.values()))), box, "ENTRIES"))
            out.write("ITEM: ENTRIES " + " ".join(names) + "\n" + rows)


def ellipse(n, a, b, angle, centre):
    """(n, 2) counter-clockwise ring on an ellipse, semi-axes a (along
    ``angle`` from +x, radians) and b."""
    t = 2 * np.pi * np.arange(n) / n
    local = np.column_stack([a * np.cos(t), b * np.sin(t)])
    rotation = np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])
    return local @ rotation.T + np.asarray(centre, float)


def rectangle(x0, y0, width, height, spacing):
    """Counter-clockwise ring along a rectangle's edges, beads ``spacing`` apart,
    starting at its lower-left corner."""
    nx, ny = int(round(width / spacing)), int(round(height / spacing))
    s = np.arange(nx) * spacing
    t = np.arange(ny) * spacing
    return np.concatenate([
        np.column_stack([x0 + s, np.full(nx, y0)]),
        np.column_stack([np.full(ny, x0 + width), y0 + t]),
        np.column_stack([x0 + width - s, np.full(nx, y0 + height)]),
        np.column_stack([np.full(ny, x0), y0 + height - t]),
    ])


def bead_columns(rings, types, box=None, first_tag=1, extra=None):
    """Per-bead columns id mol type x y xu yu ix iy of rings (list of (n, 2)
    unwrapped CCW polygons, cell i = molecule i+1). With ``box`` (xlo, xhi,
    ylo, yhi) the positions are wrapped into it with image flags, as LAMMPS
    prints them. ``extra``: dict name -> per-cell values, repeated per bead."""
    counts = np.array([len(r) for r in rings])
    xy = np.concatenate(rings)
    mol = np.repeat(np.arange(1, len(rings) + 1), counts)
    image = np.zeros_like(xy, dtype=int)
    wrapped = xy.copy()
    if box is not None:
        lo, length = np.array(box[0::2], float), np.array(box[1::2], float) - np.array(box[0::2], float)
        image = np.floor((xy - lo) / length).astype(int)
        wrapped = xy - image * length
    columns = {"id": np.arange(first_tag, first_tag + len(xy)), "mol": mol,
               "type": np.repeat(np.asarray(types, int), counts),
               "x": wrapped[:, 0], "y": wrapped[:, 1], "xu": xy[:, 0], "yu": xy[:, 1],
               "ix": image[:, 0], "iy": image[:, 1]}
    for name, values in (extra or {}).items():
        columns[name] = np.repeat(np.asarray(values, float), counts)
    return columns


def hex_tissue(rows, cols, spacing=10.0, n=40, radius=4.8, seed=0):
    """Centres, types (checkerboard-ish random) and rings of a hexagonal patch."""
    i, j = np.meshgrid(np.arange(cols), np.arange(rows))
    centres = np.column_stack([(i + 0.5 * (j % 2)).ravel() * spacing,
                               (j * np.sqrt(3) / 2).ravel() * spacing]) + spacing
    types = np.random.default_rng(seed).choice([1, 2], len(centres))
    rings = list(cells.rings(n, radius, centres))
    return centres, types, rings


def contact_list(centres, cutoff):
    """Pairs (i < j, 1-based molecule IDs) of centres closer than ``cutoff``."""
    d = np.linalg.norm(centres[:, None] - centres[None], axis=-1)
    i, j = np.nonzero(np.triu(d < cutoff, k=1))
    return i + 1, j + 1


def gauss_exp_tail_share(f0, s, f1, fc):
    """Mass share of the tail of the continuous Gaussian-core + exponential-tail density
    (epicell2d.stats): the core up to fc, then exp(-(F - fc)/f1) from the core's value."""
    from scipy import special
    g = np.exp(-0.5 * ((fc - f0) / s) ** 2)
    core = s * np.sqrt(2 * np.pi) * 0.5 * (1 + special.erf((fc - f0) / (s * np.sqrt(2))))
    return g * f1 / (g * f1 + core)


def gauss_exp_samples(rng, count, f0, s, f1, fc):
    """``count`` forces from that density (the core's part below 0 left out)."""
    n_tail = rng.binomial(count, gauss_exp_tail_share(f0, s, f1, fc))
    core = rng.normal(f0, s, 3 * count + 100)
    core = core[(core > 0) & (core < fc)][:count - n_tail]
    return rng.permutation(np.concatenate([core, fc + rng.exponential(f1, n_tail)]))


def write_table(path, rows):
    """A CSV of measures.py's layout (one row per run, columns by name) from dicts."""
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
