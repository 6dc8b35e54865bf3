#include "cells/ring_topology.h"

#include "cells/epicell_error.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "neighbor.h"
#include "update.h"

using namespace LAMMPS_NS;

namespace EpiCell {

void RingTopology::neighbours_by_tag(int i, tagint &prev_tag, tagint &next_tag) const
{
  const tagint t = atom->tag[i];
  if (atom->nspecial[i][0] != 2)
    stop_one(lmp, FLERR,
             fmt::format("{}: atom {} (cell {}) has {} bond partners, but a cell bead must have "
                         "exactly 2: one ring of N beads and N bonds per cell (was part of a "
                         "cell deleted? delete whole cells: 'delete_atoms ... mol yes'; see the "
                         "cell molecule convention in README)",
                         style_, t, atom->molecule[i], atom->nspecial[i][0]));
  const tagint a = atom->special[i][0], b = atom->special[i][1];
  if (a == t + 1 || (b != t + 1 && a != t - 1)) {
    next_tag = a;
    prev_tag = b;
  } else {
    next_tag = b;
    prev_tag = a;
  }
}

void RingTopology::update()
{
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  // Rebuilt at every call during a run's setup: the setup sorts the atoms and rebuilds
  // the neighbour lists, possibly on the step the previous build happened (a run that
  // continues one that ended on a reneighbouring step, run 0, minimize, every setup after
  // displace_atoms or change_box), which a key on the step of the last build would take
  // for the old order. LAMMPS's count of builds restarts at each setup, so it is no key
  // either. Within a run, atoms are reordered only when the lists are rebuilt, at most once
  // a step; a minimizer rebuilds them within one step (line searches do not advance it),
  // so it rebuilds at every call too.
  const bool minimizing = lmp->update->whichflag == 2;
  if (!lmp->update->setupflag && !minimizing && built_at_ == neighbor->lastcall &&
      built_nlocal_ == nlocal && built_nall_ == nall)
    return;

  prev_.assign(nlocal, -1);
  next_.assign(nlocal, -1);
  for (int i = 0; i < nlocal; i++) {
    tagint pt, nt;
    neighbours_by_tag(i, pt, nt);
    const int jp = atom->map(pt), jn = atom->map(nt);
    if (jp < 0 || jn < 0)
      stop_one(lmp, FLERR,
               fmt::format("{}: ring neighbour {} of atom {} (cell {}) is not on this processor: "
                           "either it no longer exists (part of the cell was deleted without "
                           "'bond yes'; delete whole cells with 'delete_atoms ... mol yes') or "
                           "the communication cutoff is shorter than the longest bond (raise "
                           "'comm_modify cutoff')",
                           style_, jp < 0 ? pt : nt, atom->tag[i], atom->molecule[i]));
    prev_[i] = domain->closest_image(i, jp);
    next_[i] = domain->closest_image(i, jn);
  }
  built_at_ = neighbor->lastcall;
  built_nlocal_ = nlocal;
  built_nall_ = nall;
}

bool RingTopology::is_anchor(int i) const
{
  tagint pt, nt;
  neighbours_by_tag(i, pt, nt);
  return pt > atom->tag[i];
}

}    // namespace EpiCell
