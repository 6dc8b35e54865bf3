# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The scale benchmark's item 2, parallel runs (tools/bench/scale.py): strong and weak
scaling, and the communication per step and per division check."""
import re
import shutil
import statistics
from pathlib import Path


import mpi_bytes  # the interposer beside this script (its folder is on the import path)
from epicell2d import columns
from scale_tissue import header, lammps, N_BEADS, parse_runs, SIZES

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
