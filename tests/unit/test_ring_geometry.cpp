/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "geometry/ring_geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

using namespace EpiCell::Ring;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

std::vector<Vec2> translated(std::vector<Vec2> p, Vec2 t) {
  for (Vec2 &q : p) q += t;
  return p;
}

std::vector<Vec2> rotated(std::vector<Vec2> p, double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  for (Vec2 &q : p) q = {c * q.x - s * q.y, s * q.x + c * q.y};
  return p;
}

std::vector<Vec2> ellipse(int n, double a, double b, double phi, Vec2 c) {
  std::vector<Vec2> p;
  for (int k = 0; k < n; ++k) {
    const double t = 2.0 * kPi * k / n;
    p.push_back({a * std::cos(t), b * std::sin(t)});
  }
  return translated(rotated(p, phi), c);
}

// Circle with radial noise small enough to keep the ring simple and CCW.
std::vector<Vec2> deformed_ring(int n, double R, double noise, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-noise, noise);
  std::vector<Vec2> p;
  for (int k = 0; k < n; ++k) {
    const double t = 2.0 * kPi * k / n + 0.3 * u(rng) / n;
    const double r = R * (1.0 + u(rng));
    p.push_back({r * std::cos(t), r * std::sin(t)});
  }
  return p;
}

std::vector<Vec2> l_shape() {
  return {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
}

// U with a thick base; its centroid (3, 2.7) is inside the base.
std::vector<Vec2> u_shape() {
  return {{0, 0}, {6, 0}, {6, 6}, {4, 6}, {4, 3}, {2, 3}, {2, 6}, {0, 6}};
}

double distance_to_outline(Vec2 p, const std::vector<Vec2> &ring) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2 a = ring[i], e = ring[(i + 1) % ring.size()] - a;
    const double t = std::clamp(dot(p - a, e) / norm2(e), 0.0, 1.0);
    d = std::min(d, norm(p - (a + t * e)));
  }
  return d;
}

double min_distance(const std::vector<Vec2> &a, const std::vector<Vec2> &b) {
  double d = std::numeric_limits<double>::infinity();
  for (Vec2 p : a)
    for (Vec2 q : b) d = std::min(d, norm(p - q));
  return d;
}

// Angle between two axes (directions modulo pi), in [0, pi/2].
double axis_difference(double a, double b) {
  const double d = std::fmod(std::fabs(a - b), kPi);
  return std::min(d, kPi - d);
}

}  // namespace

TEST(Vec2, AlgebraHelpers) {
  const Vec2 a{3, 4}, b{-1, 2};
  EXPECT_DOUBLE_EQ(dot(a, b), 5.0);
  EXPECT_DOUBLE_EQ(cross(a, b), 10.0);
  EXPECT_DOUBLE_EQ(cross(b, a), -10.0);
  EXPECT_DOUBLE_EQ(norm(a), 5.0);
  EXPECT_DOUBLE_EQ(norm2(a), 25.0);
  const Vec2 p = perp(a);
  EXPECT_DOUBLE_EQ(dot(p, a), 0.0);
  EXPECT_GT(cross(a, p), 0.0);  // perp turns left
  const Vec2 c = 2.0 * a - b / 2.0;
  EXPECT_DOUBLE_EQ(c.x, 6.5);
  EXPECT_DOUBLE_EQ(c.y, 7.0);
}

