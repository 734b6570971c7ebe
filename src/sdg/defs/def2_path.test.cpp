#include "sdg/defs/def2_path.hpp"

#include <catch2/catch.hpp>

using namespace sdg;

TEST_CASE("Definition 2: the angle test is inclusive at path_classifier_anglemin", "[def2]") {
  Params params;
  params.path_classifier_anglemin = 135;
  const Def2 def(params);
  CHECK(path_angle_holds({-1, 0, 0}, {0, 0, 0}, {1, 1, 0}, def));                   // exactly 135°
  CHECK_FALSE(path_angle_holds({-1, 0, 0}, {0, 0, 0}, {1, Rational(1001, 1000), 0}, def));
  const Def2 paper{Params{}};
  CHECK(path_angle_holds({-1, 0, 0}, {0, 0, 0}, {1, 0, 0}, paper));                 // straight
  CHECK(path_angle_holds({-1, 0, 0}, {0, 0, 0}, {1, Rational(176, 1000), 0}, paper));   // ≈ 170.02°
  CHECK_FALSE(path_angle_holds({-1, 0, 0}, {0, 0, 0}, {1, Rational(177, 1000), 0}, paper));  // ≈ 169.96°
}
