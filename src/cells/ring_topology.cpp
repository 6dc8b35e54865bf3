/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "cells/ring_topology.h"

#include "cells/epicell_error.h"
#include "cells/id_index.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <map>

using namespace LAMMPS_NS;

namespace EpiCell {

RingTopology::RingTopology(LAMMPS *lmp, const char *style) : Pointers(lmp), style_(style)
{
  // one table per LAMMPS instance, alive while a style holds it (a later instance at the
  // same address finds the old entry expired); styles are made on the main thread
  static std::map<LAMMPS *, std::weak_ptr<Table>> tables;
  auto &entry = tables[lmp];
  table_ = entry.lock();
  if (!table_) {
    table_ = std::make_shared<Table>();
    entry = table_;
  }
}

void RingTopology::neighbours_by_tag(int i, tagint &prev_tag, tagint &next_tag) const
{
  const tagint t = atom->tag[i];
  const int partners = atom->nspecial[i][0];
  if (partners != 2) {
    const char *see = "; see doc/epicell_cell_molecule.rst";
    if (partners == 0 && atom->molecule[i] == 0)
      stop_one(lmp, FLERR,
               fmt::format("{}: atom {} has no bonds and no molecule ID, so it is no cell bead: "
                           "atoms that read_dump or rerun add ('add yes' or 'add keep') or "
                           "create_atoms makes without a molecule template get neither; make "
                           "cells from a data file or molecule template (tools/epicell-cells), "
                           "and analyse the dumps of a growing tissue with the Python tools "
                           "(tools/epicell-analyse){}",
                           style_, t, see));
    if (partners > 2)
      stop_one(lmp, FLERR,
               fmt::format("{}: atom {} (cell {}) has {} bond partners, but a cell bead has "
                           "exactly 2, its ring neighbours: a bond to another bead (a data "
                           "file's extra bond, create_bonds, fix bond/create) breaks the ring; "
                           "remove it (delete_bonds) or leave the cells' beads out of it{}",
                           style_, t, atom->molecule[i], partners, see));
    stop_one(lmp, FLERR,
             fmt::format("{}: atom {} (cell {}) has {} bond partners, but a cell bead must have "
                         "exactly 2: one ring of N beads and N bonds per cell (was part of a "
                         "cell deleted, or its bonds? delete whole cells: 'delete_atoms ... mol "
                         "yes'){}",
                         style_, t, atom->molecule[i], partners, see));
  }
  const tagint a = atom->special[i][0], b = atom->special[i][1];
  if (a == t + 1 || (b != t + 1 && a != t - 1)) {
    next_tag = a;
    prev_tag = b;
  } else {
    next_tag = b;
    prev_tag = a;
  }
}

// The local index of the image of atom `tag` closest to bead i (Domain::closest_image,
// with its common case inline: an atom without periodic or ghost copies).
int RingTopology::closest(int i, tagint tag) const
{
  const int j = atom->map(tag);
  if (j < 0 || atom->sametag[j] < 0) return j;
  return domain->closest_image(i, j);
}

void RingTopology::update()
{
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  Table &t = *table_;
  // Rebuilt at every call during a run's setup: the setup sorts the atoms and rebuilds
  // the neighbour lists, possibly on the step the previous build happened (a run that
  // continues one that ended on a reneighbouring step, run 0, minimize, every setup after
  // displace_atoms or change_box), which a key on the step of the last build would take
  // for the old order. LAMMPS's count of builds restarts at each setup, so it is no key
  // either. Within a run, atoms are reordered only when the lists are rebuilt, at most once
  // a step; a minimizer rebuilds them within one step (line searches do not advance it),
  // so it rebuilds at every call too. The table is shared: within a run the first style
  // to call after a build fills it for the others.
  const bool minimizing = lmp->update->whichflag == 2;
  if (!lmp->update->setupflag && !minimizing && t.built_at == neighbor->lastcall &&
      t.built_nlocal == nlocal && t.built_nall == nall)
    return;

  t.prev.resize(nlocal);
  t.next.resize(nlocal);
  for (int i = 0; i < nlocal; i++) {
    tagint pt, nt;
    neighbours_by_tag(i, pt, nt);
    const int jp = closest(i, pt), jn = closest(i, nt);
    if (jp < 0 || jn < 0)
      stop_one(lmp, FLERR,
               fmt::format("{}: ring neighbour {} of atom {} (cell {}) is farther than this "
                           "processor's ghost atoms reach ({:.4g} um) at step {}: the ring is "
                           "torn apart, as in a blow-up (reduce the time step, now {} us) or a "
                           "cell inflating without bound (lower its pressure); a longer "
                           "'comm_modify cutoff' helps only a ring that is stretched but whole. "
                           "(Every bond partner existed at the run's start; a command that "
                           "deleted beads during the run would give this too.)",
                           style_, jp < 0 ? pt : nt, atom->tag[i], atom->molecule[i],
                           std::max(neighbor->cutneighmax, comm->cutghostuser),
                           lmp->update->ntimestep, lmp->update->dt));
    t.prev[i] = jp;
    t.next[i] = jn;
  }
  t.built_at = neighbor->lastcall;
  t.built_nlocal = nlocal;
  t.built_nall = nall;
  t.cells_built = false;
}

const RingTopology::Cells &RingTopology::cells()
{
  Table &t = *table_;
  if (t.cells_built) return t.cells;
  const int nlocal = atom->nlocal;
  const tagint *molecule = atom->molecule;
  Cells &c = t.cells;
  c.slot.resize(nlocal);
  c.id.clear();
  IdIndex index(nlocal / 16 + 1);    // grows if the rings are smaller
  tagint last = -1;
  int last_slot = -1;
  for (int i = 0; i < nlocal; i++) {
    const tagint m = molecule[i];
    if (m != last) {
      bool added;
      last_slot = index.find_or_add(m, static_cast<int>(c.id.size()), added);
      if (added) c.id.push_back(m);
      last = m;
    }
    c.slot[i] = last_slot;
  }
  t.cells_built = true;
  return c;
}

bool RingTopology::is_anchor(int i) const
{
  tagint pt, nt;
  neighbours_by_tag(i, pt, nt);
  return pt > atom->tag[i];
}

}    // namespace EpiCell
