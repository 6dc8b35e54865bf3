# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Numbers of an analysis written next to its picture: ``STEM.csv`` (one
table, one column per key) and ``STEM.json`` (a summary), where STEM is the
picture's path without its extension."""

import csv
import json
import math
from pathlib import Path

import numpy as np


def plain(value):
    """``value`` with numpy types turned into Python ones and NaN/inf into
    None, so that the JSON is standard (json.dump would write NaN)."""
    if isinstance(value, dict):
        return {str(k): plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [plain(v) for v in value]
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def _cell(value):
    """CSV text of one value: empty for NaN, shortest round-trip for floats."""
    if isinstance(value, (float, np.floating)):
        return "" if not np.isfinite(value) else repr(float(value))
    return str(value.item() if isinstance(value, np.generic) else value)


def write_csv(path, table):
    """``table``: dict column -> (n,) sequence, all of one length."""
    names = list(table)
    lengths = {len(table[name]) for name in names}
    if len(lengths) > 1:
        raise ValueError(f"table columns differ in length: {sorted(lengths)}")
    with open(path, "w", newline="") as out:
        writer = csv.writer(out)
        writer.writerow(names)
        writer.writerows([_cell(v) for v in row] for row in zip(*(table[name] for name in names)))


def write_results(picture, table, summary):
    """Write ``table`` to STEM.csv and ``summary`` to STEM.json beside the
    picture path; returns the two paths."""
    stem = Path(picture).with_suffix("")
    # appended, not with_suffix: a stem like "run.v2" has a dot of its own
    csv_path, json_path = (stem.parent / (stem.name + ext) for ext in (".csv", ".json"))
    write_csv(csv_path, table)
    json_path.write_text(json.dumps(plain(summary), indent=2) + "\n")
    return csv_path, json_path


def write_rows(path, rows, fields=None):
    """A CSV of one row per dict (the committed per-run tables of examples/verdicts/): floats
    to 6 significant digits, the columns `fields` (default: the first row's keys). Written
    beside and then moved into place, so a stop mid-write leaves the old file whole."""
    path = Path(path)
    part = path.with_name(path.name + ".part")
    with open(part, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(fields or rows[0]))
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})
    part.replace(path)
