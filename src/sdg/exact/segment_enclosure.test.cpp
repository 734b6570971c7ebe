#include "sdg/exact/segment_enclosure.hpp"

#include "sdg/testing/random_points.hpp"

#include <catch2/catch.hpp>

#include <vector>

using namespace sdg;

namespace {

// low <= angle(u, v) <= 180° − low for a threshold with rational cos²
// (low <= 90°), in plain rationals: d <= 0 or d² <= cos²·N; d >= 0 or d² <= cos²·N.
bool plain_in_band(const Vector3& u, const Vector3& v, const Rational& cos_squared) {
  const Rational d = dot(u, v), n = dot(u, u) * dot(v, v);
  return (sgn(d) <= 0 || d * d <= cos_squared * n) && (sgn(d) >= 0 || d * d <= cos_squared * n);
}

}  // namespace

TEST_CASE("the segment filters, when they decide, agree with the plain rational band test", "[exact][segment]") {
  testing::RandomPoints random(23);
  std::vector<Point3> points = random.blobs(50, 2);
  for (const Point3& p : testing::RandomPoints::grid(3, 3, 3)) points.push_back(p);  // 45°, 60°, 90° exactly
  struct Band {
    Rational degrees, cos_squared;
  };
  for (const Band& band : {Band{45, Rational(1, 2)}, Band{60, Rational(1, 4)}, Band{30, Rational(3, 4)}}) {
    const AngleThreshold low(band.degrees), high(180 - band.degrees);
    std::size_t decided = 0, undecided = 0;
    for (int i = 0; i < 3000; ++i) {
      const auto pick = [&] { return std::size_t(random.integer(0, long(points.size()) - 1)); };
      const std::size_t a = pick(), b = pick(), c = pick(), d = pick();
      const SegmentEnclosure e(points[a], points[b]), f(points[c], points[d]);
      const Vector3 u = points[b] - points[a], v = points[d] - points[c];
      const Vector3 offset = (points[c] - points[a]) + (points[d] - points[b]);  // (c + d) − (a + b)
      if (const auto in = direction_angle_in_band(e, f, low, high)) {
        ++decided;
        REQUIRE_FALSE(is_zero(u));
        REQUIRE_FALSE(is_zero(v));
        CHECK(*in == plain_in_band(u, v, band.cos_squared));
      } else {
        ++undecided;
      }
      if (const auto in = midpoint_offset_angle_in_band(e, f, low, high)) {
        REQUIRE_FALSE(is_zero(offset));
        CHECK(*in == plain_in_band(offset, u, band.cos_squared));
      }
    }
    CHECK(decided > 1500);
    CHECK(undecided > 50);  // zero vectors (a == b) and the grid's exact boundary angles
  }
  // A zero direction is never decided.
  const Point3 o{0, 0, 0};
  CHECK_FALSE(direction_angle_in_band(SegmentEnclosure(o, o), SegmentEnclosure(o, {1, 0, 0}), AngleThreshold(45),
                                      AngleThreshold(135)));
}
