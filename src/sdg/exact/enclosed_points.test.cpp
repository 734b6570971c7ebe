#include "sdg/exact/enclosed_points.hpp"

#include "sdg/exact/angle_key.hpp"
#include "sdg/exact/angle_predicates.hpp"
#include "sdg/exact/angle_sum.hpp"
#include "sdg/exact/point_filters.hpp"
#include "sdg/testing/random_points.hpp"

#include <catch2/catch.hpp>

#include <vector>

using namespace sdg;

namespace {

bool same_box(const Box& a, const Box& b) {
  for (int k = 0; k < 3; ++k)
    if (a.lo[k] != b.lo[k] || a.hi[k] != b.hi[k]) return false;
  return true;
}

}  // namespace

TEST_CASE("the stored enclosures are the points' boxes, and the filters on them answer as on the points",
          "[exact][filters]") {
  testing::RandomPoints random(47);
  std::vector<Point3> points = random.blobs(30, 1);
  for (const Point3& p : testing::RandomPoints::grid(3, 3, 2)) points.push_back(p);  // exact doubles, collinear triples
  for (const Point3& p : random.collinear(4)) points.push_back(p);
  points.push_back({Rational(1, 3), Rational(2, 7), Rational(-5, 11)});  // not doubles: the boxes have width
  const EnclosedPoints enclosed(points);
  REQUIRE(enclosed.size() == points.size());
  for (std::size_t i = 0; i < points.size(); ++i) CHECK(same_box(enclosed.box(i), point_box(points[i])));
  const Box& third = enclosed.box(points.size() - 1);
  CHECK(third.lo[0] < third.hi[0]);
  auto pick = [&] { return std::size_t(random.integer(0, long(points.size()) - 1)); };
  int degenerate = 0;
  for (int n = 0; n < 3000; ++n) {
    const std::size_t a = pick(), b = pick(), c = pick(), d = pick();
    const bool on_line = collinear(points[a], points[b], points[c]);
    CHECK(collinear(enclosed, a, b, c) == on_line);
    degenerate += on_line;
    CHECK(closest_points_may_be_interior(enclosed.box(a), enclosed.box(b), enclosed.box(c), enclosed.box(d)) ==
          closest_points_may_be_interior(points[a], points[b], points[c], points[d]));
    if (on_line) continue;
    const TriangleProjectionFilter from_points(points[a], points[b], points[c]);
    const TriangleProjectionFilter from_boxes(enclosed.box(a), enclosed.box(b), enclosed.box(c));
    CHECK(from_boxes.certainly_outside(enclosed.box(d)) == from_points.certainly_outside(points[d]));
    const AngleKeyBounds x = angle_key_bounds_at(points[a], points[b], points[c]);
    const AngleKeyBounds y = angle_key_bounds_at(enclosed.box(a), enclosed.box(b), enclosed.box(c));
    CHECK((x.lo == y.lo && x.hi == y.hi));
    if (d == a || d == b || collinear(points[a], points[b], points[d])) continue;
    const ExactAngle u(points[a], points[b], points[c], points[d]), v(enclosed, a, b, c, d);
    CHECK((u.lo == v.lo && u.hi == v.hi));
  }
  CHECK(degenerate > 0);
}
