/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "cells/cell_reduce.h"

#include "comm.h"
#include "error.h"
#include "memory.h"

#include <algorithm>
#include <cstring>

using namespace LAMMPS_NS;

namespace EpiCell {

namespace {

  struct ReduceContext {
    Memory *memory;
    int width;
    size_t datum;    // bytes per datum: key, source rank, width doubles
    const std::vector<Combine> *combine;
  };

  // In the rendezvous decomposition: combine the partials of each key and send the total
  // back to every rank that contributed one.
  int combine_and_return(int n, char *inbuf, int &flag, int *&procs, char *&outbuf, void *ptr)
  {
    auto *ctx = static_cast<ReduceContext *>(ptr);
    const size_t datum = ctx->datum;
    std::unordered_map<std::uint64_t, std::vector<double>> totals;
    for (int k = 0; k < n; k++) {
      const char *d = inbuf + k * datum;
      std::uint64_t key;
      memcpy(&key, d, sizeof(key));
      const double *values = reinterpret_cast<const double *>(d + 2 * sizeof(std::uint64_t));
      auto &t = totals[key];
      const bool first = t.empty();
      if (first) t.assign(ctx->width, 0.0);
      const auto &combine = *ctx->combine;
      for (int c = 0; c < ctx->width; c++) {
        if (!combine.empty() && combine[c] == Combine::min)
          t[c] = first ? values[c] : std::min(t[c], values[c]);
        else
          t[c] += values[c];
      }
    }
    ctx->memory->create(procs, n, "epicell:reduce:procs");
    for (int k = 0; k < n; k++) {
      char *d = inbuf + k * datum;
      std::uint64_t key, source;
      memcpy(&key, d, sizeof(key));
      memcpy(&source, d + sizeof(key), sizeof(source));
      procs[k] = static_cast<int>(source);
      memcpy(d + 2 * sizeof(std::uint64_t), totals[key].data(), ctx->width * sizeof(double));
    }
    outbuf = inbuf;
    flag = 1;
    return n;
  }

}    // namespace

PartialSums reduce_by_key(LAMMPS *lmp, const PartialSums &partials, int width,
                          const std::vector<Combine> &combine)
{
  if (!combine.empty() && static_cast<int>(combine.size()) != width)
    lmp->error->all(FLERR, "EpiCell2D reduce_by_key: {} combine modes for {} columns",
                    combine.size(), width);
  // one rank: each key has one partial, which is its total
  if (lmp->comm->nprocs == 1) return partials;
  ReduceContext ctx{lmp->memory, width, 2 * sizeof(std::uint64_t) + width * sizeof(double),
                    &combine};
  const int n = static_cast<int>(partials.size());
  const int nprocs = lmp->comm->nprocs;
  std::vector<char> inbuf(n * ctx.datum + 1);
  std::vector<int> procs(n + 1);
  int k = 0;
  const std::uint64_t me = lmp->comm->me;
  for (const auto &p : partials) {
    char *d = inbuf.data() + k * ctx.datum;
    memcpy(d, &p.first, sizeof(p.first));
    memcpy(d + sizeof(p.first), &me, sizeof(me));
    memcpy(d + 2 * sizeof(std::uint64_t), p.second.data(), width * sizeof(double));
    procs[k] = static_cast<int>(p.first % nprocs);
    k++;
  }
  char *outbuf = nullptr;
  const int nout =
      lmp->comm->rendezvous(0, n, inbuf.data(), static_cast<int>(ctx.datum), 0, procs.data(),
                            combine_and_return, 0, outbuf, static_cast<int>(ctx.datum), &ctx);
  PartialSums totals;
  totals.reserve(nout);
  for (int m = 0; m < nout; m++) {
    const char *d = outbuf + m * ctx.datum;
    std::uint64_t key;
    memcpy(&key, d, sizeof(key));
    const double *values = reinterpret_cast<const double *>(d + 2 * sizeof(std::uint64_t));
    totals[key].assign(values, values + width);
  }
  lmp->memory->sfree(outbuf);
  return totals;
}

}    // namespace EpiCell
