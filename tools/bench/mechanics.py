#!/usr/bin/env python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The two mechanical checks of the speed-against-accuracy axes, per method setting: the
Laplace area of an isolated stiff cell and the contact force between two stiff cells
pressed together. A benchmark-style script (prints a table, writes a CSV), not a test:

    PYTHONPATH=tools /usr/bin/python3 tools/bench/mechanics.py [--out examples/charts]

For each setting of tools/bench/fidelity.py's axes (time step, beads per cell N with the
same scaling of the parameters, same-cell repulsion, adhesion):
  laplace  one stiff cell at the constant P = 100 nN/um of potentials/epicell2d.params,
           relaxed for 100 us: its area against the discrete Laplace law of its N and K
           (A = N/2 R^2 sin(2 pi / N), R = K l0 / (2 K sin(pi/N) - P cos(pi/N))), and
           against the finest setting's area (dt 0.0025 us, N = 76)
  contact  two stiff cells at P = 100 between walls 20 um apart (their free diameters add
           up to 22.9 um), relaxed for 200 us: the contact force |F_ab| between them
           (compute epicell/contact, mean over the last 50 us) against the finest setting's
The cells' positions are deterministic (no seeds), so these are differences of method,
not noise: the equilibrium does not depend on the time step, the discretisation does.
"""
import argparse
import csv
import re
import subprocess
import tempfile
from pathlib import Path

import numpy as np

from epicell2d import bench, columns, dumps
from fidelity import PARAMS, l0, scaled_params

ROOT = Path(__file__).resolve().parents[2]
P = 100.0          # nN/um, the file's constant pressure
K76 = 4000.0       # nN/um, the stiff K at N = 76 (E_m = K l0 is held fixed)

SETTINGS = [
    ("finest", {"dt": 0.0025}),
    ("default", {}),
    ("dt 0.01 (fast)", {"dt": 0.01}),
    ("dt 0.015", {"dt": 0.015}),
    ("dt 0.02 (faster)", {"dt": 0.02}),
    ("self no", {"self": "no"}),
    ("no adhesion", {"kA": 0.0}),
    ("N 56", {"beads": 56}),
    ("N 64", {"beads": 64}),
    ("N 100", {"beads": 100}),
]
DEFAULT = {"dt": 0.005, "beads": 76, "self": "yes", "kA": None}


def laplace_area(beads):
    k = K76 * l0(76) / l0(beads)
    r = k * l0(beads) / (2 * k * np.sin(np.pi / beads) - P * np.cos(np.pi / beads))
    return beads / 2 * r ** 2 * np.sin(2 * np.pi / beads)


def script(s, params, mol, cells, microseconds):
    every = max(1, round(1.0 / s["dt"]))
    place = "\n".join(f"create_atoms 0 single {x} 0 0 mol cell {i + 1} units box"
                      for i, x in enumerate(cells))
    walls = ("fix walls all wall/harmonic xlo -10.0 1.0e4 0.0 1.0 xhi 10.0 1.0e4 0.0 1.0 "
             "units box") if len(cells) > 1 else ""
    return f"""
plugin load ${{plugin}}
units micro
dimension 2
atom_style bond
boundary f f p
atom_modify map array
region box block -40 40 -40 40 -0.5 0.5
create_box 2 box bond/types 2 extra/bond/per/atom 2 extra/special/per/atom 6
molecule cell {mol}
{place}
special_bonds lj 0.0 0.0 0.0
bond_style epicell/membrane
bond_coeff * file {params} stiff soft
pair_style epicell/contact self {s['self']}
pair_coeff * * file {params} stiff soft
comm_modify cutoff 2.0
neighbor 0.3 bin
fix p all epicell/pressure law constant file {params} stiff soft
{walls}
fix nve all nve
fix medium all epicell/medium file {params} stiff soft
fix 2d all enforce2d
timestep {s['dt']}
compute cell all epicell/cell pressure p
compute contact all epicell/contact
compute area all reduce max {columns.cell('area')}
compute force all reduce max {columns.contact('fmag')}
variable time equal step*dt
thermo_style custom step v_time c_area c_force
thermo {every}
run {round(microseconds / s['dt'])}
"""


def run(lmp, plugin, s, cells, microseconds):
    with tempfile.TemporaryDirectory() as tmp:
        params = PARAMS
        if s["beads"] != 76 or s["kA"] is not None:
            params = scaled_params(s["beads"], s["kA"], tmp)
        mol = Path(tmp, "stiff.mol")
        subprocess.run(["/usr/bin/python3", str(ROOT / "tools" / "epicell-cells"), "molecule",
                        "--n", str(s["beads"]), "--type", "1", "-o", str(mol)], check=True,
                       capture_output=True)
        r = bench.run(lmp, script(s, params, mol, cells, microseconds), 1, tmp, "mech",
                      switches=("-var", "plugin", plugin), check=False)
        if r.returncode != 0 or not re.search(r"^Loop time", r.log, re.M):
            raise RuntimeError(f"{s}: LAMMPS failed: {r.log[-800:]}")
        return dumps.read_log(Path(tmp, "mech.log"))[-1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=str(ROOT / "examples" / "charts"))
    a = ap.parse_args()
    lmp, plugin = bench.lammps_and_plugin()
    rows = []
    for label, change in SETTINGS:
        s = dict(DEFAULT, **change)
        one = run(lmp, plugin, s, [0.0], 100.0)
        two = run(lmp, plugin, s, [-5.0, 5.0], 200.0)
        last = np.asarray(two["v_time"]) >= 150.0
        rows.append({"label": label, "dt": s["dt"], "beads": s["beads"], "self": s["self"],
                     "kA": "file" if s["kA"] is None else s["kA"],
                     "area": float(one["c_area"][-1]), "laplace": laplace_area(s["beads"]),
                     "force": float(np.mean(np.asarray(two["c_force"])[last])),
                     "force_spread": float(np.ptp(np.asarray(two["c_force"])[last]))})
        print(f"{label:18s} area {rows[-1]['area']:8.3f} um^2 (Laplace {rows[-1]['laplace']:8.3f}), "
              f"contact force {rows[-1]['force']:8.2f} nN", flush=True)
    ref = rows[0]
    print(f"\n{'setting':18s} {'area':>8s} {'vs Laplace':>11s} {'vs finest':>10s} {'force':>8s} "
          f"{'vs finest':>10s}")
    for r in rows:
        r["area_vs_laplace"] = r["area"] / r["laplace"] - 1
        r["area_vs_finest"] = r["area"] / ref["area"] - 1
        r["force_vs_finest"] = r["force"] / ref["force"] - 1
        print(f"{r['label']:18s} {r['area']:8.3f} {r['area_vs_laplace']:+11.2e} "
              f"{r['area_vs_finest']:+10.2e} {r['force']:8.2f} {r['force_vs_finest']:+10.2e}")
    path = Path(a.out) / "mechanics.csv"
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows({k: (round(v, 6) if isinstance(v, float) else v) for k, v in r.items()}
                    for r in rows)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
