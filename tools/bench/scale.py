#!/usr/bin/python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Scale benchmark: the cost of a time step, its memory and its
communication for confluent tissues of about 10^3, 10^4 and 10^5 cells of 76 beads. A
benchmark (prints tables, writes a CSV and a chart), not a test:

    PYTHONPATH=tools /usr/bin/python3 tools/bench/scale.py [--sizes 1e3 1e4 1e5] [--dev]
        [--plugin SO] [--lmp LMP] [--params FILE] [--mu 200] [--wait 40]
        [--csv examples/charts/scale.csv] [--comm-csv examples/charts/scale-comm.csv]
        [--png examples/charts/scale.png]
    ... --sort-study [default "1000 8.5" "0 0" ...] --sizes 1e3 1e4   (kind=sort rows of the CSV)
    ... --setup-study --sizes 1e3 1e4 1e5                             (kind=setup rows)
    ... --replot                                                      (the chart from the CSVs)

The script is the command line and the report; what it measures is in the modules beside
it: scale_tissue.py (the tissue, its input and runs), scale_cost.py (item 1 below: the cost
per size and the studies), scale_parallel.py (item 2: scaling and communication) and
scale_chart.py (the chart).

The full run takes about 18 minutes on 2 cores (the 10^5-cell run alone 5.5, of which 80 s
are set-up); the two studies 3 and 1 minutes.

The tissue: a hexagonal packing of 32 x 32 = 1024 cells at rest radius (R0 = 4 um, gap
0.5 um: the cells' contact distance) in a periodic box of 272 x 235.6 um, stiff and soft at
random, half each, relaxed for --equil steps under the scene's force field (cells press
into one another, confluent: 55.7 um^2 per cell against 55.4 in the hexagon they fill) and
cached in /tmp/epicell-scale. 10^4 and 10^5 cells are LAMMPS's `replicate 3 3 1` (9,216
cells, 700,416 beads) and `replicate 10 10 1` (102,400 cells, 7,782,400 beads) of it, made
at the start of each run: replicate offsets atom and molecule IDs by whole copies, so every
ring keeps its own molecule ID and its consecutive counter-clockwise IDs (the cell
convention: fix epicell/pressure and epicell/divide check it at every run's setup, and
--dev checks a written 3 x 3 copy in Python).

The model: the scenes' force field and growth law (examples/common/tissue.lmp): law
constant (P = 100 nN/um in every living cell) from the parameter file, fix epicell/divide
with the file's Adiv, Adeath, Pdeath, dwell, fix viscous 100 (medium friction), dt 0.005 us,
skin 0.3 um, comm cutoff 2 um, inter-membrane friction mu = 200 ug/s (the friction scene's
value; --mu 0 for the mixture's, which drops the ghost velocities and tangents from the
communication). No fix balance (the periodic tissue is uniform).

Per size, on one rank, one LAMMPS run holding (thermo every step, its `cpu` column giving
the wall time of every step):
  O  an ordinary window of w steps;
  B  w steps with one division check in the middle, Adiv lowered to the 99th percentile of
     the relaxed cells' areas, so that ~1% of the cells divide at it: the realistic rate of
     the scenes (a check every 1 us, a division cycle of 70 us: ln 2 / 70 = 1% per check);
  D  w steps with one check at the file's Adiv (100 um^2: no cell of this tissue is that
     large): the check alone;
  C  w steps with a dump local of compute epicell/contact every w/4 steps (the scenes' 7
     columns, uncompressed): contact-tally output steps;
  T  the same compute's column 5 summed (compute reduce) into a fix ave/time every w/4 steps:
     the tally and the compute's rows without LAMMPS's text formatting of the dump;
  F  w steps with `neigh_modify every w/4 check no`: a neighbour-list rebuild forced on a
     step, LAMMPS's own cost of a step after atoms were added (what a division needs);
  A  --steps ordinary steps: ns per bead-step, LAMMPS's timing breakdown, memory.
A special step's cost, in ordinary steps, is its wall time over the median step of its
window (and, for B, the window's loop time against O's, the difference method). Memory:
LAMMPS's "Per MPI rank memory allocation" (its own estimate, max over ranks) and the peak
RSS of the process, both per bead: the peak RSS per bead is the larger of the peak up to
the end of window A (`info memory`) over A's beads and the peak at the end (GNU time) over
the beads after E (E adds ~10% of the beads).