TEST(Descriptors, RegularHexagon) {
  // Side = circumradius = 2: A = 3*sqrt(3)/2 * s^2, polar moment J = 5*sqrt(3)/8 * s^4.
  const Vec2 c{3, -1};
  const auto p = regular_ring(6, 2.0, c, 0.4);
  EXPECT_NEAR(signed_area(p), 6.0 * std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(perimeter(p), 12.0, 1e-12);
  const Vec2 g = area_centroid(p);
  EXPECT_NEAR(g.x, c.x, 1e-12);
  EXPECT_NEAR(g.y, c.y, 1e-12);
  const Moments m = second_moments(p);
  EXPECT_NEAR(m.ixx, 5.0 * std::sqrt(3.0), 1e-11);
  EXPECT_NEAR(m.iyy, 5.0 * std::sqrt(3.0), 1e-11);
  EXPECT_NEAR(m.ixy, 0.0, 1e-11);
  EXPECT_NEAR(shape(p).aspect, 1.0, 1e-12);
  EXPECT_NEAR(signed_area(p), regular_area(6, 2.0), 1e-12);
}

TEST(Descriptors, RectangleAgainstHandValues) {
  // 4 x 2 rectangle with lower-left corner (1, 2).
  const std::vector<Vec2> p{{1, 2}, {5, 2}, {5, 4}, {1, 4}};
  EXPECT_DOUBLE_EQ(signed_area(p), 8.0);
  EXPECT_DOUBLE_EQ(perimeter(p), 12.0);
  const Vec2 g = area_centroid(p);
  EXPECT_NEAR(g.x, 3.0, 1e-14);
  EXPECT_NEAR(g.y, 3.0, 1e-14);
  const Moments m = second_moments(p);
  EXPECT_NEAR(m.ixx, 4.0 * 4.0 * 4.0 * 2.0 / 12.0, 1e-13);  // w^3 h / 12
  EXPECT_NEAR(m.iyy, 4.0 * 2.0 * 2.0 * 2.0 / 12.0, 1e-13);  // w h^3 / 12
  EXPECT_NEAR(m.ixy, 0.0, 1e-13);
  const Shape s = shape(p);
  EXPECT_NEAR(s.angle, 0.0, 1e-14);
  EXPECT_NEAR(s.aspect, 2.0, 1e-13);
  // Equivalent ellipse: a = 2*sqrt(lambda/A).
  EXPECT_NEAR(s.major, 2.0 * std::sqrt(4.0 / 3.0), 1e-13);
  EXPECT_NEAR(s.minor, 2.0 * std::sqrt(1.0 / 3.0), 1e-13);
}

TEST(Descriptors, LShapeAgainstHandValues) {
  // Three unit squares centred at (.5,.5), (1.5,.5), (.5,1.5):
  // centroid (5/6, 5/6); ixx = 3/12 + (1/9 + 4/9 + 1/9) = 11/12 = iyy;
  // ixy = 1/9 - 2/9 - 2/9 = -1/3.
  const auto p = l_shape();
  EXPECT_DOUBLE_EQ(signed_area(p), 3.0);
  EXPECT_DOUBLE_EQ(perimeter(p), 8.0);
  const Vec2 g = area_centroid(p);
  EXPECT_NEAR(g.x, 5.0 / 6.0, 1e-14);
  EXPECT_NEAR(g.y, 5.0 / 6.0, 1e-14);
  const Moments m = second_moments(p);
  EXPECT_NEAR(m.ixx, 11.0 / 12.0, 1e-14);
  EXPECT_NEAR(m.iyy, 11.0 / 12.0, 1e-14);
  EXPECT_NEAR(m.ixy, -1.0 / 3.0, 1e-14);
  // Eigenvalues 11/12 +- 1/3; the arms spread along the anti-diagonal.
  const Shape s = shape(p);
  EXPECT_NEAR(s.angle, -kPi / 4.0, 1e-14);
  EXPECT_NEAR(s.aspect, std::sqrt(15.0 / 7.0), 1e-14);
}

TEST(Descriptors, OrientationReversal) {
  auto p = l_shape();
  std::reverse(p.begin(), p.end());
  EXPECT_DOUBLE_EQ(signed_area(p), -3.0);
  EXPECT_DOUBLE_EQ(perimeter(p), 8.0);
  const Vec2 g = area_centroid(p);
  EXPECT_NEAR(g.x, 5.0 / 6.0, 1e-14);
  EXPECT_NEAR(g.y, 5.0 / 6.0, 1e-14);
  const Moments m = second_moments(p);
  EXPECT_NEAR(m.ixx, 11.0 / 12.0, 1e-14);
  EXPECT_NEAR(m.ixy, -1.0 / 3.0, 1e-14);
}

TEST(Descriptors, DegenerateInputsDoNotProduceNaN) {
  const std::vector<Vec2> line{{0, 0}, {1, 1}, {2, 2}};
  EXPECT_DOUBLE_EQ(signed_area(line), 0.0);
  const Vec2 g = area_centroid(line);
  EXPECT_DOUBLE_EQ(g.x, 1.0);
  EXPECT_DOUBLE_EQ(g.y, 1.0);
  const Shape s = shape(line);
  EXPECT_FALSE(std::isnan(s.angle));
  EXPECT_FALSE(std::isnan(s.aspect));
  EXPECT_DOUBLE_EQ(s.major, 0.0);
}

TEST(Descriptors, PointerOverloadsMatchVectorForms) {
  const auto p = deformed_ring(40, 5.0, 0.1, 3);
  const int n = static_cast<int>(p.size());
  EXPECT_EQ(signed_area(p.data(), n), signed_area(p));
  EXPECT_EQ(perimeter(p.data(), n), perimeter(p));
  EXPECT_EQ(area_centroid(p.data(), n).x, area_centroid(p).x);
  EXPECT_EQ(second_moments(p.data(), n).ixy, second_moments(p).ixy);
  EXPECT_EQ(shape(p.data(), n).angle, shape(p).angle);
}

TEST(Descriptors, TranslationInvariance) {
  const auto p = deformed_ring(60, 5.0, 0.15, 7);
  const Vec2 t{1234.5, -987.25};
  const auto q = translated(p, t);
  EXPECT_NEAR(signed_area(q), signed_area(p), 1e-10 * signed_area(p));
  EXPECT_NEAR(perimeter(q), perimeter(p), 1e-10 * perimeter(p));
  const Vec2 gp = area_centroid(p), gq = area_centroid(q);
  EXPECT_NEAR(gq.x - t.x, gp.x, 1e-10);
  EXPECT_NEAR(gq.y - t.y, gp.y, 1e-10);
  const Moments mp = second_moments(p), mq = second_moments(q);
  const double scale = mp.ixx + mp.iyy;
  EXPECT_NEAR(mq.ixx, mp.ixx, 1e-10 * scale);
  EXPECT_NEAR(mq.iyy, mp.iyy, 1e-10 * scale);
  EXPECT_NEAR(mq.ixy, mp.ixy, 1e-10 * scale);
}

// Edge sums about the box origin, split into two parts as two processors hold them, give
// the moments about the centroid (parallel-axis shift) of a cell 300 um from the origin:
// the form the styles sum over ranks agrees with second_moments() to 1e-9 relative.
TEST(Descriptors, EdgeSumsInTwoPartsGiveTheCentralMoments) {
  const auto q = translated(deformed_ring(76, 5.0, 0.2, 3), Vec2{300.0, -250.0});
  const int n = static_cast<int>(q.size());
  AreaIntegrals first, second;
  for (int i = 0; i < n; ++i) (i < 30 ? first : second).add_edge(q[i], q[(i + 1) % n]);
  AreaIntegrals all = first;
  all.area += second.area;
  all.sx += second.sx;
  all.sy += second.sy;
  all.sxx += second.sxx;
  all.syy += second.syy;
  all.sxy += second.sxy;
  EXPECT_NEAR(all.area, signed_area(q), 1e-10 * signed_area(q));
  const Vec2 c = area_centroid(q);
  EXPECT_NEAR(all.centroid().x, c.x, 1e-9);
  EXPECT_NEAR(all.centroid().y, c.y, 1e-9);
  const Moments direct = second_moments(q), shifted = all.central_moments();
  const double scale = direct.ixx + direct.iyy;
  EXPECT_NEAR(shifted.ixx, direct.ixx, 1e-9 * scale);
  EXPECT_NEAR(shifted.iyy, direct.iyy, 1e-9 * scale);
  EXPECT_NEAR(shifted.ixy, direct.ixy, 1e-9 * scale);
}

TEST(Descriptors, RotationShiftsShapeAngle) {
  const auto p = ellipse(100, 4.0, 2.5, 0.0, {0, 0});
  for (double phi : {0.3, 1.2, -1.4, 2.5}) {
    const Shape s = shape(rotated(p, phi));
    EXPECT_LT(axis_difference(s.angle, phi), 1e-10) << phi;
    EXPECT_GT(s.angle, -kPi / 2);
    EXPECT_LE(s.angle, kPi / 2);
    EXPECT_NEAR(s.aspect, shape(p).aspect, 1e-10);
  }
}

TEST(Shape, VerticalLongAxisIsPlusHalfPi) {
  // The range is (-pi/2, pi/2]: a vertical axis must not come out as -pi/2.
  const std::vector<Vec2> tall{{0, 0}, {1, 0}, {1, 3}, {0, 3}};
  EXPECT_NEAR(shape(tall).angle, kPi / 2, 1e-14);
  EXPECT_NEAR(shape(rotated(tall, 1e-16)).angle, kPi / 2, 1e-12);
  EXPECT_NEAR(shape(rotated(tall, -1e-16)).angle, kPi / 2, 1e-12);
}

TEST(Shape, SampledEllipse) {
  const double phi = 0.7;
  const auto p = ellipse(200, 6.0, 3.0, phi, {10, -4});
  const Shape s = shape(p);
  EXPECT_LT(std::fabs(s.angle - phi), 0.5 * kDeg);
  EXPECT_NEAR(s.aspect, 2.0, 0.02);
  EXPECT_NEAR(s.major, 6.0, 0.06);
  EXPECT_NEAR(s.minor, 3.0, 0.03);
  // Equal parameter steps make this polygon an affine image of a regular
  // 200-gon, whose tensor is isotropic, so angle and aspect are exact.
  EXPECT_NEAR(s.angle, phi, 1e-12);
  EXPECT_NEAR(s.aspect, 2.0, 1e-12);

  // Uneven sampling breaks that symmetry; the result must stay close.
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> jitter(-0.4, 0.4);
  std::vector<Vec2> q;
  for (int k = 0; k < 200; ++k) {
    const double t = 2.0 * kPi * (k + jitter(rng)) / 200;
    q.push_back({6.0 * std::cos(t), 3.0 * std::sin(t)});
  }
  const Shape sj = shape(rotated(q, phi));
  EXPECT_LT(std::fabs(sj.angle - phi), 0.5 * kDeg);
  EXPECT_NEAR(sj.aspect, 2.0, 0.02);
}

TEST(Pressure, ForceIsMinusGradientOfMinusPA) {
  const auto p = deformed_ring(50, 5.0, 0.2, 11);
  const int n = static_cast<int>(p.size());
  const double P = 1.7;
  std::vector<Vec2> f(p.size());
  pressure_gradient(p.data(), n, P, f.data());

  // A is linear in each single coordinate, so a central difference is exact
  // up to rounding; a large step keeps the rounding error small.
  const double h = 1e-3;
  double max_err = 0.0, max_f = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int c = 0; c < 2; ++c) {
      auto plus = p, minus = p;
      (c == 0 ? plus[i].x : plus[i].y) += h;
      (c == 0 ? minus[i].x : minus[i].y) -= h;
      const double energy_plus = -P * signed_area(plus);
      const double energy_minus = -P * signed_area(minus);
      const double fd = -(energy_plus - energy_minus) / (2.0 * h);
      const double an = c == 0 ? f[i].x : f[i].y;
      max_err = std::max(max_err, std::fabs(an - fd));
      max_f = std::max(max_f, std::fabs(an));
    }
  }
  EXPECT_LT(max_err / max_f, 1e-8);
}

