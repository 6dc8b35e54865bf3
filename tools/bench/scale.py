#!/usr/bin/python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Scale benchmark (issue 15, items 1 and 2): the cost of a time step, its memory and its
communication for confluent tissues of about 10^3, 10^4 and 10^5 cells of 76 beads. A
benchmark (prints tables, writes a CSV and a chart), not a test:

    PYTHONPATH=tools /usr/bin/python3 tools/bench/scale.py [--sizes 1e3 1e4 1e5] [--dev]
        [--plugin SO] [--lmp LMP] [--params FILE] [--mu 200] [--wait 40]
        [--csv examples/charts/scale.csv] [--comm-csv examples/charts/scale-comm.csv]
        [--png examples/charts/scale.png]
    ... --sort-study [default "1000 8.5" "0 0" ...] --sizes 1e3 1e4   (kind=sort rows of the CSV)
    ... --setup-study --sizes 1e3 1e4 1e5                             (kind=setup rows)
    ... --replot                                                      (the chart from the CSVs)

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
import csv
import hashlib
import math
import os
import re
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import mpi_bytes  # the interposer beside this script (its folder is on the import path)
from epicell2d import bench, cells, columns, lammpsio

ROOT = Path(__file__).resolve().parents[2]
CACHE = Path("/tmp/epicell-scale")
SECTIONS = bench.SECTIONS
N_BEADS, R0, GAP = 76, 4.0, 0.5
LATTICE = (32, 32)                       # the base tissue: 1024 cells
SIZES = {"1e3": (1, 1), "1e4": (3, 3), "1e5": (10, 10)}
WEAK = {1: (1, 1), 2: (2, 1), 4: (2, 2), 8: (4, 2)}    # copies of a per-rank tissue
BYTES_PER_GHOST = {True: 48 + 16 + 24, False: 24 + 24}  # mu > 0: x,v + tangents + f; mu = 0: x + f
GOALS = {"linear": 0.10, "bytes_per_bead": 1000.0, "division_steps": 3.0, "contact_steps": 1.5}


# ---------------------------------------------------------------------------------------
# LAMMPS and its logs

def lmp_and_plugin(args):
    lmp, plugin = bench.lammps_and_plugin(args.lmp, args.plugin)
    # a private copy: others may rebuild build/ while this benchmark runs
    copy = Path("/tmp/scale-plugin.so")
    if Path(plugin).resolve() != copy.resolve():
        shutil.copyfile(plugin, copy)
    return lmp, str(copy), plugin


others_running = bench.others_running


def wait_for_idle(minutes):
    start = time.time()
    while True:
        busy = others_running()
        if not busy:
            return time.time() - start, False
        if time.time() - start > 60 * minutes:
            print(f"scale: gave up waiting after {minutes} min; other lmp still running:\n  " +
                  "\n  ".join(b[:160] for b in busy), flush=True)
            return time.time() - start, True
        print(f"scale: {len(busy)} other lmp process(es) running; waiting "
              f"({(time.time() - start) / 60:.0f} of {minutes} min)", flush=True)
        time.sleep(60)


def end_beads(row):
    """The beads at the end of a size run (after window E), when its peak RSS was taken;
    rows of older runs of the script have only the beads of window A."""
    v = row.get("end_beads")
    return int(float(v)) if v not in (None, "") else int(float(row["beads"]))


parse_runs = bench.parse_runs


def lammps(lmp, script, ranks, where, name, preload=None, rss=True, switches=()):
    """Run a LAMMPS input on `ranks` ranks in folder `where` (epicell2d.bench.run); returns
    (log text, wall s, peak RSS per rank in MB); a failed run stops the benchmark."""
    try:
        r = bench.run(lmp, script, ranks, where, name, switches=switches, rss=rss, preload=preload)
    except bench.BenchError as error:
        sys.exit(f"scale: {error}")
    return r.log, r.wall, r.peaks


def setup_times(text):
    out = {}
    for key in ("read_data", "replicate", "special bonds"):
        m = re.findall(rf"{key} CPU = ([0-9.]+) seconds", text)
        out[key.split()[0]] = sum(map(float, m)) if m else 0.0
    m = re.search(r"Total wall time: (\d+):(\d+):(\d+)", text)
    out["total"] = 3600 * int(m[1]) + 60 * int(m[2]) + int(m[3]) if m else float("nan")
    return out


# ---------------------------------------------------------------------------------------
# the tissue

def params_values(params):
    """Adiv, Adeath, Pdeath, dwell of the stiff and soft cells from the parameter file."""
    vals = {}
    for line in Path(params).read_text().splitlines():
        w = line.split("#")[0].split()
        if len(w) == 4 and w[0] == "cell":
            vals[(w[1], w[2])] = float(w[3])
    return {t: [vals[(t, k)] for k in ("Adiv", "Adeath", "Pdeath", "dwell")] for t in ("stiff", "soft")}


