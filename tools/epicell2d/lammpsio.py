# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""LAMMPS molecule templates and data files for ring cells (atom_style bond, units micro).

Bead-order convention (shared with ``epicell2d.cells`` and the plugin): within
a cell, bead tags are consecutive and increase counter-clockwise around the
ring, with exactly one wrap-around, from the last bead back to the first.
Bond ``i`` of a cell joins bead ``i`` to bead ``i+1 (mod n)``, so it is listed
with its first atom and runs counter-clockwise. A cell is one molecule
(molecule ID = cell index, 1-based); its atom type is the cell type and its
bond type follows the cell type.

Molecule template (``write_molecule``): sections Coords, Types, Molecules,
Masses and Bonds, and Special Bond Counts / Special Bonds only on request,
since LAMMPS builds the same lists itself. With atom_style bond LAMMPS takes
masses per type (``mass`` command or a data file) and warns that the template's
per-atom Masses do not match the atom style; they still give the template's
total mass and centre of mass.

Data file (``write_data``): ``Atoms # bond`` rows are
``atom-ID molecule-ID atom-type x y z ix iy iz``, with x_unwrapped = x + ix*Lx.
``extra bond per atom`` / ``extra special per atom`` are deliberately left out
of the header: they belong to the input script (``read_data`` or
``create_box`` keywords), where whoever adds bonds mid-run can size them.

