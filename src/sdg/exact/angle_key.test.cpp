#include "sdg/exact/angle_key.hpp"

#include "sdg/testing/random_points.hpp"

#include <catch2/catch.hpp>

#include <vector>

using namespace sdg;

namespace {

// The key by its definition, in plain rationals.
Rational plain_key(const Point3& p, const Point3& a, const Point3& b) {
  const Vector3 u = a - p, v = b - p;
  const Rational d = u.x * v.x + u.y * v.y + u.z * v.z;
  const Rational n = (u.x * u.x + u.y * u.y + u.z * u.z) * (v.x * v.x + v.y * v.y + v.z * v.z);
  return Rational(sgn(d)) * d * d / n;
}

std::vector<Point3> test_points() {
  testing::RandomPoints random(31);
  std::vector<Point3> points = random.sphere(40);
  for (const Point3& p : testing::RandomPoints::grid(3, 3, 2)) points.push_back(p);  // equal angles, right angles
  const Rational hair(1, 1000000000);
  points.push_back({1, hair, 0});  // a hair off the grid's lines
  points.push_back({-1, 1 + hair, 1});
  return points;
}

}  // namespace

TEST_CASE("angle_key is sign(d)·d²/N, its bounds enclose it and decide as the exact keys do", "[exact][angle_key]") {
  const std::vector<Point3> points = test_points();
  testing::RandomPoints random(5);
  std::size_t decided = 0, undecided = 0;
  for (int i = 0; i < 4000; ++i) {
    const std::size_t p = std::size_t(random.integer(0, long(points.size()) - 1));
    std::size_t a = std::size_t(random.integer(0, long(points.size()) - 1)),
                b = std::size_t(random.integer(0, long(points.size()) - 1));
    std::size_t c = std::size_t(random.integer(0, long(points.size()) - 1)),
                d = std::size_t(random.integer(0, long(points.size()) - 1));
    if (i % 3 == 0) c = b, d = a;  // the same angle with its sides swapped: equal keys
    if (a == p || b == p || c == p || d == p) continue;
    const Rational k1 = angle_key_at(points[p], points[a], points[b]), k2 = angle_key_at(points[p], points[c], points[d]);
    REQUIRE(k1 == plain_key(points[p], points[a], points[b]));
    CHECK(k1 == angle_key(points[a] - points[p], points[b] - points[p]));
    const AngleKeyBounds x = angle_key_bounds_at(points[p], points[a], points[b]),
                         y = angle_key_bounds_at(points[p], points[c], points[d]);
    CHECK(Rational(x.lo) <= k1);
    CHECK(k1 <= Rational(x.hi));
    const std::optional<int> apart = compare_angle_key_bounds(x, y);
    if (apart) {
      ++decided;
      const int c = cmp(k1, k2);
      CHECK(*apart == (c > 0) - (c < 0));
    } else {
      ++undecided;
    }
  }
  CHECK(decided > 1000);
  CHECK(undecided > 100);  // the equal keys
}

TEST_CASE("angle_key orders angles: a larger key is a smaller angle, 90° is key 0", "[exact][angle_key]") {
  const Point3 o{0, 0, 0};
  CHECK(angle_key_at(o, {1, 0, 0}, {1, 0, 0}) == 1);     // 0°
  CHECK(angle_key_at(o, {1, 0, 0}, {1, 1, 0}) == Rational(1, 2));  // 45°
  CHECK(angle_key_at(o, {1, 0, 0}, {0, 3, 0}) == 0);     // 90°
  CHECK(angle_key_at(o, {1, 0, 0}, {-1, 1, 0}) == Rational(-1, 2));  // 135°
  CHECK(angle_key_at(o, {2, 0, 0}, {-5, 0, 0}) == -1);   // 180°
  CHECK(angle_key(Rational(-3), Rational(36)) == Rational(-1, 4));
}