def tissue_box(data, rep):
    """The periodic 2D box of the base tissue, replicated rep[0] x rep[1] times."""
    rep_line = f"replicate {rep[0]} {rep[1]} 1" if tuple(rep) != (1, 1) else ""
    return f"""units micro
dimension 2
boundary p p p
atom_style bond
atom_modify map array
read_data {data} extra/bond/per/atom 2 extra/special/per/atom 6
{rep_line}
special_bonds lj 0.0 0.0 0.0"""


def header(plugin, params, data, rep, mu, every, adiv=None, extra=""):
    """The scene's settings (examples/common/tissue.lmp) on a replicated periodic tissue."""
    vel = "comm_modify vel yes cutoff 2.0" if mu > 0 else "comm_modify cutoff 2.0"
    return f"""plugin load {plugin}
{tissue_box(data, rep)}
bond_style epicell/membrane
bond_coeff * file {params} stiff soft
pair_style epicell/contact self yes
pair_coeff * * file {params} stiff soft mu {mu}
{vel}
neighbor 0.3 bin
neigh_modify every 1 delay 0 check yes
fix p all epicell/pressure law constant file {params} stiff soft
{divide_fix(params, every, adiv)}
fix nve all nve
fix medium all viscous 100.0
fix 2d all enforce2d
timestep 0.005
compute contact all epicell/contact
reset_timestep 0
{extra}
"""


def base_tissue(lmp, plugin, params, mu, equil):
    """Relaxed base tissue of 1024 cells (cached); returns (data file, areas of its cells)."""
    key = hashlib.sha256(f"{LATTICE} {N_BEADS} {R0} {GAP} {mu} {equil} v1".encode() +
                         Path(params).read_bytes()).hexdigest()[:10]
    CACHE.mkdir(parents=True, exist_ok=True)
    data = CACHE / f"base-{LATTICE[0]}x{LATTICE[1]}-mu{mu:g}-{key}.data"
    if not data.exists():
        nx, ny = LATTICE
        s = 2 * R0 + GAP
        j, i = np.mgrid[0:ny, 0:nx]
        centres = np.column_stack([(s * (i + 0.5 * (j % 2) + 0.25)).ravel(),
                                   (s * np.sqrt(3) / 2 * (j + 0.5)).ravel()])
        rng = np.random.default_rng(1)
        types = cells.soft_types(len(centres), 0.5, rng)
        phases = cells.random_phases(len(centres), N_BEADS, rng)
        box = (0.0, nx * s, 0.0, ny * s * np.sqrt(3) / 2)
        raw = CACHE / f"lattice-{key}.data"
        lammpsio.write_data(raw, centres, types, n=N_BEADS, radius=R0, box=box, phases=phases, wrap=True,
                            source="tools/bench/scale.py")
        t0 = time.time()
        with tempfile.TemporaryDirectory() as tmp:
            script = header(plugin, params, raw, (1, 1), mu, 10 ** 9,
                            extra=f"thermo_style custom step atoms pe ke {columns.pressure('area')} cpu\nthermo {equil // 10}\n"
                                  f"run {equil}\nwrite_data {data}.tmp nocoeff nofix\n")
            text, _, _ = lammps(lmp, script, 1, tmp, "equil", rss=False)
        os.replace(f"{data}.tmp", data)
        th = parse_runs(text)[-1]["thermo"]
        print(f"scale: relaxed the base tissue ({equil} steps, {time.time() - t0:.0f} s): total area "
              f"{th[columns.pressure('area')][0]:.0f} -> {th[columns.pressure('area')][-1]:.0f} um^2, KE {th['KinEng'][-1]:.3g}", flush=True)
    return data, cell_areas(data)


def cell_areas(path, check=True):
    """Shoelace area of every cell of a data file; with check, also the cell convention
    (one molecule per ring of 76 consecutive IDs, counter-clockwise)."""
    d = lammpsio.read_data(path)
    b = d["box"]
    xu = d["x"][:, :2] + d["image"][:, :2] * np.array([b[1] - b[0], b[3] - b[2]])
    order = np.argsort(d["tag"])
    mol = d["molecule"][order].reshape(-1, N_BEADS)
    xy = xu[order].reshape(-1, N_BEADS, 2)
    area = cells.signed_area(xy)
    if check:
        tags = d["tag"][order].reshape(-1, N_BEADS)
        ok = (np.all(mol == mol[:, :1]) and len(np.unique(mol[:, 0])) == len(mol)
              and np.all(np.diff(tags, axis=1) == 1) and np.all(area > 0))
        bonds = d["bonds"]
        nxt = dict(zip(bonds[:, 2], bonds[:, 3]))
        first, last = tags[:, 0], tags[:, -1]
        ok = ok and all(nxt.get(t) in (t + 1,) for t in tags[:, :-1].ravel()[::997]) and \
            all(nxt.get(lt) == ft for ft, lt in zip(first, last))
        if not ok:
            sys.exit(f"scale: {path} breaks the cell convention")
    return area


# ---------------------------------------------------------------------------------------
# item 1: cost per size

