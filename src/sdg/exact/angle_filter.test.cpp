#include "sdg/exact/angle_filter.hpp"

#include "sdg/testing/random_points.hpp"

#include <catch2/catch.hpp>

using namespace sdg;

TEST_CASE("AngleFilter returns exactly what compare_angle returns", "[angle_filter]") {
  testing::RandomPoints random(17);
  std::vector<Point3> points = random.blobs(200, 1);
  // Exact boundary cases: 45°, 90°, 135°, 180° at the origin, and hairs beside them.
  const Rational hair(1, 1000000000);
  for (const Point3& p : std::vector<Point3>{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-1, 1, 0}, {-1, 0, 0},
                                             {1, 1 + hair, 0}, {-1, 1 + hair, 0}, {1, Rational(176, 1000), 0},
                                             {-1, Rational(176327, 1000000), 0}})
    points.push_back(p);
  const std::vector<Box> boxes = point_boxes(points);
  for (const Rational& degrees : {Rational(10), Rational(25), Rational(45), Rational(90), Rational(135),
                                  Rational(170), Rational(180)}) {
    const AngleThreshold theta(degrees);
    const AngleFilter filter(points, boxes, theta);
    const std::size_t o = 200;  // the origin
    for (std::size_t a = 201; a < points.size(); ++a)
      for (std::size_t b = 201; b < points.size(); ++b)
        if (a != b) CHECK(filter.compare(a, o, b) == compare_angle(points[a] - points[o], points[b] - points[o], theta));
    for (int i = 0; i < 3000; ++i) {
      const std::size_t a = std::size_t(random.integer(0, 199)), v = std::size_t(random.integer(0, 199)),
                        b = std::size_t(random.integer(0, 199));
      if (a == v || b == v) continue;
      REQUIRE(filter.compare(a, v, b) == compare_angle(points[a] - points[v], points[b] - points[v], theta));
    }
  }
}
