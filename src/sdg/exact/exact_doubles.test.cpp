#include "sdg/exact/exact_doubles.hpp"

#include <catch2/catch.hpp>

#include <string>

namespace {

sdg::Rational q(const std::string& s) {
  sdg::Rational r(s);
  r.canonicalize();
  return r;
}

}  // namespace

TEST_CASE("exact_double_images: decimals times the common denominator of all coordinates") {
  // Denominators 2, 10^3 / gcd, 5 (reduced): the common one is 1000.
  const std::vector<sdg::Point3> points = {{q("1/2"), q("-3/1000"), q("0")}, {q("7/5"), q("123/8"), q("-2")}};
  const auto images = exact_double_images(points);
  REQUIRE(images);
  CHECK((*images)[0] == std::array<double, 3>{500, -3, 0});
  CHECK((*images)[1] == std::array<double, 3>{1400, 15375, -2000});
}

TEST_CASE("exact_double_images: coordinates that are doubles themselves when the scaled integers are too large") {
  // 2^60 times the common denominator 3 exceeds 2^53: no integer scaling,
  // but 2^60 and 1/4 are doubles, and 1/3 is not.
  const std::vector<sdg::Point3> doubles = {{q("1152921504606846976"), q("1/4"), q("0")}};
  const auto images = exact_double_images(doubles);
  REQUIRE(images);
  CHECK((*images)[0] == std::array<double, 3>{1152921504606846976.0, 0.25, 0});
  const std::vector<sdg::Point3> neither = {{q("1152921504606846976"), q("1/3"), q("0")}};
  CHECK_FALSE(exact_double_images(neither));
}

TEST_CASE("exact_double_images: a common denominator beyond 64 bits falls back to the general route") {
  // Denominators 3^40 and 2^63: their lcm needs 127 bits; the coordinates are
  // not doubles (1/3^40), so there is no image.
  const std::vector<sdg::Point3> points = {{q("1/12157665459056928801"), q("1/9223372036854775808"), q("0")}};
  CHECK_FALSE(exact_double_images(points));
  // 2^-63, 2^-2 and 1: the common denominator 2^63 fits in 64 bits, but
  // 2^-2 · 2^63 = 2^61 is not below 2^53; every coordinate is a double, so
  // the images are the coordinates themselves.
  const std::vector<sdg::Point3> powers = {{q("1/9223372036854775808"), q("1/4"), q("1")}};
  const auto images = exact_double_images(powers);
  REQUIRE(images);
  CHECK((*images)[0] == std::array<double, 3>{0x1p-63, 0.25, 1});
}
