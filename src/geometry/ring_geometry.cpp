/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "geometry/ring_geometry.h"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <numeric>

namespace EpiCell {
namespace Ring {

  namespace {

    constexpr double kPi = 3.14159265358979323846;

    // Maps an axis angle (defined modulo pi) into (-pi/2, pi/2].
    double wrap_axis_angle(double a)
    {
      while (a > 0.5 * kPi) a -= kPi;
      while (a <= -0.5 * kPi) a += kPi;
      return a;
    }

    int orientation(Vec2 a, Vec2 b, Vec2 c)
    {
      const double v = cross(b - a, c - a);
      return (v > 0) - (v < 0);
    }

    // p is known to be collinear with a-b; is it within the closed segment?
    bool within_segment(Vec2 a, Vec2 b, Vec2 p)
    {
      return std::fmin(a.x, b.x) <= p.x && p.x <= std::fmax(a.x, b.x) &&
          std::fmin(a.y, b.y) <= p.y && p.y <= std::fmax(a.y, b.y);
    }

    // Closed-segment test: touching counts, because a ring whose outline touches
    // itself encloses two lobes and is no longer a valid cell.
    bool segments_touch(Vec2 a, Vec2 b, Vec2 c, Vec2 d)
    {
      // Disjoint boxes first: for nearly collinear segments, such as beads along
      // a straight division membrane, the orientation signs are rounding noise.
      if (std::fmax(a.x, b.x) < std::fmin(c.x, d.x) || std::fmax(c.x, d.x) < std::fmin(a.x, b.x) ||
          std::fmax(a.y, b.y) < std::fmin(c.y, d.y) || std::fmax(c.y, d.y) < std::fmin(a.y, b.y))
        return false;
      const int o1 = orientation(a, b, c);
      const int o2 = orientation(a, b, d);
      const int o3 = orientation(c, d, a);
      const int o4 = orientation(c, d, b);
      if (o1 * o2 < 0 && o3 * o4 < 0) return true;
      return (o1 == 0 && within_segment(a, b, c)) || (o2 == 0 && within_segment(a, b, d)) ||
          (o3 == 0 && within_segment(c, d, a)) || (o4 == 0 && within_segment(c, d, b));
    }

    // Keeps the part of an arc at level >= h, where level is the signed distance
    // from the cut line toward the daughter's side. The arc starts and ends on the
    // cut line (level 0); the result runs from the first point where the arc
    // reaches level h to the last one, so only the strip next to the cut is lost.
    bool trim_arc(const std::vector<Vec2> &arc, const std::vector<double> &level, double h,
                  std::vector<Vec2> &out)
    {
      const std::size_t m = arc.size();
      std::size_t first = 0;
      while (first < m && level[first] < h) ++first;
      if (first == m) return false;
      std::size_t last = m - 1;
      while (level[last] < h) --last;

      // level[below] < h <= level[above]: the interpolation parameter is in (0, 1].
      auto at_level = [&](std::size_t below, std::size_t above) {
        const double t = (h - level[below]) / (level[above] - level[below]);
        return arc[below] + t * (arc[above] - arc[below]);
      };
      out.clear();
      if (first > 0) out.push_back(at_level(first - 1, first));
      out.insert(out.end(), arc.begin() + static_cast<std::ptrdiff_t>(first),
                 arc.begin() + static_cast<std::ptrdiff_t>(last) + 1);
      if (last + 1 < m) out.push_back(at_level(last + 1, last));
      return true;
    }

  }    // namespace

  double signed_area(const Vec2 *pts, int n)
  {
    if (n < 3) return 0.0;
    // Relative to the first bead, so cells far from the box origin do not lose
    // digits to cancellation.
    const Vec2 o = pts[0];
    double twice = 0.0;
    for (int i = 1; i + 1 < n; ++i) twice += cross(pts[i] - o, pts[i + 1] - o);
    return 0.5 * twice;
  }

