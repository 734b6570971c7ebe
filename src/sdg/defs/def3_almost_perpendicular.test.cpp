#include "sdg/defs/def3_almost_perpendicular.hpp"

#include <catch2/catch.hpp>

using namespace sdg;

namespace {
// (1,1,0) and (1,0,1) enclose exactly 60°; a hair moves the angle either way.
const Rational kHair(1, 1000000000);
}  // namespace

TEST_CASE("Definition 3: the smaller angle must exceed 60 degrees, strictly", "[def3]") {
  const Params params;
  const Def3 def(params);
  CHECK(almost_perpendicular({1, 0, 0}, {0, 1, 0}, def));          // 90°
  CHECK(almost_perpendicular({1, 0, 0}, {1, 10, 0}, def));         // 84°
  CHECK_FALSE(almost_perpendicular({1, 1, 0}, {1, 0, 1}, def));    // exactly 60°: not "exceeds"
  CHECK_FALSE(almost_perpendicular({1, 1, 0}, {-1, 0, -1}, def));  // exactly 120°: smaller angle 60°
  // Just beyond 60° / just below 120°: (1,1,0) against (1, −hair, 1) is a bit more than 60°.
  CHECK(almost_perpendicular({1, 1, 0}, {1, -kHair, 1}, def));
  CHECK(almost_perpendicular({1, 1, 0}, {-1, kHair, -1}, def));
  CHECK_FALSE(almost_perpendicular({1, 1, 0}, {1, kHair, 1}, def));  // a bit less than 60°
  CHECK_FALSE(almost_perpendicular({1, 0, 0}, {1, 0, 0}, def));      // 0°
  CHECK_FALSE(almost_perpendicular({1, 0, 0}, {-3, 0, 0}, def));     // 180°
  CHECK_FALSE(almost_perpendicular({0, 0, 0}, {0, 1, 0}, def));      // zero vector
}