TEST(Pressure, NoNetForceOrTorqueAndVirialIsTwoPA) {
  const auto p = translated(deformed_ring(64, 4.0, 0.2, 5), {7, 3});
  const int n = static_cast<int>(p.size());
  const double P = 0.8;
  std::vector<Vec2> f(p.size());
  pressure_gradient(p.data(), n, P, f.data());
  Vec2 net{0, 0};
  double torque = 0.0, virial = 0.0;
  for (int i = 0; i < n; ++i) {
    net += f[i];
    torque += cross(p[i], f[i]);
    virial += dot(p[i], f[i]);
    const Vec2 single = pressure_force(p[(i + n - 1) % n], p[(i + 1) % n], P);
    EXPECT_EQ(single.x, f[i].x);
    EXPECT_EQ(single.y, f[i].y);
  }
  EXPECT_NEAR(net.x, 0.0, 1e-12);
  EXPECT_NEAR(net.y, 0.0, 1e-12);
  EXPECT_NEAR(torque, 0.0, 1e-10);
  // A is homogeneous of degree 2, so sum r.grad(A) = 2A.
  EXPECT_NEAR(virial, 2.0 * P * signed_area(p), 1e-10);
}

TEST(Bonds, Strain) {
  EXPECT_NEAR(bond_strain(1.1, 1.0), 0.1, 1e-15);
  EXPECT_NEAR(bond_strain(0.45, 0.5), -0.1, 1e-15);
  EXPECT_DOUBLE_EQ(bond_strain(0.5, 0.5), 0.0);
}

