/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// Ring geometry shared by every EpiCell2D style.
//
// A cell is a closed ring of beads given in ring order. Unless a function says
// otherwise the ring is counter-clockwise (positive signed area) and already
// unwrapped to closest images, so plain Euclidean formulas apply. The library
// has no LAMMPS dependency so it can be unit-tested and reused by fixes,
// computes and pair styles alike.
#ifndef EPICELL_GEOMETRY_RING_GEOMETRY_H
#define EPICELL_GEOMETRY_RING_GEOMETRY_H

#include <cmath>
#include <vector>

namespace EpiCell {
namespace Ring {

  struct Vec2 {
    double x, y;
  };

  inline Vec2 operator+(Vec2 a, Vec2 b)
  {
    return {a.x + b.x, a.y + b.y};
  }
  inline Vec2 operator-(Vec2 a, Vec2 b)
  {
    return {a.x - b.x, a.y - b.y};
  }
  inline Vec2 operator-(Vec2 a)
  {
    return {-a.x, -a.y};
  }
  inline Vec2 operator*(double s, Vec2 a)
  {
    return {s * a.x, s * a.y};
  }
  inline Vec2 operator*(Vec2 a, double s)
  {
    return {s * a.x, s * a.y};
  }
  inline Vec2 operator/(Vec2 a, double s)
  {
    return {a.x / s, a.y / s};
  }
  inline Vec2 &operator+=(Vec2 &a, Vec2 b)
  {
    a.x += b.x;
    a.y += b.y;
    return a;
  }
  inline Vec2 &operator-=(Vec2 &a, Vec2 b)
  {
    a.x -= b.x;
    a.y -= b.y;
    return a;
  }
  inline double dot(Vec2 a, Vec2 b)
  {
    return a.x * b.x + a.y * b.y;
  }
  inline double cross(Vec2 a, Vec2 b)
  {
    return a.x * b.y - a.y * b.x;
  }
  inline double norm2(Vec2 a)
  {
    return dot(a, a);
  }
  inline double norm(Vec2 a)
  {
    return std::hypot(a.x, a.y);
  }
  // Rotation by +90 degrees: perp(d) points to the left of direction d.
  inline Vec2 perp(Vec2 a)
  {
    return {-a.y, a.x};
  }

  // --- Scalar descriptors -----------------------------------------------------
  // Pointer overloads exist so styles can run them on gathered per-cell buffers
  // without building a std::vector every step.

  // Shoelace area: positive for counter-clockwise rings, negative for clockwise.
  double signed_area(const Vec2 *pts, int n);
  inline double signed_area(const std::vector<Vec2> &p)
  {
    return signed_area(p.data(), static_cast<int>(p.size()));
  }

  // Length of the closed outline, including the edge from the last point back to
  // the first.
  double perimeter(const Vec2 *pts, int n);
  inline double perimeter(const std::vector<Vec2> &p)
  {
    return perimeter(p.data(), static_cast<int>(p.size()));
  }

  // Centroid of the enclosed area (not the bead mean, which is biased toward
  // densely beaded parts of the outline). Independent of orientation. Falls back
  // to the bead mean when the area is exactly zero, so callers never see NaN.
  Vec2 area_centroid(const Vec2 *pts, int n);
  inline Vec2 area_centroid(const std::vector<Vec2> &p)
  {
    return area_centroid(p.data(), static_cast<int>(p.size()));
  }

  // Second moments of the enclosed AREA about its area centroid, exact for the
  // polygon:  ixx = int (x-cx)^2 dA,  iyy = int (y-cy)^2 dA,
  //           ixy = int (x-cx)(y-cy) dA.
  // This is the covariance-style tensor (NOT the engineering convention in which
  // Ixx = int y^2 dA), so its largest eigenvector points along the long axis.
  // Values describe the enclosed region and do not depend on orientation.
  struct Moments {
    double ixx, iyy, ixy;
  };
  Moments second_moments(const Vec2 *pts, int n);

  // Integrals over the region a ring encloses, about the origin, summed edge by edge
  // (Green's theorem), so that parts of a ring held on different processors add up:
  //   area = int dA,  (sx, sy) = int (x, y) dA,
  //   sxx = int x^2 dA,  syy = int y^2 dA,  sxy = int x y dA.
  // Negative for a clockwise ring. second_moments() sums them about the centroid;
  // per-cell sums over ranks (styles' cell_sums) about the box origin.
  struct AreaIntegrals {
    double area = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, syy = 0.0, sxy = 0.0;
    // adds the edge from a to b (the ring's next bead after a)
    void add_edge(Vec2 a, Vec2 b);
    // the edge's share of the area alone (what add_edge adds to `area`)
    static double edge_area(Vec2 a, Vec2 b) { return 0.5 * cross(a, b); }
    Vec2 centroid() const { return {sx / area, sy / area}; }
    // second moments about the centroid (parallel-axis shift), signed as the area
    Moments central_moments() const;
  };
  inline Moments second_moments(const std::vector<Vec2> &p)
  {
    return second_moments(p.data(), static_cast<int>(p.size()));
  }

