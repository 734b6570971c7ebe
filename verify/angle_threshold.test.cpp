// Exact angle-against-threshold at and around thresholds with rational and
// irrational cos² (angle_threshold.hpp).
#include "angle_threshold.hpp"

#include <catch2/catch.hpp>

using sdg::verify::Rational;
using sdg::verify::ratio;
using sdg::verify::ExactVector;
using sdg::verify::AngleThreshold;
using sdg::verify::compare_angles;

namespace {
Rational canonical(const char* text) {
  Rational q(text);
  q.canonicalize();
  return q;
}
ExactVector v(Rational x, Rational y, Rational z = 0) { return {x, y, z}; }
}  // namespace

TEST_CASE("angles equal to a Niven threshold compare as ties") {
  CHECK(AngleThreshold(45).compare(v(1, 0), v(1, 1)) == 0);
  CHECK(AngleThreshold(90).compare(v(1, 0), v(0, 5)) == 0);
  CHECK(AngleThreshold(135).compare(v(1, 0), v(-1, 1)) == 0);
  CHECK(AngleThreshold(180).compare(v(1, 0), v(-2, 0)) == 0);
  CHECK(AngleThreshold(0).compare(v(1, 0), v(3, 0)) == 0);
  CHECK(AngleThreshold(60).has_rational_squared_cosine());
  CHECK_FALSE(AngleThreshold(10).has_rational_squared_cosine());
}

TEST_CASE("angles just around a rational-cos² threshold are ordered") {
  // 60°: cos² = 1/4; the vector (1, y) makes angle 60° with (1, 0) when y = √3.
  CHECK(AngleThreshold(60).compare(v(1, 0), v(1, ratio(17320508, 10000000))) < 0);
  CHECK(AngleThreshold(60).compare(v(1, 0), v(1, ratio(17320509, 10000000))) > 0);
  CHECK(AngleThreshold(90).compare(v(1, 0), v(ratio(-1, 1000000), 1)) > 0);
  CHECK(AngleThreshold(90).compare(v(1, 0), v(ratio(1, 1000000), 1)) < 0);
}

TEST_CASE("angles just around 10 degrees are decided exactly") {
  // tan 10° = 0.17632698070846497347...
  const AngleThreshold ten(10);
  CHECK(ten.compare(v(1, 0), v(1, ratio(176326980708464, 1000000000000000))) < 0);
  CHECK(ten.compare(v(1, 0), v(1, ratio(176326980708465, 1000000000000000))) > 0);
  // far below, far above, obtuse, opposite
  CHECK(ten.compare(v(1, 0), v(1, ratio(1, 100))) < 0);
  CHECK(ten.compare(v(1, 0), v(0, 1)) > 0);
  CHECK(ten.compare(v(1, 0), v(-1, 1)) > 0);
  CHECK(ten.compare(v(1, 0), v(1, 0)) < 0);
}

TEST_CASE("angles around 170 and 12.5 degrees need refinement and are decided") {
  // tan 170° = −0.17632698070846497347...: vector (−1, 0.1763269807084649...)
  const AngleThreshold t170(170);
  CHECK(t170.compare(v(1, 0), v(-1, ratio(176326980708464, 1000000000000000))) > 0);
  CHECK(t170.compare(v(1, 0), v(-1, ratio(176326980708465, 1000000000000000))) < 0);
  // tan 12.5° = 0.2216946626429399015774175351629076...; rationals 1e-30 apart force precision doubling
  const AngleThreshold t125(ratio(25, 2));
  CHECK(t125.compare(v(1, 0), v(1, canonical("2216946626429399015774175351629/10000000000000000000000000000000"))) < 0);
  CHECK(t125.compare(v(1, 0), v(1, canonical("2216946626429399015774175351630/10000000000000000000000000000000"))) > 0);
}

TEST_CASE("angle against angle, with ties") {
  CHECK(compare_angles(v(1, 0), v(1, 1), v(0, 1), v(3, 3)) == 0);
  CHECK(compare_angles(v(1, 0), v(1, 1), v(1, 0), v(0, 1)) < 0);
  CHECK(compare_angles(v(1, 0), v(-1, 1), v(1, 0), v(0, 1)) > 0);
  CHECK(compare_angles(v(1, 0), v(-1, 0), v(1, 0), v(-1, ratio(1, 1000))) > 0);
}

TEST_CASE("thresholds outside [0, 180] are refused") {
  CHECK_THROWS_AS(AngleThreshold(-1), std::invalid_argument);
  CHECK_THROWS_AS(AngleThreshold(181), std::invalid_argument);
}
