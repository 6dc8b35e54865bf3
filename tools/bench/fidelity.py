#!/usr/bin/env python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Speed against accuracy of the tissue scenes' method settings. A benchmark-style script
(prints a table, writes a CSV and a chart), not a test:

    PYTHONPATH=tools /usr/bin/python3 tools/bench/fidelity.py [--scene mixture|tumour] [--cycles C]
        [--ranks 2] [--only AXIS ...] [--out examples/charts]

Runs the quick scene (examples/SCENE/in.SCENE, the default growth law) for C division
cycles once per setting, one axis at a time, then the combined presets:
  dt      time step (us)                        check   us between division/death checks
  skin    neighbour skin (um)                   frame   us between outputs (dumps, thermo)
  terms   adhesion off (kA = 0), same-cell repulsion off (self no)
  beads   beads per cell N at fixed cell radius and membrane modulus E_m = K l0, the
          contact ranges fixed, the contact stiffnesses and frictions per bead pair in
          proportion to l0^2 and the medium friction per bead to l0 (scaled_params), the
          cell mass fixed
and the reference: the finest setting (dt = 0.0025 us, checks every 0.5 us) at three
division seeds. For each run:
  cost      wall seconds per division cycle and core-ns per bead-step (loop time x ranks
            / the sum over steps of the beads; fix halt-free full runs)
  accuracy  distances to the reference's first seed on what the paper reports: living
            cells against time (largest relative gap), the living cells' areas at the end
            and the contact forces |F_ab| at the end (Kolmogorov-Smirnov statistics); the
            noise floor of each is the largest distance between two reference seeds.