  // Principal-axis description of the area second-moment tensor.
  //   angle  : direction of the long axis (eigenvector of the largest eigenvalue),
  //            in (-pi/2, pi/2]; 0 for an isotropic tensor.
  //   aspect : sqrt(lambda_max / lambda_min) >= 1 (+inf for a degenerate sliver).
  //   major, minor : semi-axes of the ellipse with the same area second moments
  //            and the same area (for an exact ellipse these are a and b).
  struct Shape {
    double angle;
    double aspect;
    double major;
    double minor;
  };
  Shape shape(const Vec2 *pts, int n);
  // The same from the second moments and area of a region (for sums gathered in parallel).
  Shape shape(const Moments &m, double area);
  inline Shape shape(const std::vector<Vec2> &p)
  {
    return shape(p.data(), static_cast<int>(p.size()));
  }

  // --- Forces -----------------------------------------------------------------

  // Force on one bead from the internal pressure P of a counter-clockwise ring:
  // -d(-P*A)/dr_i = (P/2) * (y_next - y_prev, x_prev - x_next).
  // It only needs the two ring neighbours, which is what a per-bead fix has.
  inline Vec2 pressure_force(Vec2 prev, Vec2 next, double P)
  {
    return {0.5 * P * (next.y - prev.y), 0.5 * P * (prev.x - next.x)};
  }

  // pressure_force for every bead of the ring at once; f must hold n entries
  // and must not alias pts.
  void pressure_gradient(const Vec2 *pts, int n, double P, Vec2 *f);

  // Engineering strain of a bond of length r and rest length l0.
  inline double bond_strain(double r, double l0)
  {
    return (r - l0) / l0;
  }

  // --- Topology ---------------------------------------------------------------

  // True if no two non-adjacent edges touch or cross and no two adjacent edges
  // fold back onto each other (a zero-angle spike). Fewer than 3 points is not a
  // polygon and returns false. O(n^2), with a bounding-box test per pair of edges.
  bool is_simple(const std::vector<Vec2> &ring);

  // True if segments ab and cd cross at a point inside both (touching, collinear overlap
  // and shared end points are not crossings): two cells' membranes that cross.
  bool segments_cross(Vec2 a, Vec2 b, Vec2 c, Vec2 d);

  // Non-zero winding number test, so it works for either orientation. Points
  // exactly on the outline may be classified either way.
  bool point_in_polygon(Vec2 p, const std::vector<Vec2> &ring);

  // --- Proximity ---------------------------------------------------------------

  // A small point set sorted by x, for the per-bead queries of a division (a plain loop
  // over all points per query is n^2 work per cell). Each query gives exactly what the
  // plain loop over the points in their given order gives (also for NaN coordinates).
  // Holds a reference to `pts`.
  class PointIndex {
   public:
    explicit PointIndex(const std::vector<Vec2> &pts);
    // The index of the point nearest q (by the squared distance), the first in the
    // given order among equals; -1 for an empty set.
    int nearest(Vec2 q) const;
    // The indices, in increasing order, of every point with |p.x - q.x| < r and
    // |p.y - q.y| < r: all points within distance r of q, and some more.
    void near(Vec2 q, double r, std::vector<int> &out) const;

   private:
    const std::vector<Vec2> &pts_;
    std::vector<int> order_;    // point indices sorted by x
    std::vector<double> xs_;    // their x, in that order
    bool sorted_ = true;        // false: a NaN x, every query loops over the points
  };

  // --- Construction -----------------------------------------------------------

  // n points evenly spaced by arc length along the closed outline (closing edge
  // included), the first one equal to closed_outline[0], in the same traversal
  // direction. Returns an empty vector for n <= 0 or an empty outline.
  std::vector<Vec2> resample(const std::vector<Vec2> &closed_outline, int n);

  // Regular n-gon of circumradius `radius`, counter-clockwise, bead k at angle
  // phase + 2*pi*k/n around `center`.
  std::vector<Vec2> regular_ring(int n, double radius, Vec2 center, double phase = 0.0);

  // --- Division ---------------------------------------------------------------

  struct Division {
    std::vector<Vec2> a, b;
    bool ok;
  };

