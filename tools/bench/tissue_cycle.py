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
import sys
import tempfile
from pathlib import Path

import numpy as np

from epicell2d import bench
from epicell2d import columns, dumps
from epicell2d.celltypes import SOFT

ROOT = Path(__file__).resolve().parents[2]

BASE_US = 150.0      # run length at gamma_m = 100 (the mixture's first two doublings)
FIRST_US = 15.0      # the starting cells' synchronous first division at gamma_m = 100


def doubling(lmp, plugin, size, gamma, ranks):
    scale = gamma / 100.0
    with tempfile.TemporaryDirectory() as tmp:
        script, switches = bench.scene("mixture", plugin, size=size, gamma=gamma, cycles=1,
                                       cycle=BASE_US * scale, every=1000)
        r = bench.run(lmp, script, ranks, tmp, "mixture", switches=switches, check=False)
        log = Path(tmp, "mixture.log")
        if r.returncode != 0 or not log.exists():
            sys.exit(f"LAMMPS failed at gamma_m = {gamma}:\n{r.log[-2000:]}")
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
    lmp, plugin = bench.lammps_and_plugin()
    rows = []
    for gamma in (50.0, 100.0, 200.0):
        t2, first, last, end = doubling(lmp, plugin, a.size, gamma, a.ranks)
        rows.append({"size": a.size, "gamma_m": gamma, "doubling_us": round(t2, 2),
                     "doubling_per_gamma": round(t2 / gamma, 4), "soft_start": first,
                     "soft_end": last, "end_us": end})
        print(f"mixture {a.size}, gamma_m = {gamma:5.0f} ug/s: soft cells {first} -> {last} in {end:.0f} us, "
              f"doubling time {t2:6.1f} us ({t2 / gamma:.3f} us per ug/s)")
    bench.write_csv(rows, a.out)


if __name__ == "__main__":
    main()
