#include "sdg/exact/angle_predicates.hpp"

#include "sdg/io/decimal.hpp"

#include <catch2/catch.hpp>

#include <vector>

using namespace sdg;

namespace {

Rational q(const char* text) { return *parse_decimal(text); }
Vector3 v(const char* x, const char* y, const char* z) { return {q(x), q(y), q(z)}; }
Comparison angle_vs(const Vector3& a, const Vector3& b, const char* degrees) {
  return compare_angle(a, b, AngleThreshold(q(degrees)));
}

}  // namespace

TEST_CASE("vectors that enclose a rational threshold exactly compare EQUAL", "[exact]") {
  CHECK(angle_vs(v("1", "1", "0"), v("1", "0", "1"), "60") == CGAL::EQUAL);
  CHECK(angle_vs(v("1", "1", "0"), v("2", "1", "1"), "30") == CGAL::EQUAL);
  CHECK(angle_vs(v("1", "0", "0"), v("1", "1", "0"), "45") == CGAL::EQUAL);
  CHECK(angle_vs(v("1", "0", "0"), v("0", "3", "0"), "90") == CGAL::EQUAL);
  CHECK(angle_vs(v("1", "1", "0"), v("-1", "0", "-1"), "120") == CGAL::EQUAL);
  CHECK(angle_vs(v("1", "0", "0"), v("-1", "1", "0"), "135") == CGAL::EQUAL);
  CHECK(angle_vs(v("1", "1", "0"), v("-2", "-1", "-1"), "150") == CGAL::EQUAL);
  CHECK(angle_vs(v("1", "0", "0"), v("-2", "0", "0"), "180") == CGAL::EQUAL);
  CHECK(angle_vs(v("1", "2", "3"), v("2", "4", "6"), "0") == CGAL::EQUAL);
}

TEST_CASE("a hair on either side of a rational threshold is decided", "[exact]") {
  const char* hair_up = "1.000000000000000000000000000001";
  const char* hair_down = "0.999999999999999999999999999999";
  // 60°: (1,1,0),(1,0,1); tilting the second vector's z changes the angle.
  CHECK(angle_vs(v("1", "1", "0"), v("1", "0", hair_up), "60") == CGAL::LARGER);
  CHECK(angle_vs(v("1", "1", "0"), v("1", "0", hair_down), "60") == CGAL::SMALLER);
  CHECK(angle_vs(v("1", "0", "0"), v("1", hair_up, "0"), "45") == CGAL::LARGER);
  CHECK(angle_vs(v("1", "0", "0"), v("1", hair_down, "0"), "45") == CGAL::SMALLER);
  CHECK(angle_vs(v("1", "0", "0"), v("0.000000000000000000000000000001", "1", "0"), "90") == CGAL::SMALLER);
  CHECK(angle_vs(v("1", "0", "0"), v("-0.000000000000000000000000000001", "1", "0"), "90") == CGAL::LARGER);
  CHECK(angle_vs(v("1", "0", "0"), v("-1", hair_up, "0"), "135") == CGAL::SMALLER);
  CHECK(angle_vs(v("1", "0", "0"), v("-1", hair_down, "0"), "135") == CGAL::LARGER);
  CHECK(angle_vs(v("1", "0", "0"), v("-1", "0.000000000000000000000000000001", "0"), "180") == CGAL::SMALLER);
}

TEST_CASE("irrational thresholds (10, 25, 170 degrees) are decided around tan θ", "[exact]") {
  // angle((1,0,0), (1,t,0)) = atan t; tan 10° = 0.17632698070846497..., tan 25° = 0.46630765815499859...
  CHECK(angle_vs(v("1", "0", "0"), v("1", "0.1763269807084", "0"), "10") == CGAL::SMALLER);
  CHECK(angle_vs(v("1", "0", "0"), v("1", "0.1763269807085", "0"), "10") == CGAL::LARGER);
  CHECK(angle_vs(v("1", "0", "0"), v("1", "0.4663076581549", "0"), "25") == CGAL::SMALLER);
  CHECK(angle_vs(v("1", "0", "0"), v("1", "0.4663076581550", "0"), "25") == CGAL::LARGER);
  // angle((1,0,0), (-1,t,0)) = 180° − atan t.
  CHECK(angle_vs(v("1", "0", "0"), v("-1", "0.1763269807084", "0"), "170") == CGAL::LARGER);
  CHECK(angle_vs(v("1", "0", "0"), v("-1", "0.1763269807085", "0"), "170") == CGAL::SMALLER);
  // Deep digits: tan 10° = 0.17632698070846497347109038686861898612..., either side by 1e-37.
  CHECK(angle_vs(v("1", "0", "0"), v("1", "0.1763269807084649734710903868686189861", "0"), "10") ==
        CGAL::SMALLER);
  CHECK(angle_vs(v("1", "0", "0"), v("1", "0.1763269807084649734710903868686189862", "0"), "10") ==
        CGAL::LARGER);
}

