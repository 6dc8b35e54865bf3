# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Every EpiCell2D output's columns by name: the one place that knows their numbers.

LAMMPS addresses a compute's or fix's columns by number (``c_cell[4]``, ``f_div[3]``) and
LAMMPS 29 Sep 2021 has no ``dump_modify colname``, so scripts and tools name them here:

    >>> columns.cell("area")             # compute epicell/cell, ID cell
    'c_cell[4]'
    >>> columns.contact("fmag", "c2")     # compute epicell/contact under another ID
    'c_c2[5]'
    >>> columns.divide("living")          # fix epicell/divide's vector, ID div
    'f_div[1]'
    >>> columns.divide("living", ctype=2)  # its per-type element for atom type 2
    'f_div[8]'
    >>> columns.named(frame.columns, "cell", columns.CELL)["area"]   # a dump's column by name

Each table lists the names in LAMMPS's order (column k is the k-th name). They are the
``enum`` of each style in ``src/styles`` and the tables of its page in ``doc/``, which
tests/python/test_columns.py checks them against. The example scenes use the IDs below
(``examples/common/tissue.lmp``); pass another ID for another input.
"""

# compute epicell/cell: per atom and local, one row per cell (doc/compute_epicell_cell.rst)
CELL = ("id", "type", "alive", "area", "perimeter", "pressure", "xu", "yu", "x", "y", "angle",
        "aspect", "strain", "contacts", "ftotal", "fmean", "mother", "generation")
# compute epicell/contact: local, one row per pair of cells in contact
CONTACT = ("a", "b", "fx", "fy", "fmag", "ffx", "ffy", "contacts", "length")
# compute epicell/strain: local, one row per ring bond (its per-atom vector has no columns)
STRAIN = ("atom1", "atom2", "strain")
# fix epicell/pressure: global vector, and per-atom array
PRESSURE_VECTOR = ("cells", "mean_pressure", "max_pressure", "area", "at_pmax")
PRESSURE_ATOM = ("pressure", "growing")
# fix epicell/divide: global vector (then, per atom type t, living and dead cells of type t:
# ctype=t), and per-atom array (lineage)
DIVIDE_VECTOR = ("living", "dead", "divisions", "deaths", "failed")
DIVIDE_PER_TYPE = ("living", "dead")
DIVIDE_ATOM = ("mother", "generation", "birth", "dwell", "alive")

# the IDs of the example scenes (examples/common/tissue.lmp)
IDS = {"cell": "cell", "contact": "contact", "strain": "strain", "pressure": "p", "divide": "div"}


def index(table, name):
    """1-based column of ``name`` in ``table``; a KeyError names the columns there are."""
    try:
        return table.index(name) + 1
    except ValueError:
        raise KeyError(f"no column {name!r}: the columns are {', '.join(table)}") from None


def ref(prefix, ident, table, name):
    """The LAMMPS reference of column ``name``: ``prefix_ident[k]`` (prefix c or f)."""
    return f"{prefix}_{ident}[{index(table, name)}]"


def cell(name, ident=IDS["cell"]):
    return ref("c", ident, CELL, name)


def contact(name, ident=IDS["contact"]):
    return ref("c", ident, CONTACT, name)


def strain(name, ident=IDS["strain"]):
    return ref("c", ident, STRAIN, name)


def pressure(name, ident=IDS["pressure"], per_atom=False):
    return ref("f", ident, PRESSURE_ATOM if per_atom else PRESSURE_VECTOR, name)


def divide(name, ident=IDS["divide"], ctype=None, per_atom=False):
    """fix epicell/divide's vector element (``ctype``: the per-type element of that atom
    type) or, with ``per_atom``, its lineage column."""
    if per_atom:
        return ref("f", ident, DIVIDE_ATOM, name)
    if ctype is None:
        return ref("f", ident, DIVIDE_VECTOR, name)
    if ctype < 1:
        raise ValueError(f"atom types start at 1, not {ctype}")
    k = len(DIVIDE_VECTOR) + len(DIVIDE_PER_TYPE) * (ctype - 1) + index(DIVIDE_PER_TYPE, name)
    return f"f_{ident}[{k}]"


def named(columns, ident, table, prefix="c"):
    """A frame's (or thermo table's) columns of one compute or fix by name: {name: values}
    for every column of ``table`` under ``ident`` that ``columns`` holds."""
    out = {}
    for name in table:
        key = ref(prefix, ident, table, name)
        if key in columns:
            out[name] = columns[key]
    return out


_BY_KIND = {"cell": ("c", CELL), "contact": ("c", CONTACT), "strain": ("c", STRAIN),
            "pressure": ("f", PRESSURE_ATOM), "divide": ("f", DIVIDE_ATOM),
            "pressure-vector": ("f", PRESSURE_VECTOR), "divide-vector": ("f", DIVIDE_VECTOR)}


def resolve(column):
    """A column given on a command line: ``KIND:NAME`` (``cell:alive``) or
    ``KIND@ID:NAME`` (``cell@c2:alive``) becomes its reference (``c_cell[3]``,
    ``c_c2[3]``), KIND one of cell, contact, strain, pressure and divide (the fixes'
    per-atom arrays), pressure-vector and divide-vector (their global vectors; a third
    field is the atom type of divide-vector's per-type counts: ``divide-vector:living:2``
    is ``f_div[8]``); anything else (``c_cell[3]``, ``mol``) is kept as it is."""
    kind, sep, rest = column.partition(":")
    if not sep:
        return column
    kind, _, ident = kind.partition("@")
    if kind not in _BY_KIND:
        raise KeyError(f"{column!r}: no output kind {kind!r} (the kinds are {', '.join(_BY_KIND)})")
    name, _, ctype = rest.partition(":")
    base = kind.replace("-vector", "")
    if ctype:
        if kind != "divide-vector":
            raise KeyError(f"{column!r}: only divide-vector takes an atom type")
        return divide(name, ident or IDS[base], ctype=int(ctype))
    prefix, table = _BY_KIND[kind]
    return ref(prefix, ident or IDS[base], table, name)