TEST(Topology, IsSimple) {
  EXPECT_TRUE(is_simple(regular_ring(76, 5.64, {0, 0})));
  EXPECT_TRUE(is_simple(l_shape()));
  EXPECT_TRUE(is_simple(u_shape()));
  EXPECT_TRUE(is_simple(deformed_ring(80, 5.0, 0.2, 1)));
  const std::vector<Vec2> bowtie{{0, 0}, {2, 2}, {2, 0}, {0, 2}};
  EXPECT_FALSE(is_simple(bowtie));
  // Vertex (1,0) of a later edge lands on edge 0 without crossing it.
  const std::vector<Vec2> touching{{0, 0}, {2, 0}, {2, 2}, {1, 0}, {0, 2}};
  EXPECT_FALSE(is_simple(touching));
  // Flat triangle: all edges are adjacent, only the fold-back check sees it.
  const std::vector<Vec2> fold{{0, 0}, {2, 0}, {1, 0}};
  EXPECT_FALSE(is_simple(fold));
  EXPECT_FALSE(is_simple({{0, 0}, {1, 0}}));
}

TEST(Topology, ManyCollinearBeadsAreStillSimple) {
  // Beads interpolated along a straight membrane make orientation signs pure
  // rounding noise; these angles produced false crossings before is_simple
  // rejected pairs with disjoint bounding boxes first.
  for (double phi : {0.6617, 0.9357, 1.1960, 0.3, -2.1}) {
    const Vec2 d{std::cos(phi), std::sin(phi)}, o{3.7, -1.3};
    const std::vector<Vec2> rect{o + 5.0 * d, o + 5.0 * d + 3.0 * perp(d),
                                 o - 5.0 * d + 3.0 * perp(d), o - 5.0 * d};
    EXPECT_TRUE(is_simple(resample(rect, 120))) << phi;
  }
}

// The plain loop PointIndex::nearest replaces: the first point with the smallest
// squared distance (the division's choice of a daughter bead's velocity donor).
int nearest_by_loop(const std::vector<Vec2> &pts, Vec2 q) {
  int best = 0;
  double best_d2 = 1e300;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const double d2 = norm2(pts[k] - q);
    if (d2 < best_d2) {
      best_d2 = d2;
      best = static_cast<int>(k);
    }
  }
  return best;
}

TEST(Proximity, NearestIsTheFirstOfTheClosestPoints) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    // a deformed ring far from the origin, with repeated points and repeated x values
    std::vector<Vec2> pts = translated(deformed_ring(20 + trial % 90, 4.0, 0.3, trial), {800.0, -350.0});
    pts.push_back(pts[3]);
    pts.insert(pts.begin(), pts[7]);
    pts.push_back({pts[5].x, pts[5].y + 0.5});
    const PointIndex index(pts);
    for (int q = 0; q < 50; ++q) {
      Vec2 p{800.0 + 6.0 * u(rng), -350.0 + 6.0 * u(rng)};
      if (q < 10) p = pts[(q * 7) % pts.size()];    // exact ties at distance 0
      if (q == 10) p = {pts[5].x, pts[5].y + 0.25};    // equidistant from two points
      ASSERT_EQ(index.nearest(p), nearest_by_loop(pts, p)) << trial << " " << q;
    }
  }
  const std::vector<Vec2> none;
  EXPECT_EQ(PointIndex(none).nearest({0.0, 0.0}), -1);
  // NaN coordinates (a blown-up ring) give the plain loop's answer too, and never UB
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Vec2> odd{{nan, 0.0}, {1.0, 1.0}, {0.0, nan}, {0.2, 0.1}, {1.0, 1.0}};
  const PointIndex odd_index(odd);
  for (const Vec2 p : {Vec2{0.0, 0.0}, Vec2{1.0, 1.0}, Vec2{nan, 0.5}, Vec2{0.9, 0.9}})
    EXPECT_EQ(odd_index.nearest(p), nearest_by_loop(odd, p));
  std::vector<int> got;
  odd_index.near({0.1, 0.1}, 0.5, got);
  EXPECT_EQ(got, std::vector<int>{3});
}

TEST(Proximity, NearHoldsEveryPointWithinTheRadiusInOrder) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-6.0, 6.0);
  const std::vector<Vec2> pts = deformed_ring(150, 5.0, 0.4, 3);
  const PointIndex index(pts);
  std::vector<int> got;
  for (int q = 0; q < 500; ++q) {
    const Vec2 p{u(rng), u(rng)};
    const double r = 0.1 + 0.02 * (q % 100);
    index.near(p, r, got);
    EXPECT_TRUE(std::is_sorted(got.begin(), got.end()));
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const bool in_box = std::fabs(pts[k].x - p.x) < r && std::fabs(pts[k].y - p.y) < r;
      const bool listed = std::binary_search(got.begin(), got.end(), static_cast<int>(k));
      EXPECT_EQ(listed, in_box) << q << " " << k;
      if (norm(pts[k] - p) < r) EXPECT_TRUE(listed);
    }
  }
}

TEST(Topology, PointInPolygon) {
  auto p = l_shape();
  EXPECT_TRUE(point_in_polygon({0.5, 0.5}, p));
  EXPECT_TRUE(point_in_polygon({1.5, 0.5}, p));
  EXPECT_TRUE(point_in_polygon({0.5, 1.5}, p));
  EXPECT_FALSE(point_in_polygon({1.5, 1.5}, p));  // the notch
  EXPECT_FALSE(point_in_polygon({3, 3}, p));
  EXPECT_FALSE(point_in_polygon({-0.1, 1}, p));
  std::reverse(p.begin(), p.end());
  EXPECT_TRUE(point_in_polygon({0.5, 0.5}, p));
  EXPECT_FALSE(point_in_polygon({1.5, 1.5}, p));
  EXPECT_FALSE(point_in_polygon({3, 3.1}, u_shape()));  // in the slot...
  EXPECT_TRUE(point_in_polygon({3, 2.9}, u_shape()));   // ...just below it
}

