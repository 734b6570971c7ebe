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
    const std::optional<bool> filtered =
        in_search_space_filtered(SegmentEnclosure(pts[0], pts[1]), SegmentEnclosure(pts[2], pts[3]), rule);
    if (!filtered) continue;
    ++decided;
    CHECK(*filtered == in_search_space(pts, {0, 1}, {2, 3}, rule));
  }
  CHECK(decided > 2900);
  // The exact 45° case (v = (2, 2, 0), along = (2, 0, 0)) is left to the exact predicate.
  CHECK_FALSE(in_search_space_filtered(SegmentEnclosure({0, 0, 0}, {2, 0, 0}), SegmentEnclosure({1, 1, 0}, {3, 1, 0}),
                                       rule));
}
