/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// Collective errors that survive redirected output: every rank calls stop_all with the
// same message. Rank 0 writes it to the log and screen and flushes them, all ranks wait,
// then LAMMPS's error->all stops the run. Without the flush, mpirun may kill rank 0 as soon
// as another rank has exited, before its buffered log reaches the disk (an empty log).
#ifndef EPICELL_ERROR_H
#define EPICELL_ERROR_H

#include "comm.h"
#include "domain.h"
#include "error.h"
#include "lammps.h"

#include <cstdio>
#include <string>

namespace EpiCell {

[[noreturn]] inline void stop_all(LAMMPS_NS::LAMMPS *lmp, const char *file, int line,
                                  const std::string &message)
{
  if (lmp->comm->me == 0) {
    for (FILE *fp : {lmp->logfile, lmp->screen})
      if (fp) {
        fprintf(fp, "EpiCell2D stops the run: %s\n", message.c_str());
        fflush(fp);
      }
  }
  MPI_Barrier(lmp->world);
  lmp->error->all(file, line, message);    // [[noreturn]] in LAMMPS
}

// An error only this rank can see (a bad bead it owns). LAMMPS's error->one prints to the
// screen only, which long runs redirect (-screen none), and aborts: the message also goes
// to standard error (mpirun forwards it) and to this rank's log, flushed.
[[noreturn]] inline void stop_one(LAMMPS_NS::LAMMPS *lmp, const char *file, int line,
                                  const std::string &message)
{
  const int me = lmp->comm->me;
  fprintf(stderr, "ERROR on proc %d: %s\n", me, message.c_str());
  fflush(stderr);
  if (lmp->logfile) {
    fprintf(lmp->logfile, "ERROR on proc %d: %s\n", me, message.c_str());
    fflush(lmp->logfile);
  }
  lmp->error->one(file, line, message);    // [[noreturn]] in LAMMPS
}

// The model is 2D: a 3d box would count each bead's own periodic z image as a contact
// and give the ring geometry no meaning. Every style calls this in its init().
inline void require_2d(LAMMPS_NS::LAMMPS *lmp, const std::string &style)
{
  if (lmp->domain->dimension != 2)
    lmp->error->all(FLERR,
                    "{}: EpiCell2D cells are 2D rings, but this input has 'dimension {}'; use "
                    "'dimension 2' (before the box is made) and fix enforce2d",
                    style, lmp->domain->dimension);
}

}    // namespace EpiCell

#endif