Parallel (item 2): strong scaling (the same 10^3 and 10^4 cells on 1, 2, 4, 8 ranks) and
weak scaling (1024 and 9216 cells per rank) of a run with the scenes' division checks every
200 steps at the lowered Adiv, printing the end state (atoms, energies, living cells,
divisions, total area) of each to compare across rank counts. This machine has 2 cores:
times beyond 2 ranks are oversubscribed and not meaningful (marked so); they check
correctness. Communication: the bytes and messages each rank sends per step, measured with
a PMPI interposer (tools/bench/mpi_bytes.py) over the time-step loop, with LAMMPS's ghost
counts, for 10^3, 10^4 and 10^5 cells on 2 and 4 ranks (--comm-sizes), written to
scale-comm.csv; the model 88 B per ghost per step (x and v forward, 48 B; the pair style's
tangents, 16 B; forces reverse, 24 B) and its extrapolation to 1000 ranks are printed.

Before the timed runs the script waits (polling every 60 s, at most --wait minutes) until no
other `lmp` process runs, and records in the CSV whether one did and the load average at
each run's start (compiles or tests of others may run alongside). --dev: 10^3 cells only,
short runs, 1 and 2 ranks: for developing the script (give it other --csv, --comm-csv and
--png paths). The plugin is copied to /tmp/scale-plugin.so first, so that a rebuild of
build/ by others during the run does not change it.

