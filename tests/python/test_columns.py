# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The column schema (epicell2d.columns) is the styles' own: each table equals the enum of
its style in src/styles and the column table or numbered list of its doc page, name by
name and in order; and no tool addresses an EpiCell2D column by its number."""
import re
from pathlib import Path

import pytest

from epicell2d import columns

ROOT = Path(__file__).resolve().parents[2]


def enum_names(header, last):
    """The names of the enum in `header` that ends in `last` (NCOLUMNS, NSTATE, ...),
    lower-cased, `last` left out."""
    text = (ROOT / "src" / "styles" / header).read_text()
    for body in re.findall(r"enum\s*\{([^}]*)\}", text):
        names = [w.strip() for w in body.split(",") if w.strip()]
        if names and names[-1] == last:
            return tuple(n.lower() for n in names[:-1])
    raise AssertionError(f"no enum ending in {last} in {header}")


def doc_table(page):
    """(number, name) rows of the first list-table of a doc page whose header is
    'column | name | value'; rows such as '3, 4 | fx, fy' give one row per column."""
    lines = (ROOT / "doc" / page).read_text().splitlines()
    rows, k = [], 0
    while k < len(lines):
        m = re.match(r"\s*\* - (.+)$", lines[k])
        if m and k + 1 < len(lines):
            number = m.group(1).strip()
            name = re.match(r"\s*- (.+)$", lines[k + 1])
            if name and re.fullmatch(r"\d+(, \d+)*", number):
                nums = [int(n) for n in number.split(",")]
                names = [n.strip() for n in name.group(1).split(",")]
                assert len(nums) == len(names), (page, number, names)
                rows += list(zip(nums, names))
            k += 2
        else:
            k += 1
    return rows


def doc_numbered(page, first):
    """Names of the numbered list of a doc page whose first item names ``first``:
    items '1. ``name``: ...'."""
    text = (ROOT / "doc" / page).read_text()
    start = text.index(f"1. ``{first}``")
    names = []
    for number, name in re.findall(r"^\s*(\d+)\. ``(\w+)``", text[start:], re.M):
        if int(number) != len(names) + 1:
            break
        names.append(name)
    return tuple(names)


@pytest.mark.parametrize("table, header, last", [
    (columns.CELL, "compute_epicell_cell.h", "NCOLUMNS"),
    (columns.CONTACT, "compute_epicell_contact.h", "NCOLUMNS"),
    (columns.STRAIN, "compute_epicell_strain.h", "NCOLUMNS"),
    (columns.PRESSURE_ATOM, "fix_epicell_pressure.h", "NSTATE"),
    (columns.DIVIDE_ATOM, "fix_epicell_divide.h", "NLINEAGE"),
])
def test_each_table_is_its_styles_enum(table, header, last):
    assert table == enum_names(header, last)


@pytest.mark.parametrize("table, page", [
    (columns.CELL, "compute_epicell_cell.rst"),
    (columns.CONTACT, "compute_epicell_contact.rst"),
    (columns.STRAIN, "compute_epicell_strain.rst"),
])
def test_each_compute_table_is_its_doc_pages_table(table, page):
    rows = doc_table(page)
    assert [n for n, _ in rows] == list(range(1, len(table) + 1)), rows
    assert tuple(name for _, name in rows) == table


@pytest.mark.parametrize("table, page, first", [
    (columns.PRESSURE_VECTOR, "fix_epicell_pressure.rst", "cells"),
    (columns.PRESSURE_ATOM, "fix_epicell_pressure.rst", "pressure"),
    (columns.DIVIDE_VECTOR, "fix_epicell_divide.rst", "living"),
    (columns.DIVIDE_ATOM, "fix_epicell_divide.rst", "mother"),
])
def test_each_fix_table_is_its_doc_pages_list(table, page, first):
    assert doc_numbered(page, first) == table


def test_vector_lengths_are_those_the_fixes_declare():
    pressure = (ROOT / "src" / "styles" / "fix_epicell_pressure.cpp").read_text()
    assert f"size_vector = {len(columns.PRESSURE_VECTOR)};" in pressure
    divide = (ROOT / "src" / "styles" / "fix_epicell_divide.cpp").read_text()
    base = len(columns.DIVIDE_VECTOR)
    per = len(columns.DIVIDE_PER_TYPE)
    assert re.search(rf"size_vector = {base} \+ {per} \* (atom->)?ntypes", divide), \
        "fix epicell/divide's vector: 5 + 2 ntypes"


def test_references_by_name():
    assert columns.cell("area") == "c_cell[4]"
    assert columns.cell("generation") == "c_cell[18]"
    assert columns.contact("fmag", "c2") == "c_c2[5]"
    assert columns.divide("living") == "f_div[1]"
    assert columns.divide("living", ctype=2) == "f_div[8]"
    assert columns.divide("dead", ctype=1) == "f_div[7]"
    assert columns.divide("alive", per_atom=True) == "f_div[5]"
    assert columns.pressure("area") == "f_p[4]"
    assert columns.resolve("cell:alive") == "c_cell[3]" and columns.resolve("mol") == "mol"
    assert columns.resolve("cell@c2:fmean") == "c_c2[16]"
    assert columns.resolve("c_cell[3]") == "c_cell[3]"
    assert columns.resolve("divide:alive") == "f_div[5]"
    assert columns.resolve("divide-vector:living:2") == "f_div[8]"
    assert columns.resolve("pressure-vector@q:area") == "f_q[4]"
    with pytest.raises(KeyError, match="no output kind"):
        columns.resolve("cells:alive")
    with pytest.raises(KeyError, match="the columns are id, type"):
        columns.cell("volume")
    frame = {"c_cell[4]": [1.0], "c_cell[1]": [7], "mol": [7]}
    assert columns.named(frame, "cell", columns.CELL) == {"id": [7], "area": [1.0]}


# c_<compute>[k] / f_<fix>[k] of the EpiCell2D outputs the scenes use, written as a number
NUMBERED = re.compile(r"\b[cf]_(cell|contact|strain|agecell|div|p)\[\d+\]")


def test_no_tool_addresses_a_column_by_its_number():
    """The Python tools (and the scenes' picture commands) name columns through the
    schema; only the schema spells their numbers. (The tests' synthetic frames use such
    names as plain column names, and their LAMMPS inputs are inputs: both are left out.)"""
    allowed = {ROOT / "tools" / "epicell2d" / "columns.py"}
    found = []
    for path in sorted((ROOT / "tools").rglob("*.py")) + [ROOT / "examples" / "run.sh"]:
        if path in allowed:
            continue
        for k, line in enumerate(path.read_text().splitlines(), 1):
            if NUMBERED.search(line):
                found.append(f"{path.relative_to(ROOT)}:{k}: {line.strip()}")
    assert not found, "columns by number (use epicell2d.columns):\n" + "\n".join(found)