  // Cuts the counter-clockwise `ring` with the line through `through` (normally
  // the area centroid) of direction d = (cos angle, sin angle).
  //
  // Crossings: if the line meets the outline more than twice, the chord used is
  // the one containing `through`, i.e. the nearest crossing ahead of `through`
  // along d and the nearest one behind it. `through` must lie inside the ring.
  //
  // Gap: each daughter's membrane is the cut line shifted by gap/2 toward that
  // daughter's own side, so the two new membranes are `gap` apart; each arc of
  // the mother's outline is trimmed where it first meets the shifted line.
  //
  // Sides: `a` is the daughter left of d (cross(d, p - through) > 0), `b` the one
  // on the right.
  //
  // Bead ordering: each daughter is resampled to exactly n beads evenly spaced by
  // arc length and counter-clockwise. Bead 0 is the first bead of the outline
  // after the chord: the chord endpoint at which the counter-clockwise traversal
  // leaves the new membrane and enters the mother's arc. For `a` that is the
  // endpoint ahead of `through` along d, for `b` the one behind. Beads then run
  // along the inherited arc, and the last beads lie on the new membrane.
  //
  // Contact: with contact > 0 (the bead contact distance: fix epicell/divide passes its
  // 'gap'), a neighbour's
  // bead resting against the mother sits in a valley, `contact` away from two
  // of its beads. Evenly spaced daughter beads on the mother's straight edges
  // would sit up to c - sqrt(c^2 - s^2/4) inside its reach (0.06 um, 600 nN per
  // bead at kR = 1e4 for a spacing s = 0.47 um): each daughter bead closer than
  // `contact` to a valley point moves straight away from it to that distance
  // (but never to within gap/2 of the cut line: the new membranes stay `gap`
  // apart), so daughters are born touching their neighbours as the mother did,
  // not pressed into them. With contact = 0 the daughters lie on the mother's
  // outline.
  //
  // ok is false, and a and b must then be ignored, when: the ring has fewer
  // than 3 points or is not counter-clockwise, n < 3, gap < 0, `through` is not
  // inside the chord, a side is thinner than gap/2, or a resampled daughter is
  // not a simple counter-clockwise polygon.
  Division divide(const std::vector<Vec2> &ring, Vec2 through, double angle, double gap, int n,
                  double contact = 0.0);

  // The turning angle at each bead of a closed ring (radians, >= 0): the angle between the
  // edge into the bead and the edge out of it (0 on a straight run, 2 pi / n on a regular
  // n-gon).
  std::vector<double> turning_angles(const std::vector<Vec2> &ring);

  // Rounds the sharp corners of a closed ring in place, for a bending term: up to `passes`
  // times, every bead within `span` beads of one that turns by more than `max_turn` radians
  // moves half-way to the midpoint of its two ring neighbours (a local Laplacian step, which
  // also evens out the spacing there). Beads elsewhere do not move. The ring loses area
  // where its corners are cut (a daughter of a division about 8% at 10 degrees, 4% at 15).
  // Returns the largest turning angle left. A division's chord meets the inherited arc at
  // a corner of 90 degrees or more, where a bending energy K (1 + cos theta) per bead would
  // push with about K / l0 (thousands of nN at K = 1e3 nN um).
  double round_corners(std::vector<Vec2> &ring, double max_turn, int span, int passes);

  // Cut-line angle for Hertwig's rule: the cut runs ACROSS the long axis (line
  // direction perpendicular to it), so the daughter centroids sit along the long
  // axis. Result in (-pi/2, pi/2].
  double division_angle_long(const std::vector<Vec2> &ring);

  // Cut-line angle along the long axis (daughters side by side across it).
  // Result in (-pi/2, pi/2].
  double division_angle_short(const std::vector<Vec2> &ring);

  // --- Regular-ring mechanics -------------------------------------------------

  // Equilibrium circumradius of a regular n-ring (n >= 3) with internal pressure
  // P and harmonic bonds of rest length l0 whose tension is K*(r - l0), i.e.
  // bond energy (K/2)(r - l0)^2. LAMMPS bond_style harmonic writes the energy as
  // K_L (r - r0)^2, so pass K = 2*K_L for it.
  //   R = K*l0 / (2K sin(pi/n) - P cos(pi/n)).
  // Returns +infinity when P >= 2K tan(pi/n): no finite radius balances the
  // pressure and the ring inflates without bound.
  double laplace_radius(double K, double l0, int n, double P);

  // Area of the regular n-gon of circumradius R: (n/2) R^2 sin(2 pi/n).
  double regular_area(int n, double R);

}    // namespace Ring
}    // namespace EpiCell

#endif    // EPICELL_GEOMETRY_RING_GEOMETRY_H
