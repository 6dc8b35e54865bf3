/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// The unwrapped x and y of an owned atom: Domain::unmap inlined for the bead loops (an
// out-of-line call per bead there), orthogonal or triclinic, from the box matrix h.
#ifndef EPICELL_UNWRAP_H
#define EPICELL_UNWRAP_H

#include "lmptype.h"

namespace EpiCell {

inline void unwrapped_xy(const double *x, LAMMPS_NS::imageint image, const double *h, double &xu,
                         double &yu)
{
  const int xbox = (image & IMGMASK) - IMGMAX;
  const int ybox = (image >> IMGBITS & IMGMASK) - IMGMAX;
  const int zbox = (image >> IMG2BITS) - IMGMAX;
  xu = x[0] + h[0] * xbox + h[5] * ybox + h[4] * zbox;
  yu = x[1] + h[1] * ybox + h[3] * zbox;
}

}    // namespace EpiCell

#endif
