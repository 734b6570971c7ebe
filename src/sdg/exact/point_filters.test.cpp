#include "sdg/exact/point_filters.hpp"

#include "sdg/testing/random_points.hpp"

#include <catch2/catch.hpp>

#include <vector>

using namespace sdg;

namespace {

std::vector<Point3> test_points() {
  testing::RandomPoints random(41);
  std::vector<Point3> points = random.blobs(40, 1);
  for (const Point3& p : testing::RandomPoints::grid(3, 3, 2)) points.push_back(p);  // parallel, right angles, on edges
  for (const Point3& p : random.collinear(4)) points.push_back(p);
  return points;
}

}  // namespace

TEST_CASE("the point filters say 'certainly not' only when the plain rational test says not", "[exact][filters]") {
  const std::vector<Point3> points = test_points();
  testing::RandomPoints random(43);
  auto pick = [&] { return std::size_t(random.integer(0, long(points.size()) - 1)); };
  std::size_t ruled_out[3] = {0, 0, 0}, kept[3] = {0, 0, 0};
  std::size_t certainly_interior = 0;
  for (int i = 0; i < 5000; ++i) {
    const Point3 &a = points[pick()], &b = points[pick()], &c = points[pick()], &d = points[pick()];
    // Rule 1: the closest points strictly inside both segments (non-parallel lines).
    {
      const Vector3 u = b - a, v = d - c, w = a - c;
      const Rational uu = dot(u, u), uv = dot(u, v), vv = dot(v, v), uw = dot(u, w), vw = dot(v, w);
      const Rational denom = uu * vv - uv * uv, s_num = uv * vw - vv * uw, t_num = uu * vw - uv * uw;
      const bool interior = denom == 0 || (s_num > 0 && s_num < denom && t_num > 0 && t_num < denom);
      const bool may = closest_points_may_be_interior(a, b, c, d);
      if (!may) CHECK_FALSE(interior);
      (may ? kept : ruled_out)[0]++;
      const ClosestPoints known = closest_points_interior(point_box(a), point_box(b), point_box(c), point_box(d));
      CHECK((known == ClosestPoints::kNotInterior) == !may);
      if (known == ClosestPoints::kInterior) {
        CHECK(denom > 0);
        CHECK((s_num > 0 && s_num < denom && t_num > 0 && t_num < denom));
        ++certainly_interior;
      }
    }
    // Rule 2: p = c beside the segment ab (both angles at a and b below 90°).
    {
      const bool beside = dot(b - a, c - a) > 0 && dot(a - b, c - b) > 0;
      const BesideSegmentFilter filter = beside_segment_filter(a, b, c);
      const bool may = filter.possible;
      if (!may) CHECK_FALSE(beside);
      if (filter.certain_at_a) CHECK(dot(b - a, c - a) > 0);
      if (filter.certain_at_b) CHECK(dot(a - b, c - b) > 0);
      (may ? kept : ruled_out)[1]++;
    }
    // Rule 11: the projection of d strictly outside the triangle abc (beyond an edge).
    {
      const Vector3 n = cross(b - a, c - a);
      const Point3* corner[3] = {&a, &b, &c};
      bool outside = false;
      for (int k = 0; k < 3; ++k) {
        const Point3 &x = *corner[k], &y = *corner[(k + 1) % 3];
        if (dot(cross(y - x, d - x), n) < 0) outside = true;
      }
      const bool certain = TriangleProjectionFilter(a, b, c).certainly_outside(d);
      if (certain) CHECK(outside);
      (certain ? ruled_out : kept)[2]++;
    }
  }
  for (int k = 0; k < 3; ++k) {
    CHECK(ruled_out[k] > 500);  // the filters do rule out
    CHECK(kept[k] > 100);
  }
  CHECK(certainly_interior > 50);  // the certain yes of Rule 1's filter happens
}
