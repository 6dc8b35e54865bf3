/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "cells/cell_contacts.h"

#include "cells/cell_reduce.h"
#include "cells/id_index.h"
#include "cells/ring_topology.h"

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

  bool complete_pair(const IdIndex &complete, std::uint64_t key)
  {
    // the inverse of contact_key
    return complete.find(static_cast<tagint>(first_cell(key))) == 1 ||
        complete.find(static_cast<tagint>(second_cell(key))) == 1;
  }

  CellContact make_contact(std::uint64_t key, const ContactSum &s, double extra)
  {
    CellContact c;
    c.a = static_cast<tagint>(first_cell(key));
    c.b = static_cast<tagint>(second_cell(key));
    c.fc[0] = s.fc[0];
    c.fc[1] = s.fc[1];
    c.ff[0] = s.ff[0];
    c.ff[1] = s.ff[1];
    c.contacts = s.contacts;
    c.extra = extra;
    return c;
  }

  // cell_contacts, with the cells complete on this rank given (complete_cells); with
  // `shared_only`, the pairs of two incomplete cells only (the others the caller reads
  // from the tally itself)
  std::vector<CellContact> contacts_of(LAMMPS *lmp, const ContactTallySource &pair, bigint step,
                                       const char *who, const KeyTable<double> *extra,
                                       const IdIndex &complete, bool shared_only = false)
  {
    enum { FCX, FCY, FFX, FFY, NCONTACT, RANK, EXTRA };
    const int width = extra ? EXTRA + 1 : EXTRA;    // the caller's column travels if given
    const double me = lmp->comm->me;
    const ContactTally &tally = pair.contact_tally(step, who);
    const auto extra_of = [extra](std::uint64_t key) {
      const double *e = extra ? extra->find(key) : nullptr;
      return e ? *e : 0.0;
    };

    // A pair with a cell complete here (complete_cells) is complete here: it is reported
    // from this rank's tally as it stands. A bead pair is tallied on one rank only, but the
    // bead pairs of any other cell pair spread over every rank that computed one of them;
    // each such rank gets the totals back, and the lowest of them (a min-reduced column)
    // reports the pair.
    std::vector<CellContact> mine;
    mine.reserve(tally.size());
    PartialSums shared;
    for (const auto &kv : tally) {
      if (complete_pair(complete, kv.first)) {
        if (!shared_only && kv.second.contacts > 0)
          mine.push_back(make_contact(kv.first, kv.second, extra_of(kv.first)));
        continue;
      }
      auto &v = shared[kv.first];
      v.assign(width, 0.0);
      v[FCX] = kv.second.fc[0];
      v[FCY] = kv.second.fc[1];
      v[FFX] = kv.second.ff[0];
      v[FFY] = kv.second.ff[1];
      v[NCONTACT] = kv.second.contacts;
      v[RANK] = me;
      if (extra) v[EXTRA] = extra_of(kv.first);
    }
    // the caller's column of a pair this rank tallied no contact of
    if (extra)
      for (const auto &kv : *extra) {
        if (tally.find(kv.first) || complete_pair(complete, kv.first)) continue;
        auto &v = shared[kv.first];
        v.assign(width, 0.0);
        v[RANK] = me;
        v[EXTRA] = kv.second;
      }
    std::vector<Combine> combine(width, Combine::sum);
    combine[RANK] = Combine::min;
    for (const auto &kv : reduce_by_key(lmp, shared, width, combine)) {
      const auto &v = kv.second;
      if (v[RANK] != me || v[NCONTACT] == 0.0) continue;
      ContactSum s;
      s.fc[0] = v[FCX];
      s.fc[1] = v[FCY];
      s.ff[0] = v[FFX];
      s.ff[1] = v[FFY];
      s.contacts = static_cast<int>(v[NCONTACT]);
      mine.push_back(make_contact(kv.first, s, extra ? v[EXTRA] : 0.0));
    }
    std::sort(mine.begin(), mine.end(), [](const CellContact &p, const CellContact &q) {
      return p.a < q.a || (p.a == q.a && p.b < q.b);
    });
    return mine;
  }
}    // namespace

std::vector<CellContact> cell_contacts(LAMMPS *lmp, const ContactTallySource &pair, bigint step,
                                       const char *who, const KeyTable<double> *extra)
{
  return contacts_of(lmp, pair, step, who, extra, complete_cells(lmp, who));
}

std::unordered_map<tagint, std::array<double, 2>> cell_contact_sums(LAMMPS *lmp,
                                                                    const ContactTallySource &pair,
                                                                    const CellMap &cells,
                                                                    bigint step, const char *who)
{
  // A cell complete here has every contact in this rank's tally and is summed here. Every
  // rank with a bead of another cell asks for that cell's totals (so that every bead gets
  // them), and adds what it saw of the cell's contacts, each pair counted on one rank.
  const IdIndex complete = complete_cells(lmp, who);
  std::unordered_map<tagint, std::array<double, 2>> sums;
  sums.reserve(cells.size());
  PartialSums shared;
  for (const auto &kv : cells)
    if (complete.find(kv.first) == 1)
      sums[kv.first] = {0.0, 0.0};
    else
      shared[kv.first].assign(2, 0.0);
  const auto add = [&](tagint id, double f) {
    if (complete.find(id) == 1) {
      auto it = sums.find(id);
      if (it == sums.end()) return;    // complete here, but in no group of `cells`
      it->second[0] += f;
      it->second[1] += 1.0;
    } else {
      auto &v = shared[id];
      if (v.empty()) v.assign(2, 0.0);
      v[0] += f;
      v[1] += 1.0;
    }
  };
  for (const auto &kv : pair.contact_tally(step, who))
    if (kv.second.contacts > 0 && complete_pair(complete, kv.first)) {
      const double f = std::hypot(kv.second.fc[0], kv.second.fc[1]);
      add(static_cast<tagint>(first_cell(kv.first)), f);
      add(static_cast<tagint>(second_cell(kv.first)), f);
    }
  for (const auto &c : contacts_of(lmp, pair, step, who, nullptr, complete, true)) {
    const double f = std::hypot(c.fc[0], c.fc[1]);
    add(c.a, f);
    add(c.b, f);
  }
  for (const auto &kv : reduce_by_key(lmp, shared, 2))
    if (cells.count(kv.first)) sums[kv.first] = {kv.second[0], kv.second[1]};
  return sums;
}

}    // namespace EpiCell
