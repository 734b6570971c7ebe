#include "sdg/exact/turn_predicate.hpp"

#include "sdg/exact/angle_filter.hpp"
#include "sdg/testing/random_points.hpp"

#include <catch2/catch.hpp>

#include <vector>

using namespace sdg;

TEST_CASE("turns_agree is (e1 × e2)·(e1 × e3) > 0, filtered or not", "[exact][turn]") {
  testing::RandomPoints random(13);
  std::vector<Point3> points = random.sphere(40);
  for (const Point3& p : testing::RandomPoints::grid(3, 3, 2)) points.push_back(p);  // coplanar: product 0
  for (const Point3& p : random.collinear(5)) points.push_back(p);                   // e1 × e2 = 0
  const std::vector<Box> boxes = point_boxes(points);
  std::size_t yes = 0, no = 0, zero = 0;
  for (int i = 0; i < 6000; ++i) {
    const auto pick = [&] { return std::size_t(random.integer(0, long(points.size()) - 1)); };
    const std::size_t p0 = pick(), p1 = pick(), p2 = pick(), p3 = pick();
    const Vector3 e1 = points[p1] - points[p0], e2 = points[p2] - points[p1], e3 = points[p3] - points[p2];
    const Rational plain = dot(cross(e1, e2), cross(e1, e3));
    const bool expected = plain > 0;
    CHECK(turns_agree(points[p0], points[p1], points[p2], points[p3]) == expected);
    CHECK(turns_agree(points, boxes, p0, p1, p2, p3) == expected);
    (plain > 0 ? yes : plain < 0 ? no : zero)++;
  }
  CHECK(yes > 500);
  CHECK(no > 500);
  CHECK(zero > 100);
}
