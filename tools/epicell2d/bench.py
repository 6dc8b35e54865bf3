# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The benchmarks' runner: the LAMMPS binary and plugin to use, one LAMMPS run (ranks,
switches, wall time, peak memory per rank, its log) and the runs of a log (thermo table,
loop time, timing breakdown, memory, ghosts). Every script of tools/bench runs LAMMPS
through it:

    lmp, plugin = bench.lammps_and_plugin()
    run = bench.run(lmp, script, ranks=2, folder=tmp, name="mixture")
    last = bench.parse_runs(run.log)[-1]      # {"thermo": {...}, "loop": s, "Pair": s, ...}

A timing is a ratio measured side by side in one script: run nothing else meanwhile
(``others_running`` lists the lmp processes that are not a script's own).
"""
import os
import re
import subprocess
import time
from pathlib import Path
from typing import NamedTuple

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
# the sections of LAMMPS's timing breakdown
SECTIONS = ("Pair", "Bond", "Neigh", "Comm", "Output", "Modify", "Other")


class BenchError(RuntimeError):
    """A LAMMPS run that failed: the message holds the end of its log and of stderr."""


def lammps_and_plugin(lmp=None, plugin=None):
    """The lmp binary and the plugin: those given, else EPICELL_LMP / EPICELL_PLUGIN, else
    the bundled build (tools/setup/plugin.sh builds it when needed)."""
    lmp = lmp or os.environ.get("EPICELL_LMP")
    plugin = plugin or os.environ.get("EPICELL_PLUGIN")
    if not (lmp and plugin):
        out = subprocess.run(["bash", str(ROOT / "tools" / "setup" / "plugin.sh")], check=True,
                             capture_output=True, text=True).stdout.split()
        lmp, plugin = lmp or out[0], plugin or out[1]
    return lmp, plugin


class Run(NamedTuple):
    log: str          # the log's text
    wall: float       # wall time (s) of the whole LAMMPS process
    peaks: list       # peak RSS per rank (MB), empty without rss
    folder: Path
    returncode: int   # mpirun's (0: the run ended normally)
    cpu: list = []    # CPU seconds (user + system) per rank, with rss


def mpirun_command(ranks, threads=1, cores=None):
    """mpirun's words for `ranks` ranks of `threads` threads. OpenMPI binds each rank to a
    core, counting from core 0 in every mpirun: one-rank runs started side by side (an
    ensemble's, tools/report/ensemble.py) would then all share core 0, each at 1/k of a core.
    Threads, or more ranks than cores, would queue on their cores likewise. Those runs are not
    bound (--bind-to none) and the kernel spreads them; a run of several ranks, one per core,
    keeps OpenMPI's binding."""
    cores = cores or os.cpu_count() or 1
    cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks),
           "-x", f"OMP_NUM_THREADS={threads}"]
    if ranks == 1 or ranks > cores or threads > 1:
        cmd += ["--bind-to", "none"]
    return cmd


def run(lmp, script, ranks=1, folder=".", name="run", switches=(), rss=False, preload=None,
        env=None, threads=1, check=True):
    """Runs `script` (input text) in `folder` on `ranks` MPI ranks (mpirun, also for one)
    with `threads` OpenMP threads; more lmp command-line `switches` (e.g. -k on -sf kk);
    `rss`: the peak RSS and CPU time of each rank (GNU time); `preload`: a library preloaded into each
    rank (tools/bench/mpi_bytes.py). The input and log are folder/name.in and name.log.
    A failed run raises BenchError with the end of its log, unless check is False."""
    folder = Path(folder)
    (folder / f"{name}.in").write_text(script)
    log = folder / f"{name}.log"
    cmd = mpirun_command(ranks, threads)
    if preload:
        cmd += ["-x", f"LD_PRELOAD={preload}", "-x", f"MPIBYTES_PREFIX={folder / name}.mpi"]
    inner = [lmp, "-in", f"{name}.in", "-log", str(log), "-screen", "none", "-nocite", *switches]
    if rss:
        inner = ["sh", "-c",
                 f'exec /usr/bin/time -f "%U %S %M" -o {folder / name}.rss.$OMPI_COMM_WORLD_RANK '
                 '"$0" "$@"', *inner]
    start = time.time()
    res = subprocess.run(cmd + inner, cwd=folder, capture_output=True, text=True,
                         env=dict(os.environ, OMP_NUM_THREADS=str(threads), **(env or {})))
    wall = time.time() - start
    text = log.read_text(errors="replace") if log.exists() else ""
    if res.returncode != 0 and check:
        raise BenchError(f"LAMMPS failed ({name}, {ranks} ranks):\n{text[-2500:]}\n"
                         f"{res.stderr[-1500:]}")
    peaks, cpu = [], []
    if rss and res.returncode == 0:
        for r in range(ranks):
            words = (folder / f"{name}.rss.{r}").read_text().split()
            peaks.append(int(words[-1]) / 1024.0)
            cpu.append(float(words[-3]) + float(words[-2]))
    return Run(text, wall, peaks, folder, res.returncode, cpu)