  double perimeter(const Vec2 *pts, int n)
  {
    if (n < 2) return 0.0;
    double len = norm(pts[0] - pts[n - 1]);
    for (int i = 0; i + 1 < n; ++i) len += norm(pts[i + 1] - pts[i]);
    return len;
  }

  Vec2 area_centroid(const Vec2 *pts, int n)
  {
    if (n <= 0) return {0.0, 0.0};
    const Vec2 o = pts[0];
    double twice_area = 0.0;
    Vec2 acc{0.0, 0.0};
    Vec2 mean{0.0, 0.0};
    for (int i = 0; i < n; ++i) {
      const Vec2 q0 = pts[i] - o;
      const Vec2 q1 = pts[i + 1 == n ? 0 : i + 1] - o;
      const double c = cross(q0, q1);
      twice_area += c;
      acc += c * (q0 + q1);
      mean += q0;
    }
    if (twice_area == 0.0) return o + mean / n;
    return o + acc / (3.0 * twice_area);
  }

  void AreaIntegrals::add_edge(Vec2 a, Vec2 b)
  {
    const double w = cross(a, b);
    area += edge_area(a, b);
    sx += (a.x + b.x) * w / 6.0;
    sy += (a.y + b.y) * w / 6.0;
    sxx += (a.x * a.x + a.x * b.x + b.x * b.x) * w / 12.0;
    syy += (a.y * a.y + a.y * b.y + b.y * b.y) * w / 12.0;
    sxy += (a.x * b.y + 2.0 * a.x * a.y + 2.0 * b.x * b.y + b.x * a.y) * w / 24.0;
  }

  Moments AreaIntegrals::central_moments() const
  {
    const Vec2 c = centroid();
    return {sxx - area * c.x * c.x, syy - area * c.y * c.y, sxy - area * c.x * c.y};
  }

  Moments second_moments(const Vec2 *pts, int n)
  {
    if (n < 3) return {0.0, 0.0, 0.0};
    // Summed about the centroid, so the parallel-axis shift is tiny: no two large
    // numbers are subtracted for cells far from the origin.
    const Vec2 c = area_centroid(pts, n);
    AreaIntegrals s;
    for (int i = 0; i < n; ++i) s.add_edge(pts[i] - c, pts[i + 1 == n ? 0 : i + 1] - c);
    if (s.area == 0.0) return {0.0, 0.0, 0.0};
    const Moments m = s.central_moments();
    const double sign = s.area < 0.0 ? -1.0 : 1.0;
    return {sign * m.ixx, sign * m.iyy, sign * m.ixy};
  }

  Shape shape(const Vec2 *pts, int n)
  {
    return shape(second_moments(pts, n), std::fabs(signed_area(pts, n)));
  }

  Shape shape(const Moments &m, double area)
  {
    const double mean = 0.5 * (m.ixx + m.iyy);
    const double dev = std::hypot(0.5 * (m.ixx - m.iyy), m.ixy);
    const double lmax = mean + dev;
    const double lmin = std::fmax(mean - dev, 0.0);

    Shape s;
    s.angle = wrap_axis_angle(0.5 * std::atan2(2.0 * m.ixy, m.ixx - m.iyy));
    if (lmin > 0.0)
      s.aspect = std::sqrt(lmax / lmin);
    else
      s.aspect = lmax > 0.0 ? std::numeric_limits<double>::infinity() : 1.0;
    // An ellipse with semi-axes a, b has area pi*a*b and lambda = A*a^2/4.
    s.major = area > 0.0 ? 2.0 * std::sqrt(lmax / area) : 0.0;
    s.minor = area > 0.0 ? 2.0 * std::sqrt(lmin / area) : 0.0;
    return s;
  }

  void pressure_gradient(const Vec2 *pts, int n, double P, Vec2 *f)
  {
    if (n <= 0) return;
    int prev = n - 1;
    for (int i = 0; i < n; ++i) {
      const int next = i + 1 == n ? 0 : i + 1;
      f[i] = pressure_force(pts[prev], pts[next], P);
      prev = i;
    }
  }

