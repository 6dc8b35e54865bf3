# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Readers for LAMMPS text output: ``dump custom`` and ``dump local`` frames
(plain or gzip) and the thermo tables of a log file.

Dumps are read as a stream, one frame at a time, so a long trajectory never
has to fit in memory. A frame's numbers are parsed only when the frame is
selected (``select``); the others are skipped as text.

A frame is a ``Frame``: ``timestep``, ``box`` (a ``Box``), ``columns`` (dict
of column name -> (n,) array, names exactly as the dump header prints them,
e.g. ``c_cell[k]``: ``epicell2d.columns`` names the EpiCell2D ones), ``kind`` ("atoms" for ``dump custom``, "entries" for
``dump local``), ``index`` (0-based position in the file) and ``time`` (from
``dump_modify time yes``, else None).
"""

import collections
import gzip
import io
import itertools
import os
import sys
from pathlib import Path
from typing import NamedTuple, Optional

import numpy as np

# Columns LAMMPS prints as integers; the others stay float.
INTEGER_COLUMNS = frozenset({"id", "mol", "type", "ix", "iy", "iz", "proc", "procp1"})


class Box(NamedTuple):
    """Simulation box: ``lo``, ``hi`` (3,) edges, ``periodic`` (3,) bools
    (``pp`` in the dump header), ``tilt`` (xy, xz, yz), zero when orthogonal."""
    lo: np.ndarray
    hi: np.ndarray
    periodic: np.ndarray
    tilt: np.ndarray

    @property
    def lengths(self):
        return self.hi - self.lo


class Frame(NamedTuple):
    timestep: int
    box: Optional[Box]
    columns: dict
    kind: str
    index: int
    time: Optional[float] = None


def parse_box(flags, lines):
    """Box from the words after ``ITEM: BOX BOUNDS`` and its three lines.

    A triclinic dump prints the bounding box of the tilted cell
    (``xlo_bound xhi_bound xy``); the cell's own edges are recovered as
    LAMMPS's dump documentation describes.
    """
    values = np.array([line.split() for line in lines], float)
    bounds = values[:, :2]
    triclinic = values.shape[1] == 3
    tilt = values[:, 2] if triclinic else np.zeros(3)
    if triclinic:
        xy, xz, yz = tilt
        bounds = bounds - np.array([[min(0.0, xy, xz, xy + xz), max(0.0, xy, xz, xy + xz)],
                                    [min(0.0, yz), max(0.0, yz)],
                                    [0.0, 0.0]])
        flags = [f for f in flags if f not in ("xy", "xz", "yz")]
    periodic = np.array([f == "pp" for f in flags[:3]] + [False] * (3 - len(flags[:3])))
    return Box(bounds[:, 0].copy(), bounds[:, 1].copy(), periodic, tilt)


def _open(path):
    """(text stream, raw binary file); gzip is recognised by its magic bytes,
    so a compressed dump needs no .gz name. The raw file's position drives
    the progress bar."""
    raw = open(path, "rb")
    stream = gzip.GzipFile(fileobj=raw) if raw.read(2) == b"\x1f\x8b" else raw
    raw.seek(0)
    return io.TextIOWrapper(stream, encoding="utf-8", errors="replace"), raw


def progress_bar(label, width=30, stream=None):
    """A text progress bar: returns ``update(fraction, frames)`` and
    ``finish()``; ``update`` redraws one line on ``stream`` (default: stderr
    as it is when the bar starts)."""
    stream = sys.stderr if stream is None else stream

    def update(fraction, frames):
        filled = int(round(width * min(max(fraction, 0.0), 1.0)))
        stream.write(f"\r{label} [{'#' * filled}{'.' * (width - filled)}] {100 * fraction:5.1f}% "
                     f"{frames} frames")
        stream.flush()

    def finish():
        stream.write("\n")
        stream.flush()

    return update, finish


def _raw_frames(path, progress=False):
    """Frames as text: dicts with the header items and ``names``/``rows``
    (the data lines, unparsed). A truncated last frame, as a running
    simulation leaves (or one that stopped on an error, leaving a gzip
    stream without its end), is dropped with a warning."""
    text, raw = _open(path)
    total = max(os.path.getsize(path), 1)
    update, finish = progress_bar(Path(path).name) if progress else (None, None)
    lines = iter(text)
    item, count, index = {}, 0, 0
    try:
        for line in lines:
            if not line.strip():
                continue
            if not line.startswith("ITEM:"):
                raise ValueError(f"{path}: expected an 'ITEM:' line in frame {index}, got {line.strip()!r}")
            words = line[5:].split()
            if words[0] == "TIMESTEP":
                item["timestep"] = int(next(lines).split()[0])
            elif words[0] == "TIME":
                item["time"] = float(next(lines))
            elif words[0] == "UNITS":
                next(lines)  # the units style: the tools assume micro
            elif words[:2] == ["NUMBER", "OF"]:
                count = int(next(lines))
            elif words[:2] == ["BOX", "BOUNDS"]:
                item["box"] = parse_box(words[2:], [next(lines) for _ in range(3)])
            elif words[0] in ("ATOMS", "ENTRIES"):
                rows = list(itertools.islice(lines, count))
                if len(rows) < count or (rows and not rows[-1].endswith("\n")):
                    raise StopIteration
                item.update(kind="atoms" if words[0] == "ATOMS" else "entries", names=words[1:],
                            rows=rows, index=index)
                yield item
                if update:
                    update(raw.tell() / total, index + 1)
                item, count, index = {}, 0, index + 1
            else:
                raise ValueError(f"{path}: unknown dump item {' '.join(words)!r}")
    except (StopIteration, EOFError):  # the file (or its gzip stream) ended inside a frame
        print(f"warning: {path}: the last frame (timestep {item.get('timestep')}) is incomplete; dropped",
              file=sys.stderr)
    finally:
        if finish:
            finish()
        text.close()


def _parse_columns(names, rows):
    """Dict of column arrays from data lines. Numbers go through numpy's fast
    reader; a dump with a text column (e.g. ``element``) takes the slow path."""
    if not rows:
        return {name: np.empty(0, int if name in INTEGER_COLUMNS else float) for name in names}
    try:
        table = np.loadtxt(rows, dtype=float, ndmin=2)
        columns = dict(zip(names, table.T))
    except ValueError:
        tokens = np.array([row.split() for row in rows])
        columns = {}
        for name, column in zip(names, tokens.T):
            try:
                columns[name] = column.astype(float)
            except ValueError:
                columns[name] = column
    if len(columns) != len(names):
        raise ValueError(f"dump header names {len(names)} columns, rows have {len(columns)}")
    return {name: (values.astype(np.int64) if name in INTEGER_COLUMNS else values)
            for name, values in columns.items()}


def _frame(item):
    return Frame(item["timestep"], item.get("box"), _parse_columns(item["names"], item["rows"]),
                 item["kind"], item["index"], item.get("time"))


def parse_selection(text):
    """``--frame`` argument -> what ``select`` takes: 'all' -> None, 'last' ->
    -1, 'N' -> N (negative counts from the end), 'A:B[:S]' -> slice, as Python
    indexes a list of the frames."""
    text = str(text).strip()
    if text == "all":
        return None
    if text == "last":
        return -1
    try:
        if ":" in text:
            parts = [int(p) if p.strip() else None for p in text.split(":")]
            if len(parts) > 3:
                raise ValueError
            return slice(*parts)
        return int(text)
    except ValueError:
        raise ValueError(f"frame selection {text!r} is not 'all', 'last', an index N or a slice A:B[:S]")


def _select(items, select):
    """Apply ``select`` (None, int or slice, as ``parse_selection`` makes) to
    a stream. Negative positions count from the end, which a stream knows only
    once exhausted, so they keep just the last frames needed."""
    if select is None:
        yield from items
        return
    if isinstance(select, (int, np.integer)):
        select = slice(select, None if select == -1 else select + 1) if select < 0 else slice(select, select + 1)
    start, stop, step = select.start or 0, select.stop, select.step or 1
    if step < 1:
        raise ValueError("frame selection: the step must be positive")
    if start >= 0 and (stop is None or stop >= 0):
        yield from itertools.islice(items, start, stop, step)
    elif start < 0 and (stop is None or stop < 0):
        tail = list(collections.deque(items, maxlen=-start))
        # the tail ends where the stream ends, so a negative stop indexes it directly
        yield from tail[slice(None, stop, step)]
    else:
        yield from list(items)[select]


def read_frames(path, select=None, progress=False, kind=None):
    """Frames of a LAMMPS text dump, one at a time (a generator).

    ``select``: None (all), an int index or a slice over the frames in file
    order (see ``parse_selection``). ``kind``: "atoms" or "entries" to insist
    on ``dump custom`` or ``dump local``. ``progress`` draws a bar on stderr.
    """
    for item in _select(_raw_frames(path, progress), select):
        if kind is not None and item["kind"] != kind:
            expected = "a per-atom dump (ITEM: ATOMS)" if kind == "atoms" else "a dump local (ITEM: ENTRIES)"
            raise ValueError(f"{path}: frame {item['index']} is not {expected}")
        yield _frame(item)


def read_dump(path, select=None, progress=False):
    """Frames of a ``dump custom`` (per-atom) file; see ``read_frames``."""
    return read_frames(path, select, progress, kind="atoms")


def read_local(path, select=None, progress=False):
    """Frames of a ``dump local`` file; see ``read_frames``."""
    return read_frames(path, select, progress, kind="entries")


def read_log(path):
    """Thermo tables of a LAMMPS log file: a list with one dict per run, column
    name -> array, in the order the runs appear.

    A table starts after the "Per MPI rank memory allocation" line (older
    LAMMPS: "Memory usage per processor") with its header line, and ends at
    "Loop time of". Lines inside it that are not a full row of numbers
    (warnings) are skipped. ``thermo_style multi`` and yaml tables are not read.
    """
    tables, names, rows = [], None, []
    with open(path, errors="replace") as log:
        for line in log:
            if line.startswith(("Per MPI rank memory allocation", "Memory usage per processor")):
                names, rows = [], []
            elif names == []:
                names = line.split()
            elif names:
                if line.startswith("Loop time of"):
                    tables.append(_table(names, rows))
                    names = None
                    continue
                words = line.split()
                if len(words) == len(names):
                    try:
                        rows.append([float(w) for w in words])
                    except ValueError:
                        pass
    # a run still going (or killed) has no "Loop time" line: keep what it printed
    if names and rows:
        tables.append(_table(names, rows))
    return tables


def _table(names, rows):
    return dict(zip(names, np.array(rows, float).reshape(-1, len(names)).T))


def join_runs(tables, names):
    """One table of ``names`` from the runs (``read_log``) that have them all,
    concatenated; a run's first row is dropped when it repeats the previous
    run's last step (each run prints its starting step again)."""
    chosen = [t for t in tables if all(n in t for n in names)]
    if not chosen:
        have = sorted({n for t in tables for n in t})
        raise ValueError(f"no thermo table has all of {names}; columns present: {have}")
    key = "Step" if all("Step" in t for t in chosen) else None
    parts, last = [], None
    for table in chosen:
        keep = np.ones(len(table[names[0]]), bool)
        if key and last is not None and len(keep) and table[key][0] == last:
            keep[0] = False
        parts.append({n: table[n][keep] for n in set(names) | ({key} if key else set())})
        last = table[key][-1] if key and len(table[key]) else last
    return {n: np.concatenate([p[n] for p in parts]) for n in parts[0]}
