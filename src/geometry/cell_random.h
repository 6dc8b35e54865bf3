/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// Random numbers that depend only on (seed, cell, step), so a run makes the same
// divisions whatever the number of ranks and whichever rank computes them.
#ifndef EPICELL_CELL_RANDOM_H
#define EPICELL_CELL_RANDOM_H

#include <cstdint>

namespace EpiCell {

inline std::uint64_t splitmix64(std::uint64_t z)
{
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Uniform in [0, 1), `stream` tells apart several numbers of one cell and step.
inline double cell_uniform(std::uint64_t seed, std::uint64_t cell, std::uint64_t step,
                           std::uint64_t stream = 0)
{
  const std::uint64_t h =
      splitmix64(splitmix64(splitmix64(splitmix64(seed) ^ cell) ^ step) ^ stream);
  return (h >> 11) * (1.0 / 9007199254740992.0);
}

}    // namespace EpiCell

#endif
