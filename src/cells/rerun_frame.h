/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// LAMMPS's rerun reads a dump frame by frame into the system: it replaces the
// coordinates of the atoms the system has, drops the frame's other atoms and keeps the
// system's atoms that the frame lacks, without a word. For a growing tissue (whose
// divisions add beads and whose deaths remove them) that gives wrong cells, and read_dump's
// 'add' cannot help: the atoms it adds have neither a molecule ID nor bonds. So inside a
// rerun the styles compare the atoms of each frame with the system's and stop on a
// difference, with what works instead.
#ifndef EPICELL_RERUN_FRAME_H
#define EPICELL_RERUN_FRAME_H

#include "pointers.h"

namespace EpiCell {

// True while LAMMPS executes the rerun command.
bool in_rerun(LAMMPS_NS::LAMMPS *lmp);

// Collective. Outside a rerun it returns at once. Inside, it reads the frame at the
// current step from rerun's dump files (text dumps, native format, gzipped or not; the
// files are read on rank 0, each frame once) and stops with an error naming `style` when
// the frame's atom IDs differ from the system's. A frame it cannot read (another format,
// several files per frame) gives one warning and no check.
void check_rerun_frame(LAMMPS_NS::LAMMPS *lmp, const char *style);

}    // namespace EpiCell

#endif
