#!/usr/bin/env bash
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
# The main job from a fresh machine: installs what is missing, builds LAMMPS and the
# plugin, runs the default scene (the paper's stiff/soft mixture, quick size, on all
# cores) and writes its pictures to examples/mixture/out/quick/.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/examples/run.sh" mixture quick "$@"
