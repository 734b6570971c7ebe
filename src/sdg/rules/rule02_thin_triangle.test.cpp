#include "sdg/rules/rule02_thin_triangle.hpp"

#include "sdg/testing/random_points.hpp"
#include "sdg/testing/test_sets.hpp"

#include <catch2/catch.hpp>

using namespace sdg;

namespace {

Rational q(long p, long d = 1) { return Rational(p, d); }

bool thin(const Point3& a, const Point3& b, const Point3& p, const Params& params = {}) {
  const Rule02 rule(params);
  const bool result = makes_thin_triangle(a, b, p, rule);
  CHECK(makes_thin_triangle(b, a, p, rule) == result);
  return result;
}

}  // namespace

TEST_CASE("Rule 2: a point close beside the middle of the edge rejects it", "[rule02]") {
  CHECK(thin({0, 0, 0}, {2, 0, 0}, {1, q(1, 10), 0}));
  CHECK(thin({0, 0, 0}, {2, 0, 0}, {1, 0, 0}));  // on the segment: angle 0°
}

TEST_CASE("Rule 2: a point far beyond an end point on the same line does not count", "[rule02]") {
  CHECK_FALSE(thin({0, 0, 0}, {2, 0, 0}, {10, 0, 0}));
  CHECK_FALSE(thin({0, 0, 0}, {2, 0, 0}, {3, q(1, 100), 0}));  // beyond b, tiny angle at a, but not beside
  CHECK_FALSE(thin({0, 0, 0}, {2, 0, 0}, {2, q(1, 100), 0}));  // exactly 90° at b: not beside
  CHECK_FALSE(thin({0, 0, 0}, {2, 0, 0}, {0, 0, 0}));          // an end point is not p
}

TEST_CASE("Rule 2: a point well beside the edge passes", "[rule02]") {
  CHECK_FALSE(thin({0, 0, 0}, {2, 0, 0}, {1, 1, 0}));
}

TEST_CASE("Rule 2 at its threshold: an angle equal to thin_triangle_anglemin passes", "[rule02]") {
  Params params;
  params.thin_triangle_anglemin = 45;
  CHECK_FALSE(thin({0, 0, 0}, {2, 0, 0}, {1, 1, 0}, params));        // exactly 45° at a and at b
  CHECK(thin({0, 0, 0}, {2, 0, 0}, {1, q(999, 1000), 0}, params));  // just below
  CHECK(thin({0, 0, 0}, {3, 0, 0}, {1, 1, 0}, params));             // 45° at a, atan(1/2) at b
  // The default 10°: tan 10° ≈ 0.176327
  CHECK(thin({0, 0, 0}, {2, 0, 0}, {1, q(176, 1000), 0}));
  CHECK_FALSE(thin({0, 0, 0}, {2, 0, 0}, {1, q(177, 1000), 0}));
}

TEST_CASE("Rule 2: the indexed form returns the brute form's witness", "[rule02]") {
  testing::RandomPoints random(11);
  const PointSet set = testing::point_set(random.sphere(600), "sphere");
  for (const Rational& theta : {Rational(10), Rational(30), Rational(90)}) {
    Params params;
    params.thin_triangle_anglemin = theta;
    const Rule02 rule(params);
    const PointKdTree index(set.points);
    int rejected = 0;
    for (int i = 0; i < 500; ++i) {
      const std::size_t a = std::size_t(random.integer(0, long(set.size()) - 1));
      const std::size_t b = std::size_t(random.integer(0, long(set.size()) - 1));
      if (a == b) continue;
      const Verdict brute = rule02_thin_triangle_brute(set.points, edge_key(a, b), rule);
      const Verdict indexed = rule02_thin_triangle_indexed(set.points, edge_key(a, b), rule, index);
      REQUIRE(brute.accepted == indexed.accepted);
      REQUIRE(brute.witness == indexed.witness);
      rejected += brute.accepted ? 0 : 1;
    }
    CHECK(rejected > 20);
  }
}
