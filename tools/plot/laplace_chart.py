#!/usr/bin/python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Area against pressure of isolated cells (examples/single-cell) next to the discrete
Laplace law A(P) of a ring of N harmonic springs, and the relative deviation."""
import argparse

import numpy as np

from epicell2d import columns, dumps


def laplace_area(pressure, K, l0, n):
    """Equilibrium area of a regular n-ring, R = K l0 / (2K sin(pi/n) - P cos(pi/n))."""
    denom = 2 * K * np.sin(np.pi / n) - pressure * np.cos(np.pi / n)
    radius = np.where(denom > 0, K * l0 / np.where(denom > 0, denom, 1), np.inf)
    return 0.5 * n * radius**2 * np.sin(2 * np.pi / n)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("logs", nargs="+", help="KIND=log.lammps pairs, e.g. soft=soft.log")
    ap.add_argument("--K", nargs="+", type=float, default=None,
                    help="spring constant per log in nN/um (default: stiff 4000, soft 1000)")
    ap.add_argument("--beads", type=int, default=76)
    ap.add_argument("--radius", type=float, default=4.0, help="rest radius R0 in um")
    ap.add_argument("-o", "--output", default="laplace.png")
    args = ap.parse_args(argv)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    l0 = 2 * args.radius * np.sin(np.pi / args.beads)
    fig, (ax, dev) = plt.subplots(2, 1, figsize=(6, 6.5), sharex=True,
                                  gridspec_kw={"height_ratios": [3, 1.3]})
    rows = []
    for k, spec in enumerate(args.logs):
        kind, path = spec.split("=", 1)
        K = args.K[k] if args.K else {"stiff": 4000.0, "soft": 1000.0}[kind]
        thermo = dumps.read_log(path)[-1]
        p, area = thermo[columns.pressure("mean_pressure")], thermo[columns.pressure("area")]
        theory = laplace_area(p, K, l0, args.beads)
        colour = {"stiff": "tab:red", "soft": "tab:blue"}.get(kind, None)
        grid = np.linspace(0, p.max(), 300)
        ax.plot(grid, laplace_area(grid, K, l0, args.beads), color=colour, lw=1,
                label=f"{kind}: Laplace law, K = {K:g} nN/um")
        ax.plot(p, area, "o", ms=3, color=colour, label=f"{kind}: simulation")
        rel = (area - theory) / theory
        dev.plot(p, 100 * rel, "o-", ms=3, color=colour)
        rows.append((kind, K, p.max(), float(np.abs(rel[p > 0]).max())))
    ax.axhline(100.0, color="grey", ls="--", lw=0.8, label="A_div = 100 um^2")
    ax.set_ylabel("cell area (um^2)")
    ax.set_ylim(0, 300)
    ax.legend(fontsize=8)
    dev.set_xlabel("internal pressure P (nN/um)")
    dev.set_ylabel("simulation - theory (%)")
    dev.axhline(0, color="k", lw=0.5)
    fig.tight_layout()
    from epicell2d.draw import write_figure  # a 256-colour PNG
    write_figure(fig, args.output, dpi=130)
    for kind, K, pmax, worst in rows:
        print(f"{kind}: K = {K:g} nN/um, up to P = {pmax:g} nN/um, largest |deviation| = "
              f"{100 * worst:.3f} %")


if __name__ == "__main__":
    main()
