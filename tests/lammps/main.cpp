/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// GoogleTest main for in-process LAMMPS tests: LAMMPS needs MPI initialised.
#include "library.h"

#include <gtest/gtest.h>
#include <mpi.h>

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  const int rc = RUN_ALL_TESTS();
  // Kokkos stays initialised across the LAMMPS instances of the /kk tests (-k on): once
  // per process, as LAMMPS's own main does (a no-op without KOKKOS)
  lammps_kokkos_finalize();
  MPI_Finalize();
  return rc;
}
