#!/usr/bin/env python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""OpenMP threads against MPI ranks on the quick mixture. A benchmark-style script
(prints a table, writes a CSV), not a test:

    PYTHONPATH=tools /usr/bin/python3 tools/bench/threads.py [--cycles 3] [--out examples/charts/threads.csv]

Runs examples/mixture/in.mixture (quick, default growth law) for C division cycles as
  1 rank, serial styles        1 rank, 2 threads (-sf omp -pk omp 2)
  2 ranks, serial styles
and prints the loop time, the speed-up over 1 rank, core-ns per bead-step, LAMMPS's
timing breakdown (pair, bond, modify, comm) and the living cells at the end: the same in
every run (divisions do not depend on ranks or threads). Timings are ratios within one
invocation on an otherwise idle machine.
"""
import argparse
import csv
import re
import sys
import tempfile
from pathlib import Path

import numpy as np

from epicell2d import bench
from epicell2d import columns, dumps

ROOT = Path(__file__).resolve().parents[2]

# 2 ranks x 2 threads oversubscribe the 2 cores: its spinning threads took 285 s for half a
# cycle (the same cells and divisions); it is left out of the timing
CONFIGS = [("1 rank", 1, 0), ("1 rank x 2 threads", 1, 2), ("2 ranks", 2, 0)]


def run(lmp, plugin, ranks, threads, cycles):
    with tempfile.TemporaryDirectory() as tmp:
        script, switches = bench.scene("mixture", plugin, size="quick", cycles=cycles)
        if threads:
            switches += ("-sf", "omp", "-pk", "omp", str(threads))
        r = bench.run(lmp, script, ranks, tmp, "mixture", switches=switches, threads=max(threads, 1),
                      check=False)
        text = r.log
        loop = re.search(r"^Loop time of (\S+) on (\d+) procs for (\d+) steps", text, re.M)
        if r.returncode != 0 or not loop:
            sys.exit(f"LAMMPS failed ({ranks} ranks, {threads} threads):\n{text[-1500:]}")
        used = re.findall(r"using (\d+) OpenMP thread", text)
        thermo = dumps.read_log(Path(tmp, "mixture.log"))[-1]
        sections = {}
        for name in bench.SECTIONS:
            m = re.search(rf"^{name}\s+\|\s*(\S+)\s*\|\s*(\S+)", text, re.M)
            if m:
                sections[name] = float(m.group(2) if name != "Other" else m.group(1))
        bead_steps = float(np.trapz(thermo["Atoms"], thermo["Step"]))
        return {"loop_s": float(loop.group(1)), "bead_steps": bead_steps,
                "living": int(thermo[columns.divide("living")][-1]), "divisions": int(thermo[columns.divide("divisions")][-1]),
                "omp_threads": int(used[-1]) if used else 0, **sections}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--cycles", type=float, default=3.0)
    ap.add_argument("--out", default=str(ROOT / "examples" / "charts" / "threads.csv"))
    a = ap.parse_args()
    lmp, plugin = bench.lammps_and_plugin()
    rows = []
    for label, ranks, threads in CONFIGS:
        r = run(lmp, plugin, ranks, threads, a.cycles)
        cores = ranks * max(threads, 1)
        rows.append({"config": label, "ranks": ranks, "threads": max(threads, 1),
                     "loop_s": round(r["loop_s"], 2),
                     "core_ns_per_bead_step": round(1e9 * r["loop_s"] * cores / r["bead_steps"], 1),
                     "pair_s": r.get("Pair"), "bond_s": r.get("Bond"), "modify_s": r.get("Modify"),
                     "comm_s": r.get("Comm"), "living": r["living"], "divisions": r["divisions"],
                     "omp_threads_in_log": r["omp_threads"]})
        print(f"{label:22s} loop {r['loop_s']:7.2f} s  pair {r.get('Pair', 0):6.2f} bond {r.get('Bond', 0):5.2f} "
              f"modify {r.get('Modify', 0):6.2f} comm {r.get('Comm', 0):5.2f}  living {r['living']}, "
              f"divisions {r['divisions']}", flush=True)
    base = rows[0]["loop_s"]
    for row in rows:
        row["speedup"] = round(base / row["loop_s"], 2)
    print("\nspeed-up over 1 rank: " + ", ".join(f"{r['config']} {r['speedup']}x" for r in rows))
    same = len({r["living"] for r in rows}) == 1 and len({r["divisions"] for r in rows}) == 1
    print("same cells and divisions in every run: " + ("yes" if same else "NO"))
    with open(a.out, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