TEST_CASE("any rational number of degrees is a valid threshold", "[exact]") {
  // tan 22.5° = √2 − 1 = 0.41421356237309504880...
  CHECK(angle_vs(v("1", "0", "0"), v("1", "0.4142135623730950", "0"), "22.5") == CGAL::SMALLER);
  CHECK(angle_vs(v("1", "0", "0"), v("1", "0.4142135623730951", "0"), "22.5") == CGAL::LARGER);
  const AngleThreshold third(Rational(37, 3));
  CHECK(compare_angle(v("1", "0", "0"), v("1", "1", "0"), third) == CGAL::LARGER);
  // A threshold with a 28-digit denominator, a hair either side of the exact 120°.
  CHECK(angle_vs(v("1", "1", "0"), v("-1", "0", "-1"), "120.0000000000000000000000000001") == CGAL::SMALLER);
  CHECK(angle_vs(v("1", "1", "0"), v("-1", "0", "-1"), "119.9999999999999999999999999999") == CGAL::LARGER);
  CHECK_THROWS_AS(AngleThreshold(Rational(-1)), std::invalid_argument);
  CHECK_THROWS_AS(AngleThreshold(Rational(181)), std::invalid_argument);
}

TEST_CASE("huge and tiny magnitudes do not change the decision", "[exact]") {
  for (const char* scale : {"1e300", "1e-300"}) {
    const Rational s = q(scale);
    const Vector3 a = s * v("1", "1", "0"), b = s * v("1", "0", "1");
    CHECK(compare_angle(a, b, AngleThreshold(60)) == CGAL::EQUAL);
    const Vector3 c = s * v("1", "0", "0"), d = s * v("1", "0.1763269807085", "0");
    CHECK(compare_angle(c, d, AngleThreshold(10)) == CGAL::LARGER);
    CHECK(compare_angle(c, q("1e-300") * d, AngleThreshold(10)) == CGAL::LARGER);
  }
}

TEST_CASE("angle against angle, with exact ties", "[exact]") {
  const Vector3 x = v("1", "0", "0");
  CHECK(compare_angles(x, v("1", "1", "0"), v("0", "0", "1"), v("0", "5", "5")) == CGAL::EQUAL);
  CHECK(compare_angles(x, v("1", "1", "0"), x, v("1", "2", "0")) == CGAL::SMALLER);
  CHECK(compare_angles(x, v("-1", "1", "0"), x, v("-1", "2", "0")) == CGAL::LARGER);
  CHECK(compare_angles(x, v("0", "1", "0"), x, v("-1", "1", "0")) == CGAL::SMALLER);
  CHECK(compare_angles(x, v("0", "1", "0"), x, v("0", "0", "7")) == CGAL::EQUAL);
}

TEST_CASE("dihedral angle: folded shut is 0, flat is 180", "[exact]") {
  const Point3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  CHECK(compare_dihedral_angle(a, b, c, Point3{0, -1, 0}, AngleThreshold(180)) == CGAL::EQUAL);
  CHECK(compare_dihedral_angle(a, b, c, Point3{5, 2, 0}, AngleThreshold(0)) == CGAL::EQUAL);
  CHECK(compare_dihedral_angle(a, b, c, Point3{0, 1, 1}, AngleThreshold(45)) == CGAL::EQUAL);
  CHECK(compare_dihedral_angle(a, b, c, Point3{0, 0, 1}, AngleThreshold(90)) == CGAL::EQUAL);
  CHECK(compare_dihedral_angle(a, b, c, Point3{0, -1, 1}, AngleThreshold(135)) == CGAL::EQUAL);
  CHECK(compare_dihedral_angle(a, b, c, Point3{0, -1, 1}, AngleThreshold(60)) == CGAL::LARGER);
}

TEST_CASE("collinear: exact, also where the interval filter cannot decide", "[exact]") {
  const Point3 p{0, 0, 0}, a{1, 1, 1};
  const Rational third = ratio(1, 3), hair = ratio(1, mpz_class("1000000000000000000000000"));
  CHECK(collinear(p, a, Point3{third, third, third}));       // on the line, not an exact double
  CHECK(collinear(p, a, Point3{-2, -2, -2}));                // the other side of p
  CHECK(collinear(p, a, a));                                  // a repeated point
  CHECK_FALSE(collinear(p, a, Point3{third, third, third + hair}));  // 10^-24 off the line
  CHECK_FALSE(collinear(p, a, Point3{1, 0, 0}));
}

TEST_CASE("sign_dot is the sign of (b − a)·(d − c), right angles and zero vectors included", "[exact]") {
  std::vector<Point3> points;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 2; ++k) points.push_back({i, j, k});  // many exact right angles
  points.push_back({q("0.1"), q("0.2"), q("0.3")});
  points.push_back({q("1e-12"), q("1"), q("0")});  // a hair off a right angle
  points.push_back({q("-3.25"), q("0.125"), q("7")});
  std::size_t signs[3] = {0, 0, 0};
  for (std::size_t a = 0; a < points.size(); ++a)
    for (std::size_t b = 0; b < points.size(); b += 2)
      for (std::size_t c = 1; c < points.size(); c += 3)
        for (std::size_t d = 0; d < points.size(); ++d) {
          const int plain = sgn((points[b] - points[a]).x * (points[d] - points[c]).x +
                                (points[b] - points[a]).y * (points[d] - points[c]).y +
                                (points[b] - points[a]).z * (points[d] - points[c]).z);
          REQUIRE(sign_dot(points[a], points[b], points[c], points[d]) == plain);
          ++signs[plain + 1];
        }
  CHECK(signs[0] > 100);
  CHECK(signs[1] > 100);
  CHECK(signs[2] > 100);
}
