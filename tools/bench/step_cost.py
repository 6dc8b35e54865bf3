#!/usr/bin/python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Cost of a time step in the shipped tissue scenes: runs each scene's own input script
(examples/SCENE/in.SCENE at -var size quick|paper) for a fixed number of steps on 1 and
more MPI ranks, and prints wall time per step, nanoseconds per bead-step and LAMMPS's
timing breakdown (Pair, Bond, Neigh, Comm, Modify: the fixes, including our pressure and
division), best of --repeat runs. Writes the table as CSV.

    tools/bench/step_cost.py [--scenes mixture tumour] [--size quick] [--steps 20000]
                             [--ranks 1 2] [--repeat 2] [--plugin SO] [--laws constant area]
                             [-o step_cost.csv]

--plugin compares another build of the plugin (e.g. an older commit's) on the same scripts.
--laws runs each scene under each growth law of fix epicell/pressure (the scenes' -var law,
the shipped parameter file's values), interleaved within each repeat so that the laws are
timed side by side, and prints each law's time per step over the first law's.

The scenes' starting cells (not yet grown), so this is the cost per bead of the force
field, growth and division checks; a grown tissue costs about the same per bead.
"""
import argparse
import csv
import re
import sys
import tempfile
from pathlib import Path

from epicell2d import bench

ROOT = Path(__file__).resolve().parents[2]
SECTIONS = bench.SECTIONS


CYCLE_US, DT_US = 70.0, 0.005    # the scenes' division cycle and time step (examples/*/in.*)


def scene_command(lmp, plugin, scene, size, steps, ranks, where):
    """The mpirun command that runs examples/SCENE/in.SCENE at `size` for `steps` steps
    (its `cycles` variable set to steps dt / cycle) with frames only past the end, from the
    scratch folder `where` (epicell2d.bench.scene gives the paths absolute); and its log's
    path. profile.py runs the same command under perf."""
    cycles = steps * DT_US / CYCLE_US    # the scripts run cycles * cycle / dt steps
    script, switches = bench.scene(scene, plugin, size=size, cycles=cycles, every=10 * steps)
    name = f"{scene}-{ranks}"
    (Path(where) / f"{name}.in").write_text(script)
    log = Path(where) / f"{name}.log"
    cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), lmp,
           "-in", f"{name}.in", *switches, "-log", str(log), "-screen", "none"]
    return cmd, log


def run(lmp, plugin, scene, size, steps, ranks, where, law="constant"):
    cycles = steps * DT_US / CYCLE_US
    script, switches = bench.scene(scene, plugin, size=size, cycles=cycles, every=10 * steps, law=law)
    name = f"{scene}-{ranks}-{law}"
    r = bench.run(lmp, script, ranks, where, name, switches=switches)
    return dict(timing_row(r.folder / f"{name}.log", scene, size, ranks, steps), law=law)


def timing_row(log, scene, size, ranks, steps):
    """LAMMPS's loop time and timing breakdown of the scene run logged in `log`."""
    text = Path(log).read_text()
    loop = re.search(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", text)
    total, _, nsteps, atoms = float(loop[1]), int(loop[2]), int(loop[3]), int(loop[4])
    if abs(nsteps - steps) > 1:
        sys.exit(f"step_cost: {scene} ran {nsteps} steps, not {steps}: has its division cycle "
                 f"({CYCLE_US} us) or time step ({DT_US} us) changed?")
    row = {"scene": scene, "size": size, "ranks": ranks, "atoms": atoms, "steps": nsteps, "seconds": total,
           "us_per_step": 1e6 * total / nsteps, "ns_per_bead_step": 1e9 * total * ranks / (nsteps * atoms)}
    for name in SECTIONS:
        m = re.search(rf"^{name}\s*\|\s*[0-9.eE+-]+\s*\|\s*([0-9.eE+-]+)", text, re.M) or \
            re.search(rf"^{name}\s*\|\s*\|\s*([0-9.eE+-]+)", text, re.M)
        row[name] = float(m[1]) if m else float("nan")
    return row


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scenes", nargs="+", default=["mixture", "tumour"], choices=["mixture", "friction", "tumour"])
    ap.add_argument("--size", default="quick", choices=["quick", "paper"])
    ap.add_argument("--steps", type=int, default=20000)
    ap.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--repeat", type=int, default=2, help="runs per point; the fastest is kept")
    ap.add_argument("--plugin", help="plugin to load (default: build it with tools/setup/plugin.sh)")
    ap.add_argument("--laws", nargs="+", default=["constant"],
                    choices=["constant", "ramp", "inherit", "tissue", "area"],
                    help="growth laws to time side by side (default: constant)")
    ap.add_argument("-o", "--output", default="step_cost.csv")
    args = ap.parse_args(argv)
    lmp, plugin = bench.lammps_and_plugin()
    plugin = args.plugin or plugin
    rows = []
    with tempfile.TemporaryDirectory() as where:
        for scene in args.scenes:
            for ranks in args.ranks:
                # each repeat runs every law once, so the laws share the machine's state
                tries = {law: [] for law in args.laws}
                for _ in range(args.repeat):
                    for law in args.laws:
                        tries[law].append(run(lmp, plugin, scene, args.size, args.steps, ranks, where, law))
                rows += [min(t, key=lambda r: r["seconds"]) for t in tries.values()]
    head = f"{'scene':>8} {'size':>6} {'ranks':>5} {'law':>8} {'atoms':>7} {'us/step':>8} {'ns/bead-step':>12} " + \
        " ".join(f"{s:>7}" for s in SECTIONS)
    print(head)
    for r in rows:
        print(f"{r['scene']:>8} {r['size']:>6} {r['ranks']:>5} {r['law']:>8} {r['atoms']:>7} {r['us_per_step']:8.1f} "
              f"{r['ns_per_bead_step']:12.1f} " + " ".join(f"{r[s]:7.2f}" for s in SECTIONS))
    if len(args.laws) > 1:
        first = {(r["scene"], r["ranks"]): r for r in rows if r["law"] == args.laws[0]}
        for r in rows:
            base = first[(r["scene"], r["ranks"])]
            if r is not base:
                print(f"step_cost: {r['scene']} on {r['ranks']} ranks, law {r['law']} over {base['law']}: "
                      f"{r['ns_per_bead_step'] / base['ns_per_bead_step']:.3f} per bead-step, "
                      f"Modify {r['Modify'] / base['Modify']:.3f}")
    with open(args.output, "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    print(f"step_cost: wrote {args.output}", file=sys.stderr)


if __name__ == "__main__":
    main()
