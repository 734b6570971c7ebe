#include "sdg/rules/rule06_quadrilateral.hpp"

#include <catch2/catch.hpp>

using namespace sdg;

TEST_CASE("Rule 6: no edge at an end point closer than quadri_edge_anglemin, existing edges valid", "[rule06]") {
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
