/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "omp/pair_epicell_contact_omp.h"

#include "atom.h"
#include "comm.h"
#include "fix_omp.h"
#include "neigh_list.h"
#include "suffix.h"
#include "timer.h"

using namespace LAMMPS_NS;

PairEpiCellContactOMP::PairEpiCellContactOMP(LAMMPS *lmp) :
    PairEpiCellContact(lmp), ThrOMP(lmp, THR_PAIR)
{
  suffix_flag |= Suffix::OMP;
  respa_enable = 0;
}

void PairEpiCellContactOMP::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  const bool tally = prepare_step();    // tangents (forward comm) and the tally decision
  const int nall = atom->nlocal + atom->nghost;
  const int nthreads = comm->nthreads;
  const int inum = list->inum;
  if (tally) {
    thread_contacts.resize(nthreads);    // cleared, their storage kept
    for (auto &t : thread_contacts) t.clear();
  }

#if defined(_OPENMP)
#pragma omp parallel default(shared)
#endif
  {
    int ifrom, ito, tid;
    loop_setup_thr(ifrom, ito, tid, inum, nthreads);
    ThrData *thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    ev_setup_thr(eflag, vflag, nall, eatom, vatom, nullptr, thr);
    eval(ifrom, ito, thr->get_f(), tally ? &thread_contacts[tid] : nullptr, thr);
    thr->timer(Timer::PAIR);
    reduce_thr(this, eflag, vflag, thr);
  }

  if (tally)
    for (const auto &mine : thread_contacts)
      for (const auto &kv : mine) {
        auto &c = contacts[kv.first];
        for (int d = 0; d < 2; d++) {
          c.fc[d] += kv.second.fc[d];
          c.ff[d] += kv.second.ff[d];
        }
        c.contacts += kv.second.contacts;
      }
}

void PairEpiCellContactOMP::tally_pair(int i, int j, int nlocal, int newton_pair, double energy,
                                       double fx, double fy, double delx, double dely, void *ctx)
{
  ev_tally_xyz_thr(this, i, j, nlocal, newton_pair, energy, 0.0, fx, fy, 0.0, delx, dely, 0.0,
                   static_cast<ThrData *>(ctx));
}

double PairEpiCellContactOMP::memory_usage()
{
  double bytes = memory_usage_thr();
  bytes += PairEpiCellContact::memory_usage();
  return bytes;
}
