#!/usr/bin/python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Cost of a time step in the shipped tissue scenes: runs each scene's own input script
(examples/SCENE/in.SCENE at -var size quick|paper) for a fixed number of steps on 1 and
more MPI ranks, and prints wall time per step, nanoseconds per bead-step and LAMMPS's
timing breakdown (Pair, Bond, Neigh, Comm, Modify: the fixes, including our pressure and
division), best of --repeat runs. Writes the table as CSV.

    tools/bench/step_cost.py [--scenes mixture tumour] [--size quick] [--steps 20000]
                             [--ranks 1 2] [--repeat 2] [--plugin SO] [-o step_cost.csv]

--plugin compares another build of the plugin (e.g. an older commit's) on the same scripts.

The scenes' starting cells (not yet grown), so this is the cost per bead of the force
field, growth and division checks; a grown tissue costs about the same per bead.
"""
import argparse
import csv
import re
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SECTIONS = ("Pair", "Bond", "Neigh", "Comm", "Output", "Modify", "Other")


def lmp_and_plugin():
    out = subprocess.run(["bash", str(ROOT / "tools" / "setup" / "plugin.sh")], check=True,
                         capture_output=True, text=True).stdout.split()
    return out[0], out[1]


CYCLE_US, DT_US = 70.0, 0.005    # the scenes' division cycle and time step (examples/*/in.*)


def scene_command(lmp, plugin, scene, size, steps, ranks, where):
    """The mpirun command that runs examples/SCENE/in.SCENE at `size` for `steps` steps
    (its `cycles` variable set to steps dt / cycle) with frames only past the end, from the
    scratch folder `where` (the script's paths given absolute); and its log's path."""
    script = ROOT / "examples" / scene / f"in.{scene}"
    cycles = steps * DT_US / CYCLE_US    # the scripts run cycles * cycle / dt steps
    log = Path(where) / f"{scene}-{ranks}.log"
    cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), lmp, "-in", str(script),
           "-var", "plugin", plugin, "-var", "size", size, "-var", "cycles", f"{cycles:.12g}",
           "-var", "every", str(10 * steps), "-log", str(log), "-screen", "none"]
    cmd += ["-var", "common", str(ROOT / "examples" / "common"), "-var", "data_dir", str(ROOT / "examples" / "data"),
            "-var", "params", str(ROOT / "potentials" / "epicell2d.params")]
    return cmd, log


def run(lmp, plugin, scene, size, steps, ranks, where):
    cmd, log = scene_command(lmp, plugin, scene, size, steps, ranks, where)
    subprocess.run(cmd, cwd=where, check=True)
    return timing_row(log, scene, size, ranks, steps)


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
    ap.add_argument("-o", "--output", default="step_cost.csv")
    args = ap.parse_args(argv)
    lmp, plugin = lmp_and_plugin()
    plugin = args.plugin or plugin
    rows = []
    with tempfile.TemporaryDirectory() as where:
        for scene in args.scenes:
            for ranks in args.ranks:
                rows.append(min((run(lmp, plugin, scene, args.size, args.steps, ranks, where)
                                 for _ in range(args.repeat)), key=lambda r: r["seconds"]))
    head = f"{'scene':>8} {'size':>6} {'ranks':>5} {'atoms':>7} {'us/step':>8} {'ns/bead-step':>12} " + \
        " ".join(f"{s:>7}" for s in SECTIONS)
    print(head)
    for r in rows:
        print(f"{r['scene']:>8} {r['size']:>6} {r['ranks']:>5} {r['atoms']:>7} {r['us_per_step']:8.1f} "
              f"{r['ns_per_bead_step']:12.1f} " + " ".join(f"{r[s]:7.2f}" for s in SECTIONS))
    with open(args.output, "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    print(f"step_cost: wrote {args.output}", file=sys.stderr)


if __name__ == "__main__":
    main()
