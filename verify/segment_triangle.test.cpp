// The checker's orientation determinants and segment–triangle predicates
// (orientation.hpp, segment_triangle.hpp): the integer fallback agrees with the
// rational determinant where the interval filter cannot decide, and hand-made
// contacts (crossing, touching at a corner or a side, coplanar overlap,
// collinear sides, leaving a corner along a side) are decided as drawn.
#include "segment_triangle.hpp"
#include "sdg/io/decimal.hpp"

#include <catch2/catch.hpp>
#include <rapidcheck.h>
#include <rapidcheck/catch.h>

using namespace sdg::verify;

namespace {

ExactPoint pt(const char* x, const char* y, const char* z) {
  return {*sdg::parse_decimal(x), *sdg::parse_decimal(y), *sdg::parse_decimal(z)};
}

// Runs f(orientation) on `points` under the rounding guard the predicates need.
template <class F>
auto with_orientation(const std::vector<ExactPoint>& points, F f) {
  const Orientation o(points);
  CGAL::Protect_FPU_rounding<true> upward;
  return f(o);
}

int rational_orient3(const ExactPoint& p, const ExactPoint& q, const ExactPoint& r, const ExactPoint& s) {
  return sgn(dot(q - p, cross(r - p, s - p)));
}

}  // namespace

TEST_CASE("orient3 and orient2 agree with the rational determinant on coplanar-heavy decimals") {
  rc::prop("signs agree", [] {
    // Tenths: coplanar and collinear quadruples are frequent and no double is exact.
    auto coordinate = [] { return ratio(*rc::gen::inRange(-3, 4), 10); };
    std::vector<ExactPoint> p;
    for (int i = 0; i < 4; ++i) p.push_back({coordinate(), coordinate(), *rc::gen::arbitrary<bool>() ? 0 : coordinate()});
    const int exact3 = rational_orient3(p[0], p[1], p[2], p[3]);
    const ExactVector n = cross(p[1] - p[0], p[2] - p[0]);  // n.x is the orientation in (y, z), etc.
    const auto [got3, got2x, got2y, got2z] = with_orientation(p, [](const Orientation& o) {
      return std::make_tuple(o.orient3(0, 1, 2, 3), o.orient2(0, 0, 1, 2), o.orient2(1, 0, 1, 2), o.orient2(2, 0, 1, 2));
    });
    RC_ASSERT(got3 == exact3);
    RC_ASSERT(got2x == sgn(n.x));
    RC_ASSERT(got2y == sgn(n.y));
    RC_ASSERT(got2z == sgn(n.z));
    RC_TAG(exact3 == 0 ? "coplanar" : "not coplanar");
  });
}

TEST_CASE("segment against triangle: crossing and touching and coplanar and collinear") {
  // Triangle 0 1 2 in z = 0; segment end points 3, 4 vary.
  auto meets = [](const ExactPoint& p, const ExactPoint& q) {
    const std::vector<ExactPoint> v = {pt("0", "0", "0"), pt("1", "0", "0"), pt("0", "1", "0"), p, q};
    return with_orientation(v, [](const Orientation& o) { return segment_meets_triangle(o, 3, 4, 0, 1, 2); });
  };
  CHECK(meets(pt("0.2", "0.2", "-1"), pt("0.2", "0.2", "1")));      // through the inside
  CHECK(meets(pt("0.5", "0.5", "-1"), pt("0.5", "0.5", "1")));      // through the hypotenuse
  CHECK(meets(pt("0", "0", "-1"), pt("0", "0", "1")));              // through a corner
  CHECK(meets(pt("0.1", "0.1", "0"), pt("0.1", "0.1", "1")));       // ends on the inside
  CHECK_FALSE(meets(pt("0.6", "0.6", "-1"), pt("0.6", "0.6", "1"))); // beside the hypotenuse
  CHECK_FALSE(meets(pt("0.1", "0.1", "0.1"), pt("0.2", "0.2", "1"))); // above
  CHECK(meets(pt("-1", "0.3", "0"), pt("2", "0.3", "0")));          // coplanar, across
  CHECK(meets(pt("0.1", "0.1", "0"), pt("0.2", "0.1", "0")));       // coplanar, inside
  CHECK(meets(pt("-1", "0", "0"), pt("-0.5", "0", "0")) == false);  // collinear with a side, before it
  CHECK(meets(pt("-1", "0", "0"), pt("0", "0", "0")));              // collinear, touching the corner
  CHECK(meets(pt("1", "-1", "0"), pt("1", "1", "0")));              // coplanar, touching corner 1
  CHECK_FALSE(meets(pt("0.6", "0.5", "0"), pt("2", "0.5", "0")));   // coplanar, beside the hypotenuse
  CHECK(meets(pt("0.5", "0.5", "0"), pt("2", "0.5", "0")));         // coplanar, from a point on the hypotenuse
}

TEST_CASE("leaving a corner into the triangle") {
  // Triangle v=0, a=1, b=2 with the right angle at v; q = point 3.
  auto leaves = [](const ExactPoint& q) {
    const std::vector<ExactPoint> v = {pt("0", "0", "0"), pt("1", "0", "0"), pt("0", "1", "0"), q};
    return with_orientation(v, [](const Orientation& o) { return leaves_corner_into_triangle(o, 0, 3, 1, 2); });
  };
  CHECK(leaves(pt("0.3", "0.1", "0")));      // into the inside
  CHECK(leaves(pt("5", "5", "0")));          // far, but leaving v inside the angle
  CHECK(leaves(pt("2", "0", "0")));          // along side va
  CHECK(leaves(pt("0", "0.1", "0")));        // along side vb
  CHECK_FALSE(leaves(pt("-1", "0.1", "0"))); // outside the angle
  CHECK_FALSE(leaves(pt("-1", "0", "0")));   // along va, backwards
  CHECK_FALSE(leaves(pt("0.3", "0.1", "0.001")));  // off the plane
}