TEST(Resample, SquareHitsCornersAndMidpoints) {
  const std::vector<Vec2> sq{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  const auto r = resample(sq, 8);
  const std::vector<Vec2> expect{{0, 0}, {1, 0}, {2, 0}, {2, 1},
                                 {2, 2}, {1, 2}, {0, 2}, {0, 1}};
  ASSERT_EQ(r.size(), expect.size());
  for (std::size_t i = 0; i < r.size(); ++i) {
    EXPECT_NEAR(r[i].x, expect[i].x, 1e-14) << i;
    EXPECT_NEAR(r[i].y, expect[i].y, 1e-14) << i;
  }
  EXPECT_TRUE(resample(sq, 0).empty());
}

TEST(Resample, CirclePerimeterAndUniformSpacing) {
  const double R = 5.64;
  const auto fine = regular_ring(2000, R, {1, 2}, 0.25);
  const int n = 100;
  const auto r = resample(fine, n);
  ASSERT_EQ(static_cast<int>(r.size()), n);
  EXPECT_EQ(r[0].x, fine[0].x);
  EXPECT_EQ(r[0].y, fine[0].y);
  EXPECT_GT(signed_area(r), 0.0);
  // A 100-gon inscribed in a circle is shorter by ~pi^2/(6 n^2) = 1.6e-4.
  EXPECT_NEAR(perimeter(r), 2.0 * kPi * R, 1e-3 * 2.0 * kPi * R);
  const double mean = perimeter(r) / n;
  for (int i = 0; i < n; ++i)
    EXPECT_NEAR(norm(r[(i + 1) % n] - r[i]), mean, 1e-4 * mean) << i;

  auto cw = fine;
  std::reverse(cw.begin(), cw.end());
  EXPECT_LT(signed_area(resample(cw, n)), 0.0);
}

TEST(Resample, IrregularOutlineIsEvenByArcLength) {
  // Beads of the L-shape are unevenly spaced; output spacing along the
  // outline must be exactly perimeter/n, so chord lengths equal it except
  // where a corner is cut, where they can only be shorter.
  const auto r = resample(l_shape(), 16);
  const double step = 8.0 / 16;
  int exact = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const double d = norm(r[(i + 1) % r.size()] - r[i]);
    EXPECT_LE(d, step + 1e-14);
    if (std::fabs(d - step) < 1e-14) ++exact;
  }
  EXPECT_EQ(exact, 16);  // every corner falls on a multiple of 0.5 here
}

TEST(RegularRing, GeometryAndArea) {
  const Vec2 c{-2, 5};
  const auto p = regular_ring(12, 3.0, c, 0.1);
  ASSERT_EQ(p.size(), 12u);
  for (int k = 0; k < 12; ++k) {
    EXPECT_NEAR(norm(p[k] - c), 3.0, 1e-14);
    const double t = std::atan2(p[k].y - c.y, p[k].x - c.x);
    EXPECT_LT(axis_difference(2 * t, 2 * (0.1 + 2 * kPi * k / 12)), 1e-12);
  }
  EXPECT_GT(signed_area(p), 0.0);
  EXPECT_NEAR(signed_area(p), regular_area(12, 3.0), 1e-12);
  EXPECT_NEAR(regular_area(12, 3.0), 3.0 * 9.0, 1e-12);  // (n/2) R^2 sin(30 deg)
}

TEST(Laplace, ForceBalance) {
  for (int n : {6, 20, 76, 200}) {
    for (double K : {1.0, 37.5}) {
      for (double l0 : {0.3, 1.0}) {
        const double pmax = 2.0 * K * std::tan(kPi / n);
        for (double frac : {-0.5, 0.0, 0.1, 0.5, 0.9}) {
          const double P = frac * pmax;
          const double R = laplace_radius(K, l0, n, P);
          ASSERT_TRUE(std::isfinite(R));
          ASSERT_GT(R, 0.0);
          const double s = std::sin(kPi / n), c = std::cos(kPi / n);
          const double lhs = 2.0 * K * (2.0 * R * s - l0) * s;
          const double rhs = 2.0 * P * R * s * c;
          EXPECT_NEAR(lhs, rhs, 1e-12 * std::max(1.0, 2.0 * K * l0 * s))
              << n << " " << K << " " << l0 << " " << P;
        }
      }
    }
  }
  // Without pressure the bonds sit at rest length.
  EXPECT_NEAR(2.0 * laplace_radius(2.0, 0.5, 76, 0.0) * std::sin(kPi / 76),
              0.5, 1e-14);
}

TEST(Laplace, RegularRingAtLaplaceRadiusIsInEquilibrium) {
  // Ties laplace_radius to pressure_force and the bond-tension convention
  // T = K (r - l0): the net force on every bead must vanish.
  const int n = 76;
  const double K = 10.0, l0 = 0.45, P = 0.6;
  const double R = laplace_radius(K, l0, n, P);
  const auto p = regular_ring(n, R, {3, 4}, 0.2);
  double max_f = 0.0, scale = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vec2 prev = p[(i + n - 1) % n], next = p[(i + 1) % n];
    Vec2 f = pressure_force(prev, next, P);
    scale = std::max(scale, norm(f));
    for (Vec2 nb : {prev, next}) {
      const Vec2 d = nb - p[i];
      f += (K * (norm(d) - l0) / norm(d)) * d;
    }
    max_f = std::max(max_f, norm(f));
  }
  EXPECT_LT(max_f, 1e-10 * scale);
}

