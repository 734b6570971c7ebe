#include "sdg/rules/rule06_quadrilateral.hpp"
#include "sdg/rules/rule07_search_space.hpp"
#include "sdg/rules/rule08_object.hpp"

#include <catch2/catch.hpp>

using namespace sdg;

TEST_CASE("Rule 6: no edge at an end point closer than quadri_edge_anglemin; existing edges valid", "[rule06]") {
  Params params;
  params.quadri_edge_anglemin = 45;  // a rational cos² for an exact boundary test
  const Rule06 rule(params);
  // New edge 0-1 along x from the origin; an edge 0-2 at exactly 45°, then at a hair less.
  std::vector<Point3> pts{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {5, 5, 5}};
  Sdg g(4);
  g.add_edge(0, 2, 5);
  CHECK(rule06_quadrilateral(pts, g, {0, 1}, rule).accepted);  // 45° is not smaller
  pts[2].y = Rational(999999, 1000000);
  const Verdict v = rule06_quadrilateral(pts, g, {0, 1}, rule);
  CHECK_FALSE(v.accepted);
  CHECK(v.witness == std::vector<std::size_t>{0, 2});
  // At the other end point: edge 1-3 almost along 1→0.
  pts[2].y = 1;
  pts[3] = {-5, Rational(1, 10), 0};
  g.add_edge(1, 3, 5);
  const Verdict w = rule06_quadrilateral(pts, g, {0, 1}, rule);
  CHECK_FALSE(w.accepted);
  CHECK(w.witness == std::vector<std::size_t>{1, 3});
  g.add_edge(0, 1, 5);
  CHECK(rule06_quadrilateral(pts, g, {0, 1}, rule).accepted);  // already there: valid by default
}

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

TEST_CASE("Rule 8: no edge between objects or between rings separated in Step 4", "[rule08]") {
  Features f;
  f.rings.push_back({{0, 1, 2}, {0, 0, 1}, {0, 0, 0}});
  f.rings.push_back({{3, 4, 5}, {0, 0, 1}, {0, 0, 0}});
  f.rings.push_back({{6, 7, 8}, {0, 0, 1}, {0, 0, 0}});
  const FeatureIndex index(f, 10);
  Rule08 rule{{0, 0, 0, 0, 0, 0, 0, 0, 0, 9}, {{0, 1}}, &index};
  const Verdict objects = rule08_object(rule, {0, 9});
  CHECK_FALSE(objects.accepted);
  CHECK(objects.witness_kind == "objects");
  CHECK(objects.witness == std::vector<std::size_t>{0, 9});
  const Verdict rings = rule08_object(rule, {2, 4});
  CHECK_FALSE(rings.accepted);
  CHECK(rings.witness_kind == "rings");
  CHECK(rings.witness == std::vector<std::size_t>{0, 1, 2, 3, 4, 5});
  CHECK(rule08_object(rule, {2, 6}).accepted);  // rings 0 and 2 were not separated
  CHECK(rule08_object(rule, {0, 1}).accepted);  // along a ring
}
