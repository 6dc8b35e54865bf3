#!/usr/bin/python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Speed against accuracy of the time step: runs one small tissue scene (a 4 x 4 patch of
stiff and soft cells pressed together, growing, with friction) for the same simulated
time at several time steps, and charts the error of the final configuration against the
cost of the run. The error is the RMS bead displacement from the run at the smallest time
step; a run that blows up is marked unstable (the pressure fix stops it on a non-finite
position). Prints the table and writes a PNG and a CSV.

    PYTHONPATH=tools tools/bench/timestep_chart.py [--dt 0.0025 0.005 0.01 0.02 0.04] [--time 40] [--repeat 3] [-o out.png]
"""
import argparse
import csv
import os
import re
import sys
import tempfile
from pathlib import Path

import numpy as np

from epicell2d import bench, cells, lammpsio

ROOT = Path(__file__).resolve().parents[2]

SCRIPT = """
plugin load {plugin}
units micro
dimension 2
atom_style bond
boundary p p p
atom_modify map array
read_data {data}
special_bonds lj 0.0 0.0 0.0
mass * {mass}
bond_style epicell/membrane
bond_coeff * file {params} stiff soft
pair_style epicell/contact self yes
pair_coeff * * file {params} stiff soft
pair_coeff * * 1.0e4 0.5 100.0 0.75 200.0
comm_modify vel yes cutoff 2.0
neighbor 0.3 bin
fix p all epicell/pressure law ramp type 1 60.0 100.0 1.0 type 2 10.0 30.0 1.0
fix nve all nve
fix medium all viscous 100.0
fix 2d all enforce2d
timestep {dt}
thermo 1000
run {steps}
dump d all custom 1 final.dump id xu yu
dump_modify d sort id format float %.12g
run 0
"""


def make_scene(folder):
    spacing = 2 * 4.0 + 0.3
    grid = np.arange(4) * spacing
    centres = np.array([(x, y) for x in grid for y in grid])
    types = np.array([cells.STIFF if (k + k // 4) % 2 == 0 else cells.SOFT for k in range(16)])
    path = folder / "patch.data"
    lammpsio.write_data(path, centres, types, box=(-4.15, 4 * spacing - 4.15, -4.15, 4 * spacing - 4.15),
                        wrap=True)
    return path


def run(lmp, plugin, folder, data, dt, time):
    folder.mkdir(parents=True, exist_ok=True)
    steps = int(round(time / dt))
    script = SCRIPT.format(
        plugin=plugin, data=data, mass=cells.bead_mass(1000.0, 76), dt=dt, steps=steps,
        params=ROOT / "potentials" / "epicell2d.params")
    r = bench.run(lmp, script, 1, folder, "bench", check=False)
    log = r.log
    if r.returncode != 0 or "ERROR" in log:
        return None, None
    loop = float(re.search(r"Loop time of ([0-9.eE+-]+) on", log).group(1))
    lines = (folder / "final.dump").read_text().splitlines()
    start = max(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    xy = np.array([[float(v) for v in l.split()[1:3]] for l in lines[start + 1:]])
    return loop, xy


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dt", nargs="+", type=float, default=[0.00125, 0.0025, 0.005, 0.01, 0.02, 0.04],
                    help="time steps in us; the smallest is the reference")
    ap.add_argument("--time", type=float, default=40.0, help="simulated time in us")
    ap.add_argument("--lmp", default=os.environ.get("EPICELL_LMP"), help="LAMMPS binary")
    ap.add_argument("--plugin", default=os.environ.get("EPICELL_PLUGIN"), help="epicell2dplugin.so")
    ap.add_argument("--repeat", type=int, default=3,
                    help="runs per time step; the fastest counts (the machine may be shared)")
    ap.add_argument("-o", "--output", default="timestep.png")
    args = ap.parse_args(argv)
    if not args.lmp or not args.plugin:
        ap.error("give --lmp and --plugin (or set EPICELL_LMP, EPICELL_PLUGIN; "
                 "`bash tools/setup/plugin.sh` prints both)")

    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        data = make_scene(tmp)
        dts = sorted(args.dt)
        results = []
        for dt in dts:
            runs = [run(args.lmp, args.plugin, tmp / f"dt{dt}_{k}", data, dt, args.time)
                    for k in range(args.repeat)]
            times = [r[0] for r in runs if r[0] is not None]
            results.append((dt, min(times) if times else None, runs[0][1]))
    ref = results[0][2]
    if ref is None:
        sys.exit("the reference run (smallest dt) failed")
    rows = []
    for dt, loop, xy in results:
        if xy is None:
            rows.append((dt, float("nan"), float("nan"), "unstable"))
            continue
        err = float(np.sqrt(np.mean(np.sum((xy - ref) ** 2, axis=1))))
        rows.append((dt, loop / args.time, err, "ok"))
    print(f"{'dt (us)':>9} {'cost (s per us)':>16} {'RMS error (um)':>15}  status")
    for dt, cost, err, status in rows:
        print(f"{dt:9.5f} {cost:16.4f} {err:15.3e}  {status}")

    stem = Path(args.output).with_suffix("")
    with open(f"{stem}.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["dt_us", "wall_seconds_per_simulated_us", "rms_error_um", "status"])
        w.writerows(rows)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4.2))
    ok = [r for r in rows[1:] if r[3] == "ok"]
    ax.loglog([r[1] for r in ok], [r[2] for r in ok], "o-", color="tab:blue")
    for dt, cost, err, _ in ok:
        ax.annotate(f"dt = {dt:g} us", (cost, err), textcoords="offset points", xytext=(6, 4), fontsize=8)
    for dt, _, _, status in rows:
        if status == "unstable":
            ax.text(0.98, 0.04, f"dt = {dt:g} us: unstable", transform=ax.transAxes, ha="right",
                    fontsize=8, color="tab:red")
    ax.set_xlabel("cost (wall-clock seconds per simulated us, 1 core, 16 cells)")
    ax.set_ylabel(f"RMS bead error after {args.time:g} us (um)")
    ax.set_title(f"time step: accuracy against speed (reference dt = {rows[0][0]:g} us)", fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    from epicell2d.draw import write_figure  # a 256-colour PNG
    write_figure(fig, args.output, dpi=130)


if __name__ == "__main__":
    main()
