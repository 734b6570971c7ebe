#include "sdg/spatial/point_kd_tree.hpp"

#include "sdg/testing/random_points.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>

using namespace sdg;

namespace {

// The exact squared distance from p to the nearest point of the box b's exact
// double corners (the box's points, as rationals).
Rational exact_squared_gap(const Box& b, const Point3& p) {
  Rational s = 0;
  const Rational* c[3] = {&p.x, &p.y, &p.z};
  for (int k = 0; k < 3; ++k) {
    const Rational lo(b.lo[k]), hi(b.hi[k]);
    if (*c[k] < lo) s += (lo - *c[k]) * (lo - *c[k]);
    if (*c[k] > hi) s += (*c[k] - hi) * (*c[k] - hi);
  }
  return s;
}

// The exact squared distance from p to the farthest point of the box b.
Rational exact_squared_extent(const Box& b, const Point3& p) {
  Rational s = 0;
  const Rational* c[3] = {&p.x, &p.y, &p.z};
  for (int k = 0; k < 3; ++k) {
    const Rational lo = abs(Rational(b.lo[k]) - *c[k]), hi = abs(Rational(b.hi[k]) - *c[k]);
    s += std::max(lo, hi) * std::max(lo, hi);
  }
  return s;
}

}  // namespace

TEST_CASE("squared distance bounds of boxes enclose the exact squared distances", "[spatial][kdtree]") {
  testing::RandomPoints random(11);
  for (int i = 0; i < 2000; ++i) {
    const double scale = std::ldexp(1.0, int(random.integer(-40, 40)));
    const Point3 p = testing::RandomPoints::point(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
    Box b;
    for (int k = 0; k < 3; ++k) {
      const double x = random.uniform(-1, 1) * scale, w = random.uniform(0, 1) * scale;
      b.lo[k] = x;
      b.hi[k] = x + w;
    }
    const Box q = point_box(p);
    const double bound = squared_distance_lower_bound(b, q);
    CHECK(bound >= 0);
    CHECK(Rational(bound) <= exact_squared_gap(b, p));
    CHECK(Rational(squared_distance_upper_bound(b, q)) >= exact_squared_extent(b, p));
  }
  const Box zero{{0, 0, 0}, {0, 0, 0}};
  CHECK(squared_distance_lower_bound(zero, zero) == 0);
}

TEST_CASE("PointKdTree::visit_nearest_first: nondecreasing bounds, every point within the cut-off", "[spatial][kdtree]") {
  testing::RandomPoints random(5);
  const std::vector<Point3> points = random.sphere(500);
  const PointKdTree tree(points);
  for (int q = 0; q < 20; ++q) {
    const Point3 centre = testing::RandomPoints::point(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
    const Box query = point_box(centre);
    // Unlimited: every point once, bounds nondecreasing.
    std::vector<std::size_t> order;
    double last = 0;
    bool sorted = true;
    tree.visit_nearest_first(query, [&](std::size_t i) {
      const double b = squared_distance_lower_bound(point_box(points[i]), query);
      sorted = sorted && b >= last;
      last = b;
      order.push_back(i);
      return std::numeric_limits<double>::infinity();
    });
    CHECK(sorted);
    std::sort(order.begin(), order.end());
    CHECK(order.size() == points.size());
    CHECK(std::unique(order.begin(), order.end()) == order.end());
    // Cut-off after the 10th visit at its bound: every point exactly within it is visited.
    std::vector<bool> seen(points.size(), false);
    std::size_t count = 0;
    double cutoff = std::numeric_limits<double>::infinity();
    tree.visit_nearest_first(query, [&](std::size_t i) {
      seen[i] = true;
      if (++count == 10) cutoff = squared_distance_lower_bound(point_box(points[i]), query) + 0.01;
      return cutoff;
    });
    CHECK(count < points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
      if (squared_distance(points[i], centre) <= Rational(cutoff)) CHECK(seen[i]);
  }
}