TEST(Laplace, BlowUpReturnsInfinity) {
  const int n = 30;
  const double K = 5.0;
  const double pmax = 2.0 * K * std::tan(kPi / n);
  EXPECT_TRUE(std::isinf(laplace_radius(K, 1.0, n, pmax)));
  EXPECT_TRUE(std::isinf(laplace_radius(K, 1.0, n, 2.0 * pmax)));
  EXPECT_GT(laplace_radius(K, 1.0, n, pmax), 0.0);
  EXPECT_TRUE(std::isfinite(laplace_radius(K, 1.0, n, 0.999 * pmax)));
}

namespace {

// Checks shared by every successful division.
void expect_valid_division(const Division &dv, const std::vector<Vec2> &mother,
                           Vec2 through, double angle, double gap, int n) {
  ASSERT_TRUE(dv.ok);
  ASSERT_EQ(static_cast<int>(dv.a.size()), n);
  ASSERT_EQ(static_cast<int>(dv.b.size()), n);
  EXPECT_GT(signed_area(dv.a), 0.0);
  EXPECT_GT(signed_area(dv.b), 0.0);
  EXPECT_TRUE(is_simple(dv.a));
  EXPECT_TRUE(is_simple(dv.b));
  const Vec2 d{std::cos(angle), std::sin(angle)};
  EXPECT_GT(cross(d, area_centroid(dv.a) - through), 0.0);
  EXPECT_LT(cross(d, area_centroid(dv.b) - through), 0.0);
  // Bead 0 is the chord endpoint where the outline enters the inherited arc:
  // it lies on the shifted membrane, ahead of `through` for a, behind for b.
  EXPECT_NEAR(cross(d, dv.a[0] - through), 0.5 * gap, 1e-9);
  EXPECT_NEAR(cross(d, dv.b[0] - through), -0.5 * gap, 1e-9);
  EXPECT_GT(dot(d, dv.a[0] - through), 0.0);
  EXPECT_LT(dot(d, dv.b[0] - through), 0.0);
  // Daughters are carved out of the mother: no bead outside it (beads on the
  // inherited arcs lie on its outline, where point_in_polygon may say either).
  for (const auto *daughter : {&dv.a, &dv.b})
    for (Vec2 q : *daughter)
      EXPECT_TRUE(point_in_polygon(q, mother) ||
                  distance_to_outline(q, mother) < 1e-9);
}

}  // namespace

TEST(Divide, CircleRandomAngles) {
  const double R = 5.64, gap = 0.5;
  const int n = 76;
  const Vec2 c{12.0, -3.0};
  const auto mother = regular_ring(n, R, c, 0.13);
  const double area_m = signed_area(mother);
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> angle_dist(-kPi, kPi);
  for (int trial = 0; trial < 50; ++trial) {
    const double angle = angle_dist(rng);
    const Vec2 through = area_centroid(mother);
    const Division dv = divide(mother, through, angle, gap, n);
    SCOPED_TRACE(angle);
    expect_valid_division(dv, mother, through, angle, gap, n);

    // The lost strip is gap x chord, chord in [2R cos(pi/n), 2R] for a
    // chord of the inscribed 76-gon through its centre. Resampling the
    // daughters cuts corners and mother vertices and loses a little more
    // (measured 1.3% of the strip), hence the 3% tolerance on the strip.
    const double strip = gap * 2.0 * R;
    const double lost = area_m - signed_area(dv.a) - signed_area(dv.b);
    EXPECT_GT(lost, 0.99 * strip);
    EXPECT_NEAR(lost, strip, 0.03 * strip);
    // Cut through the centre: equal halves up to resampling noise.
    EXPECT_NEAR(signed_area(dv.a), signed_area(dv.b), 1e-3 * area_m);

    // Every daughter bead sits on or beyond its own shifted membrane, so the
    // two daughters are at least `gap` apart, bead to bead.
    const Vec2 d{std::cos(angle), std::sin(angle)};
    for (Vec2 q : dv.a) EXPECT_GE(cross(d, q - through), 0.5 * gap - 1e-9);
    for (Vec2 q : dv.b) EXPECT_LE(cross(d, q - through), -0.5 * gap + 1e-9);
    EXPECT_GE(min_distance(dv.a, dv.b), gap - 1e-9);
  }
}

TEST(Divide, MildlyDeformedRingsRandomCuts) {
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> angle_dist(-kPi, kPi);
  std::uniform_real_distribution<double> shift(-0.5, 0.5);
  for (int trial = 0; trial < 200; ++trial) {
    const auto mother = translated(deformed_ring(60, 5.0, 0.05, trial),
                                   {shift(rng) * 100, shift(rng) * 100});
    ASSERT_TRUE(is_simple(mother));
    const Vec2 through = area_centroid(mother) + Vec2{shift(rng), shift(rng)};
    const double angle = angle_dist(rng);
    const Division dv = divide(mother, through, angle, 0.4, 50);
    SCOPED_TRACE(trial);
    expect_valid_division(dv, mother, through, angle, 0.4, 50);
    EXPECT_GE(min_distance(dv.a, dv.b), 0.4 - 1e-9);
  }
}

