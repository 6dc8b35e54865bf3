#!/usr/bin/env python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""pair_style epicell/contact/kk against the plain styles, side by side: the mixture scene
(examples/mixture, growing and dividing, outputs included) in interleaved rounds under

    plain     the plain styles on a LAMMPS built with KOKKOS (tools/setup's default);
    kk        the same binary with -k on -sf kk (KOKKOS's atom style, neighbour lists,
              integrator and enforce2d, and pair epicell/contact/kk; the other EpiCell2D
              styles stay on the host, synchronised by LAMMPS), the kokkos package's
              default half neighbour list on one host thread;
    kkfull    the same with -pk kokkos neigh full (the full-list loop a GPU runs);
    nokokkos  (with --nokokkos-lmp and --nokokkos-plugin) the plain styles on a LAMMPS
              built without KOKKOS (EPICELL_KOKKOS=0 tools/setup/setup.sh): whether
              building KOKKOS in costs the plain styles anything.

    PYTHONPATH=tools /usr/bin/python3 tools/bench/kokkos.py [--ranks 2] [--rounds 3]
        [--size quick] [--cycles 3] [--nokokkos-lmp LMP --nokokkos-plugin SO] [--csv F]

Per run it prints LAMMPS's loop time, its Pair section and the cells at the end; then the
median of each configuration over the rounds and its ratio to `plain`. The rounds
alternate the order of the configurations; run nothing else meanwhile (other lmp
processes are waited for, as in scale.py). Every run must end with the same cells, or the
comparison stops: the kk pair's forces equal the plain ones to round-off (the tests), and
the divisions they drive must agree.
"""
import argparse
import csv
import statistics
import sys
import tempfile
from pathlib import Path

import scale_tissue as scale  # the scale benchmark's tissue and runs, beside this script
from epicell2d import bench, columns

ROOT = Path(__file__).resolve().parents[2]
KOKKOS = ("-k", "on", "-sf", "kk")


def scene(plugin, size, cycles, mu):
    """The mixture input with its variables set (absolute paths: it runs in a scratch folder)."""
    ex = ROOT / "examples"
    return f"""variable plugin index {plugin}
variable params index {ROOT / 'potentials' / 'epicell2d.params'}
variable common index {ex / 'common'}
variable data_dir index {ex / 'data'}
variable size index {size}
variable cycles index {cycles}
variable mu index {mu}
include {ex / 'mixture' / 'in.mixture'}
print "CELLS $({columns.divide('living')}) $({columns.divide('divisions')})"
"""


def cells_at_end(text):
    line = [l for l in text.splitlines() if l.startswith("CELLS")][-1]
    return tuple(float(v) for v in line.split()[1:])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ranks", type=int, default=2)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--size", default="quick")
    ap.add_argument("--cycles", type=float, default=3.0)
    ap.add_argument("--mu", type=float, default=0.0)
    ap.add_argument("--lmp")
    ap.add_argument("--plugin")
    ap.add_argument("--nokokkos-lmp")
    ap.add_argument("--nokokkos-plugin")
    ap.add_argument("--csv", help="write the runs to this CSV file")
    args = ap.parse_args(argv)

    lmp, plugin, _ = scale.lmp_and_plugin(args)
    configs = {"plain": (lmp, plugin, ()), "kk": (lmp, plugin, KOKKOS),
               "kkfull": (lmp, plugin, KOKKOS + ("-pk", "kokkos", "neigh", "full"))}
    if args.nokokkos_lmp and args.nokokkos_plugin:
        configs["nokokkos"] = (args.nokokkos_lmp, args.nokokkos_plugin, ())
    scale.wait_for_idle(30)
    rows = []
    names = list(configs)
    for r in range(args.rounds):
        order = names[r % len(names):] + names[:r % len(names)]
        for name in order:
            exe, so, switches = configs[name]
            with tempfile.TemporaryDirectory() as tmp:
                text, wall, _ = scale.lammps(exe, scene(so, args.size, args.cycles, args.mu),
                                             args.ranks, tmp, name, rss=False, switches=switches)
            runs = bench.parse_runs(text)
            row = {"config": name, "round": r, "ranks": args.ranks, "size": args.size,
                   "cycles": args.cycles, "mu": args.mu,
                   "loop_s": sum(x["loop"] for x in runs), "pair_s": sum(x["Pair"] for x in runs),
                   "neigh_s": sum(x["Neigh"] for x in runs), "modify_s": sum(x["Modify"] for x in runs),
                   "wall_s": wall, "cells": cells_at_end(text)}
            rows.append(row)
            print(f"round {r} {name:9s} loop {row['loop_s']:7.1f} s  pair {row['pair_s']:6.1f} s  "
                  f"neigh {row['neigh_s']:5.1f} s  modify {row['modify_s']:5.1f} s  "
                  f"cells {row['cells']}", flush=True)
    ends = {row["cells"] for row in rows}
    if len(ends) != 1:
        sys.exit(f"kokkos: the runs ended with different cells: {sorted(ends)}")
    med = {n: {k: statistics.median(row[k] for row in rows if row["config"] == n)
               for k in ("loop_s", "pair_s", "neigh_s", "modify_s")} for n in names}
    print(f"\nmedians over {args.rounds} rounds ({args.size} mixture, {args.cycles:g} cycles, "
          f"{args.ranks} ranks, mu = {args.mu:g}; every run ended with cells {ends.pop()}):")
    for n in names:
        m = med[n]
        print(f"  {n:9s} loop {m['loop_s']:7.1f} s ({m['loop_s'] / med['plain']['loop_s']:.2f} of plain)  "
              f"pair {m['pair_s']:6.1f} s ({m['pair_s'] / med['plain']['pair_s']:.2f})  "
              f"neigh {m['neigh_s']:5.1f} s  modify {m['modify_s']:5.1f} s")
    if args.csv:
        with open(args.csv, "w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=list(rows[0]))
            w.writeheader()
            for row in rows:
                w.writerow({**row, "cells": " ".join(f"{c:g}" for c in row["cells"])})
    return 0


if __name__ == "__main__":
    sys.exit(main())