def divide_fix(params, every, adiv=None):
    """fix epicell/divide with the file's values, Adiv lowered to adiv when given (the type
    keyword restates the file's Adeath, Pdeath and dwell)."""
    low = ""
    if adiv is not None:
        pv = params_values(params)
        low = "".join(f" type {t} {adiv:.6f} {' '.join(f'{v:g}' for v in pv[name][1:])}"
                      for t, name in ((1, "stiff"), (2, "soft")))
    return f"fix div all epicell/divide {every} pressure p file {params} stiff soft{low} seed 2020"


def size_run(lmp, plugin, params, data, rep, mu, adiv, adiv_heavy, steps, w, where):
    """One LAMMPS run: windows O, B, D, C, T, F (thermo every step), the ordinary run A,
    then window E (a check where ~10% of the cells divide)."""
    s = 5
    c_b, c_d = s + w + w // 2, s + 2 * w + w // 2
    k_out = max(w // 4, 2)
    c_e = s + 6 * w + steps + w // 2
    th1 = "thermo_style custom step atoms cpu\nthermo_modify format float %.7f\nthermo 1"
    script = header(plugin, params, data, rep, mu, c_b, adiv) + f"""{th1}
run {s}
run {w}
run {w}
unfix div
{divide_fix(params, c_d)}
run {w}
unfix div
{divide_fix(params, 10 ** 9)}
dump contacts all local {k_out} contacts.dump {' '.join(columns.contact(n) for n in ('a', 'b', 'fx', 'fy', 'fmag', 'contacts', 'length'))}
run {w}
undump contacts
compute tally all reduce sum {columns.contact('fmag')}
fix tally all ave/time {k_out} 1 {k_out} c_tally
run {w}
unfix tally
neigh_modify every {k_out} delay 0 check no
run {w}
neigh_modify every 1 delay 0 check yes
thermo {steps}
run {steps}
info memory out log
unfix div
{divide_fix(params, c_e, adiv_heavy)}
thermo 1
run {w}
"""
    text, wall, peaks = lammps(lmp, script, 1, where, "size")
    runs = parse_runs(text)
    _, o, b, d, c, t, f, a, e = runs
    # the peak RSS so far after window A (LAMMPS's `info memory`), and at the end (GNU
    # time), each over the beads then: window E adds ~10% of beads, so the peak at the end
    # is over more beads than A holds
    hwm_a = float(re.search(r"Maximum resident set size: ([0-9.]+) Mbyte", text)[1])
    rss_per_bead = max(hwm_a / a["atoms"], max(peaks) / e["atoms"]) * 1048576

    def special(r, steps_at):
        """Mean wall time of the given steps over the median of the others in the window."""
        st, dt = r["thermo"]["Step"][1:], np.diff(r["thermo"]["CPU"])
        mask = np.isin(st, steps_at)
        return float(np.mean(dt[mask])) / float(np.median(dt[~mask]))

    def excess(r, count):
        """Per special step, the time each section spent beyond the ordinary window O, in
        ordinary steps."""
        unit = o["loop"] / o["steps"]
        return {k: (r[k] - o[k] * r["steps"] / o["steps"]) / unit / count for k in SECTIONS}

    def fmt(ex):
        return " ".join(f"{k} {v:+.2f}" for k, v in ex.items() if abs(v) >= 0.05)

    outs = [x for x in range(s + 3 * w + 1, s + 4 * w + 1) if x % k_out == 0]
    tallies = [x for x in range(s + 4 * w + 1, s + 5 * w + 1) if x % k_out == 0]
    # `neigh_modify every k_out check no`: LAMMPS rebuilds k_out, 2 k_out, ... steps after the
    # window's set-up
    rebuilds = [x for x in range(s + 5 * w + 1, s + 6 * w + 1) if (x - s - 5 * w) % k_out == 0]
    divisions = (b["atoms"] - o["atoms"]) // N_BEADS
    divisions_e = (e["atoms"] - a["atoms"]) // N_BEADS
    unit = a["loop"] / a["steps"]
    row = {"kind": "size", "cells": a["atoms"] // N_BEADS, "beads": a["atoms"], "ranks": 1,
           "steps": a["steps"], "loop_s": a["loop"],
           "ns_per_bead_step": 1e9 * a["loop"] / (a["atoms"] * a["steps"]),
           **{f"{k}_pct": 100.0 * a[k] / a["loop"] for k in SECTIONS},
           "neigh_builds": a["builds"],
           # an ordinary rebuild (atoms moved past half the skin), in ordinary steps
           "neigh_build_cost": (a["Neigh"] / a["builds"]) / unit if a["builds"] else float("nan"),
           "mem_lammps_MB": a["mem_max"], "rss_MB": max(peaks),
           "mem_lammps_B_per_bead": a["mem_max"] * 1048576 / a["atoms"],
           "rss_B_per_bead": rss_per_bead, "rss_A_MB": hwm_a, "end_beads": e["atoms"],
           "division_step_cost": special(b, [c_b]),
           # the difference method: window B's loop time against the ordinary window O's
           "division_step_cost_diff": (b["loop"] - o["loop"]) / (o["loop"] / w) + 1.0,
           "divisions": divisions, "division_pct": 100.0 * divisions / (o["atoms"] // N_BEADS),
           "division_excess": fmt(excess(b, 1)),
           "check_step_cost": special(d, [c_d]), "check_excess": fmt(excess(d, 1)),
           "contact_step_cost": special(c, outs), "contact_excess": fmt(excess(c, len(outs))),
           "contact_every": k_out, "contact_rows": contact_rows(where / "contacts.dump"),
           # the same compute's values summed into a fix ave/time: its tally and rows without
           # LAMMPS's text formatting
           "tally_step_cost": special(t, tallies), "tally_excess": fmt(excess(t, len(tallies))),
           # a rebuild of the neighbour lists forced on a step (LAMMPS's own cost, as after
           # any change of the atoms)
           "rebuild_step_cost": special(f, rebuilds), "rebuild_excess": fmt(excess(f, len(rebuilds))),
           "heavy_step_cost": special(e, [c_e]), "heavy_divisions": divisions_e,
           "heavy_pct": 100.0 * divisions_e / (a["atoms"] // N_BEADS),
           "window_steps": w, "setup_s": wall - sum(r["loop"] for r in runs), "wall_s": wall,
           "replicate_s": setup_times(text)["replicate"], "read_data_s": setup_times(text)["read_data"],
           "special_s": setup_times(text)["special"]}
    return row, text


def ordinary_row(kind, a, peaks, wall, **more):
    """A CSV row for a run of ordinary steps on 1 rank (parse_runs' `a`)."""
    return {"kind": kind, **more, "cells": a["atoms"] // N_BEADS, "beads": a["atoms"], "ranks": 1,
            "steps": a["steps"], "loop_s": a["loop"],
            "ns_per_bead_step": 1e9 * a["loop"] / (a["atoms"] * a["steps"]),
            **{f"{k}_pct": 100.0 * a[k] / a["loop"] for k in SECTIONS},
            "rss_MB": max(peaks), "wall_s": wall, "other_lmp": len(others_running()),
            "load1": round(os.getloadavg()[0], 2)}


def ordinary_text(row):
    per = {k: row["ns_per_bead_step"] * row[f"{k}_pct"] / 100 for k in SECTIONS}
    return (f"{row['cells']:>7,} cells {row['ns_per_bead_step']:6.1f} ns/bead-step ("
            + ", ".join(f"{k} {v:.1f}" for k, v in per.items()) + f") [load {row['load1']}]")


def sort_study(lmp, plugin, params, data, mu, sizes, steps, settings, work):
    """Ordinary steps only (1 rank), one run per atom_modify sort setting: what the spatial
    sort of the atoms does to the cost per bead-step at each size."""
    rows = []
    for size in sizes:
        for setting in settings:
            where = Path(work) / f"sort-{size}-{setting.replace(' ', '_')}"
            where.mkdir(parents=True)
            extra = "" if setting == "default" else f"atom_modify sort {setting}\n"
            script = header(plugin, params, data, SIZES[size], mu, 10 ** 9) + extra + \
                f"thermo_style custom step atoms cpu\nthermo {steps[size]}\nrun 5\nrun {steps[size]}\n"
            text, wall, peaks = lammps(lmp, script, 1, where, "sort")
            a = parse_runs(text)[-1]
            shutil.rmtree(where)
            row = ordinary_row("sort", a, peaks, wall, sort=setting)
            rows.append(row)
            print(f"scale: sort {setting:>10}: {ordinary_text(row)}", flush=True)
    return rows


def lammps_header(data, rep):
    """The same beads, bonds and box with LAMMPS's own styles only (bond harmonic, pair
    soft at the adhesion range, fix nve + viscous + enforce2d, no pressure, no division):
    the reference for how the cost per bead-step of this machine grows with the size."""
    return f"""{tissue_box(data, rep)}
mass * {1000.0 / N_BEADS}
bond_style harmonic
bond_coeff * 2000.0 {2 * R0 * math.sin(math.pi / N_BEADS)}
pair_style soft 0.75
pair_coeff * * 10.0
comm_modify vel yes cutoff 2.0
neighbor 0.3 bin
neigh_modify every 1 delay 0 check yes
fix nve all nve
fix medium all viscous 100.0
fix 2d all enforce2d
timestep 0.005
reset_timestep 0
"""


def reference_study(lmp, plugin, params, data, mu, sizes, steps, rounds, work):
    """Ordinary steps only (1 rank): the model (header(), no division check, no contact
    output) against LAMMPS's own styles on the same beads (lammps_header()), interleaved
    over `rounds`, at each size. If LAMMPS's own styles grow from 10^3 to 10^5 cells by as
    much as the model, the growth is the machine's (caches, memory bandwidth), not ours."""
    rows = []
    for rnd in range(rounds):
        for size in sizes:
            for styles in ("epicell", "lammps"):
                where = Path(work) / f"ref-{size}-{styles}-{rnd}"
                where.mkdir(parents=True)
                head = header(plugin, params, data, SIZES[size], mu, 10 ** 9) if styles == "epicell" \
                    else lammps_header(data, SIZES[size])
                script = head + f"thermo_style custom step atoms cpu\nthermo {steps[size]}\nrun 5\nrun {steps[size]}\n"
                text, wall, peaks = lammps(lmp, script, 1, where, "ref")
                a = parse_runs(text)[-1]
                shutil.rmtree(where)
                row = ordinary_row("reference", a, peaks, wall, styles=styles, round=rnd,
                                   neigh_builds=a["builds"])
                rows.append(row)
                print(f"scale: reference {styles:>7} round {rnd}: {ordinary_text(row)}", flush=True)
    for styles in ("epicell", "lammps"):
        best = {size: min(r["ns_per_bead_step"] for r in rows if r["styles"] == styles and
                          r["cells"] == SIZES[size][0] * SIZES[size][1] * LATTICE[0] * LATTICE[1])
                for size in sizes}
        small = best[sizes[0]]
        print(f"scale: reference {styles:>7}: best of {rounds} rounds " +
              ", ".join(f"{size} {v:.1f} ns ({v / small:.2f}x)" for size, v in best.items()), flush=True)
    return rows


def setup_study(lmp, plugin, params, data, mu, sizes, work):
    """Where the setup time goes (1 rank): wall-clock stamps (`shell date`) around
    read_data, replicate, the styles, the fixes and three `run 0`: with every fix, again,
    and without the EpiCell2D fixes (whose setup checks the cell convention)."""
    rows = []
    for size in sizes:
        where = Path(work) / f"setup-{size}"
        where.mkdir(parents=True)
        stamp = f"shell date +%s.%N >> {where / 'stamps'}"
        lines = []
        for line in header(plugin, params, data, SIZES[size], mu, 10 ** 9).splitlines():
            lines.append(line)
            if line.startswith(("plugin load", "read_data", "replicate", "neigh_modify", "fix 2d", "reset_timestep")):
                lines.append(stamp)
        script = "\n".join(lines) + f"""
thermo_style custom step atoms cpu
run 0
{stamp}
run 0
{stamp}
unfix div
unfix p
run 0
{stamp}
"""
        text, wall, peaks = lammps(lmp, script, 1, where, "setup")
        t = [float(v) for v in (where / "stamps").read_text().split()]
        d = np.diff(t)
        names = ["read_data", "replicate", "styles", "fixes", "computes", "run0_all_fixes", "run0_again",
                 "run0_no_epicell_fixes"]
        if tuple(SIZES[size]) == (1, 1):
            names.remove("replicate")
        row = {"kind": "setup", "cells": parse_runs(text)[-1]["atoms"] // N_BEADS,
               "beads": parse_runs(text)[-1]["atoms"], "ranks": 1, "wall_s": wall, "rss_MB": max(peaks),
               **{f"{n}_s": v for n, v in zip(names, d)}, "replicate_cpu_s": setup_times(text)["replicate"],
               "special_cpu_s": setup_times(text)["special"], "other_lmp": len(others_running()),
               "load1": round(os.getloadavg()[0], 2)}
        shutil.rmtree(where)
        rows.append(row)
        print(f"scale: setup of {row['cells']:,} cells: " +
              ", ".join(f"{n} {row[n + '_s']:.1f} s" for n in names) +
              f" (replicate's own CPU {row['replicate_cpu_s']:.1f} s, special lists {row['special_cpu_s']:.1f} s); "
              f"wall {wall:.0f} s", flush=True)
    return rows


def contact_rows(path):
    """Rows of the last frame of a dump local (the number of contacting cell pairs)."""
    last = 0
    with open(path) as fh:
        for line in fh:
            if line.startswith("ITEM: NUMBER OF ENTRIES"):
                last = int(next(fh))
    return last


# ---------------------------------------------------------------------------------------
# item 2: parallel runs

END = " ".join([columns.divide("living"), columns.divide("divisions"), columns.pressure("area")])


def scaling_run(lmp, plugin, params, data, rep, mu, adiv, steps, ranks, where, name):
    script = header(plugin, params, data, rep, mu, 200, adiv) + \
        f"thermo_style custom step atoms pe ke ebond evdwl {END} cpu\nthermo_modify format float %.15g\n" \
        f"thermo {steps}\nrun {steps}\n"
    text, wall, peaks = lammps(lmp, script, ranks, where, name)
    r = parse_runs(text)[-1]
    t = r["thermo"]
    end = {k: t[k][-1] for k in ("Atoms", "PotEng", "KinEng", "E_bond", "E_vdwl")}
    end.update({name: t[key][-1] for name, key in (("living", columns.divide("living")),
                                                   ("divisions", columns.divide("divisions")),
                                                   ("area", columns.pressure("area")))})
    return r, end, wall, peaks


def comm_run(lmp, plugin, params, data, rep, mu, steps, ranks, where, name, lib):
    script = header(plugin, params, data, rep, mu, 10 ** 9) + \
        f"thermo_style custom step atoms cpu\nthermo {steps}\nrun {steps}\n"
    text, wall, _ = lammps(lmp, script, ranks, where, name, preload=lib, rss=False)
    r = parse_runs(text)[-1]
    grid = re.search(r"(\d+) by (\d+) by (\d+) MPI processor grid", text)
    counts = mpi_bytes.loop_counts(str(Path(where) / f"{name}.mpi"), ranks, r["loop"])
    return r, counts, "x".join(grid.groups()[:2]), wall


def division_comm_study(lmp, plugin, params, data, mu, sizes, adiv, ranks, steps, work, lib):
    """The bytes a division check sends, by difference (one LAMMPS run of steps[size] steps per
    variant, the PMPI
    counts of its time-step loop, per rank): `ordinary` steps only; `check`, one check in the
    run where no cell divides (the per-cell reductions); `divide`, one check at the lowered
    Adiv (about 1% of the cells divide: the reductions, the rendezvous that cuts the mothers
    and the neighbour-list rebuild it forces); `rebuild`, a rebuild on every step (LAMMPS's
    exchange and borders, per rebuild). The rendezvous is divide - check - one rebuild."""
    rows = []
    for size in sizes:
        rep = SIZES[size]
        nsteps = steps[size]
        one = nsteps // 2 + 1    # the one check step of the run
        variants = {
            "ordinary": header(plugin, params, data, rep, mu, 10 ** 9),
            "check": header(plugin, params, data, rep, mu, one),
            "divide": header(plugin, params, data, rep, mu, one, adiv),
            "rebuild": header(plugin, params, data, rep, mu, 10 ** 9).replace(
                "neigh_modify every 1 delay 0 check yes", "neigh_modify every 1 delay 0 check no"),
        }
        got = {}
        for name, head in variants.items():
            where = Path(work) / f"dcomm-{size}-{name}"
            where.mkdir(parents=True)
            script = head + f"thermo_style custom step atoms {columns.divide('divisions')} cpu\nthermo {nsteps}\nrun {nsteps}\n"
            text, wall, _ = lammps(lmp, script, ranks, where, "dcomm", preload=lib, rss=False)
            r = parse_runs(text)[-1]
            counts = mpi_bytes.loop_counts(str(where / "dcomm.mpi"), ranks, r["loop"], spans=True)
            got[name] = {"bytes": [c["p2p_bytes"] + c["coll_bytes"] for c in counts],
                         "divisions": int(r["thermo"][columns.divide("divisions")][-1]), "atoms": r["atoms"],
                         "nghost": r.get("Nghost_ave", float("nan"))}
            shutil.rmtree(where)
        mean = {k: statistics.mean(v["bytes"]) for k, v in got.items()}
        per_rebuild = (mean["rebuild"] - mean["ordinary"]) / nsteps
        reductions = mean["check"] - mean["ordinary"]
        rendezvous = mean["divide"] - mean["check"] - per_rebuild
        ndiv = got["divide"]["divisions"]
        row = {"kind": "division_comm", "cells": got["ordinary"]["atoms"] // N_BEADS,
               "beads": got["ordinary"]["atoms"], "ranks": ranks, "steps": nsteps, "divisions": ndiv,
               "check_bytes_per_rank": reductions, "rebuild_bytes_per_rank": per_rebuild,
               "rendezvous_bytes_per_rank": rendezvous,
               "rendezvous_bytes_per_division": rendezvous * ranks / ndiv if ndiv else float("nan"),
               "nghost_ave": got["ordinary"]["nghost"]}
        rows.append(row)
        print(f"scale: division comm {row['cells']:>7,} cells {ranks} ranks: the check's reductions "
              f"{reductions / 1e3:.1f} kB per rank, a rebuild {per_rebuild / 1e3:.1f} kB, the rendezvous of "
              f"{ndiv} divisions {rendezvous / 1e3:.1f} kB per rank ({row['rendezvous_bytes_per_division'] / 1e3:.1f} "
              f"kB per division, sent and returned)", flush=True)
    return rows


# ---------------------------------------------------------------------------------------
# chart

def chart(rows, comm_rows, png, mu, note):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    colours = dict(zip(SECTIONS, ["#4878d0", "#ee854a", "#6acc64", "#d65f5f", "#956cb4", "#8c613c", "#a0a0a0"]))
    fig, ax = plt.subplots(2, 3, figsize=(17, 10.5))
    sizes = [r for r in rows if r["kind"] == "size"]
    cells_ = [r["cells"] for r in sizes]
    labels = [f"{c:,}\ncells" for c in cells_]
    xs = np.arange(len(sizes))

    a = ax[0, 0]
    bottom = np.zeros(len(sizes))
    for k in SECTIONS:
        v = np.array([r["ns_per_bead_step"] * r[f"{k}_pct"] / 100 for r in sizes])
        a.bar(xs, v, 0.6, bottom=bottom, color=colours[k], label=k)
        bottom += v
    for x, r in zip(xs, sizes):
        a.text(x, r["ns_per_bead_step"] * 1.01, f"{r['ns_per_bead_step']:.0f}", ha="center", va="bottom")
    sorts = [r for r in rows if r["kind"] == "sort"]
    for k, setting in enumerate(sorted({r["sort"] for r in sorts}, key=lambda v: (v != "default", v))):
        pts = [(list(cells_).index(min(cells_, key=lambda c: abs(c - r["cells"]))), r["ns_per_bead_step"])
               for r in sorts if r["sort"] == setting]
        a.plot([p[0] + 0.38 for p in pts], [p[1] for p in pts], ["x", "D", "v", "^", "s"][k % 5], color="k",
               mfc="none", ms=7, ls="none", label="sort study: " +
               ("default bins" if setting == "default" else f"sort {setting}"))
    refs = [r for r in rows if r["kind"] == "reference"]
    for styles, marker, name in (("epicell", "o", "the model"),
                                 ("lammps", "s", "LAMMPS's own styles, same beads")):
        mine = [r for r in refs if r["styles"] == styles]
        if not mine:
            continue
        best = {}
        for r in mine:
            x = list(cells_).index(min(cells_, key=lambda c: abs(c - r["cells"])))
            best[x] = min(best.get(x, math.inf), r["ns_per_bead_step"])
        rounds = len({r["round"] for r in mine})
        xs_ = sorted(best)
        a.plot([x - 0.38 for x in xs_], [best[x] for x in xs_], marker + "--", color="k", mfc="white", ms=6,
               lw=0.8, label=f"reference study: {name} (best of {rounds}; "
                              f"{best[xs_[-1]] / best[xs_[0]]:.2f}x)")
    if sizes:
        ref = sizes[0]["ns_per_bead_step"]
        a.axhspan(ref * (1 - GOALS["linear"]), ref * (1 + GOALS["linear"]), color="k", alpha=0.08,
                  label="goal: within 10% of 10^3")
    a.set_xticks(xs, labels)
    a.set_ylim(0, 1.45 * max([r["ns_per_bead_step"] for r in sizes] + [r["ns_per_bead_step"] for r in sorts]
                             + [r["ns_per_bead_step"] for r in refs]))
    a.set_ylabel("ns per bead-step, 1 rank")
    a.set_title("Cost per bead-step, stacked by LAMMPS's timing sections")
    handles, names = a.get_legend_handles_labels()
    studies = ("sort study", "reference study")
    first = [k for k, n in enumerate(names) if not n.startswith(studies)]
    later = [k for k, n in enumerate(names) if n.startswith(studies)]
    a.add_artist(a.legend([handles[k] for k in first], [names[k] for k in first], fontsize=7.5, ncol=4,
                          loc="upper left"))
    if later:
        a.legend([handles[k] for k in later], [names[k] for k in later], fontsize=6.5, ncol=2,
                 loc="upper center", bbox_to_anchor=(0.5, -0.13))

    a = ax[0, 1]
    a.plot(cells_, [r["mem_lammps_B_per_bead"] for r in sizes], "o-", label="LAMMPS estimate (per rank)")
    a.plot(cells_, [r["rss_B_per_bead"] for r in sizes], "s-", label="peak RSS of the process")
    if len(sizes) > 1:
        m = [(sizes[i]["rss_MB"] - sizes[0]["rss_MB"]) * 1048576 / (end_beads(sizes[i]) - end_beads(sizes[0]))
             for i in range(1, len(sizes))]
        a.plot(cells_[1:], m, "^--", label="peak RSS, marginal (over 10^3)")
    a.axhline(GOALS["bytes_per_bead"], color="r", ls=":", label="goal: 1 kB per bead")
    a.set_xscale("log")
    a.set_ylim(0, None)
    a.set_xlabel("cells")
    a.set_ylabel("bytes per bead")
    a.set_title("Memory per bead")
    a.legend(fontsize=8)

    a = ax[0, 2]
    bars = (("check_step_cost", "check step, no cell divides", "#a0a0a0"),
            ("division_step_cost", "check step, ~1% of cells divide", "#4878d0"),
            ("heavy_step_cost", "check step, ~10% of cells divide", "#82c6e2"),
            ("contact_step_cost", "output step, dump of compute epicell/contact", "#6acc64"),
            ("tally_step_cost", "the same summed, no dump text", "#b5e8b0"),
            ("rebuild_step_cost", "LAMMPS's forced neighbour rebuild", "#d65f5f"))
    bars = tuple(b for b in bars if all(r.get(b[0]) not in ("", None) for r in sizes))
    wid = 0.8 / len(bars)
    for k, (key, lab, col) in enumerate(bars):
        x = xs + (k - (len(bars) - 1) / 2) * wid
        v = [r[key] for r in sizes]
        a.bar(x, v, wid, color=col, label=lab)
        for xx, vv in zip(x, v):
            if np.isfinite(vv):
                a.text(xx, vv, f"{vv:.1f}", ha="center", va="bottom", fontsize=8)
    a.axhline(GOALS["division_steps"], color="#4878d0", ls="--", lw=1, label="goal, divisions: <= 3")
    a.axhline(GOALS["contact_steps"], color="#3a923a", ls="--", lw=1, label="goal, contact output: <= 1.5")
    a.axhline(1.0, color="k", lw=0.8)
    a.set_xticks(xs, labels)
    tops = [r[k] for r in sizes for k, _, _ in bars if np.isfinite(r[k])]
    a.set_ylim(0, 2.1 * max(tops + [3.2]))
    a.set_ylabel("wall time, in ordinary steps")
    a.set_title("Special steps (1 rank)")
    a.legend(fontsize=7, loc="upper left", ncol=2)

    for a, kind, title in ((ax[1, 0], "strong", "Strong scaling: speed-up"),
                           (ax[1, 1], "weak", "Weak scaling: efficiency t(1) / t(N)")):
        groups = sorted({r["cells_per_group"] for r in rows if r["kind"] == kind})
        for g in groups:
            pts = sorted((r for r in rows if r["kind"] == kind and r["cells_per_group"] == g),
                         key=lambda r: r["ranks"])
            y = [r["speedup"] if kind == "strong" else r["efficiency"] for r in pts]
            a.plot([r["ranks"] for r in pts], y, "o-",
                   label=f"{g:,} cells" + (" per rank" if kind == "weak" else ""))
        rk = np.array([1, 2, 4, 8])
        a.plot(rk, rk if kind == "strong" else np.ones(4), "k:", label="ideal")
        a.axvspan(2.5, 8.5, color="0.85", zorder=0)
        a.text(5.5, 3.3 if kind == "strong" else 1.19, "oversubscribed:\n2 cores, not meaningful",
               ha="center", va="top", fontsize=9)
        a.set_xscale("log", base=2)
        a.set_xticks(rk, [str(x) for x in rk])
        a.set_xlabel("MPI ranks")
        a.set_ylim(0, 8.5 if kind == "strong" else 1.22)
        a.set_title(title)
        a.legend(fontsize=8, loc="upper left" if kind == "strong" else "lower left")

    a = ax[1, 2]
    rho = None
    for ranks, mark in ((2, "o"), (4, "s")):
        pts = [r for r in comm_rows if r["ranks"] == ranks]
        if pts:
            a.loglog([r["beads_per_rank"] for r in pts], [r["p2p_bytes_per_step"] for r in pts], mark,
                     ms=8, label=f"measured, {ranks} ranks ({pts[0]['grid']} grid)")
            rho = pts[0]["bead_density"]
    if comm_rows and rho:
        n = np.logspace(2.8, 7, 60)
        w_ = comm_rows[0]["ghost_width"]
        g = ghost_fraction(n, rho, w_)
        a.loglog(n, BYTES_PER_GHOST[mu > 0] * g * n, "k-", lw=1,
                 label=f"model: {BYTES_PER_GHOST[mu > 0]} B x ghosts of a square\nsubdomain, "
                       f"ghost band {w_:.2f} um")
        a2 = a.twinx()
        a2.semilogx(n, 100 * g, "C3--", lw=1)
        a2.set_ylabel("ghost fraction of a square subdomain, % (dashed)", color="C3")
        a2.set_ylim(0, 50)
        for cells_total, lab in ((1e4, "10^4"), (1e5, "10^5"), (1e6, "10^6")):
            nb = cells_total * N_BEADS / 1000
            a2.plot([nb], [100 * ghost_fraction(nb, rho, w_)], "C3v")
            a2.annotate(f"{lab} cells\non 1000 ranks", (nb, 100 * ghost_fraction(nb, rho, w_)),
                        textcoords="offset points", xytext=(6, -2), fontsize=8, color="C3")
    a.set_xlabel("beads per rank")
    a.set_ylabel("bytes sent per rank per step")
    a.set_title("Communication per rank per step (point-to-point)")
    a.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=2)

    fig.suptitle(f"EpiCell2D scale benchmark: confluent periodic tissue, N = 76, mu = {mu:g}, dt 0.005 us "
                 f"(tools/bench/scale.py)\n{note}", fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    from epicell2d.draw import write_figure  # a 256-colour PNG
    write_figure(fig, png, dpi=110)
    plt.close(fig)


def ghost_fraction(n, rho, w):
    """Ghosts over owned beads of a square subdomain of n beads at bead density rho (per
    um^2) with a ghost band w um wide on all four sides (and corners)."""
    side = np.sqrt(np.asarray(n, float) / rho)
    return (4 * w * side + 4 * w * w) / side ** 2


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


def write_csv(rows, path):
    bench.write_csv(rows, path, float_format=".6g")


def read_csv(path):
    def value(v):
        for kind in (int, float):
            try:
                return kind(v)
            except ValueError:
                pass
        return v
    with open(path) as fh:
        return [{k: value(v) for k, v in r.items()} for r in csv.DictReader(fh)]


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
