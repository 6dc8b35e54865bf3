#!/usr/bin/python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Where a scene's time goes (issue 15, item 4: the profile of a paper scene that misses
10 minutes): runs the scene's own input script (examples/SCENE/in.SCENE, as
tools/bench/step_cost.py does) for --steps steps on --ranks MPI ranks under `perf record`,
and prints the share of the samples of each group of functions (the model's styles,
LAMMPS's integrator and fixes, its neighbour lists, its communication, MPI's waiting, the
kernel, output) with the top functions, next to LAMMPS's own timing breakdown of the same
run. A benchmark (prints, writes a CSV), not a test.

    PYTHONPATH=tools /usr/bin/python3 tools/bench/profile.py [--scene tumour] [--size paper]
        [--steps 20000] [--ranks 2] [--top 15] [--csv examples/charts/profile-tumour.csv]

The run starts from the scene's starting cells (the paper tumour: 331 cells, 25,156 beads),
so it profiles the start of the scene, not its full arena; the groups' shares of a step
are what the profile is for. perf samples every process of the run (both ranks) at 999
Hz; a function's share is of all samples, the set-up included (a few per cent).
"""
import argparse
import csv
import re
import subprocess
import tempfile
from pathlib import Path

import step_cost  # the scene command beside this script (its folder is on the import path)
from epicell2d import bench

# (group, pattern on "dso symbol"): the first match names a sample's group
GROUPS = (
    ("pair epicell/contact", r"PairEpiCellContact"),
    ("bond epicell/membrane", r"BondEpiCellMembrane"),
    ("fix epicell/pressure", r"FixEpiCellPressure"),
    ("fix epicell/divide, cell sums, ring geometry",
     r"FixEpiCellDivide|FixEpiCellState|cell_sums|EpiCell::Ring::|check_cell_convention|cell_contact|divide_cells"),
    ("ring table (RingTopology)", r"RingTopology"),
    ("computes epicell/*", r"ComputeEpiCell"),
    ("fix epicell/medium", r"FixEpiCellMedium"),
    ("LAMMPS neighbour lists", r"NPair|NBin|NStencil|Neighbor::|NTopo|closest_image|minimum_image"),
    ("LAMMPS communication", r"Comm(Brick|Tiled)?::|AtomVec\w*::(pack|unpack)|Irregular|Balance|RCB"),
    ("LAMMPS integrator and fixes", r"FixNVE|FixViscous|FixEnforce2D|FixWall|FixLangevin|Verlet|Fix\w+::"),
    ("MPI library (waiting, copies)", r"libmpi|libopen-pal|libopen-rte|mca_|libucp|libucs|libfabric"),
    ("output (dumps, thermo)", r"Dump|Thermo|Output|printf|vfprintf|gz"),
    ("kernel", r"\[kernel"),
)


def group_of(dso, symbol):
    text = f"{dso} {symbol}"
    for name, pattern in GROUPS:
        if re.search(pattern, text):
            return name
    return "other (LAMMPS set-up, libc, ...)"


def perf_rows(data):
    """(share %, command, dso, symbol) of every function in the perf data file."""
    out = subprocess.run(["perf", "report", "-i", str(data), "--no-children", "--sort", "comm,dso,sym",
                          "--stdio", "--percent-limit", "0"], check=True, capture_output=True, text=True).stdout
    rows = []
    for line in out.splitlines():
        m = re.match(r"\s*([0-9.]+)%\s+(\S+)\s+(\S+)\s+\[[.k]\]\s+(.*)$", line)
        if m:
            rows.append((float(m[1]), m[2], m[3], m[4].strip()))
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scene", default="tumour", choices=["mixture", "friction", "tumour", "interface"])
    ap.add_argument("--size", default="paper", choices=["quick", "paper"])
    ap.add_argument("--steps", type=int, default=20000)
    ap.add_argument("--ranks", type=int, default=2)
    ap.add_argument("--top", type=int, default=15, help="functions listed")
    ap.add_argument("--plugin", help="plugin to load (default: build it with tools/setup/plugin.sh)")
    ap.add_argument("--csv", help="write the groups and the top functions here")
    args = ap.parse_args(argv)
    lmp, plugin = bench.lammps_and_plugin()
    plugin = args.plugin or plugin
    with tempfile.TemporaryDirectory() as where:
        cmd, log = step_cost.scene_command(lmp, plugin, args.scene, args.size, args.steps, args.ranks, where)
        data = Path(where) / "perf.data"
        subprocess.run(["perf", "record", "-F", "999", "-o", str(data), "--", *cmd], cwd=where, check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        timing = step_cost.timing_row(log, args.scene, args.size, args.ranks, args.steps)
        rows = [r for r in perf_rows(data) if r[1] == "lmp"]
    total = sum(r[0] for r in rows)
    groups = {}
    for share, _, dso, sym in rows:
        g = group_of(dso, sym)
        groups[g] = groups.get(g, 0.0) + 100.0 * share / total

    print(f"profile: {args.scene} at the {args.size} size, {timing['steps']} steps on {args.ranks} ranks, "
          f"{timing['atoms']:,} beads at the end: {timing['seconds']:.1f} s loop, {timing['us_per_step']:.0f} us "
          "per step")
    print("LAMMPS's timing breakdown (s, average over ranks): " +
          ", ".join(f"{s} {timing[s]:.2f}" for s in bench.SECTIONS))
    print("\nshare of the lmp processes' samples by group:")
    for g, v in sorted(groups.items(), key=lambda kv: -kv[1]):
        print(f"  {v:5.1f}%  {g}")
    print(f"\ntop {args.top} functions:")
    for share, _, dso, sym in sorted(rows, reverse=True)[:args.top]:
        print(f"  {100.0 * share / total:5.1f}%  {sym[:90]}  ({dso}; {group_of(dso, sym)})")
    if args.csv:
        with open(args.csv, "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(["kind", "name", "share_pct", "dso", "scene", "size", "ranks", "steps", "atoms",
                        "loop_s", "us_per_step"])
            meta = [args.scene, args.size, args.ranks, timing["steps"], timing["atoms"],
                    f"{timing['seconds']:.4g}", f"{timing['us_per_step']:.4g}"]
            for g, v in sorted(groups.items(), key=lambda kv: -kv[1]):
                w.writerow(["group", g, f"{v:.3f}", "", *meta])
            for share, _, dso, sym in sorted(rows, reverse=True)[:args.top]:
                w.writerow(["function", sym, f"{100.0 * share / total:.3f}", dso, *meta])
            for s in bench.SECTIONS:
                w.writerow(["lammps_section", s, f"{100.0 * timing[s] / timing['seconds']:.3f}", "", *meta])
        print(f"profile: wrote {args.csv}")


if __name__ == "__main__":
    main()