  bool segments_cross(Vec2 a, Vec2 b, Vec2 c, Vec2 d)
  {
    const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
    const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
    return ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) &&
        ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0));
  }

  bool is_simple(const std::vector<Vec2> &ring)
  {
    const std::size_t n = ring.size();
    if (n < 3) return false;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 to_prev = ring[(i + n - 1) % n] - ring[i];
      const Vec2 to_next = ring[(i + 1) % n] - ring[i];
      if (cross(to_prev, to_next) == 0.0 && dot(to_prev, to_next) > 0.0) return false;
    }
    // each edge's bounding box once: most pairs of edges are far apart, and the box
    // test segments_touch starts with rejects them (the same comparisons)
    struct Box {
      double x0, x1, y0, y1;
    };
    std::vector<Box> box(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 a = ring[i], b = ring[(i + 1) % n];
      box[i] = {std::fmin(a.x, b.x), std::fmax(a.x, b.x), std::fmin(a.y, b.y), std::fmax(a.y, b.y)};
    }
    for (std::size_t i = 0; i < n; ++i) {
      const Box bi = box[i];
      for (std::size_t j = i + 2; j < n; ++j) {
        if (i == 0 && j == n - 1) continue;    // shares vertex 0 with edge 0
        const Box &bj = box[j];
        if (bi.x1 < bj.x0 || bj.x1 < bi.x0 || bi.y1 < bj.y0 || bj.y1 < bi.y0) continue;
        if (segments_touch(ring[i], ring[(i + 1) % n], ring[j], ring[(j + 1) % n])) return false;
      }
    }
    return true;
  }

  bool point_in_polygon(Vec2 p, const std::vector<Vec2> &ring)
  {
    const std::size_t n = ring.size();
    int winding = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 a = ring[i];
      const Vec2 b = ring[(i + 1) % n];
      const double side = cross(b - a, p - a);
      if (a.y <= p.y) {
        if (b.y > p.y && side > 0.0) ++winding;
      } else if (b.y <= p.y && side < 0.0) {
        --winding;
      }
    }
    return winding != 0;
  }

  PointIndex::PointIndex(const std::vector<Vec2> &pts) : pts_(pts), order_(pts.size())
  {
    std::iota(order_.begin(), order_.end(), 0);
    // a NaN x has no place in a sorted order: such a set is searched point by point
    for (const Vec2 &p : pts) sorted_ = sorted_ && !std::isnan(p.x);
    if (!sorted_) return;
    std::sort(order_.begin(), order_.end(), [&pts](int a, int b) {
      return pts[a].x < pts[b].x || (pts[a].x == pts[b].x && a < b);
    });
    xs_.resize(pts.size());
    for (std::size_t k = 0; k < pts.size(); ++k) xs_[k] = pts[order_[k]].x;
  }

  int PointIndex::nearest(Vec2 q) const
  {
    // Outward from q.x in both directions, each stopping where dx^2 alone exceeds the
    // best squared distance: dx = p.x - q.x is monotone along the sorted x (rounding is
    // monotone), and the squared distance, as computed, is never below dx^2.
    const int n = static_cast<int>(order_.size());
    if (n == 0) return -1;
    // the plain loop's rule: the first point with a squared distance below 1e300 and
    // below every one before it, else the first point
    int best = -1;
    double best_d2 = 1e300;
    const auto consider = [&](int k) {
      const int i = order_[k];
      const double d2 = norm2(pts_[i] - q);
      if (d2 < best_d2 || (d2 == best_d2 && best >= 0 && i < best)) {
        best = i;
        best_d2 = d2;
      }
    };
    if (!sorted_) {
      for (int k = 0; k < n; ++k) consider(k);
      return best >= 0 ? best : 0;
    }
    const int start = static_cast<int>(std::lower_bound(xs_.begin(), xs_.end(), q.x) - xs_.begin());
    int right = start, left = start - 1;
    while (right < n || left >= 0) {
      if (right < n) {
        const double dx = xs_[right] - q.x;
        if (dx * dx > best_d2)
          right = n;
        else
          consider(right++);
      }
      if (left >= 0) {
        const double dx = xs_[left] - q.x;
        if (dx * dx > best_d2)
          left = -1;
        else
          consider(left--);
      }
    }
    return best >= 0 ? best : 0;
  }

  void PointIndex::near(Vec2 q, double r, std::vector<int> &out) const
  {
    out.clear();
    if (!sorted_) {
      for (std::size_t i = 0; i < pts_.size(); ++i)
        if (std::fabs(pts_[i].x - q.x) < r && std::fabs(pts_[i].y - q.y) < r)
          out.push_back(static_cast<int>(i));
      return;
    }
    auto k = std::upper_bound(xs_.begin(), xs_.end(), q.x - r) - xs_.begin();
    for (; k < static_cast<std::ptrdiff_t>(xs_.size()) && xs_[k] < q.x + r; ++k) {
      const int i = order_[k];
      if (std::fabs(pts_[i].y - q.y) < r) out.push_back(i);
    }
    std::sort(out.begin(), out.end());
  }

  namespace {

    // Where a foreign bead rests against a ring in contact: outside each edge
    // shorter than 2c, `contact` away from both of its beads (the bottom of the
    // valley between them).
    std::vector<Vec2> valley_points(const std::vector<Vec2> &ring, double contact)
    {
      std::vector<Vec2> q;
      const std::size_t m = ring.size();
      for (std::size_t e = 0; e < m; ++e) {
        const Vec2 a = ring[e], b = ring[(e + 1) % m];
        const double s = norm(b - a);
        if (s <= 0.0 || s >= 2.0 * contact) continue;
        const Vec2 outward{(b.y - a.y) / s, -(b.x - a.x) / s};    // right of a CCW edge
        q.push_back(0.5 * (a + b) + std::sqrt(contact * contact - 0.25 * s * s) * outward);
      }
      return q;
    }

    // Moves x straight away from each of the valleys[idx[k]] (in that order) it is closer
    // to than `contact`, to that distance, up to three passes (a bead between two valleys:
    // both). Returns false, x partly moved, if x gets `reach` or farther from x0.
    bool push_from_valleys(Vec2 &x, const std::vector<Vec2> &valleys, const std::vector<int> &idx,
                           double contact, Vec2 x0, double reach)
    {
      const double contact2 = contact * contact;
      for (int pass = 0; pass < 3; ++pass) {
        bool moved = false;
        for (const int k : idx) {
          const Vec2 q = valleys[k];
          const double d2 = norm2(x - q);    // most valleys are far: no square root
          if (d2 >= contact2 || !(d2 > 0.0)) continue;
          const double dist = std::sqrt(d2);
          if (dist < contact) {
            x = q + (contact / dist) * (x - q);
            moved = true;
            if (!(norm2(x - x0) < reach * reach)) return false;
          }
        }
        if (!moved) break;
      }
      return true;
    }

    // A daughter resampled from its outline (inherited arc closed by the new
    // membrane), each bead then moved straight away from any of the mother's
    // `valleys` (valley_points) it is closer to than `contact`, to that distance: a neighbour's
    // bead resting against the mother is then no closer to a daughter bead than it
    // was to the mother's own; a bead that would come within h of the cut line
    // (`side` +1: left of direction d through `through`, -1: right) is put back at
    // h, so the two new membranes stay 2h = gap apart.
    std::vector<Vec2> resample_daughter(const std::vector<Vec2> &outline, int n, double contact,
                                        const std::vector<Vec2> &valleys, Vec2 through, Vec2 d,
                                        double side, double h)
    {
      std::vector<Vec2> pts = resample(outline, n);
      if (!(contact > 0.0)) return pts;
      const Vec2 normal{-side * d.y, side * d.x};    // from the cut line into this daughter
      // Only the valleys within 2 contact of a bead can reach it while it stays within
      // contact/2 of where it started (a margin of contact/2 for rounding); a bead pushed
      // farther starts over against every valley. Either way the moves are those of the
      // loop over every valley in order.
      const PointIndex index(valleys);
      std::vector<int> near;
      for (Vec2 &x : pts) {
        const Vec2 x0 = x;
        index.near(x0, 2.0 * contact, near);
        if (!push_from_valleys(x, valleys, near, contact, x0, 0.5 * contact)) {
          x = x0;
          near.resize(valleys.size());
          std::iota(near.begin(), near.end(), 0);
          push_from_valleys(x, valleys, near, contact, x0, std::numeric_limits<double>::infinity());
        }
        // never toward the sister: the new membranes stay `gap` apart
        const double level = side * cross(d, x - through);
        if (level < h) x = x + (h - level) * normal;
      }
      return pts;
    }

  }    // namespace

  std::vector<Vec2> resample(const std::vector<Vec2> &closed_outline, int n)
  {
    std::vector<Vec2> out;
    if (n <= 0 || closed_outline.empty()) return out;
    const std::size_t m = closed_outline.size();
    std::vector<double> seg(m);
    double total = 0.0;
    for (std::size_t i = 0; i < m; ++i) {
      seg[i] = norm(closed_outline[(i + 1) % m] - closed_outline[i]);
      total += seg[i];
    }
    out.reserve(static_cast<std::size_t>(n));
    if (total == 0.0) {
      out.assign(static_cast<std::size_t>(n), closed_outline[0]);
      return out;
    }
    const double step = total / n;
    std::size_t i = 0;
    double start = 0.0;    // arc length at closed_outline[i]
    out.push_back(closed_outline[0]);
    for (int k = 1; k < n; ++k) {
      const double target = k * step;
      while (i + 1 < m && start + seg[i] < target) start += seg[i++];
      const double t = seg[i] > 0.0 ? std::fmin(1.0, (target - start) / seg[i]) : 0.0;
      const Vec2 a = closed_outline[i];
      out.push_back(a + t * (closed_outline[(i + 1) % m] - a));
    }
    return out;
  }

  std::vector<Vec2> regular_ring(int n, double radius, Vec2 center, double phase)
  {
    std::vector<Vec2> pts;
    if (n <= 0) return pts;
    pts.reserve(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {
      const double t = phase + 2.0 * kPi * k / n;
      pts.push_back({center.x + radius * std::cos(t), center.y + radius * std::sin(t)});
    }
    return pts;
  }

  Division divide(const std::vector<Vec2> &ring, Vec2 through, double angle, double gap, int n,
                  double contact)
  {
    Division out{{}, {}, false};
    const std::size_t m = ring.size();
    if (m < 3 || n < 3 || !(gap >= 0.0) || !(signed_area(ring) > 0.0)) return out;

    const Vec2 d{std::cos(angle), std::sin(angle)};
    std::vector<double> s(m);
    for (std::size_t i = 0; i < m; ++i) s[i] = cross(d, ring[i] - through);

    // Nearest crossing of the line on each side of `through`. A bead exactly on
    // the line counts as left, so it yields one crossing instead of two.
    std::size_t ahead = m, behind = m;    // edge index; m = not found
    bool ahead_enters_left = false, behind_enters_left = false;
    double u_ahead = std::numeric_limits<double>::infinity();
    double u_behind = -std::numeric_limits<double>::infinity();
    Vec2 x_ahead{0.0, 0.0}, x_behind{0.0, 0.0};
    for (std::size_t i = 0; i < m; ++i) {
      const std::size_t j = i + 1 == m ? 0 : i + 1;
      const bool left_i = s[i] >= 0.0;
      const bool left_j = s[j] >= 0.0;
      if (left_i == left_j) continue;
      const Vec2 x = ring[i] + (s[i] / (s[i] - s[j])) * (ring[j] - ring[i]);
      const double u = dot(d, x - through);
      if (u > 0.0 && u < u_ahead) {
        u_ahead = u;
        ahead = i;
        x_ahead = x;
        ahead_enters_left = left_j;
      } else if (u <= 0.0 && u > u_behind) {
        u_behind = u;
        behind = i;
        x_behind = x;
        behind_enters_left = left_j;
      }
    }
    if (ahead == m || behind == m) return out;
    // For a counter-clockwise outline the chord lies inside the cell exactly
    // when the outline crosses to the left side ahead of `through` and back to
    // the right behind it; otherwise `through` sits in a pocket outside the cell.
    if (!ahead_enters_left || behind_enters_left) return out;

    // Arc of the mother outline from crossing `from` (on edge e_from) to `to`
    // (on edge e_to), with its level = signed distance toward its own side.
    auto arc = [&](std::size_t e_from, Vec2 from, std::size_t e_to, Vec2 to, double side,
                   std::vector<Vec2> &pts, std::vector<double> &level) {
      pts.assign(1, from);
      level.assign(1, 0.0);
      for (std::size_t k = e_from + 1 == m ? 0 : e_from + 1;; k = k + 1 == m ? 0 : k + 1) {
        pts.push_back(ring[k]);
        level.push_back(side * s[k]);
        if (k == e_to) break;
      }
      pts.push_back(to);
      level.push_back(0.0);
    };

    const double h = 0.5 * gap;
    const std::vector<Vec2> valleys = valley_points(ring, contact);
    std::vector<Vec2> pts, outline;
    std::vector<double> level;

    arc(ahead, x_ahead, behind, x_behind, 1.0, pts, level);
    if (!trim_arc(pts, level, h, outline)) return out;
    out.a = resample_daughter(outline, n, contact, valleys, through, d, 1.0, h);

    arc(behind, x_behind, ahead, x_ahead, -1.0, pts, level);
    if (!trim_arc(pts, level, h, outline)) return out;
    out.b = resample_daughter(outline, n, contact, valleys, through, d, -1.0, h);

    out.ok = signed_area(out.a) > 0.0 && signed_area(out.b) > 0.0 && is_simple(out.a) &&
        is_simple(out.b);
    return out;
  }

  std::vector<double> turning_angles(const std::vector<Vec2> &ring)
  {
    const std::size_t n = ring.size();
    std::vector<double> turn(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 in = ring[i] - ring[(i + n - 1) % n];
      const Vec2 out = ring[(i + 1) % n] - ring[i];
      turn[i] = std::fabs(std::atan2(cross(in, out), dot(in, out)));
    }
    return turn;
  }

  double round_corners(std::vector<Vec2> &ring, double max_turn, int span, int passes)
  {
    const int n = static_cast<int>(ring.size());
    if (n < 3) return 0.0;
    std::vector<double> turn = turning_angles(ring);
    for (int pass = 0; pass < passes; ++pass) {
      std::vector<char> move(n, 0);
      bool any = false;
      for (int i = 0; i < n; ++i) {
        if (!(turn[i] > max_turn)) continue;
        any = true;
        for (int k = -span; k <= span; ++k) move[((i + k) % n + n) % n] = 1;
      }
      if (!any) break;
      const std::vector<Vec2> old = ring;
      for (int i = 0; i < n; ++i)
        if (move[i]) {
          const Vec2 mid = 0.5 * (old[(i + n - 1) % n] + old[(i + 1) % n]);
          ring[i] = old[i] + 0.5 * (mid - old[i]);
        }
      turn = turning_angles(ring);
    }
    return *std::max_element(turn.begin(), turn.end());
  }

  double division_angle_long(const std::vector<Vec2> &ring)
  {
    return wrap_axis_angle(shape(ring).angle + 0.5 * kPi);
  }

  double division_angle_short(const std::vector<Vec2> &ring)
  {
    return shape(ring).angle;
  }

  double laplace_radius(double K, double l0, int n, double P)
  {
    const double half = kPi / n;
    const double denom = 2.0 * K * std::sin(half) - P * std::cos(half);
    if (P >= 2.0 * K * std::tan(half) || denom <= 0.0)
      return std::numeric_limits<double>::infinity();
    return K * l0 / denom;
  }

  double regular_area(int n, double R)
  {
    return 0.5 * n * R * R * std::sin(2.0 * kPi / n);
  }

}    // namespace Ring
}    // namespace EpiCell
