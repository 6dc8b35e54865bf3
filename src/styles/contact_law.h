/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

/* The force law of pair_style epicell/contact for one bead pair, shared by the plain style
   (styles/pair_epicell_contact) and its KOKKOS variant (kokkos/pair_epicell_contact_kokkos),
   so the two compute the same numbers from one definition. Pure functions of a type pair's
   coefficients and scalars; in a KOKKOS build they are KOKKOS_INLINE_FUNCTIONs (include
   Kokkos before this header). */
#ifndef EPICELL_CONTACT_LAW_H
#define EPICELL_CONTACT_LAW_H

#include <cmath>

#ifdef KOKKOS_INLINE_FUNCTION
#define EPICELL_INLINE KOKKOS_INLINE_FUNCTION
#else
#define EPICELL_INLINE inline
#endif

namespace EpiCell {

// One type pair's coefficients, in one cache line (the loops read them per bead pair):
// kR, rR repulsion; kA, rA adhesion; mu friction; cutsq the pair cutoff squared; `well` =
// kA (rA - rR)^2 / 4, which keeps U continuous at rR; rmid = (rR + rA) / 2, the tent's peak.
struct ContactCoeff {
  double kR = 0.0, rR = 0.0, kA = 0.0, rA = 0.0, mu = 0.0, cutsq = 0.0, well = 0.0, rmid = 0.0;
};

// Conservative force along r between beads of different cells (positive pushes apart) and
// its energy: repulsion (kR/2)(rR - r)^2 below rR, the adhesion tent of peak kA (rA - rR)/2
// at rmid up to rA, zero beyond.
EPICELL_INLINE double contact_force_law(const ContactCoeff &c, double r, double &energy)
{
  if (r < c.rR) {
    const double d = c.rR - r;
    energy = 0.5 * c.kR * d * d - c.well;
    return c.kR * d;
  }
  if (r >= c.rA || c.kA == 0.0) {
    energy = 0.0;
    return 0.0;
  }
  if (r < c.rmid) {
    const double d = r - c.rR;
    energy = 0.5 * c.kA * d * d - c.well;
    return -c.kA * d;
  }
  const double d = c.rA - r;
  energy = -0.5 * c.kA * d * d;
  return -c.kA * d;
}

// Repulsion between two beads of one cell (`self yes`): the repulsive branch alone.
EPICELL_INLINE double self_force_law(const ContactCoeff &c, double r, double &energy)
{
  const double d = c.rR - r;
  energy = 0.5 * c.kR * d * d;
  return c.kR * d;
}

// Friction F_i = -mu (v_ij . t) t along the shared tangent t of two membranes (unit
// tangents ti, tj): facing membranes of two CCW cells run antiparallel, so t is the
// normalised mean of ti and -tj (of tj if they run alike). (dvx, dvy) = v_i - v_j.
EPICELL_INLINE void friction_law(double tix, double tiy, double tjx, double tjy, double dvx,
                                 double dvy, double mu, double &ffx, double &ffy)
{
  const double sign = tix * tjx + tiy * tjy > 0.0 ? 1.0 : -1.0;
  const double tx = tix + sign * tjx, ty = tiy + sign * tjy;
  const double lensq = tx * tx + ty * ty;
  ffx = ffy = 0.0;
  if (lensq > 0.0) {
    // (v . T) T / |T|^2 for the unnormalised T
    const double s = -mu * (dvx * tx + dvy * ty) / lensq;
    ffx = s * tx;
    ffy = s * ty;
  }
}

}    // namespace EpiCell

#endif
