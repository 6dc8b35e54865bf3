#!/usr/bin/env python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The division cycle of an isolated cell under each growth law: the time from a
rest-size ring (50 um^2, just born) to its first division (A >= A_div = 100 um^2, checked
every 20 steps), against the medium friction gamma_m. A benchmark-style script (prints a
table, writes a CSV), not a test:

    /usr/bin/python3 tools/bench/division_cycle.py [--out examples/charts/division_cycle.csv]

Laws: constant P = 100 nN/um (the default: identical pressure; also at P = 90 and 150, the
law's one parameter), and the ramp from 0 at 0.025 nN/um/us (the first reading of the
model). Under the ramp the cycle is set by the
rate (the cell follows the quasi-static Laplace law); under a constant pressure above the
soft ring's critical 82.7 nN/um it is set by gamma_m alone (no equilibrium to slow it)."""
import argparse
import re
import sys
import tempfile
from pathlib import Path

from epicell2d import bench, columns

ROOT = Path(__file__).resolve().parents[2]
PARAMS = ROOT / "potentials" / "epicell2d.params"

SCRIPT = """plugin load {plugin}
units micro
dimension 2
atom_style bond
boundary f f p
atom_modify map array
region box block -60 60 -60 60 -0.5 0.5
create_box 2 box bond/types 2 extra/bond/per/atom 2 extra/special/per/atom 6
molecule cell {mol}
create_atoms 0 single 0 0 0 mol cell 1 units box
mass * 13.157894736842
bond_style epicell/membrane
bond_coeff * file {params} stiff soft
comm_modify cutoff 4.0
fix p all epicell/pressure {law}
fix div all epicell/divide 20 pressure p type * 100 0 0 0
fix nve all nve
fix medium all viscous {gamma}
fix 2d all enforce2d
timestep 0.005
thermo 100000
variable first equal {divisions}
fix stop all halt 20 v_first > 0.5 error continue
run {steps}
print "CYCLE $(step*dt) $({divisions})"
"""

LAWS = {"constant P=100": "type * 100.0", "constant P=90": "type * 90.0", "constant P=150": "type * 150.0",
        "ramp 0->100 at 0.025": "law ramp type * 0.0 100.0 0.025"}


def cycle(lmp, plugin, kind, law, gamma, steps):
    with tempfile.TemporaryDirectory() as tmp:
        mol = ROOT / "examples" / "single-cell" / f"{kind}.mol"
        script = SCRIPT.format(plugin=plugin, mol=mol, params=PARAMS, law=law, gamma=gamma,
                               steps=steps, divisions=columns.divide("divisions"))
        r = bench.run(lmp, script, 1, tmp, "cycle", check=False)
        log = r.log
        m = re.search(r"^CYCLE (\S+) (\S+)", log, re.M)
        if r.returncode != 0 or not m:
            sys.exit(f"LAMMPS failed for {kind} {law} gamma={gamma}:\n{log[-2000:]}")
        t, divided = float(m.group(1)), float(m.group(2))
        return t if divided > 0.5 else float("inf")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=str(ROOT / "examples" / "charts" / "division_cycle.csv"))
    a = ap.parse_args()
    lmp, plugin = bench.lammps_and_plugin()
    rows = []
    for name, law in LAWS.items():
        gammas = [50.0, 100.0, 200.0] if name == "constant P=100" else [100.0]
        steps = 200000 if name.startswith("constant") else 1000000
        for kind in ("soft", "stiff"):
            for g in gammas:
                t = cycle(lmp, plugin, kind, law, g, steps)
                rows.append({"law": name, "cell": kind, "gamma_m": g, "cycle_us": t})
                print(f"{name:22s} {kind:5s} gamma_m={g:5.0f} ug/s: first division after "
                      f"{t:8.1f} us")
    bench.write_csv(rows, a.out)


if __name__ == "__main__":
    main()
