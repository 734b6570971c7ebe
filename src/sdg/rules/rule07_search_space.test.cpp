#include "sdg/rules/rule07_search_space.hpp"

#include <catch2/catch.hpp>

using namespace sdg;

TEST_CASE("Rule 7: the midpoint connection at least 45 degrees from e", "[rule07]") {
  const Params params;
  const Rule07 rule(params);
  // e = 0-1 along x, midpoint (1, 0, 0). e1 with midpoint (2, 1, 0): exactly 45° (passes, >=).
  std::vector<Point3> pts{{0, 0, 0}, {2, 0, 0}, {1, 1, 0}, {3, 1, 0}};
  CHECK(in_search_space(pts, {0, 1}, {2, 3}, rule));
  pts[2].x += Rational(1, 1000), pts[3].x += Rational(1, 1000);  // a hair ahead: below 45°
  CHECK_FALSE(in_search_space(pts, {0, 1}, {2, 3}, rule));
  pts[2].x = -1, pts[3].x = 1;  // midpoint (0, 1, 0): 135° from e's direction, smallest angle 45°
  CHECK(in_search_space(pts, {0, 1}, {2, 3}, rule));
  pts[2] = {0, 0, 1}, pts[3] = {2, 0, 1};  // straight above: 90°
  CHECK(in_search_space(pts, {0, 1}, {2, 3}, rule));
  pts[2] = {2, 0, 0}, pts[3] = {0, 0, 0};  // same midpoint: no direction
  CHECK_FALSE(in_search_space(pts, {0, 1}, {2, 3}, rule));
}
