#include "styles/ring_topology.h"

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
    error->one(FLERR,
               "{}: atom {} has {} bond partners, but a cell bead must have exactly 2 (one ring "
               "of N beads and N bonds per cell; see the cell molecule convention in README)",
               style_, t, atom->nspecial[i][0]);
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
  // either. Within a run, atoms are reordered only when the lists are rebuilt.
  if (!lmp->update->setupflag && built_at_ == neighbor->lastcall && built_nlocal_ == nlocal &&
      built_nall_ == nall)
    return;

  prev_.assign(nlocal, -1);
  next_.assign(nlocal, -1);
  for (int i = 0; i < nlocal; i++) {
    tagint pt, nt;
    neighbours_by_tag(i, pt, nt);
    const int jp = atom->map(pt), jn = atom->map(nt);
    if (jp < 0 || jn < 0)
      error->one(FLERR,
                 "{}: ring neighbour of atom {} is missing on this processor; the "
                 "communication cutoff must exceed the longest bond (comm_modify cutoff)",
                 style_, atom->tag[i]);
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
