#include "sdg/defs/def1_ring.hpp"

#include "sdg/testing/random_points.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numeric>

using namespace sdg;

namespace {

Rational q(long p, long d = 1) { return Rational(p, d); }
const double kPi = 3.14159265358979323846;

// A rational rotation (Pythagorean: 3-4-5 about z, then 5-12-13 about x) and a shift.
Point3 place(const Point3& p) {
  const Rational c1(3, 5), s1(4, 5), c2(5, 13), s2(12, 13);
  const Rational x = c1 * p.x - s1 * p.y, y = s1 * p.x + c1 * p.y;
  return {x + 7, c2 * y - s2 * p.z + q(1, 3), s2 * y + c2 * p.z - 2};
}

// The equiangular octagon: a 6x6 square with its corners cut, every angle exactly 135°.
std::vector<Point3> octagon() {
  const std::vector<std::pair<long, long>> xy = {{-2, 3}, {2, 3}, {3, 2}, {3, -2}, {2, -3}, {-2, -3}, {-3, -2}, {-3, 2}};
  std::vector<Point3> out;
  for (const auto& [x, y] : xy) out.push_back(place({x, y, 0}));
  return out;
}

std::vector<Point3> polygon(int n, double radius, double z_amplitude = 0, int z_waves = 0) {
  std::vector<Point3> out;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * kPi * k / n;
    out.push_back(place(testing::RandomPoints::point(radius * std::cos(t), radius * std::sin(t),
                                                     z_amplitude * std::cos(z_waves * t))));
  }
  return out;
}

int failed(const std::vector<Point3>& points, const Params& params = {}) {
  std::vector<std::size_t> cycle(points.size());
  std::iota(cycle.begin(), cycle.end(), std::size_t{0});
  const Def1 def(params);
  const int f = check_ring(points, cycle, def).failed_condition;
  std::reverse(cycle.begin(), cycle.end());  // the traversal direction does not matter
  CHECK(check_ring(points, cycle, def).failed_condition == f);
  return f;
}

}  // namespace

TEST_CASE("Definition 1: the equiangular octagon (all angles exactly 135°) is a ring", "[def1]") {
  CHECK(failed(octagon()) == 0);
  Params stricter;
  stricter.ring_classifier_anglemin = q(135001, 1000);
  CHECK(failed(octagon(), stricter) == 1);
}

TEST_CASE("Definition 1: a regular 16-gon is a ring, normal and centroid are exact", "[def1]") {
  const auto points = polygon(16, 1);
  CHECK(failed(points) == 0);
  std::vector<std::size_t> cycle(16);
  std::iota(cycle.begin(), cycle.end(), std::size_t{0});
  const RingCheck check = check_ring(points, cycle, Def1(Params{}));
  // The ring lies in the rotated plane z = 0: its normal is the rotated z-axis.
  const Vector3 up = place({0, 0, 1}) - place({0, 0, 0});
  CHECK(is_zero(cross(check.ring.normal, up)));
  Rational sx = 0;
  for (const Point3& p : points) sx += p.x;
  CHECK(check.ring.centroid.x == sx / 16);
}

TEST_CASE("Definition 1: a 16-gon crown zig-zagging in height fails condition 1", "[def1]") {
  std::vector<Point3> crown;
  for (int k = 0; k < 16; ++k) {
    const double t = 2 * kPi * k / 16;
    crown.push_back(place(testing::RandomPoints::point(std::cos(t), std::sin(t), k % 2 ? 0.3 : -0.3)));
  }
  CHECK(failed(crown) == 1);
}

TEST_CASE("Definition 1: a planar zig-zag with alternating turns fails condition 4 only", "[def1]") {
  // 32 vertices, turns alternating +40° and −17.5° (angles 140° and 162.5°), closing after 360°.
  std::vector<Point3> zigzag;
  double x = 0, y = 0, heading = 0;
  for (int k = 0; k < 32; ++k) {
    zigzag.push_back(place(testing::RandomPoints::point(x, y, 0)));
    x += std::cos(heading);
    y += std::sin(heading);
    heading += (k % 2 == 0 ? 40.0 : -17.5) * kPi / 180;
  }
  CHECK(failed(zigzag) == 4);
}

TEST_CASE("Definition 1: a cycle winding twice around fails condition 3", "[def1]") {
  std::vector<Point3> spiral;
  for (int k = 0; k < 32; ++k) {
    const double t = 2 * kPi * k / 16, r = 1 + k / 800.0;
    spiral.push_back(place(testing::RandomPoints::point(r * std::cos(t), r * std::sin(t), 0)));
  }
  CHECK(failed(spiral) == 3);
}

TEST_CASE("Definition 1 condition 2: the mean deviation 1 - sign(c)c^2 against the percentage", "[def1]") {
  // A saddle-shaped 16-gon; its exact mean deviation, recomputed here, is the boundary.
  const auto points = polygon(16, 1, 0.25, 2);
  Point3 g{0, 0, 0};
  for (const Point3& p : points) g = {g.x + p.x / 16, g.y + p.y / 16, g.z + p.z / 16};
  std::vector<Vector3> t(16);
  Vector3 n{0, 0, 0};
  for (int i = 0; i < 16; ++i) n = n + (t[i] = cross(points[i] - g, points[(i + 1) % 16] - g));
  Rational sum = 0;
  for (const Vector3& ti : t) {
    const Rational d = dot(ti, n);
    sum += 1 - Rational(sgn(d)) * d * d / (dot(ti, ti) * dot(n, n));
  }
  const Rational percent = sum / 16 * 100;
  CHECK(percent > q(1, 100));  // not trivially planar
  Params at;
  at.ring_classifier_percentagemax = percent;
  CHECK(failed(points, at) == 0);
  Params below;
  below.ring_classifier_percentagemax = percent - q(1, 1000000);
  CHECK(failed(points, below) == 2);
  CHECK(failed(polygon(64, 1, 0.9, 2)) == 2);  // a strong saddle fails at the default 20 %
}

TEST_CASE("Definition 1: condition 4 is the paper's (e1 x e2).(e1 x e3) > 0", "[def1]") {
  CHECK(ring_turn_holds({0, 0, 0}, {1, 0, 0}, {2, 1, 0}, {2, 2, 0}));       // left, left
  CHECK_FALSE(ring_turn_holds({0, 0, 0}, {1, 0, 0}, {2, 1, 0}, {3, 1, 0})); // left, then straight back: e1 x e3 = 0
  CHECK_FALSE(ring_turn_holds({0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 1, 0})); // straight: no orientation
  CHECK_FALSE(ring_turn_holds({0, 0, 0}, {1, 0, 0}, {2, 1, 0}, {3, 0, 0})); // left, right
}
