#!/usr/bin/python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Copies a scene's run into its expected outputs, the copies the scenes' READMEs show:

    bash examples/run.sh SCENE [quick|paper]
    PYTHONPATH=tools /usr/bin/python3 tools/report/expected.py SCENE [quick|paper]

From examples/SCENE/out/SIZE (one run: its log.lammps there; several: one folder each,
e.g. mu0/, mu200/) into examples/SCENE/expected/ (quick) or expected/paper/: each run's log
(as log.lammps for a single run, NAME.log for a run in NAME/) and its pictures (NAME-*.png
as run.sh names them). A picture that another expected/ folder already holds byte for
byte is not copied again (the quick friction scene at mu = 0 is the quick mixture). Only a
finished run is copied: its log must end with LAMMPS's "Total wall time".
"""
import argparse
import shutil
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def runs(out):
    """(name, folder) of each run under out/: "." for a run in out/ itself, else each
    subfolder holding a log.lammps."""
    if (out / "log.lammps").exists():
        return [(".", out)]
    return sorted((d.name, d) for d in out.iterdir() if (d / "log.lammps").exists())


def finished(folder):
    return "Total wall time" in (folder / "log.lammps").read_text(errors="replace")


def held_elsewhere(png, target, examples):
    """True when an expected/ folder other than `target` holds this picture byte for byte."""
    data = png.read_bytes()
    for other in examples.glob("*/expected/**/*.png"):
        if other.parent != target and other.stat().st_size == len(data) and other.read_bytes() == data:
            return True
    return False


def keep(scene, size, examples=ROOT / "examples"):
    """Copies the scene's finished runs of this size into its expected folder; returns the
    files written. Raises SystemExit naming the run when one is missing or unfinished."""
    out = examples / scene / "out" / size
    if not out.is_dir() or not runs(out):
        raise SystemExit(f"expected.py: no run of {scene} at the {size} size in {out}: "
                         f"run `bash examples/run.sh {scene} {size}` first")
    target = examples / scene / "expected" / ("" if size == "quick" else size)
    target.mkdir(parents=True, exist_ok=True)
    written = []
    for name, folder in runs(out):
        if not finished(folder):
            raise SystemExit(f"expected.py: {folder / 'log.lammps'} has no 'Total wall time': the run "
                             "stopped or is still going; nothing copied from it")
        log = target / ("log.lammps" if name == "." else f"{name}.log")
        shutil.copy2(folder / "log.lammps", log)
        written.append(log)
        for png in sorted(folder.glob("*.png")):
            if not held_elsewhere(png, target, examples):
                shutil.copy2(png, target / png.name)
                written.append(target / png.name)
    return written


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scene", choices=("mixture", "friction", "tumour", "interface"))
    ap.add_argument("size", nargs="?", default="quick", choices=("quick", "paper"))
    args = ap.parse_args(argv)
    for path in keep(args.scene, args.size):
        print(f"expected.py: {path.relative_to(ROOT) if path.is_relative_to(ROOT) else path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
