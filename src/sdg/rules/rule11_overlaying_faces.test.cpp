#include "sdg/rules/rule11_overlaying_faces.hpp"

#include "sdg/core/face_set.hpp"
#include "sdg/testing/random_points.hpp"

#include <catch2/catch.hpp>

using namespace sdg;

TEST_CASE("Rule 11: a point just above a candidate face refuses it", "[rule11]") {
  const Params params;
  const Rule11 rule(params);
  const Point3 a{0, 0, 0}, b{4, 0, 0}, c{0, 4, 0};
  CHECK(overlays_face(a, b, c, {1, 1, Rational(1, 100)}, rule));   // just above
  CHECK(overlays_face(a, b, c, {1, 1, Rational(-1, 100)}, rule));  // just below
  CHECK(overlays_face(a, b, c, {1, 1, 0}, rule));                  // in the face: 0°
  CHECK(overlays_face(a, b, c, {2, 0, 0}, rule));                  // on the edge ab
  CHECK_FALSE(overlays_face(a, b, c, {1, 1, 5}, rule));            // high above: all angles > 45°
  CHECK_FALSE(overlays_face(a, b, c, {5, 5, Rational(1, 100)}, rule));  // projects outside
  CHECK_FALSE(overlays_face(a, b, c, a, rule));                    // corners are not p
  // At the threshold: (1,2) is 2 from ab, 1 from ac, 1/√2 from bc; at height 2 the angle at ab
  // is exactly 45° (not > 45°), a hair higher every angle exceeds 45°.
  CHECK(overlays_face(a, b, c, {1, 2, 2}, rule));
  CHECK_FALSE(overlays_face(a, b, c, {1, 2, Rational(2000001, 1000000)}, rule));
}

TEST_CASE("Rule 11: indexed equals brute", "[rule11]") {
  testing::RandomPoints random(11);
  std::vector<Point3> pts;
  for (int i = 0; i < 300; ++i) pts.push_back(random.point(random.uniform(0, 1), random.uniform(0, 1), random.uniform(0, 0.2)));
  const PointKdTree kd(pts);
  const EnclosedPoints enclosed(pts);
  const Params params;
  const Rule11 rule(params);
  int refused = 0;
  for (std::size_t i = 0; i + 2 < 150; i += 3) {
    const Face f = canonical_face(i, i + 1, i + 2);
    if (is_zero(cross(pts[f[1]] - pts[f[0]], pts[f[2]] - pts[f[0]]))) continue;
    const Verdict b = rule11_overlaying_faces_brute(enclosed, f, rule);
    const Verdict x = rule11_overlaying_faces_indexed(enclosed, f, rule, kd);
    CHECK(b.accepted == x.accepted);
    CHECK(b.witness == x.witness);
    refused += b.accepted ? 0 : 1;
  }
  CHECK(refused > 0);
}
