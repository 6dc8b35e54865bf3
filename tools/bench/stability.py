#!/usr/bin/env python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The largest stable time step of the model against its stiff and dissipative
parameters, measured by bisection and drawn over the theoretical limits. A
benchmark-style script (prints a table, writes a CSV and a chart), not a test:

    /usr/bin/python3 tools/bench/stability.py [--out examples/charts] [--span 20]

The system: 7 cells (4 stiff around 3 soft, a hexagonal patch 0.5 um apart) inflated
at the file's constant pressure for --span us (about three isolated soft division times),
so membranes stretch and contacts press, with friction mu = 200 ug/s on. One parameter
at a time is scaled (kR, K of both types, mu, gamma_m, P); for each value the time step
is bisected on a log scale between 0.001 and 0.2 us. A step is stable when the run ends
without an error (the styles stop on a non-finite position or a torn bond) and the cells'
mean area at the end is within 2% of the one at dt = 0.001 us.

Theoretical limits (velocity Verlet, bead mass m = cell mass / N):
  membrane   the chain's fastest mode, omega = 2 sqrt(K/m): dt < 2/omega = sqrt(m/K)
  contact    a bead pressed by z beads of a neighbour: omega^2 = 2 z kR / m (drawn for
             reference: a one-sided contact is left by a bead that overshoots, so it
             jitters rather than blows up, and the measurement does not see it)
  friction   each bead rubs against the z beads of the facing membrane within rA at
             contact distance rR, z = 2 sqrt(rA^2 - rR^2) / l0 = 3.4; the alternating
             mode's relative velocity is damped at 2 z mu / m: dt < m / (z mu)
  medium     velocity damped at rate gamma / m: dt < 2 m / gamma