A setting is "inside the floor" when all three distances are at most their floors.
Timings are ratios taken in one invocation on an otherwise idle machine: run nothing
else meanwhile.
"""
import argparse
import csv
import gzip
import hashlib
import json
import re
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
from scipy import stats as sps

from epicell2d import bench, columns, dumps

ROOT = Path(__file__).resolve().parents[2]

PARAMS = ROOT / "potentials" / "epicell2d.params"
DEFAULT = {"dt": 0.005, "check": 1.0, "skin": 0.3, "frame": 20.0, "self": "yes", "kA": None,
           "beads": 76, "seed": 2020}
REFERENCE = {"dt": 0.0025, "check": 0.5}
SEEDS = (2020, 2021, 2022)

# one axis at a time: (axis, label, changes to DEFAULT)
AXES = [
    ("dt", "dt 0.0075", {"dt": 0.0075}),
    ("dt", "dt 0.01", {"dt": 0.01}),
    ("dt", "dt 0.015", {"dt": 0.015}),
    ("dt", "dt 0.02", {"dt": 0.02}),
    ("skin", "skin 0.15", {"skin": 0.15}),
    ("skin", "skin 0.5", {"skin": 0.5}),
    ("skin", "skin 0.8", {"skin": 0.8}),
    ("check", "check 5 us", {"check": 5.0}),
    ("check", "check 10 us", {"check": 10.0}),
    ("frame", "frame 10 us", {"frame": 10.0}),
    ("frame", "frame 70 us", {"frame": 70.0}),
    ("terms", "no adhesion", {"kA": 0.0}),
    ("terms", "self no", {"self": "no"}),
    ("beads", "N 56", {"beads": 56}),
    ("beads", "N 64", {"beads": 64}),
    ("beads", "N 100", {"beads": 100}),
]
PRESET_CHOICES = {
    "fast": {"dt": 0.01},
    "fast-N56": {"dt": 0.01, "beads": 56},
    "fast-N64": {"dt": 0.01, "beads": 64},
}


def l0(beads, radius=4.0):
    return 2 * radius * np.sin(np.pi / beads)


def scaled_params(beads, kA, folder, ranges=False):
    """A copy of the parameter file for N beads per cell at the same cell: the same rest
    radius, cell mass (the bead mass follows from `beads`) and contact ranges (a membrane
    separation, not a bead spacing: N must keep l0 below rR, N > 2 pi R0 / rR = 50), and
    the same stiffness and friction per membrane length: K = E_m / l0 (E_m = K l0 of the
    file); kR, kA and mu in proportion to l0^2 (a bead pair's force, summed over the beads
    of both membranes, 1/l0 per length on each side: force per length ~ k / l0^2). kA
    given: that adhesion for every pair instead. ranges: rR and rA in proportion to l0
    too, the only way below N = 50 to keep a neighbour's bead from slipping between two
    beads (it moves the cells' separation with N)."""
    ratio = l0(beads) / l0(76)
    out = []
    for line in PARAMS.read_text().splitlines():
        w = line.split()
        if len(w) >= 4 and w[0] == "cell" and w[2] in ("beads", "K"):
            value = beads if w[2] == "beads" else float(w[3]) / ratio
            line = f"cell {w[1]} {w[2]} {value}"
        elif len(w) >= 5 and w[0] == "pair" and w[3] in ("rR", "rA") and ranges:
            line = f"pair {w[1]} {w[2]} {w[3]} {float(w[4]) * ratio}"
        elif len(w) >= 5 and w[0] == "pair" and w[3] in ("kR", "kA", "mu"):
            value = float(w[4]) * ratio ** 2
            if w[3] == "kA" and kA is not None:
                value = kA
            line = f"pair {w[1]} {w[2]} {w[3]} {value}"
        out.append(line)
    path = Path(folder, "params")
    path.write_text("\n".join(out) + "\n")
    return path


def scaled_data(scene, beads, folder):
    """The scene's starting cells with N beads each: the command recorded in the header of
    examples/data/SCENE-quick.data.gz, run again with --n N."""
    name = "tumour" if scene == "tumour" else "mixture"
    src = ROOT / "examples" / "data" / f"{name}-quick.data.gz"
    with gzip.open(src, "rt") as f:
        header = f.readline().strip()
    command = header.split("| epicell-cells ", 1)[1]
    out = Path(folder, f"{name}-N{beads}.data")
    args = re.sub(r"-o \S+", f"-o {out}", command).split() + ["--n", str(beads)]
    subprocess.run(["/usr/bin/python3", str(ROOT / "tools" / "epicell-cells")] + args, check=True,
                   capture_output=True, text=True)
    return out


SCALING = "kR kA mu ~ l0^2, gamma ~ l0"     # part of a cached run's key (scaled_params)


def cached_run(cache, lmp, plugin, scene, setting, cycles, ranks, size="quick", need=()):
    """run(), or its result from an earlier invocation with the same inputs (--cache) that
    holds the keys `need` (a run cached before a key was added runs again)."""
    sized = {} if size == "quick" else {"size": size}
    key = json.dumps({"scene": scene, "cycles": cycles, "ranks": ranks, "scaling": SCALING,
                      **sized, **dict(DEFAULT, **setting)}, sort_keys=True)
    if cache:
        Path(cache).mkdir(parents=True, exist_ok=True)
        path = Path(cache, hashlib.sha1(key.encode()).hexdigest()[:16] + ".json")
        for candidate in Path(cache).glob("*.json"):
            stored = json.loads(candidate.read_text())
            if stored["key"] == key and all(k in stored["result"] for k in need):
                return stored["result"]
    result = run(lmp, plugin, scene, setting, cycles, ranks, size)
    if cache and not result["failed"]:
        path.write_text(json.dumps({"key": key, "result": result}))
    return result


def run(lmp, plugin, scene, setting, cycles, ranks, size="quick"):
    s = dict(DEFAULT, **setting)
    if size != "quick" and s["beads"] != 76:
        raise ValueError("other bead counts are made from the quick scenes' cells only")
    with tempfile.TemporaryDirectory() as tmp:
        params = PARAMS
        extra = []
        if s["beads"] != 76 or s["kA"] is not None or s.get("ranges"):
            params = scaled_params(s["beads"], s["kA"], tmp, s.get("ranges", False))
        if s["beads"] != 76:
            # the medium friction per bead, too, in proportion to l0
            extra += ["-var", "data", str(scaled_data(scene, s["beads"], tmp)),
                      "-var", "gamma", str(100.0 * l0(s["beads"]) / l0(76))]
        every = max(1, round(s["frame"] / s["dt"]))
        check = max(1, round(s["check"] / s["dt"]))
        variables = dict(cycles=cycles, seed=s["seed"], dt=s["dt"], check=check, skin=s["skin"],
                         self=s["self"], every=every)
        if "rebuild" in s:   # not in DEFAULT, so that earlier runs' cache keys stay valid
            variables["rebuild"] = s["rebuild"]
        script, switches = bench.scene(scene, plugin, size=size, params=params, **variables)
        r = bench.run(lmp, script, ranks, tmp, "log", switches=switches + tuple(extra),
                      check=False)
        wall = r.wall
        log = Path(tmp, "log.log")
        text = r.log
        loop = re.search(r"^Loop time of (\S+) on (\d+) procs for (\d+) steps", text, re.M)
        if r.returncode != 0 or not loop:
            tail = text[-600:]
            return {"failed": True, "why": tail.strip().splitlines()[-1] if tail.strip() else "no log"}
        thermo = dumps.read_log(log)[-1]
        dangerous = re.search(r"^Dangerous builds = (\d+)", text, re.M)
        loop_s, steps = float(loop.group(1)), int(loop.group(3))
        step, atoms = thermo["Step"], thermo["Atoms"]
        bead_steps = float(np.trapz(atoms, step))
        cells = list(dumps.read_local(Path(tmp, "cells.dump.gz"), -1))[0].columns
        contacts = list(dumps.read_local(Path(tmp, "contacts.dump.gz"), -1))[0].columns
        alive = np.asarray(cells[columns.cell("alive")]) > 0
        return {"failed": False, "loop_s": loop_s, "steps": steps, "wall_s": wall,
                "s_per_cycle": loop_s / cycles, "ns_per_bead_step": 1e9 * loop_s * ranks / bead_steps,
                "time": thermo["v_time"].tolist(), "living": thermo[columns.divide("living")].tolist(),
                "dead": float(thermo[columns.divide("dead")][-1]),
                "dangerous_builds": int(dangerous.group(1)) if dangerous else None,
                "areas": np.asarray(cells[columns.cell("area")])[alive].tolist(),
                "types": np.asarray(cells[columns.cell("type")])[alive].astype(int).tolist(),
                "forces": np.asarray(contacts[columns.contact("fmag")]).tolist()}


def distances(a, b):
    """Living cells against time (largest relative gap over b's times), areas and forces
    at the end (Kolmogorov-Smirnov statistics) between runs a and b."""
    tb, nb = np.asarray(b["time"]), np.asarray(b["living"])
    na = np.interp(tb, a["time"], a["living"])
    keep = tb > 0
    return {"count": float(np.max(np.abs(na[keep] - nb[keep]) / nb[keep])),
            "areas": float(sps.ks_2samp(a["areas"], b["areas"]).statistic),
            "forces": float(sps.ks_2samp(a["forces"], b["forces"]).statistic)}


def chart(rows, floor, scene, cycles, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    metrics = [("count", "living cells against time: largest relative gap"),
               ("areas", "areas at the end: KS distance"),
               ("forces", "contact forces at the end: KS distance")]
    colours = {"reference": "black", "default": "tab:red", "dt": "tab:blue", "skin": "tab:orange",
               "check": "tab:green", "frame": "tab:purple", "terms": "tab:brown",
               "beads": "tab:pink", "preset": "tab:cyan"}
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.8))
    for ax, (key, title) in zip(axes, metrics):
        ax.axhspan(0, floor[key], color="0.85", label="noise floor (seed to seed)")
        for axis in colours:
            pts = [r for r in rows if r["axis"] == axis and not r["failed"]]
            if not pts:
                continue
            ax.scatter([r["s_per_cycle"] for r in pts], [r[key] for r in pts], color=colours[axis],
                       label=axis, zorder=3, marker="*" if axis == "preset" else "o",
                       s=90 if axis == "preset" else 30)
            for r in pts:
                ax.annotate(r["label"], (r["s_per_cycle"], r[key]), fontsize=6, xytext=(3, 3),
                            textcoords="offset points")
        ax.set_xscale("log")
        ax.set_xlabel(f"cost: wall s per division cycle ({rows[0]['ranks']} ranks)")
        ax.set_title(title, fontsize=9)
    save_chart(fig, axes, f"quick {scene}, {cycles} division cycles: distance to the finest "
               "setting against cost (tools/bench/fidelity.py)", path, top=1.0)


