# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The scale benchmark's item 1, the cost per size (tools/bench/scale.py): one run per size
with its windows of special steps, the ordinary-step rows, and the sort, reference and
set-up studies."""
import math
import os
import re
import shutil
from pathlib import Path

import numpy as np

from epicell2d import columns
from scale_tissue import (divide_fix, header, lammps, LATTICE, N_BEADS, others_running,
    parse_runs, R0, SECTIONS, setup_times, SIZES, tissue_box)

# ---------------------------------------------------------------------------------------
# item 1: cost per size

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
