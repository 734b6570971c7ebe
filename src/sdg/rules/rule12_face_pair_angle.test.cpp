#include "sdg/rules/rule12_face_pair_angle.hpp"

#include <catch2/catch.hpp>

using namespace sdg;

TEST_CASE("Rule 12: a fold-over is refused, flat and 60° pass", "[rule12]") {
  // Face 0 1 2 in z = 0; candidates 0 1 k share the edge 01.
  const std::vector<Point3> pts = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0},
                                   {0, -1, 0},                       // 3: flat continuation, 180°
                                   {0, 1, 1},                        // 4: 45°
                                   {0, -1, 1},                       // 5: 135°
                                   {0, 1, Rational(1, 10)}};         // 6: a fold-over, ~6°
  FaceSet faces(pts.size());
  faces.add({0, 1, 2});
  const AngleThreshold sixty(60);
  CHECK(rule12_face_pair_angle(pts, faces, {0, 1, 3}, sixty).accepted);
  CHECK(rule12_face_pair_angle(pts, faces, {0, 1, 5}, sixty).accepted);
  const Verdict fold = rule12_face_pair_angle(pts, faces, {0, 1, 6}, sixty);
  CHECK_FALSE(fold.accepted);
  CHECK(fold.witness_kind == WitnessKind::kFace);
  CHECK(fold.witness == std::vector<std::size_t>{0, 1, 2});
  CHECK_FALSE(rule12_face_pair_angle(pts, faces, {0, 1, 4}, sixty).accepted);
  CHECK(rule12_face_pair_angle(pts, faces, {0, 1, 4}, AngleThreshold(45)).accepted);  // exactly 45°: not less
  CHECK(rule12_face_pair_angle(pts, faces, {0, 3, 4}, sixty).accepted);  // no common edge with 012
}
