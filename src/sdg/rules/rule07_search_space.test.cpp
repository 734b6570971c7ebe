#include "sdg/rules/rule07_search_space.hpp"

#include <catch2/catch.hpp>

#include <random>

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

TEST_CASE("Rule 7 filtered: whenever the intervals decide, they agree with the exact test", "[rule07]") {
  const Params params;
  const Rule07 rule(params);
  std::mt19937_64 engine(7);
  auto coordinate = [&] { return Rational(long(engine() % 2001) - 1000, 100); };
  std::size_t decided = 0;
  for (int i = 0; i < 3000; ++i) {
    std::vector<Point3> pts;
    for (int k = 0; k < 4; ++k) pts.push_back({coordinate(), coordinate(), coordinate()});
    auto iv = [&](std::size_t k) { return interval_of(pts[k]); };
    const IntervalVector3 s_e{iv(0).x + iv(1).x, iv(0).y + iv(1).y, iv(0).z + iv(1).z};
    const IntervalVector3 s_e1{iv(2).x + iv(3).x, iv(2).y + iv(3).y, iv(2).z + iv(3).z};
    const std::optional<bool> filtered = in_search_space_filtered(s_e1 - s_e, iv(1) - iv(0), rule);
    if (!filtered) continue;
    ++decided;
    CHECK(*filtered == in_search_space(pts, {0, 1}, {2, 3}, rule));
  }
  CHECK(decided > 2900);
  // The exact 45° case of the first test (v = (4, 2, 0) − (2, 0, 0)) is left to the exact predicate.
  CHECK_FALSE(in_search_space_filtered(interval_of(Vector3{2, 2, 0}), interval_of(Vector3{2, 0, 0}), rule));
}