def scene(name, plugin, size="quick", params=None, **variables):
    """The input of example scene `name` (examples/NAME/in.NAME) for run(): (script, switches)
    with the scene's paths absolute (it runs in a scratch folder) and every keyword given
    as an index variable (-var KEY VALUE; e.g. cycles=4, seed=2, mu=200, dt=0.01)."""
    examples = ROOT / "examples"
    values = {"plugin": plugin, "params": params or ROOT / "potentials" / "epicell2d.params",
              "common": examples / "common", "data_dir": examples / "data", "size": size,
              **variables}
    switches = []
    for key, value in values.items():
        switches += ["-var", key, f"{value:.12g}" if isinstance(value, float) else str(value)]
    return f"include {examples / name / f'in.{name}'}\n", tuple(switches)


def parse_runs(text):
    """One dict per `run` of a LAMMPS log: memory (mem_min/avg/max, MB), thermo (column ->
    array), loop (s), procs, steps, atoms, the timing breakdown (SECTIONS, s), Nlocal /
    Nghost / Neighs (ave, max, min) and the neighbour-list builds."""
    runs = []
    starts = [m.start() for m in re.finditer(r"^Per MPI rank memory allocation", text, re.M)]
    for k, s in enumerate(starts):
        chunk = text[s:starts[k + 1] if k + 1 < len(starts) else len(text)]
        r = {}
        m = re.search(r"= ([0-9.]+) \| ([0-9.]+) \| ([0-9.]+) Mbytes", chunk)
        r["mem_min"], r["mem_avg"], r["mem_max"] = map(float, m.groups())
        lines = chunk.splitlines()
        head = next(i for i, line in enumerate(lines) if line.split()[:1] == ["Step"])
        cols = lines[head].split()
        rows = []
        for line in lines[head + 1:]:
            if line.startswith("Loop time"):
                break
            w = line.split()
            if len(w) == len(cols):
                try:
                    rows.append([float(v) for v in w])
                except ValueError:
                    pass
        r["thermo"] = {c: np.array([row[i] for row in rows]) for i, c in enumerate(cols)}
        loop = re.search(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms",
                         chunk)
        r["loop"], r["procs"], r["steps"], r["atoms"] = float(loop[1]), int(loop[2]), \
            int(loop[3]), int(loop[4])
        for section in SECTIONS:
            m = re.search(rf"^{section}\s*\|([^|]*)\|([^|]*)\|([^|]*)\|", chunk, re.M)
            r[section] = float(m[2]) if m and m[2].strip() else 0.0
        for key in ("Nlocal", "Nghost", "Neighs"):
            m = re.search(rf"^{key}:\s+(\S+) ave\s+(\S+) max\s+(\S+) min", chunk, re.M)
            if m:
                r[key + "_ave"], r[key + "_max"], r[key + "_min"] = map(float, m.groups())
        m = re.search(r"Neighbor list builds = (\d+)", chunk)
        r["builds"] = int(m[1]) if m else 0
        runs.append(r)
    return runs


def others_running():
    """Command lines of lmp processes running now (call it when none of the script's own
    runs): a timing taken beside them measures the machine's sharing, not the code."""
    res = subprocess.run(["pgrep", "-a", "-x", "lmp"], capture_output=True, text=True)
    return [line for line in res.stdout.splitlines() if line.strip()]


def write_csv(rows, path, float_format=None):
    """Rows (dicts) as a CSV file with a header of every key in order of first use;
    `float_format` (e.g. ".6g") formats the floats."""
    import csv
    keys = []
    for r in rows:
        keys += [k for k in r if k not in keys]
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for r in rows:
            w.writerow({k: (format(v, float_format) if float_format and isinstance(v, float)
                            else v) for k, v in r.items()})
