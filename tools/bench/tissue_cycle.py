#!/usr/bin/env python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The division cycle of the scenes: the doubling time of a young open tissue, against
the medium friction gamma_m. A benchmark-style script (prints a table, writes a CSV),
not a test:

    PYTHONPATH=tools /usr/bin/python3 tools/bench/tissue_cycle.py [--size paper] [--ranks 2]
        [--out examples/charts/tissue_cycle.csv]

Runs the mixture scene (examples/mixture/in.mixture, default growth law, mu = 0) for
150 us x gamma_m / 100 at gamma_m = 50, 100, 200 ug/s per bead, and fits ln N(t) of its
soft cells by least squares from their first division (~15 us x gamma_m / 100: every
starting cell grows from 50 to 100 um^2 as an isolated one does) to the end. The doubling
time ln 2 / slope is the scenes' division cycle (examples/README.md). Time in the medium
is viscous, so the cycle should be proportional to gamma_m: the script prints the ratio.
"""
import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from division_cycle import plugin_and_lmp, write_csv
from epicell2d import columns, dumps
from epicell2d.celltypes import SOFT

ROOT = Path(__file__).resolve().parents[2]

BASE_US = 150.0      # run length at gamma_m = 100 (the mixture's first two doublings)
FIRST_US = 15.0      # the starting cells' synchronous first division at gamma_m = 100


def doubling(lmp, plugin, size, gamma, ranks):
    scale = gamma / 100.0
    with tempfile.TemporaryDirectory() as tmp:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), lmp,
               "-in", str(ROOT / "examples" / "mixture" / "in.mixture"), "-screen", "none",
               "-log", "log.lammps", "-var", "plugin", plugin,
               "-var", "params", str(ROOT / "potentials" / "epicell2d.params"),
               "-var", "common", str(ROOT / "examples" / "common"),
               "-var", "data_dir", str(ROOT / "examples" / "data"), "-var", "size", size,
               "-var", "gamma", str(gamma), "-var", "cycles", "1",
               "-var", "cycle", str(BASE_US * scale), "-var", "every", "1000"]
        res = subprocess.run(cmd, cwd=tmp, capture_output=True, text=True)
        log = Path(tmp, "log.lammps")
        if res.returncode != 0 or not log.exists():
            sys.exit(f"LAMMPS failed at gamma_m = {gamma}:\n{res.stderr[-2000:]}")
        thermo = dumps.read_log(log)[-1]
    time, soft = thermo["v_time"], thermo[columns.divide("living", ctype=SOFT)]
    keep = time >= FIRST_US * scale
    slope = np.polyfit(time[keep], np.log(soft[keep]), 1)[0]
    return np.log(2) / slope, int(soft[0]), int(soft[-1]), float(time[-1])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--size", choices=("quick", "paper"), default="paper")
    ap.add_argument("--ranks", type=int, default=2)
    ap.add_argument("--out", default=str(ROOT / "examples" / "charts" / "tissue_cycle.csv"))
    a = ap.parse_args()
    lmp, plugin = plugin_and_lmp()
    rows = []
    for gamma in (50.0, 100.0, 200.0):
        t2, first, last, end = doubling(lmp, plugin, a.size, gamma, a.ranks)
        rows.append({"size": a.size, "gamma_m": gamma, "doubling_us": round(t2, 2),
                     "doubling_per_gamma": round(t2 / gamma, 4), "soft_start": first,
                     "soft_end": last, "end_us": end})
        print(f"mixture {a.size}, gamma_m = {gamma:5.0f} ug/s: soft cells {first} -> {last} in {end:.0f} us, "
              f"doubling time {t2:6.1f} us ({t2 / gamma:.3f} us per ug/s)")
    write_csv(rows, a.out)


if __name__ == "__main__":
    main()
