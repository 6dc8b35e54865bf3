# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The scale benchmark's tissue and runs (tools/bench/scale.py): its constants, the LAMMPS
runner it uses (epicell2d.bench), the periodic base tissue, its input header and the
division fix, and the CSV files."""
import csv
import hashlib
import os
import re
import shutil
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from epicell2d import bench, cells, columns, lammpsio
from epicell2d.paramfile import cell_values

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
    vals = cell_values(params)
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


def divide_fix(params, every, adiv=None):
    """fix epicell/divide with the file's values, Adiv lowered to adiv when given (the type
    keyword restates the file's Adeath, Pdeath and dwell)."""
    low = ""
    if adiv is not None:
        pv = params_values(params)
        low = "".join(f" type {t} {adiv:.6f} {' '.join(f'{v:g}' for v in pv[name][1:])}"
                      for t, name in ((1, "stiff"), (2, "soft")))
    return f"fix div all epicell/divide {every} pressure p file {params} stiff soft{low} seed 2020"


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