TEST(Divide, DaughtersDoNotPressIntoTheNeighboursOfTheirMother) {
  // A stretched soft mother (100 um^2, 76 beads 0.47 um apart) with a foreign
  // bead resting outside every valley of its outline, exactly `contact` from
  // the two beads around it: as in a confluent tissue, where a neighbour's
  // beads nestle between the mother's. No daughter bead may come closer to a
  // foreign bead than `contact` (the mother's own beads were not).
  const int n = 76;
  const double R = 5.64, contact = 0.5;
  const auto mother = regular_ring(n, R, {3.0, -2.0}, 0.2);
  std::vector<Vec2> neighbours;
  for (int k = 0; k < n; ++k) {
    const Vec2 a = mother[k], b = mother[(k + 1) % n];
    const double s = norm(b - a);
    const Vec2 outward{(b.y - a.y) / s, -(b.x - a.x) / s};
    neighbours.push_back(0.5 * (a + b) +
                         std::sqrt(contact * contact - 0.25 * s * s) * outward);
  }
  EXPECT_NEAR(min_distance(mother, neighbours), contact, 1e-12);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle_dist(-kPi, kPi);
  for (int trial = 0; trial < 20; ++trial) {
    const double angle = angle_dist(rng);
    SCOPED_TRACE(angle);
    const Vec2 through = area_centroid(mother);
    const Division tucked = divide(mother, through, angle, contact, n, contact);
    ASSERT_TRUE(tucked.ok);
    // (to 1%: a bead at a chord end is held gap/2 from the cut line, which a
    // valley next to the cut may want it to cross; 0.005 um, 50 nN at kR = 1e4)
    EXPECT_GE(min_distance(tucked.a, neighbours), 0.99 * contact);
    EXPECT_GE(min_distance(tucked.b, neighbours), 0.99 * contact);
    // and the two new membranes stay gap apart
    EXPECT_GE(min_distance(tucked.a, tucked.b), contact - 1e-9);
    // without the tuck, evenly spaced beads on the straight edges reach into
    // the valleys: up to c - sqrt(c^2 - s^2/4) = 0.06 um too close
    const Division plain = divide(mother, through, angle, contact, n);
    EXPECT_LT(std::min(min_distance(plain.a, neighbours), min_distance(plain.b, neighbours)),
              contact - 0.03);
    // the tuck costs the daughters a sliver of area: about the mean valley
    // depth (2/3 of the deepest, 0.04 um) along the arcs, under 1.5% of the mother
    const double lost = signed_area(plain.a) + signed_area(plain.b) -
                        signed_area(tucked.a) - signed_area(tucked.b);
    EXPECT_GT(lost, 0.0);
    EXPECT_LT(lost, 0.015 * signed_area(mother));
    EXPECT_TRUE(is_simple(tucked.a) && is_simple(tucked.b));
  }
}

TEST(Divide, ZeroGapSharesTheChord) {
  const auto mother = regular_ring(40, 3.0, {0, 0});
  const Division dv = divide(mother, {0, 0}, 0.4, 0.0, 40);
  expect_valid_division(dv, mother, {0, 0}, 0.4, 0.0, 40);
  const double lost = signed_area(mother) - signed_area(dv.a) -
                      signed_area(dv.b);
  EXPECT_GT(lost, 0.0);
  EXPECT_LT(lost, 0.01 * signed_area(mother));
}

TEST(Divide, LongAxisDivisionOfEllipse) {
  const double phi = 0.7;
  const auto mother = ellipse(120, 6.0, 3.0, phi, {-5, 8});
  const double angle = division_angle_long(mother);
  EXPECT_GT(angle, -kPi / 2);
  EXPECT_LE(angle, kPi / 2);
  EXPECT_LT(axis_difference(angle, phi + kPi / 2), 1e-6);
  const Vec2 g = area_centroid(mother);
  const Division dv = divide(mother, g, angle, 0.4, 60);
  expect_valid_division(dv, mother, g, angle, 0.4, 60);
  const Vec2 sep = area_centroid(dv.a) - area_centroid(dv.b);
  EXPECT_LT(axis_difference(std::atan2(sep.y, sep.x), phi), 5.0 * kDeg);
  // Each daughter of a 2:1 cell cut across is close to round.
  EXPECT_LT(shape(dv.a).aspect, 1.5);
}

TEST(Divide, ShortAxisDivisionOfEllipse) {
  const double phi = -1.1;
  const auto mother = ellipse(120, 6.0, 3.0, phi, {0, 0});
  const double angle = division_angle_short(mother);
  EXPECT_LT(axis_difference(angle, phi), 1e-6);
  const Division dv = divide(mother, area_centroid(mother), angle, 0.4, 60);
  expect_valid_division(dv, mother, area_centroid(mother), angle, 0.4, 60);
  const Vec2 sep = area_centroid(dv.a) - area_centroid(dv.b);
  EXPECT_LT(axis_difference(std::atan2(sep.y, sep.x), phi + kPi / 2),
            5.0 * kDeg);
  // Cut along the long axis: daughters are elongated halves.
  EXPECT_GT(shape(dv.a).aspect, 2.0);
}

TEST(Divide, ConcaveCellUsesChordThroughCentroid) {
  // The 60-degree line through the U's centroid (3, 2.7) crosses the outline
  // four times: it leaves the base into the slot at y = 3 and then traverses
  // the right arm. The chord used must be the one in the base.
  const auto mother = u_shape();
  const Vec2 g = area_centroid(mother);
  ASSERT_NEAR(g.x, 3.0, 1e-14);
  ASSERT_NEAR(g.y, 2.7, 1e-14);
  const double angle = 60.0 * kDeg, gap = 0.2;
  const Division dv = divide(mother, g, angle, gap, 80);
  expect_valid_division(dv, mother, g, angle, gap, 80);
  // Chord from the base bottom (y = 0) to the slot floor (y = 3).
  const double chord = 3.0 / std::sin(angle);
  const double lost = 30.0 - signed_area(dv.a) - signed_area(dv.b);
  // Resampling cuts the U's eight corners: measured 5% on top of the strip.
  EXPECT_GT(lost, gap * chord);
  EXPECT_LT(lost, 1.15 * gap * chord);
  // b keeps the whole right arm, although part of it lies left of the line.
  EXPECT_TRUE(point_in_polygon({5, 5.5}, dv.b));
  EXPECT_TRUE(point_in_polygon({1, 5.5}, dv.a));
  EXPECT_GE(min_distance(dv.a, dv.b), gap - 1e-9);
}