The two studies explain two findings: --sort-study times ordinary steps under other
`atom_modify sort` settings (is the growth of the cost per bead with the size a matter of
memory order?), --setup-study stamps the wall clock around read_data, replicate and three
`run 0` (with every fix, again, and without the EpiCell2D fixes, whose set-up checks the
cell convention).
"""
import argparse
import hashlib
import math
import os
import shutil
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

import mpi_bytes  # the interposer beside this script (its folder is on the import path)
from scale_chart import chart, ghost_fraction
from scale_cost import reference_study, setup_study, size_run, sort_study
from scale_parallel import comm_run, division_comm_study, scaling_run
from scale_tissue import (base_tissue, BYTES_PER_GHOST, CACHE, cell_areas, end_beads, GAP,
    GOALS, header, lammps, LATTICE, lmp_and_plugin, N_BEADS, others_running, R0, read_csv, ROOT,
    SECTIONS, SIZES, wait_for_idle, WEAK, write_csv)

# ---------------------------------------------------------------------------------------

def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", nargs="+", default=list(SIZES), choices=list(SIZES))
    ap.add_argument("--steps", nargs=3, type=int, default=[1000, 500, 100], metavar=("S3", "S4", "S5"),
                    help="ordinary steps timed at 10^3, 10^4, 10^5 cells (default 1000 500 100)")
    ap.add_argument("--window", nargs=3, type=int, default=[40, 40, 24], metavar=("W3", "W4", "W5"),
                    help="steps per special-step window (default 40 40 24)")
    ap.add_argument("--scaling-sizes", nargs="*", default=["1e3", "1e4"], choices=["1e3", "1e4"])
    ap.add_argument("--scaling-steps", nargs=2, type=int, default=[1000, 400], metavar=("S3", "S4"))
    ap.add_argument("--ranks", nargs="+", type=int, default=[1, 2, 4, 8])
    ap.add_argument("--comm-sizes", nargs="*", default=["1e3", "1e4", "1e5"], choices=list(SIZES))
    ap.add_argument("--comm-ranks", nargs="+", type=int, default=[2, 4])
    ap.add_argument("--comm-steps", nargs=3, type=int, default=[200, 50, 20], metavar=("S3", "S4", "S5"))
    ap.add_argument("--mu", type=float, default=200.0)
    ap.add_argument("--equil", type=int, default=4000, help="relaxation steps of the base tissue")
    ap.add_argument("--plugin", help="plugin .so (default: tools/setup/plugin.sh builds it)")
    ap.add_argument("--lmp", help="LAMMPS binary (default: tools/setup/plugin.sh's)")
    ap.add_argument("--params", default=str(ROOT / "potentials" / "epicell2d.params"))
    ap.add_argument("--wait", type=float, default=40.0, help="minutes to wait for other lmp processes")
    ap.add_argument("--dev", action="store_true", help="10^3 cells only, short runs, 1 and 2 ranks")
    ap.add_argument("--csv", default=str(ROOT / "examples" / "charts" / "scale.csv"))
    ap.add_argument("--comm-csv", default=str(ROOT / "examples" / "charts" / "scale-comm.csv"))
    ap.add_argument("--png", default=str(ROOT / "examples" / "charts" / "scale.png"))
    ap.add_argument("--replot", action="store_true", help="only redraw the chart from --csv and --comm-csv")
    ap.add_argument("--setup-study", action="store_true",
                    help="only time the setup (read_data, replicate, run 0 with and without the EpiCell2D "
                         "fixes) at --sizes, replacing the kind=setup rows of --csv")
    ap.add_argument("--reference-study", type=int, metavar="ROUNDS", nargs="?", const=2,
                    help="only time ordinary steps at --sizes for the model and for LAMMPS's own styles on "
                         "the same beads, ROUNDS interleaved rounds (default 2), replacing the "
                         "kind=reference rows of --csv")
    ap.add_argument("--division-comm", action="store_true",
                    help="only measure the bytes of a division check (reductions, rendezvous, rebuild) at "
                         "--sizes on --comm-ranks[-1] ranks, replacing the kind=division_comm rows of --csv")
    ap.add_argument("--sort-study", nargs="*", metavar="SETTING",
                    help="only time ordinary steps at --sizes under each `atom_modify sort` SETTING "
                         "('default' or e.g. '1000 8.5'), replacing the kind=sort rows of --csv")
    args = ap.parse_args(argv)
    if args.replot:
        rows, comm_rows = read_csv(args.csv), read_csv(args.comm_csv)
        chart(rows, comm_rows, args.png, args.mu, rows[0].get("notes", "") +
              "; other work (compiles, tests) may have run alongside; 2 cores, ranks > 2 oversubscribed")
        print(f"scale: wrote {args.png}")
        return
    if args.dev:
        args.sizes, args.steps, args.window = ["1e3"], [200, 0, 0], [20, 0, 0]
        args.scaling_sizes, args.scaling_steps, args.ranks = ["1e3"], [200, 0], [1, 2]
        args.comm_sizes, args.comm_ranks, args.comm_steps = ["1e3"], [2, 4], [50, 0, 0]
        args.wait = 0.0
    t_start = time.time()
    lmp, plugin, source = lmp_and_plugin(args)
    params = str(Path(args.params).resolve())
    print(f"scale: lmp {lmp}\nscale: plugin {source} (copied to {plugin}, sha256 "
          f"{hashlib.sha256(Path(plugin).read_bytes()).hexdigest()[:12]})\nscale: params {params}", flush=True)
    data, areas = base_tissue(lmp, plugin, params, args.mu, args.equil)
    adiv = float(np.percentile(areas, 99.0))
    adiv_heavy = float(np.percentile(areas, 90.0))
    print(f"scale: base tissue {data}: {len(areas)} cells, areas {areas.min():.1f}-{areas.max():.1f} um^2 "
          f"(median {np.median(areas):.1f}); lowered Adiv = 99th percentile = {adiv:.3f} um^2 (90th: {adiv_heavy:.3f})", flush=True)
    if args.dev:
        with tempfile.TemporaryDirectory() as tmp:
            out = Path(tmp) / "rep.data"
            lammps(lmp, header(plugin, params, data, (3, 3), args.mu, 10 ** 9) +
                   f"write_data {out} nocoeff nofix\n", 1, tmp, "rep", rss=False)
            rep_areas = cell_areas(out)
            print(f"scale: replicate 3 3 1 keeps the cell convention ({len(rep_areas)} cells, areas as the "
                  f"base: {np.allclose(np.sort(rep_areas), np.sort(np.tile(areas, 9)), atol=1e-6)})")

    if args.setup_study:
        waited, gave_up = wait_for_idle(args.wait)
        work = Path(tempfile.mkdtemp(prefix="scale-setup-", dir="/tmp"))
        new_rows = setup_study(lmp, plugin, params, data, args.mu, args.sizes, work)
        shutil.rmtree(work, ignore_errors=True)
        replace_rows(args.csv, "setup", new_rows, study_note("setup study", waited, gave_up))
        return
    if args.division_comm:
        work = Path(tempfile.mkdtemp(prefix="scale-dcomm-", dir="/tmp"))
        new_rows = division_comm_study(lmp, plugin, params, data, args.mu, args.sizes, adiv,
                                       args.comm_ranks[-1], {k: args.comm_steps[i] for i, k in enumerate(SIZES)},
                                       work, mpi_bytes.build(CACHE))
        shutil.rmtree(work, ignore_errors=True)
        replace_rows(args.csv, "division_comm", new_rows, "division comm study (bytes: no timing)")
        return
    if args.reference_study is not None:
        waited, gave_up = wait_for_idle(args.wait)
        work = Path(tempfile.mkdtemp(prefix="scale-ref-", dir="/tmp"))
        steps = {k: args.steps[i] for i, k in enumerate(SIZES)}
        new_rows = reference_study(lmp, plugin, params, data, args.mu, args.sizes, steps,
                                   args.reference_study, work)
        shutil.rmtree(work, ignore_errors=True)
        replace_rows(args.csv, "reference", new_rows, study_note("reference study", waited, gave_up))
        return
    if args.sort_study is not None:
        settings = args.sort_study or ["default", "1000 8.5", "0 0"]
        waited, gave_up = wait_for_idle(args.wait)
        work = Path(tempfile.mkdtemp(prefix="scale-sort-", dir="/tmp"))
        steps = {k: args.steps[i] for i, k in enumerate(SIZES)}
        new_rows = sort_study(lmp, plugin, params, data, args.mu, args.sizes, steps, settings, work)
        shutil.rmtree(work, ignore_errors=True)
        replace_rows(args.csv, "sort", new_rows, study_note("sort study", waited, gave_up))
        return
    waited, gave_up = wait_for_idle(args.wait)
    note = (f"waited {waited / 60:.0f} min for other lmp runs" + ("; gave up and ran alongside them" if gave_up
                                                                    else "; none running at the start"))
    print(f"scale: {note}", flush=True)
    work = Path(tempfile.mkdtemp(prefix="scale-", dir="/tmp"))
    rows, comm_rows = [], []

    def context():
        busy = others_running()
        return {"other_lmp": len(busy), "load1": round(os.getloadavg()[0], 2)}

    idx = {k: i for i, k in enumerate(SIZES)}
    for size in args.sizes:
        i = idx[size]
        ctx = context()
        where = work / f"size-{size}"
        where.mkdir()
        row, _ = size_run(lmp, plugin, params, data, SIZES[size], args.mu, adiv, adiv_heavy, args.steps[i],
                          args.window[i], where)
        row.update(ctx)
        rows.append(row)
        print(f"scale: {row['cells']:>7,} cells {row['ns_per_bead_step']:7.1f} ns/bead-step, "
              f"LAMMPS {row['mem_lammps_B_per_bead']:.0f} B/bead, RSS {row['rss_B_per_bead']:.0f} B/bead, "
              f"division step {row['division_step_cost']:.2f} ({row['divisions']} divisions), "
              f"contact output {row['contact_step_cost']:.2f}; setup {row['setup_s']:.0f} s "
              f"(replicate {row['replicate_s']:.1f} s), wall {row['wall_s']:.0f} s [{ctx}]", flush=True)
        shutil.rmtree(where)

    ends = {}
    for size in args.scaling_sizes:
        i = idx[size]
        rep = SIZES[size]
        for kind in ("strong", "weak"):
            for ranks in args.ranks:
                if kind == "weak" and ranks == 1:
                    continue    # the strong run on 1 rank is the same run
                r_rep = rep if kind == "strong" else (rep[0] * WEAK[ranks][0], rep[1] * WEAK[ranks][1])
                where = work / f"{kind}-{size}-{ranks}"
                where.mkdir()
                ctx = context()
                r, end, wall, peaks = scaling_run(lmp, plugin, params, data, r_rep, args.mu, adiv,
                                                  args.scaling_steps[i], ranks, where, "run")
                shutil.rmtree(where)
                ends[(kind, size, ranks)] = end
                row = {"kind": kind, "cells": r["atoms"] // N_BEADS, "beads": r["atoms"], "ranks": ranks,
                       "steps": r["steps"], "loop_s": r["loop"],
                       "ns_per_bead_step": 1e9 * r["loop"] / (r["atoms"] * r["steps"]),
                       "core_ns_per_bead_step": 1e9 * r["loop"] * min(ranks, os.cpu_count()) /
                       (r["atoms"] * r["steps"]),
                       **{f"{k}_pct": 100.0 * r[k] / r["loop"] for k in SECTIONS},
                       "mem_lammps_MB": r["mem_max"], "rss_MB": max(peaks),
                       "nghost_ave": r.get("Nghost_ave"), "cells_per_group": rep[0] * rep[1] * 1024,
                       "meaningful": "yes" if ranks <= os.cpu_count() else "no (oversubscribed)",
                       "end_atoms": int(end["Atoms"]), "end_living": int(end["living"]),
                       "end_divisions": int(end["divisions"]), "end_pe": end["PotEng"], "end_ke": end["KinEng"],
                       "end_area": end["area"], "wall_s": wall, **ctx}
                rows.append(row)
                if kind == "strong" and ranks == 1:
                    w = dict(row, kind="weak")
                    rows.append(w)
                print(f"scale: {kind:6s} {row['cells']:>7,} cells {ranks} ranks: loop {r['loop']:7.2f} s, "
                      f"{row['ns_per_bead_step']:6.1f} ns/bead-step; end atoms {row['end_atoms']}, living "
                      f"{row['end_living']}, divisions {row['end_divisions']}, pe {end['PotEng']:.12g} "
                      f"[{ctx}]", flush=True)
    for r in rows:
        if r["kind"] in ("strong", "weak"):
            one = next(q for q in rows if q["kind"] == r["kind"] and q["cells_per_group"] == r["cells_per_group"]
                       and q["ranks"] == 1)
            r["speedup"] = one["loop_s"] / r["loop_s"] if r["kind"] == "strong" else float("nan")
            r["efficiency"] = (one["loop_s"] / r["loop_s"] if r["kind"] == "weak"
                               else one["loop_s"] / (r["loop_s"] * r["ranks"]))

    lib = mpi_bytes.build(CACHE)
    for size in args.comm_sizes:
        i = idx[size]
        for ranks in args.comm_ranks:
            where = work / f"comm-{size}-{ranks}"
            where.mkdir()
            r, counts, grid, wall = comm_run(lmp, plugin, params, data, SIZES[size], args.mu, args.comm_steps[i],
                                             ranks, where, "comm", lib)
            shutil.rmtree(where)
            steps = r["steps"]
            box_area = (LATTICE[0] * (2 * R0 + GAP)) * (LATTICE[1] * (2 * R0 + GAP) * np.sqrt(3) / 2) * \
                SIZES[size][0] * SIZES[size][1]
            rho = r["atoms"] / box_area
            per = [c["p2p_bytes"] / steps for c in counts]
            crow = {"cells": r["atoms"] // N_BEADS, "beads": r["atoms"], "ranks": ranks, "grid": grid,
                    "steps": steps, "neigh_builds": r["builds"], "beads_per_rank": r["atoms"] / ranks,
                    "nghost_ave": r["Nghost_ave"], "nghost_max": r["Nghost_max"], "nghost_min": r["Nghost_min"],
                    "ghost_fraction": r["Nghost_ave"] / (r["atoms"] / ranks),
                    "p2p_bytes_per_step": statistics.mean(per), "p2p_bytes_per_step_max": max(per),
                    "p2p_msgs_per_step": statistics.mean(c["p2p_msgs"] / steps for c in counts),
                    "coll_bytes_per_step": statistics.mean(c["coll_bytes"] / steps for c in counts),
                    "coll_calls_per_step": statistics.mean(c["coll_calls"] / steps for c in counts),
                    "bead_density": rho}
            # the ghost band w from the subdomain's sides: Nghost = rho (2 w (lx + ly) + 4 w^2)
            nx_, ny_ = map(int, grid.split("x"))
            lx = LATTICE[0] * (2 * R0 + GAP) * SIZES[size][0] / nx_
            ly = LATTICE[1] * (2 * R0 + GAP) * np.sqrt(3) / 2 * SIZES[size][1] / ny_
            g_area = crow["nghost_ave"] / rho
            w_ = (-2 * (lx + ly) + math.sqrt(4 * (lx + ly) ** 2 + 16 * g_area)) / 8
            # on a grid cut in x and y every ghost arrives by MPI; with one rank across y the
            # y images (about half the ghosts) are copied locally
            crow.update({"subdomain_um": f"{lx:.1f}x{ly:.1f}", "ghost_width_fit": w_,
                         "bytes_per_ghost": crow["p2p_bytes_per_step"] / crow["nghost_ave"]})
            comm_rows.append(crow)
            print(f"scale: comm {crow['cells']:>7,} cells {ranks} ranks ({grid}): {crow['p2p_bytes_per_step'] / 1e3:8.1f} kB "
                  f"and {crow['p2p_msgs_per_step']:.1f} messages per rank per step, ghosts "
                  f"{crow['nghost_ave']:.0f} per rank ({100 * crow['ghost_fraction']:.2f}% of its beads), "
                  f"collectives {crow['coll_bytes_per_step']:.0f} B in {crow['coll_calls_per_step']:.1f} calls",
                  flush=True)
    shutil.rmtree(work, ignore_errors=True)
    # the model's ghost band: the mean of the fitted ones (the comm cutoff, 2 um, at each rebuild)
    for c in comm_rows:
        c["ghost_width"] = statistics.mean(q["ghost_width_fit"] for q in comm_rows)

    report(rows, comm_rows, args, note, time.time() - t_start, adiv)
    for r in rows:
        r["notes"] = note
    # the studies' rows (their own options) stay
    kept = [r for r in read_csv(args.csv) if r["kind"] in ("sort", "setup", "reference", "division_comm")] \
        if Path(args.csv).exists() and not args.dev else []
    write_csv(rows + kept, args.csv)
    if comm_rows:
        write_csv(comm_rows, args.comm_csv)
    chart(rows + kept, comm_rows, args.png, args.mu,
          f"{note}; other work (compiles, tests) may have run alongside; 2 cores, ranks > 2 oversubscribed")
    print(f"scale: wrote {args.csv}, {args.comm_csv}, {args.png}; total {(time.time() - t_start) / 60:.1f} min")



def study_note(what, waited, gave_up):
    return f"{what}; waited {waited / 60:.0f} min for other lmp runs" + ("; ran alongside them" if gave_up else "")


def replace_rows(path, kind, new_rows, note):
    """Writes `new_rows` into the CSV at `path` in place of its rows of `kind` (a study's),
    each noted with `note`."""
    old_rows = [r for r in read_csv(path) if r["kind"] != kind] if Path(path).exists() else []
    for r in new_rows:
        r["notes"] = note
    write_csv(old_rows + new_rows, path)
    print(f"scale: wrote {path}")


def report(rows, comm_rows, args, note, wall, adiv):
    sizes = [r for r in rows if r["kind"] == "size"]
    print(f"\n== cost per size, 1 rank, mu = {args.mu:g} ({note}) ==")
    print(f"{'cells':>8} {'beads':>9} {'steps':>5} {'ns/b-s':>7} " + " ".join(f"{s[:6]:>6}" for s in SECTIONS) +
          f" {'builds':>6} {'LMP MB':>7} {'RSS MB':>7} {'LMP B/b':>7} {'RSS B/b':>7} {'div':>5} {'(diff)':>6} "
          f"{'ndiv':>5} {'check':>5} {'cont':>5} {'tally':>5} {'build':>5} {'setup s':>7}")
    for r in sizes:
        print(f"{r['cells']:>8,} {r['beads']:>9,} {r['steps']:>5} {r['ns_per_bead_step']:7.1f} " +
              " ".join(f"{r[f'{s}_pct']:5.1f}%" for s in SECTIONS) +
              f" {r['neigh_builds']:>6} {r['mem_lammps_MB']:7.1f} {r['rss_MB']:7.1f} {r['mem_lammps_B_per_bead']:7.0f} "
              f"{r['rss_B_per_bead']:7.0f} {r['division_step_cost']:5.2f} {r['division_step_cost_diff']:6.2f} "
              f"{r['divisions']:>5} {r['check_step_cost']:5.2f} {r['contact_step_cost']:5.2f} "
              f"{r['tally_step_cost']:5.2f} {r['rebuild_step_cost']:5.2f} {r['setup_s']:7.1f}")
    print("(div: the step with divisions, in ordinary steps (its window's median step); (diff): the same from "
          "the window's loop time against an ordinary window; check: a check step without divisions; cont: an "
          "output step with a dump of compute epicell/contact; tally: the same compute summed into a fix "
          "ave/time, no text; build: a step with a forced neighbour-list rebuild; ndiv: cells divided at "
          f"Adiv = {adiv:.2f} um^2)")
    print("\nwhat the special steps spend beyond an ordinary step, by LAMMPS section, in ordinary steps:")
    for r in sizes:
        print(f"{r['cells']:>8,} cells: check {r['check_step_cost']:.2f} [{r['check_excess']}]; with "
              f"{r['divisions']} divisions {r['division_step_cost']:.2f} [{r['division_excess']}]; contact output "
              f"{r['contact_step_cost']:.2f} ({r['contact_rows']:,} rows) [{r['contact_excess']}], without the "
              f"text {r['tally_step_cost']:.2f} [{r['tally_excess']}]; a forced rebuild {r['rebuild_step_cost']:.2f} "
              f"[{r['rebuild_excess']}]; an ordinary "
              f"neighbour-list rebuild {r['neigh_build_cost']:.2f} (Neigh only); {r['heavy_divisions']} divisions "
              f"({r['heavy_pct']:.1f}% of cells) {r['heavy_step_cost']:.2f}")
        print(f"{'':>8}  setup {r['setup_s']:.0f} s of {r['wall_s']:.0f} s wall (read_data {r['read_data_s']:.1f} s, "
              f"replicate {r['replicate_s']:.1f} s, special lists {r['special_s']:.1f} s)")
    print("\n== goals ==")
    if len(sizes) > 1:
        ref = sizes[0]["ns_per_bead_step"]
        for r in sizes[1:]:
            dev = r["ns_per_bead_step"] / ref - 1
            print(f"linear in cells: {r['cells']:,} cells {r['ns_per_bead_step']:.1f} ns/bead-step vs "
                  f"{ref:.1f} at {sizes[0]['cells']:,}: {100 * dev:+.1f}% -> "
                  f"{'met' if abs(dev) <= GOALS['linear'] else 'NOT met'} (goal within 10%)")
    if len(sizes) > 1:
        a, z = sizes[0], sizes[-1]
        marg = (z["rss_MB"] - a["rss_MB"]) * 1048576 / (end_beads(z) - end_beads(a))
        print(f"memory, marginal: peak RSS {(z['rss_MB'] - a['rss_MB']):.0f} MB more for "
              f"{end_beads(z) - end_beads(a):,} more beads at the end = {marg:.0f} B/bead")
    for r in sizes:
        mem = max(r["mem_lammps_B_per_bead"], r["rss_B_per_bead"])
        print(f"{r['cells']:>7,} cells: memory {r['rss_B_per_bead']:.0f} B/bead RSS, {r['mem_lammps_B_per_bead']:.0f} "
              f"LAMMPS -> {'met' if mem <= GOALS['bytes_per_bead'] else 'NOT met'} (goal <= 1000); division "
              f"step {r['division_step_cost']:.2f} ({r['division_pct']:.2f}% of cells) -> "
              f"{'met' if r['division_step_cost'] <= GOALS['division_steps'] else 'NOT met'} (<= 3); contact "
              f"output step {r['contact_step_cost']:.2f} -> "
              f"{'met' if r['contact_step_cost'] <= GOALS['contact_steps'] else 'NOT met'} (<= 1.5), without "
              f"the text {r['tally_step_cost']:.2f} -> "
              f"{'met' if r['tally_step_cost'] <= GOALS['contact_steps'] else 'NOT met'}; LAMMPS's forced "
              f"rebuild alone {r['rebuild_step_cost']:.2f}")
    sc = [r for r in rows if r["kind"] in ("strong", "weak")]
    if sc:
        print("\n== parallel (times beyond 2 ranks: oversubscribed, not meaningful) ==")
        print(f"{'kind':>6} {'cells':>7} {'ranks':>5} {'loop s':>8} {'ns/b-s':>7} {'speedup':>7} {'eff':>5} "
              f"{'Comm%':>6} {'ghosts':>7} {'atoms':>8} {'living':>6} {'div':>4} {'pe':>22} {'area':>18}")
        for r in sc:
            print(f"{r['kind']:>6} {r['cells']:>7} {r['ranks']:>5} {r['loop_s']:8.2f} {r['ns_per_bead_step']:7.1f} "
                  f"{r['speedup']:7.2f} {r['efficiency']:5.2f} {r['Comm_pct']:6.1f} {r['nghost_ave'] or 0:7.0f} "
                  f"{r['end_atoms']:>8} {r['end_living']:>6} {r['end_divisions']:>4} {r['end_pe']:22.15g} "
                  f"{r['end_area']:18.12g}" + ("" if r["meaningful"] == "yes" else "  (oversubscribed)"))
        for kind in ("strong",):
            for g in sorted({r["cells_per_group"] for r in sc}):
                pts = [r for r in sc if r["kind"] == kind and r["cells_per_group"] == g]
                if len(pts) > 1:
                    ref = pts[0]
                    same = all(p["end_atoms"] == ref["end_atoms"] and p["end_living"] == ref["end_living"]
                               and p["end_divisions"] == ref["end_divisions"] for p in pts)
                    dpe = max(abs(p["end_pe"] / ref["end_pe"] - 1) for p in pts)
                    dar = max(abs(p["end_area"] / ref["end_area"] - 1) for p in pts)
                    print(f"correctness, {g:,} cells on {', '.join(str(p['ranks']) for p in pts)} ranks: atoms, "
                          f"living cells and divisions {'identical' if same else 'DIFFER'}; largest relative "
                          f"difference of the potential energy {dpe:.2g}, of the total area {dar:.2g}")
    if comm_rows:
        bpg = BYTES_PER_GHOST[args.mu > 0]
        w_ = comm_rows[0]["ghost_width"]
        rho = comm_rows[0]["bead_density"]
        print(f"\n== communication per rank per step (point-to-point, measured; model {bpg} B per remote ghost) ==")
        print(f"{'cells':>8} {'ranks':>5} {'grid':>5} {'beads/rank':>10} {'ghosts':>7} {'ghost%':>6} {'kB/step':>8} "
              f"{'max kB':>7} {'msgs':>5} {'B/ghost':>7} {'coll B':>6} {'builds':>6}")
        for c in comm_rows:
            print(f"{c['cells']:>8,} {c['ranks']:>5} {c['grid']:>5} {c['beads_per_rank']:>10,.0f} {c['nghost_ave']:7.0f} "
                  f"{100 * c['ghost_fraction']:6.2f} {c['p2p_bytes_per_step'] / 1e3:8.1f} "
                  f"{c['p2p_bytes_per_step_max'] / 1e3:7.1f} {c['p2p_msgs_per_step']:5.1f} "
                  f"{c['bytes_per_ghost']:7.1f} {c['coll_bytes_per_step']:6.0f} {c['neigh_builds']:>6}")
        print(f"(B/ghost: bytes sent over all ghosts; on a 2x2 grid every ghost arrives by MPI, on 2x1 the periodic "
              f"y images, about half, are copied locally. Bead density {rho:.4f} per um^2, effective ghost band "
              f"{w_:.2f} um for a comm cutoff of 2 um)")
        print("\n== 1000 ranks (square subdomains, every side remote) ==")
        for total in (1e4, 1e5, 1e6, 1e7):
            n = total * N_BEADS / 1000
            g = ghost_fraction(n, rho, w_)
            print(f"{total:9.0e} cells: {n:9,.0f} beads per rank, ghost fraction {100 * g:5.1f}%, "
                  f"{bpg * g * n / 1e3:8.1f} kB per rank per step in 12 messages")
    print(f"\nscale: {wall / 60:.1f} min in all")


if __name__ == "__main__":
    main()
