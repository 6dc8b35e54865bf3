#!/usr/bin/python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The paper's S4, "All contact forces would relax toward zero if proliferation stopped and
forces were measured after a long enough time", measured on runs of a scene with -var relax C
(examples/common/relax.lmp: C division cycles more with divisions off):

    PYTHONPATH=tools /usr/bin/python3 tools/report/relaxation.py RUN_DIR [...] [-o FILE.csv]

For each run folder (its log.log or log.lammps and contacts.dump.gz): the median contact
force F_ab over the contacts of each frame from the stop on (the last step of the growth
run), in cycles since the stop (the log's "division cycle" line), and its ratio to the
median at the stop. S4 holds in a run when the ratio falls below 0.1 within the relaxation
(relaxation_ratio in tools/report/measures.py: the ratio at the run's end). A run whose
cells blow up has no frame after its error; the table then ends where the run did.
"""
import argparse
import csv
import sys

from epicell2d.relaxation import ending, series


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", help="run folders of a scene run with -var relax C")
    ap.add_argument("-o", "--output", help="a CSV of every run's rows")
    args = ap.parse_args(argv)
    out = []
    for run in args.runs:
        rows = series(run)
        end = ending(run)
        print(f"{run}: median contact force from the stop (cycles since the stop: median nN, ratio); "
              f"the run: {end}")
        for step, cycles, n, median, ratio in rows:
            print(f"  {cycles:6.2f}  {median:9.2f}  {ratio:6.3f}  ({n} contacts)")
        out += [{"run": run, "step": s, "cycles": f"{c:.4g}", "contacts": n, "median": f"{m:.6g}",
                 "ratio": f"{r:.6g}", "run_ended": end} for s, c, n, m, r in rows]
    if args.output:
        with open(args.output, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=["run", "step", "cycles", "contacts", "median", "ratio", "run_ended"])
            w.writeheader()
            w.writerows(out)
        print(f"relaxation: {len(out)} rows -> {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