TEST(Divide, RejectsInvalidRequests) {
  const auto circle = regular_ring(40, 3.0, {0, 0});
  EXPECT_FALSE(divide(circle, {5, 0}, 0.3, 0.2, 40).ok);  // outside the cell
  EXPECT_FALSE(divide(circle, {0, 0}, 0.3, 7.0, 40).ok);  // gap > diameter
  EXPECT_FALSE(divide(circle, {0, 0}, 0.3, -0.1, 40).ok);
  EXPECT_FALSE(divide(circle, {0, 0}, 0.3, 0.2, 2).ok);
  auto cw = circle;
  std::reverse(cw.begin(), cw.end());
  EXPECT_FALSE(divide(cw, {0, 0}, 0.3, 0.2, 40).ok);
  // Through a point in the U's slot: between the arms, outside the cell.
  EXPECT_FALSE(divide(u_shape(), {3, 4.5}, 0.0, 0.1, 40).ok);
  // Off-centre cut leaving a sliver thinner than gap/2 on the left.
  EXPECT_FALSE(divide(circle, {0, 2.9}, 0.0, 0.4, 40).ok);
}

TEST(Topology, SegmentsCrossOnlyAtAPointInsideBoth)
{
  using EpiCell::Ring::segments_cross;
  using V = EpiCell::Ring::Vec2;
  EXPECT_TRUE(segments_cross(V{0, 0}, V{2, 2}, V{0, 2}, V{2, 0}));
  EXPECT_TRUE(segments_cross(V{2, 2}, V{0, 0}, V{2, 0}, V{0, 2}));    // either direction
  EXPECT_FALSE(segments_cross(V{0, 0}, V{1, 1}, V{0, 3}, V{3, 0}));   // would meet beyond ab
  EXPECT_FALSE(segments_cross(V{0, 0}, V{2, 0}, V{1, 0}, V{1, 1}));   // touches at an end
  EXPECT_FALSE(segments_cross(V{0, 0}, V{2, 0}, V{1, 0}, V{3, 0}));   // collinear overlap
  EXPECT_FALSE(segments_cross(V{0, 0}, V{2, 0}, V{0, 1}, V{2, 1}));   // parallel
}

// turning_angles: 2 pi / n at every bead of a regular n-gon, pi/2 at a square's corners and
// 0 along its straight sides.
TEST(RoundCorners, TurningAnglesOfARegularRingAndASquare) {
  for (double t : turning_angles(regular_ring(76, 4.0, {1, 2}))) EXPECT_NEAR(t, 2 * kPi / 76, 1e-12);
  std::vector<Vec2> square;
  for (int side = 0; side < 4; side++)
    for (int k = 0; k < 10; k++) {
      const double u = k / 10.0;
      const Vec2 corners[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      square.push_back(corners[side] + u * (corners[(side + 1) % 4] - corners[side]));
    }
  const auto turn = turning_angles(square);
  for (int i = 0; i < 40; i++) EXPECT_NEAR(turn[i], i % 10 == 0 ? kPi / 2 : 0.0, 1e-12) << i;
}

// round_corners: a daughter of a division (a chord meeting the arc at about 90 degrees) comes
// out with no bead turning by more than the limit, still a simple CCW ring, its area nearly
// kept and only the beads near the two corners moved; a ring that turns less everywhere (a
// regular 76-gon, 4.7 degrees) does not move at all.
TEST(RoundCorners, RoundsADaughtersCornersAndLeavesTheRestInPlace) {
  const auto mother = regular_ring(76, 5.7, {0, 0});
  const Division dv = divide(mother, {0, 0}, 0.3, 0.5, 76);
  ASSERT_TRUE(dv.ok);
  auto daughter = dv.a;
  const auto before = turning_angles(daughter);
  const double sharpest = *std::max_element(before.begin(), before.end());
  EXPECT_GT(sharpest, 60.0 * kDeg);
  for (double deg : {10.0, 15.0, 20.0}) {
    auto copy = dv.a;
    round_corners(copy, deg * kDeg, 3, 200);
    int n = 0;
    for (std::size_t i = 0; i < copy.size(); i++) n += norm(copy[i] - dv.a[i]) > 1e-12;
    std::printf("[ measured ] round %g deg: area %.3f of %.3f, %d beads moved\n", deg,
                signed_area(copy), signed_area(dv.a), n);
  }
  const double limit = 10.0 * kDeg;
  const double left = round_corners(daughter, limit, 3, 200);
  EXPECT_LE(left, limit);
  EXPECT_TRUE(is_simple(daughter));
  EXPECT_GT(signed_area(daughter), 0.0);
  // the corners are cut: some area is lost, less than a tenth
  EXPECT_LT(signed_area(daughter), signed_area(dv.a));
  EXPECT_GT(signed_area(daughter), 0.9 * signed_area(dv.a));
  int moved = 0;
  for (std::size_t i = 0; i < daughter.size(); i++)
    moved += norm(daughter[i] - dv.a[i]) > 1e-12;
  EXPECT_GT(moved, 0);
  EXPECT_LT(moved, 50) << "only the beads near the two corners move";
  auto regular = regular_ring(76, 4.0, {0, 0});
  const auto copy = regular;
  EXPECT_NEAR(round_corners(regular, limit, 3, 200), 2 * kPi / 76, 1e-12);
  for (std::size_t i = 0; i < regular.size(); i++) EXPECT_EQ(norm(regular[i] - copy[i]), 0.0);
}
