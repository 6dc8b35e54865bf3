/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "omp/bond_epicell_membrane_omp.h"

#include "atom.h"
#include "comm.h"
#include "fix_omp.h"
#include "neighbor.h"
#include "suffix.h"
#include "timer.h"

#include <algorithm>

using namespace LAMMPS_NS;

BondEpiCellMembraneOMP::BondEpiCellMembraneOMP(LAMMPS *lmp) :
    BondEpiCellMembrane(lmp), ThrOMP(lmp, THR_BOND)
{
  suffix_flag |= Suffix::OMP;
}

void BondEpiCellMembraneOMP::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  set_limits();    // before the threads: they read rmax
  const int nall = atom->nlocal + atom->nghost;
  const int nthreads = comm->nthreads;
  const int inum = neighbor->nbondlist;
  int torn = -1;

#if defined(_OPENMP)
#pragma omp parallel default(shared) reduction(max : torn)
#endif
  {
    int ifrom, ito, tid;
    loop_setup_thr(ifrom, ito, tid, inum, nthreads);
    ThrData *thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    ev_setup_thr(eflag, vflag, nall, eatom, vatom, nullptr, thr);
    // a torn bond is reported after the threads join (no MPI call from a thread)
    if (inum > 0) torn = std::max(torn, eval(ifrom, ito, thr->get_f(), thr));
    thr->timer(Timer::BOND);
    reduce_thr(this, eflag, vflag, thr);
  }
  if (torn >= 0) blow_up(torn);
}

void BondEpiCellMembraneOMP::tally_bond(int i1, int i2, int nlocal, int newton_bond, double ebond,
                                        double fbond, double delx, double dely, double delz,
                                        void *ctx)
{
  ev_tally_thr(this, i1, i2, nlocal, newton_bond, ebond, fbond, delx, dely, delz,
               static_cast<ThrData *>(ctx));
}