def save_chart(fig, axes, title, path, top=0.95):
    """The legend of the first panel's entries under the panels, the title, the file."""
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, fontsize=8, loc="lower center", ncol=len(labels))
    fig.suptitle(title, fontsize=10)
    fig.tight_layout(rect=(0, 0.07, 1, top))
    from epicell2d.draw import write_figure  # a 256-colour PNG
    write_figure(fig, path, dpi=110)
    print(f"wrote {path}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scene", choices=("mixture", "tumour"), default="mixture")
    ap.add_argument("--cycles", type=float, default=4.0)
    ap.add_argument("--ranks", type=int, default=2)
    ap.add_argument("--only", nargs="*", help="axes to run (default: all)")
    ap.add_argument("--out", default=str(ROOT / "examples" / "charts"))
    ap.add_argument("--cache", default="/tmp/epicell-fidelity-cache",
                    help="folder of finished runs to reuse ('' for none; timings then come from "
                         "several invocations: keep the machine idle for all)")
    a = ap.parse_args()
    lmp, plugin = bench.lammps_and_plugin()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)

    def one(axis, label, setting):
        r = cached_run(a.cache, lmp, plugin, a.scene, setting, a.cycles, a.ranks)
        r.update(axis=axis, label=label, ranks=a.ranks, setting=json.dumps(setting))
        if r["failed"]:
            print(f"{axis:9s} {label:14s} FAILED: {r['why']}", flush=True)
        else:
            print(f"{axis:9s} {label:14s} {r['s_per_cycle']:7.1f} s/cycle {r['ns_per_bead_step']:6.1f} "
                  f"ns/bead-step, {int(r['living'][-1])} living cells", flush=True)
        return r

    refs = [one("reference", f"seed {s}", dict(REFERENCE, seed=s)) for s in SEEDS]
    if any(r["failed"] for r in refs):
        sys.exit("the reference failed")
    pairs = [distances(refs[i], refs[j]) for i in range(3) for j in range(3) if i != j]
    floor = {k: max(p[k] for p in pairs) for k in ("count", "areas", "forces")}
    runs = refs + [one("default", "default", {})]
    runs += [one(ax, label, s) for ax, label, s in AXES if not a.only or ax in a.only]
    runs += [one("preset", name, s) for name, s in PRESET_CHOICES.items()]
    default = next(r for r in runs if r["axis"] == "default")
    rows = []
    for r in runs:
        row = {"scene": a.scene, "cycles": a.cycles, "ranks": a.ranks, "axis": r["axis"],
               "label": r["label"], "setting": r["setting"], "failed": r["failed"]}
        if not r["failed"]:
            d = distances(r, refs[0]) if r is not refs[0] else {"count": 0.0, "areas": 0.0, "forces": 0.0}
            row.update(s_per_cycle=round(r["s_per_cycle"], 2),
                       ns_per_bead_step=round(r["ns_per_bead_step"], 1),
                       speedup=round(default["s_per_cycle"] / r["s_per_cycle"], 2),
                       living=int(r["living"][-1]), dead=int(r["dead"]),
                       **{k: round(v, 4) for k, v in d.items()},
                       inside_floor=all(d[k] <= floor[k] for k in floor))
        else:
            row["why"] = r["why"]
        rows.append(row)
    print(f"\nnoise floor (largest of 6 seed-to-seed distances of the reference): "
          f"count {floor['count']:.3f}, areas {floor['areas']:.3f}, forces {floor['forces']:.3f}")
    print(f"{'axis':9s} {'setting':14s} {'s/cycle':>8s} {'x default':>9s} {'count':>7s} {'areas':>7s} "
          f"{'forces':>7s}  inside floor")
    for row in rows:
        if row["failed"]:
            print(f"{row['axis']:9s} {row['label']:14s} failed: {row['why']}")
            continue
        print(f"{row['axis']:9s} {row['label']:14s} {row['s_per_cycle']:8.1f} {row['speedup']:9.2f} "
              f"{row['count']:7.3f} {row['areas']:7.3f} {row['forces']:7.3f}  {row['inside_floor']}")
    stem = out / f"fidelity-{a.scene}"
    fields = sorted({k for row in rows for k in row}, key=lambda k: list(rows[0]).index(k)
                    if k in rows[0] else 99)
    with open(f"{stem}.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)
    Path(f"{stem}-floor.json").write_text(json.dumps(floor, indent=1) + "\n")
    print(f"wrote {stem}.csv")
    chart([r for r in rows if not r["failed"]], floor, a.scene, a.cycles, f"{stem}.png")


if __name__ == "__main__":
    main()