Integrators: fix nve + fix viscous (the scenes'), fix nve/limit + fix viscous (a
displacement cap of 0.05 um per step: stable by construction, exact only below the cap),
and fix langevin at zero temperature with damp = m / gamma + fix nve (the same drag).
"""
import argparse
import csv
import math
import subprocess
import tempfile
from pathlib import Path

import numpy as np

from epicell2d import bench, columns

ROOT = Path(__file__).resolve().parents[2]

PARAMS = ROOT / "potentials" / "epicell2d.params"
MASS = 1000.0 / 76
BASE = {"kR": 1.0e4, "K": 1.0, "mu": 200.0, "gamma": 100.0, "P": 100.0}   # K: factor on the file's
SCAN = {"kR": (2.5e3, 1.0e4, 4.0e4, 1.6e5), "K": (0.25, 1.0, 4.0, 16.0), "mu": (0.0, 200.0, 800.0, 3200.0),
        "gamma": (25.0, 100.0, 400.0, 1600.0), "P": (25.0, 100.0, 200.0)}
INTEGRATORS = {
    "nve + viscous": "fix nve all nve\nfix medium all viscous {gamma}",
    "nve/limit + viscous": "fix nve all nve/limit 0.05\nfix medium all viscous {gamma}",
    "langevin T=0 + nve": "fix nve all nve\nfix medium all langevin 0.0 0.0 {damp} 4817",
}

SCRIPT = """plugin load {plugin}
units micro
dimension 2
atom_style bond
boundary f f p
atom_modify map array
read_data {data}
special_bonds lj 0.0 0.0 0.0
bond_style epicell/membrane
bond_coeff * file {params} stiff soft
pair_style epicell/contact self yes
pair_coeff * * file {params} stiff soft kR {kR} mu {mu}
comm_modify vel yes cutoff 3.0
neighbor 0.3 bin
fix p all epicell/pressure file {params} stiff soft
{integrator}
fix 2d all enforce2d
timestep {dt}
thermo_style custom step {area}
thermo_modify format float %.10g
thermo {steps}
run {steps}
print "AREA $({area}/{cells})"
"""


def params_copy(folder, k_factor, pressure):
    out = []
    for line in PARAMS.read_text().splitlines():
        w = line.split()
        if len(w) >= 4 and w[0] == "cell" and w[2] == "K":
            line = f"cell {w[1]} K {float(w[3]) * k_factor}"
        elif len(w) >= 4 and w[0] == "cell" and w[2] == "P":
            line = f"cell {w[1]} P {pressure}"
        out.append(line)
    path = Path(folder, "params")
    path.write_text("\n".join(out) + "\n")
    return path


def mean_area(lmp, plugin, data, folder, values, dt, span, integrator):
    params = params_copy(folder, values["K"], values["P"])
    steps = max(1, round(span / dt))
    fixes = INTEGRATORS[integrator].format(gamma=values["gamma"], damp=MASS / values["gamma"])
    script = SCRIPT.format(
        area=columns.pressure("area"), cells=columns.pressure("cells"),
        plugin=plugin, data=data, params=params, kR=values["kR"], mu=values["mu"], dt=dt,
        steps=steps, integrator=fixes)
    r = bench.run(lmp, script, 1, folder, "stab", check=False)
    for line in r.log.splitlines():
        if line.startswith("AREA "):
            area = float(line.split()[1])
            return area if r.returncode == 0 and math.isfinite(area) else None
    return None


def largest_stable(lmp, plugin, data, folder, values, span, integrator, iterations=7):
    ref = mean_area(lmp, plugin, data, folder, values, 0.001, span, integrator)
    if ref is None:
        return None, None
    lo, hi = math.log(0.001), math.log(0.2)
    top = mean_area(lmp, plugin, data, folder, values, 0.2, span, integrator)
    if top is not None and abs(top / ref - 1) < 0.02:
        return 0.2, ref
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        a = mean_area(lmp, plugin, data, folder, values, math.exp(mid), span, integrator)
        if a is not None and abs(a / ref - 1) < 0.02:
            lo = mid
        else:
            hi = mid
    return math.exp(lo), ref


L0, RR, RA = 2 * 4.0 * math.sin(math.pi / 76), 0.5, 0.75
Z = 2 * math.sqrt(RA ** 2 - RR ** 2) / L0      # facing beads within rA at contact distance


def theory(values):
    k_stiff = 4000.0 * values["K"]
    out = {"membrane": math.sqrt(MASS / k_stiff),
           "contact": 2.0 / math.sqrt(2 * Z * values["kR"] / MASS),
           "medium": 2 * MASS / values["gamma"]}
    out["friction"] = MASS / (Z * values["mu"]) if values["mu"] > 0 else math.inf
    out["lowest"] = min(out["membrane"], out["friction"], out["medium"])
    return out


def chart(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, grid_axes = plt.subplots(2, 3, figsize=(13, 8), sharey=True)
    axes, key_ax = grid_axes.flat[:len(SCAN)], grid_axes.flat[-1]
    styles = {"nve + viscous": ("o", "tab:red"), "nve/limit + viscous": ("s", "tab:green"),
              "langevin T=0 + nve": ("^", "tab:blue")}
    lines = {"membrane": ":", "contact": "--", "friction": "-.", "medium": (0, (1, 3)),
             "lowest": "-"}
    for ax, name in zip(axes, SCAN):
        pts = [r for r in rows if r["parameter"] == name]
        xs = sorted({r["value"] for r in pts})
        low = min(xs) if min(xs) > 0 else sorted(xs)[1] / 4
        grid = np.linspace(low, max(xs), 50) if name == "P" else np.geomspace(low, max(xs), 50)
        for key, ls in lines.items():
            ys = [theory(dict(BASE, **{name: g}))[key] for g in grid]
            ax.plot(grid, ys, ls=ls, color="0.2" if key == "lowest" else "0.55",
                    lw=2.0 if key == "lowest" else 1.0,
                    label="theory: lowest of membrane, friction, medium" if key == "lowest"
                    else f"theory: {key}")
        for integ, (marker, colour) in styles.items():
            sel = [r for r in pts if r["integrator"] == integ and r["dt_max"]]
            x = [r["value"] if r["value"] > 0 else grid[0] for r in sel]
            ax.plot(x, [r["dt_max"] for r in sel], marker=marker, color=colour, ls="none",
                    label=f"measured: {integ}", ms=7, alpha=0.85)
        ax.set_xscale("linear" if name == "P" else "log")
        ax.set_yscale("log")
        ax.set_ylim(1e-3, 0.5)
        ax.axhline(0.005, color="tab:red", lw=0.6, ls="--")
        ax.set_xlabel({"kR": "kR (nN/um)", "K": "K / file K (stiff 4000, soft 1000 nN/um)",
                       "mu": "mu (ug/s; 0 drawn at left)", "gamma": "gamma_m (ug/s per bead)",
                       "P": "P (nN/um)"}[name])
    for ax in grid_axes[:, 0]:
        ax.set_ylabel("largest stable time step (us)")
    handles, labels = axes[0].get_legend_handles_labels()
    key_ax.axis("off")
    key_ax.legend(handles + [plt.Line2D([], [], color="tab:red", lw=0.6, ls="--")],
                  labels + ["the scenes' time step, 0.005 us"], fontsize=8, loc="center")
    fig.suptitle("largest stable time step: measured (bisection, 7 cells, mu = 200 unless scanned; "
                 "tools/bench/stability.py) over the theoretical limits", fontsize=10)
    fig.tight_layout()
    from epicell2d.draw import write_figure  # a 256-colour PNG
    write_figure(fig, path, dpi=110)
    print(f"wrote {path}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=str(ROOT / "examples" / "charts"))
    ap.add_argument("--span", type=float, default=20.0, help="simulated us per trial")
    ap.add_argument("--integrators", nargs="*", default=list(INTEGRATORS))
    ap.add_argument("--chart-only", metavar="CSV", help="redraw the chart from a CSV of this script")
    a = ap.parse_args()
    if a.chart_only:
        with open(a.chart_only) as f:
            rows = [{**r, "value": float(r["value"]), "dt_max": float(r["dt_max"]) if r["dt_max"] else None}
                    for r in csv.DictReader(f)]
        chart(rows, Path(a.out) / "stability.png")
        return
    lmp, plugin = bench.lammps_and_plugin()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        data = Path(tmp, "cells.data")
        subprocess.run(["/usr/bin/python3", str(ROOT / "tools" / "epicell-cells"), "data", "--layout",
                        "cluster", "--count", "7", "--cluster", "3", "--box", "-40", "40", "-40", "40",
                        "-o", str(data)], check=True, capture_output=True)
        for name, scan in SCAN.items():
            for value in scan:
                values = dict(BASE, **{name: value})
                for integ in a.integrators:
                    dt, area = largest_stable(lmp, plugin, data, tmp, values, a.span, integ)
                    th = theory(values)
                    row = {"parameter": name, "value": value, "integrator": integ,
                           "dt_max": round(dt, 5) if dt else None,
                           "mean_area": round(area, 3) if area else None,
                           **{f"theory_{k}": round(v, 5) for k, v in th.items()}}
                    rows.append(row)
                    print(f"{name:6s} {value:10g} {integ:20s} dt_max {row['dt_max']}  "
                          f"theory: membrane {th['membrane']:.4f}, friction {th['friction']:.4f}, "
                          f"medium {th['medium']:.4f}", flush=True)
    out = Path(a.out)
    with open(out / "stability.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print(f"wrote {out / 'stability.csv'}")
    chart(rows, out / "stability.png")


if __name__ == "__main__":
    main()
