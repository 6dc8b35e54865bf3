#include "cells/cell_contacts.h"

#include "styles/pair_epicell_contact.h"

#include "comm.h"
#include "force.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;

namespace EpiCell {

std::vector<CellContact> cell_contacts(LAMMPS *lmp, const PairEpiCellContact &pair, bigint step,
                                       const char *who, const PartialSums &extra, int nextra)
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
  std::vector<Combine> combine(width, Combine::sum);
  combine[RANK] = Combine::min;
  const PartialSums totals = reduce_by_key(lmp, partials, width, combine);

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
  // every rank with a bead of a cell asks for its totals, so that every bead gets them
  PartialSums partials;
  for (const auto &kv : cells) partials[kv.first].assign(2, 0.0);
  for (const auto &c : cell_contacts(lmp, pair, step, who)) {
    const double f = std::hypot(c.fc[0], c.fc[1]);
    for (const tagint id : {c.a, c.b}) {
      auto &v = partials[id];
      if (v.empty()) v.assign(2, 0.0);
      v[0] += f;
      v[1] += 1.0;
    }
  }
  std::unordered_map<tagint, std::array<double, 2>> sums;
  for (const auto &kv : reduce_by_key(lmp, partials, 2))
    if (cells.count(kv.first)) sums[kv.first] = {kv.second[0], kv.second[1]};
  return sums;
}

}    // namespace EpiCell
