#!/usr/bin/env python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Two builds of the plugin side by side: the per-step cost of an ordinary step and of a
step that writes a dump of compute epicell/contact, in interleaved rounds (the order of
the two builds alternates), on the confluent tissue of tools/bench/scale.py.

    PYTHONPATH=tools /usr/bin/python3 tools/bench/ab_builds.py --old A.so --new B.so \\
        [--size 1e3|1e4|1e5] [--rounds 5] [--steps 300] [--contact-steps 60] [--mu 200]

Per run it prints the ordinary step (ms) with its Pair share, the contact output (ms per
dump) and, in ordinary steps: the output step (every second step writes the dump; thermo
every step, the median over the dump steps of the step's wall time over the step
before's); the same with the compute's values summed into a fix ave/time instead of
written (`compute reduce`: the tally and the compute without LAMMPS's text formatting); a
division check with the tally it reads on the step before (a check every 2 steps at the
file's Adiv, where no cell divides: 1 + 2 x (mean - ordinary)); and a check step where
~1% of the cells divide (Adiv at the 99th percentile of the areas, one check in a window of
--window steps with thermo every step: its wall time over the window's median step, as
scale.py); at the end the median of each and new/old. A timing is a ratio
measured here, side by side: run nothing else meanwhile (other lmp processes are waited
for, as in scale.py). One rank, OMP_NUM_THREADS=1.
"""
import argparse
import shutil
import statistics
import tempfile
from pathlib import Path

import numpy as np

import scale_tissue as scale  # the scale benchmark's tissue and runs, beside this script
from epicell2d import bench, columns


def script(plugin, params, data, rep, mu, steps, contact_steps, adiv, window):
    s0 = 5 + steps + 3 * contact_steps    # the step at which the division window starts
    return scale.header(plugin, params, data, rep, mu, 10 ** 9, extra=f"""thermo 1000
run 5
run {steps}
thermo_style custom step atoms cpu
thermo_modify format float %.7f
thermo 1
dump contacts all local 2 contacts.dump {' '.join(columns.contact(n) for n in ('a', 'b', 'fx', 'fy', 'fmag', 'contacts', 'length'))}
run {contact_steps}
undump contacts
compute sumf all reduce sum {columns.contact('fy')}
fix sumf all ave/time 2 1 2 c_sumf
run {contact_steps}
unfix sumf
thermo_style one
thermo 1000
unfix div
{scale.divide_fix(params, 2)}
run {contact_steps}
unfix div
{scale.divide_fix(params, s0 + window // 2, adiv)}
thermo_style custom step atoms cpu
thermo_modify format float %.7f
thermo 1
run {window}
""")


def measure(lmp, plugin, args, data, work, name, adiv):
    text, _, _ = scale.lammps(lmp, script(plugin, args.params, data, scale.SIZES[args.size], args.mu,
                                          args.steps, args.contact_steps, adiv, args.window),
                              1, work, name, rss=False)
    runs = bench.parse_runs(text)
    plain, dumped, reduced, checked, window = runs[-5:]
    ordinary = 1e3 * plain["loop"] / plain["steps"]

    def every_second(r):
        """The cost of a step of r whose every second step is special, in ordinary steps: the
        median over its special (even) steps of the wall time over the step before's. Each
        pair of steps is a few tenths of a second apart, so the machine's drift between
        windows and runs cancels."""
        st, dt = np.array(r["thermo"]["Step"][1:]), np.diff(r["thermo"]["CPU"])
        special = np.flatnonzero(st % 2 == 0)
        special = special[special > 0]
        return float(np.median(dt[special] / dt[special - 1]))

    st, dt = window["thermo"]["Step"][1:], np.diff(window["thermo"]["CPU"])
    at = np.isin(st, [window["thermo"]["Step"][0] + args.window // 2])
    return {"ordinary": ordinary, "pair": 1e3 * plain["Pair"] / plain["steps"],
            "output": 1e3 * dumped["Output"] / (dumped["steps"] // 2),
            # output steps (a dump of the compute, or its column summed into a fix ave/time
            # with no text) every second step, thermo every step
            "output_steps": every_second(dumped),
            "compute_steps": every_second(reduced),
            # a check every 2 steps: the check step and its tally step before it, less one
            # ordinary step, is what a check adds
            "check_steps": 1.0 + 2 * (1e3 * checked["loop"] / checked["steps"] - ordinary) / ordinary,
            "division_steps": float(np.mean(dt[at]) / np.median(dt[~at])),
            "divided": (window["atoms"] - checked["atoms"]) // scale.N_BEADS}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--old", required=True, help="plugin .so of the first build")
    ap.add_argument("--new", required=True, help="plugin .so of the second build")
    ap.add_argument("--lmp", help="LAMMPS binary (default: tools/setup/plugin.sh's)")
    ap.add_argument("--params", default=str(scale.ROOT / "potentials" / "epicell2d.params"))
    ap.add_argument("--size", default="1e4", choices=list(scale.SIZES))
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--steps", type=int, default=300, help="ordinary steps per run")
    ap.add_argument("--contact-steps", type=int, default=60, help="steps with a contact dump every 2")
    ap.add_argument("--window", type=int, default=40, help="steps of the window with one division check")
    ap.add_argument("--mu", type=float, default=200.0)
    ap.add_argument("--equil", type=int, default=4000, help="relaxation steps of the base tissue")
    ap.add_argument("--wait", type=float, default=40.0, help="minutes to wait for other lmp processes")
    args = ap.parse_args(argv)
    if args.contact_steps < 2 or args.contact_steps % 2:
        ap.error("--contact-steps must be even and at least 2")

    lmp = args.lmp or scale.lmp_and_plugin(argparse.Namespace(lmp=None, plugin=args.old))[0]
    work = Path(tempfile.mkdtemp(prefix="epicell-ab-"))
    builds = {}
    for tag in ("old", "new"):    # private copies: a rebuild meanwhile changes nothing here
        builds[tag] = str(work / f"{tag}.so")
        shutil.copyfile(getattr(args, tag), builds[tag])
    data, areas = scale.base_tissue(lmp, builds["old"], args.params, args.mu, args.equil)
    adiv = float(np.percentile(areas, 99))    # ~1% of the cells divide at the check (scale.py)
    scale.wait_for_idle(args.wait)

    results = {"old": [], "new": []}
    for r in range(args.rounds):
        for tag in (("old", "new") if r % 2 == 0 else ("new", "old")):
            m = measure(lmp, builds[tag], args, data, work, f"{tag}{r}", adiv)
            results[tag].append(m)
            print(f"{tag} round {r + 1}: ordinary {m['ordinary']:.1f} ms/step (Pair {m['pair']:.1f}); "
                  f"contact output {m['output']:.1f} ms per dump; in ordinary steps: output step "
                  f"{m['output_steps']:.2f}, compute-only output step {m['compute_steps']:.2f}, check "
                  f"{m['check_steps']:.2f}, division step {m['division_steps']:.2f} "
                  f"({m['divided']} divisions)", flush=True)
    print(f"medians over {args.rounds} rounds ({args.size} cells, mu {args.mu:g}, 1 rank):")
    for key, unit in (("ordinary", "ms/step"), ("pair", "ms/step"), ("output", "ms per dump"),
                      ("output_steps", "ordinary steps"), ("compute_steps", "ordinary steps"),
                      ("check_steps", "ordinary steps"), ("division_steps", "ordinary steps")):
        old = statistics.median(m[key] for m in results["old"])
        new = statistics.median(m[key] for m in results["new"])
        ratios = [n[key] / o[key] for o, n in zip(results["old"], results["new"])]
        print(f"  {key:13s} old {old:8.2f}  new {new:8.2f} {unit}; new/old per round median "
              f"{statistics.median(ratios):.3f} (range {min(ratios):.3f}-{max(ratios):.3f})")
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
