#include "cells/cell_contacts.h"

#include "cells/id_index.h"
#include "cells/ring_topology.h"
#include "styles/pair_epicell_contact.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "force.h"
#include "neighbor.h"
#include "pair.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;

namespace EpiCell {

namespace {
  // The cells whose every bead is owned here, farther than the pair cutoff plus twice the skin
  // from this subdomain's faces (slot 1 in the index). Every bead pair of such a cell is
  // computed on this rank, between owned beads (its neighbours' beads within the cutoff
  // lie inside the subdomain too), so its contact sums are complete here and need no
  // reduction over ranks. One rank: every cell; a triclinic box: none (not worked out).
  IdIndex complete_cells(LAMMPS *lmp, const char *who)
  {
    Atom *atom = lmp->atom;
    RingTopology ring(lmp, who);
    ring.update();
    const RingTopology::Cells &slots = ring.cells();
    const int nlocal = atom->nlocal;
    const bool all = lmp->comm->nprocs == 1;
    std::vector<char> complete(slots.id.size(), all || !lmp->domain->triclinic);
    if (!all && !lmp->domain->triclinic) {
      // the skin twice: a bead moves up to half of it between rebuilds, and the tally may be
      // a step older than these positions
      const double margin = lmp->force->pair->cutforce + 2.0 * lmp->neighbor->skin;
      const double *lo = lmp->domain->sublo, *hi = lmp->domain->subhi;
      double **x = atom->x;
      for (int i = 0; i < nlocal; i++) {
        const bool inside = x[i][0] - lo[0] >= margin && hi[0] - x[i][0] >= margin &&
            x[i][1] - lo[1] >= margin && hi[1] - x[i][1] >= margin;
        if (!inside || ring.next(i) >= nlocal || ring.prev(i) >= nlocal)
          complete[slots.slot[i]] = 0;
      }
    }
    IdIndex set(slots.id.size());
    bool added;
    for (size_t c = 0; c < slots.id.size(); c++)
      if (complete[c]) set.find_or_add(slots.id[c], 1, added);
    return set;
  }

  // cell_contacts, with the cells complete on this rank given (complete_cells)
  std::vector<CellContact> contacts_of(LAMMPS *lmp, const PairEpiCellContact &pair, bigint step,
                                       const char *who, const PartialSums &extra, int nextra,
                                       const IdIndex &complete)
  {
    enum { FCX, FCY, FFX, FFY, NCONTACT, RANK, NFIXED };
    const int width = NFIXED + nextra;
    const double me = lmp->comm->me;

    // A bead pair is tallied on one rank only, but the bead pairs of one cell pair spread
    // over every rank that computed one of them; each such rank gets the totals back.
    // The lowest of those ranks (a min-reduced column) is the one that reports the pair.
    PartialSums partials;
    for (const auto &kv : pair.contact_tally(step, who)) {
      auto &v = partials[kv.first];
      v.assign(width, 0.0);
      v[FCX] = kv.second.fc[0];
      v[FCY] = kv.second.fc[1];
      v[FFX] = kv.second.ff[0];
      v[FFY] = kv.second.ff[1];
      v[NCONTACT] = kv.second.contacts;
      v[RANK] = me;
    }
    for (const auto &kv : extra) {
      auto &v = partials[kv.first];
      if (v.empty()) {
        v.assign(width, 0.0);
        v[RANK] = me;
      }
      std::copy(kv.second.begin(), kv.second.end(), v.begin() + NFIXED);
    }
    // a pair with a cell complete here is complete here: only the others go to the owners
    PartialSums totals, shared;
    for (auto &kv : partials) {
      const tagint a = static_cast<tagint>(kv.first >> 32),
                   b = static_cast<tagint>(kv.first & 0xffffffffu);
      (complete.find(a) == 1 || complete.find(b) == 1 ? totals : shared)[kv.first] =
          std::move(kv.second);
    }
    std::vector<Combine> combine(width, Combine::sum);
    combine[RANK] = Combine::min;
    for (auto &kv : reduce_by_key(lmp, shared, width, combine))
      totals[kv.first] = std::move(kv.second);

    std::vector<CellContact> mine;
    for (const auto &kv : totals) {
      const auto &v = kv.second;
      if (v[RANK] != me || v[NCONTACT] == 0.0) continue;
      CellContact c;
      // the inverse of PairEpiCellContact::contact_key
      c.a = static_cast<tagint>(kv.first >> 32);
      c.b = static_cast<tagint>(kv.first & 0xffffffffu);
      c.fc[0] = v[FCX];
      c.fc[1] = v[FCY];
      c.ff[0] = v[FFX];
      c.ff[1] = v[FFY];
      c.contacts = v[NCONTACT];
      c.extra.assign(v.begin() + NFIXED, v.end());
      mine.push_back(std::move(c));
    }
    std::sort(mine.begin(), mine.end(), [](const CellContact &p, const CellContact &q) {
      return p.a < q.a || (p.a == q.a && p.b < q.b);
    });
    return mine;
  }
}    // namespace

std::vector<CellContact> cell_contacts(LAMMPS *lmp, const PairEpiCellContact &pair, bigint step,
                                       const char *who, const PartialSums &extra, int nextra)
{
  return contacts_of(lmp, pair, step, who, extra, nextra, complete_cells(lmp, who));
}

PairEpiCellContact *find_contact_pair(LAMMPS *lmp)
{
  // LAMMPS deletes force before modify: a compute's destructor may find none
  if (!lmp->force) return nullptr;
  // the style or its /omp variant, alone or in pair_style hybrid
  return dynamic_cast<PairEpiCellContact *>(lmp->force->pair_match("^epicell/contact", 0));
}

std::unordered_map<tagint, std::array<double, 2>> cell_contact_sums(LAMMPS *lmp,
                                                                    const PairEpiCellContact &pair,
                                                                    const CellMap &cells,
                                                                    bigint step, const char *who)
{
  // every rank with a bead of a cell asks for its totals, so that every bead gets them;
  // a cell complete here has every contact reported here (cell_contacts) and is summed here
  const IdIndex complete = complete_cells(lmp, who);
  PartialSums partials;
  for (const auto &kv : cells) partials[kv.first].assign(2, 0.0);
  for (const auto &c : contacts_of(lmp, pair, step, who, {}, 0, complete)) {
    const double f = std::hypot(c.fc[0], c.fc[1]);
    for (const tagint id : {c.a, c.b}) {
      auto &v = partials[id];
      if (v.empty()) v.assign(2, 0.0);
      v[0] += f;
      v[1] += 1.0;
    }
  }
  PartialSums shared;
  std::unordered_map<tagint, std::array<double, 2>> sums;
  for (auto &kv : partials) {
    const tagint id = static_cast<tagint>(kv.first);
    if (complete.find(id) == 1) {
      if (cells.count(id)) sums[id] = {kv.second[0], kv.second[1]};
    } else
      shared[kv.first] = std::move(kv.second);
  }
  for (const auto &kv : reduce_by_key(lmp, shared, 2))
    if (cells.count(kv.first)) sums[kv.first] = {kv.second[0], kv.second[1]};
  return sums;
}

}    // namespace EpiCell
