/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// libFuzzer harness: the division geometry on arbitrary rings, cut points, angles, gaps and
// bead counts either refuses (ok = false) or returns two simple counter-clockwise rings of
// exactly n finite beads; never a crash, a hang, NaN beads or an invalid daughter. The
// resampling and shape functions are exercised on the same rings. Built and run by
// tools/fuzz/run.sh.
#include "geometry/ring_geometry.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

using EpiCell::Ring::Vec2;

namespace {
double take(const uint8_t *&data, size_t &size)
{
  int16_t v = 0;
  if (size >= 2) {
    std::memcpy(&v, data, 2);
    data += 2;
    size -= 2;
  }
  return v / 1000.0;    // -32.8 .. 32.8, with 1e-3 resolution: near-degenerate rings too
}
}    // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  if (size < 8) return 0;
  const int n = 3 + data[0] % 98;
  const int points = 3 + data[1] % 120;
  data += 2;
  size -= 2;
  const double angle = take(data, size) * 0.2;
  const double gap = std::fabs(take(data, size)) * 0.05;
  std::vector<Vec2> ring;
  for (int k = 0; k < points && size >= 4; k++) ring.push_back({take(data, size), take(data, size)});
  if (ring.size() < 3) return 0;

  const auto resampled = EpiCell::Ring::resample(ring, n);
  for (const Vec2 &p : resampled)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) std::abort();
  (void) EpiCell::Ring::shape(ring.data(), static_cast<int>(ring.size()));

  const double area = EpiCell::Ring::signed_area(ring);
  if (!(area > 0.0)) return 0;
  const Vec2 centroid = EpiCell::Ring::area_centroid(ring);
  // without and with the daughters moved out of the mother's valleys (contact = gap)
  for (const double contact : {0.0, gap}) {
    const auto cut = EpiCell::Ring::divide(ring, centroid, angle, gap, n, contact);
    if (!cut.ok) continue;
    for (const auto *d : {&cut.a, &cut.b}) {
      if (static_cast<int>(d->size()) != n) std::abort();
      for (const Vec2 &p : *d)
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) std::abort();
      if (!(EpiCell::Ring::signed_area(*d) > 0.0) || !EpiCell::Ring::is_simple(*d)) std::abort();
    }
  }
  return 0;
}
