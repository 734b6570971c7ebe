#include "sdg/rules/rule09_triangle_incidence.hpp"

#include <catch2/catch.hpp>

using namespace sdg;

TEST_CASE("Rule 9: a third triangle at an edge is refused, with the edge as witness", "[rule09]") {
  FaceSet faces(6);
  CHECK(rule09_triangle_incidence(faces, {0, 1, 2}).accepted);
  faces.add({0, 1, 2});
  CHECK(rule09_triangle_incidence(faces, {0, 1, 3}).accepted);  // the second face at 01
  faces.add({0, 1, 3});
  const Verdict v = rule09_triangle_incidence(faces, {0, 1, 4});
  CHECK_FALSE(v.accepted);
  CHECK(v.witness_kind == WitnessKind::kEdge);
  CHECK(v.witness == std::vector<std::size_t>{0, 1});
  CHECK(rule09_triangle_incidence(faces, {1, 2, 3}).accepted);  // 12, 13, 23 have at most one face
  faces.add({1, 2, 3});
  CHECK_FALSE(rule09_triangle_incidence(faces, {1, 2, 5}).accepted);  // 12 carries 012 and 123
}
