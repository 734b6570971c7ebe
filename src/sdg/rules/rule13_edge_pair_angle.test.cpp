#include "sdg/rules/rule13_edge_pair_angle.hpp"

#include <catch2/catch.hpp>

using namespace sdg;

TEST_CASE("Rule 13: the enclosed angle must not exceed edgepair_anglemax", "[rule13]") {
  // At p = point 0: (1,0,1) and (−1,−1,0) enclose exactly 120°, (1,0,1) and (1,1,0) 60°.
  const std::vector<Point3> pts = {{0, 0, 0}, {1, 0, 1}, {-1, -1, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, Rational(1, 1000), 0}};
  const AngleThreshold a120(120), a180(180);
  CHECK(rule13_edge_pair_angle(pts, 0, 1, 2, a120).accepted);     // exactly 120°
  CHECK(rule13_edge_pair_angle(pts, 0, 1, 3, a120).accepted);     // 60°
  CHECK_FALSE(rule13_edge_pair_angle(pts, 0, 3, 5, a120).accepted);  // ~135°
  CHECK(rule13_edge_pair_angle(pts, 0, 3, 5, a180).accepted);     // 180° disables the rule
  CHECK(rule13_edge_pair_angle(pts, 0, 4, 1, a180).accepted);
}
