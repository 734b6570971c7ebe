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

TEST_CASE("Rule 13's scope: which edge pairs the bound judges (reading rule13_scope)", "[rule13][readings]") {
  // At point 0: one fan 1-3-4-5-2 (faces 013, 034, 045, 052) and a lone face 067 (a second fan).
  FaceSet faces(8);
  for (Face f : {Face{0, 1, 3}, Face{0, 3, 4}, Face{0, 4, 5}, Face{0, 2, 5}, Face{0, 6, 7}}) faces.add(f);
  auto scope = [](const std::string& value) {
    ReadingSet readings = ReadingSet::profile("paper");
    readings.set("rule13_scope", value);
    return Rule13Scope(readings);
  };
  const Rule13Scope every = scope("every_pair"), border = scope("border_pairs"), fan = scope("fan_border_pairs");
  CHECK(every.judges(faces, 0, 1, 3));     // an interior edge: judged only under every_pair
  CHECK_FALSE(border.judges(faces, 0, 1, 3));
  CHECK_FALSE(fan.judges(faces, 0, 1, 3));
  CHECK(border.judges(faces, 0, 1, 2));    // the fan's two border edges
  CHECK(fan.judges(faces, 0, 1, 2));
  CHECK(fan.judges(faces, 0, 2, 1));       // walked from either end
  CHECK(border.judges(faces, 0, 1, 6));    // border edges of two different fans
  CHECK_FALSE(fan.judges(faces, 0, 1, 6));
  CHECK_FALSE(fan.judges(faces, 0, 2, 7));
  CHECK(fan.judges(faces, 0, 6, 7));       // the lone face's own two border edges
}
