#!/usr/bin/python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Runs one scene at one size over several seeds: the independent runs that the paper's
claims are decided over (one run per scene is no test). A script, not a test:

    PYTHONPATH=tools /usr/bin/python3 tools/report/ensemble.py SCENE [--size quick|paper]
        [--seeds 5] [--first-seed 1] [--mu MU] [--fidelity paper|fast|faster]
        [--jobs N] [--out DIR] [--var NAME VALUE ...] [--tissue soft|stiff] [--set KEY VALUE ...]
        [--stream K]

Each seed varies the division planes (`-var seed`) and, for the scenes whose cells are
placed at random (mixture, friction), the initial placement too: the seed's own starting
cells are written as examples/data/make.sh writes the scene's, with that seed. --tissue soft
(or stiff) places the same cells all soft (all stiff), the one-type tissue of the controls;
for the tumour, whose cells are committed, the same cells with every one soft (stiff): the
tumour's arena without a tumour/matrix boundary. --set KEY VALUE changes
one value of both cell types in a copy of the parameter file in DIR (e.g. --set Adiv 150, a
control whose division area differs). --stream K (K >= 1) keeps each seed's placement and
gives its divisions another random stream, -var seed S + 100000 K: the seed's twin, which a
paired claim's control compares it with seed by seed (the same physics, other chances). Up to
--jobs runs go at once (default: the cores), each on one rank. The runs land in
DIR/seed-S/ (default /tmp/epicell-ensembles/SCENE-SIZE[-muMU][-FIDELITY]; dumps stay out
of the repository), each with run.json: the seed, the scene's settings, the CPU and wall
time, the peak memory, the final counts. A seed whose run.json says complete is not run
again, so a stopped ensemble resumes where it stopped; --force runs every seed afresh.
The ensemble's index, DIR/ensemble.json, lists every seed of the folder (of this run and of
earlier ones, which must have had the same settings) and their totals. The measures of
the verdicts are taken from the last frame, which must be the run's end: give a dump
interval that divides the run's steps (the scenes' default, 4000 steps, does not divide
their 70,000 or 210,000; --var every 3500 does).
"""
import argparse
import concurrent.futures
import json
import os
import subprocess
import sys
from pathlib import Path

from epicell2d import bench, columns, dumps

ROOT = Path(__file__).resolve().parents[2]
SCENES = ("mixture", "friction", "tumour", "interface")
# the random placements of examples/data/make.sh, by scene and size: (data file name,
# epicell-cells data arguments without --seed)
PLACED = {
    ("mixture", "quick"): ("mixture", ["--layout", "random", "--count", "24", "--fraction-soft", "0.5",
                                       "--region", "disc:34", "--box", "-300", "300", "-300", "300"]),
    ("mixture", "paper"): ("mixture", ["--layout", "random", "--count", "100", "--fraction-soft", "0.5",
                                       "--region", "disc:64", "--box", "-300", "300", "-300", "300"]),
}
PLACED[("friction", "quick")] = PLACED[("mixture", "quick")]
PLACED[("friction", "paper")] = PLACED[("mixture", "paper")]
# the tumour's committed cells as examples/data/make.sh writes them (a deterministic layout:
# no seed): --tissue soft or stiff writes the same cells with the cluster of soft cells grown
# to every cell or to none, a one-type tissue in the tumour's arena
COMMITTED = {
    ("tumour", "quick"): ["--layout", "cluster", "--count", "61", "--cluster", "4", "--min-gap", "0.3",
                          "--box", "-60", "60", "-60", "60"],
    ("tumour", "paper"): ["--layout", "cluster", "--count", "331", "--cluster", "7", "--min-gap", "0.3",
                          "--box", "-120", "120", "-120", "120"],
}
TISSUES = ("mixture", "soft", "stiff")


PARAMS = ROOT / "potentials" / "epicell2d.params"
DEFAULT_RADIUS = 4.0    # um, the placements' rest radius (epicell-cells' default, the file's radius)
STREAM_STRIDE = 100000  # --stream K: the divisions' seed is the seed + K times this


def folder_name(scene, size, mu, fidelity, tissue="mixture", settings=(), stream=0):
    name = f"{scene}-{size}"
    if mu is not None:
        name += f"-mu{mu:g}"
    if tissue != "mixture":
        name += f"-{tissue}"
    for key, value in settings:
        name += f"-{key.lower()}{value}"
    if stream:
        name += f"-stream{stream}"
    if fidelity != "paper":
        name += f"-{fidelity}"
    return name


def parameter_file(settings, folder, source=PARAMS):
    """A copy of the parameter file in `folder` with each (KEY, VALUE) of `settings` set for
    every cell type; refuses a key the file does not have."""
    lines = Path(source).read_text().splitlines(keepends=True)
    for key, value in settings:
        try:
            float(value)
        except ValueError:
            raise SystemExit(f"ensemble: --set {key} {value}: the value must be a number") from None
        hits = 0
        for i, line in enumerate(lines):
            words = line.split("#")[0].split()
            if len(words) == 4 and words[0] == "cell" and words[2] == key:
                lines[i] = f"cell {words[1]} {key} {value}    # --set {key} {value} (was {words[3]})\n"
                hits += 1
        if not hits:
            raise SystemExit(f"ensemble: --set {key}: {source} has no cell value {key!r}")
    path = Path(folder) / "epicell2d.params"
    path.write_text("".join(lines))
    return path


def with_value(args, flag, new):
    """The command line `args` with the value after `flag` replaced by new(old value)."""
    return [new(a) if prev == flag else a for prev, a in zip([None] + args, args)]


def placement(scene, size, seed, folder, tissue="mixture", radius=None, angles=False):
    """The seed's own starting cells for a scene placed at random, else None (the scene's
    committed cells: a deterministic layout). `radius`: the cells' rest radius (um) when
    --set radius changes it, so that the cells start at rest as they do at the default.
    `angles`: the cells with their ring angles (epicell-cells data --angles), for -var bend."""
    if (scene, size) not in PLACED:
        if angles:
            raise SystemExit(f"ensemble: --var bend: {scene} keeps its committed cells, which have no ring angles")
        if tissue == "mixture":
            return None
        if (scene, size) not in COMMITTED:
            raise SystemExit(f"ensemble: --tissue {tissue}: {scene} keeps its committed cells")
        if radius is not None:
            raise SystemExit(f"ensemble: --set radius: {scene} keeps its committed cells")
        args = COMMITTED[(scene, size)]
        args = with_value(args, "--cluster", lambda _: args[args.index("--count") + 1] if tissue == "soft" else "0")
    else:
        _, args = PLACED[(scene, size)]
        if tissue != "mixture":
            args = with_value(args, "--fraction-soft", lambda _: "1.0" if tissue == "soft" else "0.0")
    path = Path(folder) / "cells.data"
    if radius is not None:
        # the same cells at another rest radius, in a disc scaled with it: the same packing
        scale = float(radius) / DEFAULT_RADIUS
        args = with_value(args, "--region", lambda a: f"disc:{float(a.split(':')[1]) * scale:g}") + [
            "--radius", str(radius)]
    if angles:
        args = args + ["--angles"]
    # the committed cells were written with epicell-cells' own seed (make.sh gives none): the
    # seed sets the rings' bead phases, so theirs is kept
    seeded = ["--seed", str(seed)] if (scene, size) in PLACED else []
    subprocess.run(["/usr/bin/python3", str(ROOT / "tools" / "epicell-cells"), "data", *args,
                    *seeded, "-o", str(path)], check=True, capture_output=True)
    return path


def run_seed(lmp, plugin, scene, size, seed, out, variables, force=False, tissue="mixture", radius=None,
             stream=0):
    """One seed's run in out/seed-S; returns its run.json record. `stream`: the divisions'
    seed is seed + STREAM_STRIDE * stream, the placement the seed's own."""
    folder = Path(out) / f"seed-{seed}"
    record_path = folder / "run.json"
    if record_path.exists() and not force:
        record = json.loads(record_path.read_text())
        if record.get("complete"):
            return dict(record, skipped=True)
    folder.mkdir(parents=True, exist_ok=True)
    values = dict(variables, seed=seed + STREAM_STRIDE * stream)
    data = placement(scene, size, seed, folder, tissue, radius,
                     angles=float(variables.get("bend", 0)) > 0)
    if data is not None:
        values["data"] = data
    script, switches = bench.scene(scene, plugin, size=size, **values)
    r = bench.run(lmp, script, 1, folder, "log", switches=switches, rss=True, check=False)
    record = {"scene": scene, "size": size, "seed": seed, "complete": False,
              "variables": {k: str(v) for k, v in values.items()}, "wall_s": r.wall,
              "cpu_s": sum(r.cpu), "peak_rss_mb": max(r.peaks) if r.peaks else None,
              "placement": ("seeded" if (scene, size) in PLACED else "the scene's committed cells") +
                           ("" if tissue == "mixture" else f", all {tissue}"),
              "tissue": tissue, **({"stream": stream} if stream else {})}
    if r.returncode == 0:
        thermo = dumps.read_log(folder / "log.log")[-1]
        record.update(complete=True, steps=int(thermo["Step"][-1]),
                      living=int(thermo[columns.divide("living")][-1]),
                      dead=int(thermo[columns.divide("dead")][-1]),
                      divisions=int(thermo[columns.divide("divisions")][-1]))
    else:
        tail = r.log.strip().splitlines()[-3:] if r.log.strip() else ["no log"]
        record["error"] = " / ".join(tail)
    record_path.write_text(json.dumps(record, indent=1) + "\n")
    return record


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scene", choices=SCENES)
    ap.add_argument("--size", choices=("quick", "paper"), default="quick")
    ap.add_argument("--seeds", type=int, default=5, help="number of seeds (default 5)")
    ap.add_argument("--first-seed", type=int, default=1)
    ap.add_argument("--mu", type=float, help="inter-membrane friction (ug/s; the scene's default)")
    ap.add_argument("--fidelity", choices=("paper", "fast", "faster"), default="paper")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="runs at once")
    ap.add_argument("--out", help="ensemble folder (default /tmp/epicell-ensembles/...)")
    ap.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"),
                    help="more scene variables, e.g. --var cycles 2")
    ap.add_argument("--tissue", choices=TISSUES, default="mixture",
                    help="soft or stiff: the same cells all of one type (a random placement's, or "
                    "the tumour's committed cells)")
    ap.add_argument("--set", nargs=2, action="append", default=[], metavar=("KEY", "VALUE"),
                    help="a parameter-file value for both cell types, e.g. --set Adiv 150")
    ap.add_argument("--stream", type=int, default=0, help="K >= 1: each seed's placement with "
                    "another division stream (the seed's twin, for a paired control)")
    ap.add_argument("--force", action="store_true", help="run every seed again")
    ap.add_argument("--lmp")
    ap.add_argument("--plugin")
    args = ap.parse_args(argv)
    if args.seeds < 1 or args.jobs < 1:
        sys.exit("ensemble: --seeds and --jobs must be at least 1")
    if args.stream < 0 or args.first_seed + args.seeds > STREAM_STRIDE:
        sys.exit(f"ensemble: --stream {args.stream}: give K >= 0 (0, the default, is the seed's own "
                 f"stream) with seeds below {STREAM_STRIDE}")
    lmp, plugin = bench.lammps_and_plugin(args.lmp, args.plugin)
    out = Path(args.out or Path("/tmp/epicell-ensembles") /
               folder_name(args.scene, args.size, args.mu, args.fidelity, args.tissue, args.set, args.stream))
    out.mkdir(parents=True, exist_ok=True)
    variables = dict(args.var)
    if args.set:
        variables["params"] = parameter_file(args.set, out)
    radius = dict(args.set).get("radius")
    if radius is not None and (args.scene, args.size) not in PLACED:
        sys.exit(f"ensemble: --set radius {radius}: {args.scene} starts from its committed cells, "
                 f"placed at the default radius; write its data file at that radius first")
    if args.mu is not None:
        variables["mu"] = args.mu
    if args.fidelity != "paper":
        variables["fidelity"] = args.fidelity
    seeds = list(range(args.first_seed, args.first_seed + args.seeds))
    settings = {"scene": args.scene, "size": args.size, "tissue": args.tissue, "set": args.set,
                "variables": {k: str(v) for k, v in variables.items()},
                **({"stream": args.stream} if args.stream else {})}   # absent at 0: earlier folders match
    earlier = out / "ensemble.json"
    if earlier.exists():
        # more seeds may join an ensemble, but only under its settings
        before = json.loads(earlier.read_text())
        mine = {**settings, "stream": args.stream}      # a folder without "stream" ran stream 0
        theirs = {k: before.get(k, 0 if k == "stream" else None) for k in mine}
        differ = [k for k in mine if theirs[k] != json.loads(json.dumps(mine[k]))]
        if differ:
            sys.exit(f"ensemble: {out} holds runs made with other settings ({', '.join(differ)}: "
                     f"{', '.join(str(before.get(k)) for k in differ)}); give another --out")
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        jobs = {pool.submit(run_seed, lmp, plugin, args.scene, args.size, s, out, variables,
                            args.force, args.tissue, radius, args.stream): s for s in seeds}
        records = []
        for done in concurrent.futures.as_completed(jobs):
            r = done.result()
            records.append(r)
            state = "done before" if r.get("skipped") else ("complete" if r["complete"] else
                                                             f"FAILED: {r.get('error')}")
            print(f"ensemble: {args.scene} {args.size} seed {r['seed']}: {state} "
                  f"(cpu {r['cpu_s']:.0f} s)", flush=True)
    # the index lists every seed of the folder, from this run and earlier ones
    every = sorted((json.loads(f.read_text()) for f in out.glob("seed-*/run.json")), key=lambda r: r["seed"])
    index = {**settings, "seeds": [r["seed"] for r in every],
             "complete": [r["seed"] for r in every if r["complete"]],
             "cpu_s": sum(r["cpu_s"] for r in every if r["complete"])}
    (out / "ensemble.json").write_text(json.dumps(index, indent=1) + "\n")
    done_now = [r for r in records if r["complete"]]
    print(f"ensemble: {len(done_now)} of {len(seeds)} seeds complete in {out} "
          f"({len(index['complete'])} in the folder); CPU {index['cpu_s'] / 60:.1f} min in all", flush=True)
    return 0 if len(done_now) == len(seeds) else 1


if __name__ == "__main__":
    sys.exit(main())
