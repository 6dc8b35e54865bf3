/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// Per-cell totals (area, perimeter, moments, bead count, pressure, strain, plus caller
// columns) for every cell that has an owned bead in a group, available on each rank that
// holds a bead of it. Cells whose beads are all on this rank are summed locally; only
// cells cut by a processor boundary go through reduce_by_key.
#ifndef EPICELL_CELL_SUMS_H
#define EPICELL_CELL_SUMS_H

#include "geometry/ring_geometry.h"
#include "lmptype.h"
#include "pointers.h"

#include <functional>
#include <unordered_map>
#include <vector>

namespace EpiCell {

class RingTopology;

struct CellTotals {
  // polygon integrals of the ring in unwrapped coordinates, about the box origin
  Ring::AreaIntegrals integrals;
  double area = 0.0, perimeter = 0.0;
  double beads = 0.0, pressure_sum = 0.0, strain_sum = 0.0;
  int type = 0;
  int slot = -1;    // the cell's slot on this rank (RingTopology::cells)
  int bead = -1;    // one of its owned beads (per-cell state is on every bead)
  std::vector<double> extra;

  double cx() const { return integrals.centroid().x; }
  double cy() const { return integrals.centroid().y; }
  double pressure() const { return pressure_sum / beads; }
  double mean_strain() const { return strain_sum / beads; }
  // principal axes and aspect ratio (a ring turned inside out has negative area and moments)
  Ring::Shape shape() const
  {
    const double s = area < 0.0 ? -1.0 : 1.0;
    const Ring::Moments m = integrals.central_moments();
    return Ring::shape({s * m.ixx, s * m.iyy, s * m.ixy}, s * area);
  }
};

using CellMap = std::unordered_map<LAMMPS_NS::tagint, CellTotals>;

// Optional columns of cell_sums: the area, perimeter, bead count and type are always
// summed; the centroid and second moments (cx(), shape()) and the mean bond strain only
// when asked for (the division check reads neither, and they are half a bead's work).
enum CellColumns : unsigned { CELL_MOMENTS = 1u, CELL_STRAIN = 2u, CELL_ALL = 3u };

// `pressure(i)` gives the cell pressure a bead carries (nullptr: 0); `extra(i, out)`
// writes `nextra` more values per bead to be summed per cell; `columns` the optional
// columns (CellColumns) to sum, the others left 0.
CellMap cell_sums(LAMMPS_NS::LAMMPS *lmp, RingTopology &ring, int groupbit,
                  const std::function<double(int)> &pressure, int nextra = 0,
                  const std::function<void(int, double *)> &extra = nullptr,
                  unsigned columns = CELL_ALL);

// Stops with an error naming `style` when group `igroup` holds part of a cell: cell
// values are integrals over whole rings, and membership decides which cells are reported.
// Collective.
void require_whole_cells(LAMMPS_NS::LAMMPS *lmp, RingTopology &ring, int igroup, const char *style);

// The bond style's rest length per bond type (l0 of bond_style epicell/membrane, or r0 of
// a style that extracts it); an error naming the remedy when there is none.
const double *bond_rest_lengths(LAMMPS_NS::LAMMPS *lmp);
// Rest length of the ring bond from owned bead i to the bead with tag `next_tag` (l0 for
// that bond's type; the bead's type if the bond is stored on the partner).
double ring_bond_rest_length(LAMMPS_NS::LAMMPS *lmp, const double *l0, int i,
                             LAMMPS_NS::tagint next_tag);

}    // namespace EpiCell

#endif
