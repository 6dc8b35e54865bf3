# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The contact forces of a scene run after proliferation stopped (-var relax C,
examples/common/relax.lmp): the paper's S4. tools/report/relaxation.py prints them;
tools/report/measures.py takes relaxation_ratio from them."""
import re
from pathlib import Path

import numpy as np

from epicell2d import columns, dumps


def stop_and_cycle(log):
    """(the last step of the growth run, the division cycle in us, the time step in us) from
    a scene log with a relaxation run."""
    text = Path(log).read_text()
    tables = dumps.read_log(log)
    if len(tables) < 2:
        raise SystemExit(f"relaxation: {log}: one run only; run the scene with -var relax C")
    cycle = re.search(r"^division cycle: ([0-9.eE+-]+) us", text, re.M)
    if not cycle:
        raise SystemExit(f"relaxation: {log}: no 'division cycle:' line (not a scene log)")
    steps, times = np.asarray(tables[-2]["Step"], int), np.asarray(tables[-2]["v_time"], float)
    dt = (times[-1] - times[0]) / (steps[-1] - steps[0])
    return int(steps[-1]), float(cycle.group(1)), dt


def series(folder):
    """Rows (step, cycles since the stop, contacts, median F_ab, ratio to the stop's median)
    of one run from the stop on."""
    folder = Path(folder)
    log = folder / "log.log" if (folder / "log.log").exists() else folder / "log.lammps"
    stop, cycle, dt = stop_and_cycle(log)
    rows, at_stop = [], None
    for frame in dumps.read_local(folder / "contacts.dump.gz"):
        if frame.timestep < stop:
            continue
        force = np.asarray(frame.columns[columns.contact("fmag")], float)
        median = float(np.median(force)) if force.size else 0.0
        if at_stop is None:
            if frame.timestep != stop:
                raise SystemExit(f"relaxation: {folder}: no frame at the stop (step {stop}); "
                                 f"the dump interval must divide the growth run's steps")
            at_stop = median
        rows.append((frame.timestep, (frame.timestep - stop) * dt / cycle, int(force.size), median,
                     median / at_stop if at_stop > 0 else float("nan")))
    return rows


def ending(folder):
    """How the run ended: "complete", or "error at step N" from the log's first ERROR line
    (a cell that inflates without bound stops the bond style, naming the step)."""
    folder = Path(folder)
    log = folder / "log.log" if (folder / "log.log").exists() else folder / "log.lammps"
    for line in Path(log).read_text().splitlines():
        if line.startswith("ERROR"):
            step = re.search(r"at step (\d+)", line)
            return f"error at step {step.group(1)}" if step else "error"
    return "complete"