``read_molecule`` / ``read_data`` parse these files back (and any file in the
same simple layout), for tests and analysis.
"""

import io
from pathlib import Path

import numpy as np

from . import cells

# Fixed decimals (0.01 nm in µm) so that wrapping, done on the printed values,
# can never print a bead on the excluded upper edge of a periodic box.
DECIMALS = 8
_COORD = f"%.{DECIMALS}f"


def ring_specials(n):
    """LAMMPS's special lists for one n-bead ring, 1-based within the ring.

    Returns (counts, partners): counts (n, 3) of 1-2, 1-3 and 1-4 partners, and
    partners (n, sum(counts[0])) listing them in that order. As in LAMMPS, the
    1-(d+1) partners are the beads at ring distance d (d = 1, 2, 3), each
    counted once, at its shortest distance, so small rings have fewer.
    """
    index = np.arange(n)
    counts, partners = [], []
    for d in (1, 2, 3):
        if 2 * d < n:
            shell = [(index - d) % n, (index + d) % n]
        elif 2 * d == n:
            shell = [(index + d) % n]
        else:
            shell = []
        counts.append(len(shell))
        partners.extend(shell)
    partners = np.array(partners, dtype=int).reshape(-1, n).T + 1
    return np.tile(counts, (n, 1)), partners


def _ring_bonds(m, n):
    """(m*n, 2) atom pairs of the bonds of m consecutive n-bead rings: tag t ->
    t+1 within each ring, and its last bead back to its first."""
    tags = np.arange(1, m * n + 1).reshape(m, n)
    return np.column_stack([tags.ravel(), np.roll(tags, -1, axis=1).ravel()])


def _ring_angles(m, n):
    """(m*n, 3) atom triples of the ring angles of m consecutive n-bead rings: for each
    tag t, its predecessor, t, and its successor (LAMMPS's angle: the middle atom second)."""
    tags = np.arange(1, m * n + 1).reshape(m, n)
    return np.column_stack([np.roll(tags, 1, axis=1).ravel(), tags.ravel(), np.roll(tags, -1, axis=1).ravel()])


def _table(rows, fmt):
    buffer = io.StringIO()
    np.savetxt(buffer, rows, fmt=fmt)
    return buffer.getvalue()


def _title(description, source):
    title = description if source is None else f"{description} | {source}"
    # LAMMPS reads molecule files with fgets into 256 chars: a longer title
    # would spill into the header and end it early
    return title if len(title) < 250 else title[:246] + " ..."


def _write(path, text):
    """Write to a path, or to an open text stream such as sys.stdout."""
    if hasattr(path, "write"):
        path.write(text)
    else:
        Path(path).write_text(text)


def write_molecule(path, n=76, radius=4.0, cell_type=1, bond_type=None,
                   cell_mass=1000.0, special=False, source=None):
    """Write a molecule template of one ring cell centred at the origin.

    Bead i sits at angle 2*pi*i/n (bead 1 on +x, counter-clockwise); every
    bead has type ``cell_type``, molecule 1 and mass ``cell_mass / n``; bond i
    joins beads i and i+1 (mod n) with type ``bond_type`` (default: the cell
    type). ``special=True`` writes the special lists LAMMPS would generate.
    ``source`` (e.g. the command line) is appended to the title line. With
    ``angles=True`` the file also has one ring angle per bead, prev-bead-next
    (``_ring_angles``), of angle type = cell type, for a bending term of LAMMPS's
    angle styles: read it with atom_style angle, whose Atoms rows are the same.
    """
    if n < 3:
        raise ValueError(f"write_molecule: a ring needs at least 3 beads, got {n}")
    bond_type = cell_type if bond_type is None else bond_type
    ids = np.arange(1, n + 1)
    xy = cells.ring(n, radius)
    l0 = cells.rest_length(radius, n)
    counts, partners = ring_specials(n)
    title = _title(f"EpiCell2D ring cell: {n} beads, R0 = {radius:g} um, type {cell_type}", source)
    parts = [
        f"{title}\n",
        f"# N = {n} beads, R0 = {radius:g} um, l0 = 2 R0 sin(pi/N) = {l0:.6f} um, "
        f"cell type {cell_type}, bond type {bond_type}\n",
        "# beads counter-clockwise, bead i at angle 2 pi (i-1)/N; bond i joins bead i -> i+1 (mod N)\n",
        f"# box needs bond/types >= {bond_type}, extra/bond/per/atom >= 2 and "
        f"extra/special/per/atom >= {counts[0].sum()} (create_box keywords)\n",
        f"\n{n} atoms\n{n} bonds\n",
        "\nCoords\n\n" + _table(np.column_stack([ids, xy, np.zeros(n)]), ["%d"] + [_COORD] * 3),
        "\nTypes\n\n" + _table(np.column_stack([ids, np.full(n, cell_type)]), "%d"),
        "\nMolecules\n\n" + _table(np.column_stack([ids, np.ones(n, int)]), "%d"),
        "\nMasses\n\n" + _table(np.column_stack([ids, np.full(n, cells.bead_mass(cell_mass, n))]),
                                ["%d", "%.10g"]),
        "\nBonds\n\n" + _table(np.column_stack([ids, np.full(n, bond_type), _ring_bonds(1, n)]), "%d"),
    ]
    if special:
        parts += [
            "\nSpecial Bond Counts\n\n" + _table(np.column_stack([ids, counts]), "%d"),
            "\nSpecial Bonds\n\n" + _table(np.column_stack([ids, partners]), "%d"),
        ]
    _write(path, "".join(parts))


def _wrap(x, lo, hi):
    """Fold coordinates into [lo, hi); returns (wrapped, image) with x = wrapped + image*(hi-lo)."""
    length = hi - lo
    image = np.floor((x - lo) / length)
    wrapped = np.round(x - image * length, DECIMALS)
    # rounding can land a bead exactly on hi, which LAMMPS assigns to the next image
    over = wrapped >= hi
    wrapped = np.where(over, np.round(wrapped - length, DECIMALS), wrapped)
    return wrapped, (image + over).astype(int)


def data_hint(n):
    """Reminder, as a comment line, of the per-atom topology sizes an input script must allow."""
    counts, _ = ring_specials(n)
    return (f"# per atom: 1 bond (2 if newton_bond off), <= {counts[0].sum()} specials; read_data "
            "sizes both from the file: add extra/bond/per/atom, extra/special/per/atom if fixes add bonds")


def write_data(path, centres, types, n=76, radius=4.0, box=None, ntypes=2,
               nbondtypes=None, cell_mass=1000.0, phases=None, wrap=False, source=None, angles=False):
    """Write a LAMMPS data file (atom_style bond) of ring cells.

    ``centres`` (m, 2) and ``types`` (m,) give each cell; ``phases`` (m,)
    rotates each ring (default none). ``box`` = (xlo, xhi, ylo, yhi), default
    ``cells.enclosing_box`` (20 µm margin); z spans -0.5 .. 0.5. With
    ``wrap=True`` beads outside the box are folded in and get image flags so
    every cell stays contiguous when unwrapped; otherwise image flags are 0 and
    a bead outside [lo, hi) raises ValueError. Masses are per type, all
    ``cell_mass / n``; bond type = cell type, so both must fit the type counts.
    ``source`` (e.g. the command line) is appended to the title line. With
    ``angles=True`` the file also has one ring angle per bead, prev-bead-next
    (``_ring_angles``), of angle type = cell type, for a bending term of LAMMPS's
    angle styles: read it with atom_style angle, whose Atoms rows are the same.
    """
    if n < 3:
        raise ValueError(f"write_data: a ring needs at least 3 beads, got {n}")
    centres = np.asarray(centres, float).reshape(-1, 2)
    types = np.asarray(types, int).reshape(-1)
    nbondtypes = ntypes if nbondtypes is None else nbondtypes
    if len(types) != len(centres):
        raise ValueError(f"write_data: {len(centres)} centres but {len(types)} types")
    if types.min() < 1 or types.max() > min(ntypes, nbondtypes):
        raise ValueError(f"write_data: cell types {sorted(set(types))} need atom types and bond types "
                         f">= {types.max()} (have {ntypes}, {nbondtypes}); raise --ntypes/--nbondtypes")
    box = cells.enclosing_box(centres, radius) if box is None else box
    lo = np.round(np.array(box[0::2], float), DECIMALS)
    hi = np.round(np.array(box[1::2], float), DECIMALS)
    if np.any(hi <= lo):
        raise ValueError(f"write_data: box {tuple(box)} has hi <= lo")

    m = len(centres)
    xy = cells.rings(n, radius, centres, phases).reshape(-1, 2)
    if wrap:
        wrapped = [_wrap(xy[:, k], lo[k], hi[k]) for k in range(2)]
        xy = np.column_stack([w for w, _ in wrapped])
        image = np.column_stack([i for _, i in wrapped])
    else:
        xy = np.round(xy, DECIMALS)
        outside = np.any((xy < lo) | (xy >= hi), axis=1)
        if outside.any():
            cell = np.flatnonzero(outside)[0] // n + 1
            raise ValueError(f"write_data: {outside.sum()} beads (first in cell {cell}) lie outside the box "
                             f"{tuple(box)}; enlarge --box or use --wrap for a periodic box")
        image = np.zeros((len(xy), 2), int)

    tags = np.arange(1, m * n + 1)
    molecule = np.repeat(np.arange(1, m + 1), n)
    atom_type = np.repeat(types, n)
    bonds = _ring_bonds(m, n)
    zeros = np.zeros(m * n, int)
    title = _title(f"EpiCell2D data file: {m} cells x {n} beads, R0 = {radius:g} um", source)
    parts = [
        f"{title}\n",
        f"# l0 = 2 R0 sin(pi/N) = {cells.rest_length(radius, n):.6f} um; bead tags of a cell are "
        "consecutive and counter-clockwise, molecule ID = cell\n",
        data_hint(n) + "\n",
        f"\n{m * n} atoms\n{m * n} bonds\n"
        + (f"{m * n} angles\n" if angles else "")
        + f"{ntypes} atom types\n{nbondtypes} bond types\n"
        + (f"{nbondtypes} angle types\n" if angles else "") + "\n",
        f"{lo[0]:.{DECIMALS}f} {hi[0]:.{DECIMALS}f} xlo xhi\n",
        f"{lo[1]:.{DECIMALS}f} {hi[1]:.{DECIMALS}f} ylo yhi\n",
        "-0.5 0.5 zlo zhi\n",
        "\nMasses\n\n" + _table(np.column_stack([np.arange(1, ntypes + 1),
                                                  np.full(ntypes, cells.bead_mass(cell_mass, n))]),
                                 ["%d", "%.10g"]),
        f"\nAtoms # {'angle' if angles else 'bond'}\n\n" + _table(
            np.column_stack([tags, molecule, atom_type, xy, zeros, image, zeros]),
            ["%d"] * 3 + [_COORD] * 2 + ["%d"] * 4),
        "\nBonds\n\n" + _table(np.column_stack([tags, atom_type, bonds]), "%d"),
    ]
    if angles:
        parts.append("\nAngles\n\n" + _table(np.column_stack([tags, atom_type, _ring_angles(m, n)]), "%d"))
    _write(path, "".join(parts))


def _sections(path):
    """Split a LAMMPS-style file into header lines and {section: rows of tokens}.

    As LAMMPS does: the first line is a title, '#' starts a comment, and a
    line of letters and spaces only starts a section.
    """
    lines = Path(path).read_text().splitlines()[1:]
    header, sections, rows = [], {}, None
    for line in lines:
        text = line.split("#", 1)[0].strip()
        if not text:
            continue
        if text.replace(" ", "").isalpha():
            rows = sections.setdefault(text, [])
        elif rows is None:
            header.append(text.split())
        else:
            rows.append(text.split())
    return header, sections


def _array(rows, dtype):
    """Rows sorted by their first column (the ID), as an array."""
    table = np.array(rows, dtype=float)
    return table[np.argsort(table[:, 0], kind="stable")].astype(dtype)


def read_molecule(path):
    """Parse a molecule template into a dict of numpy arrays indexed by bead - 1.

    Keys: natoms, nbonds, coords (n, 3), types, molecules, masses, bonds (rows
    ID type atom1 atom2), and special_counts (n, 3) / special (n, k) when present.
    """
    header, sections = _sections(path)
    counts = {words[1]: int(words[0]) for words in header}
    out = {"natoms": counts["atoms"], "nbonds": counts.get("bonds", 0)}
    columns = {"Coords": ("coords", float), "Types": ("types", int), "Molecules": ("molecules", int),
               "Masses": ("masses", float), "Bonds": ("bonds", int),
               "Special Bond Counts": ("special_counts", int), "Special Bonds": ("special", int)}
    for name, (key, dtype) in columns.items():
        if name in sections:
            table = _array(sections[name], dtype)
            out[key] = table if key == "bonds" else table[:, 1:]
    for key in ("types", "molecules", "masses"):
        if key in out:
            out[key] = out[key][:, 0]
    return out


def read_data(path):
    """Parse a data file written by ``write_data`` (atom_style bond) into a dict.

    Keys: natoms, nbonds, ntypes, nbondtypes, box (xlo, xhi, ylo, yhi, zlo,
    zhi), masses (indexed by type - 1), and arrays sorted by atom ID: tag,
    molecule, type, x (n, 3), image (n, 3); bonds (rows ID type atom1 atom2);
    angles (rows ID type atom1 atom2 atom3, empty without an Angles section).
    Other header counts are kept under their keyword, e.g. "angle types".
    """
    header, sections = _sections(path)
    names = {"atoms": "natoms", "bonds": "nbonds", "atom types": "ntypes", "bond types": "nbondtypes"}
    out, box = {}, {}
    for words in header:
        if words[-1] in ("xhi", "yhi", "zhi"):
            box[" ".join(words[2:])] = (float(words[0]), float(words[1]))
        else:
            keyword = " ".join(words[1:])
            out[names.get(keyword, keyword)] = int(words[0])
    out["box"] = box["xlo xhi"] + box["ylo yhi"] + box["zlo zhi"]
    out["masses"] = _array(sections["Masses"], float)[:, 1]
    atoms = _array(sections["Atoms"], float)
    out["tag"], out["molecule"], out["type"] = atoms[:, :3].astype(int).T
    out["x"] = atoms[:, 3:6]
    out["image"] = atoms[:, 6:9].astype(int) if atoms.shape[1] >= 9 else np.zeros((len(atoms), 3), int)
    out["bonds"] = _array(sections.get("Bonds", np.empty((0, 4))), int)
    out["angles"] = _array(sections.get("Angles", np.empty((0, 5))), int)
    return out
