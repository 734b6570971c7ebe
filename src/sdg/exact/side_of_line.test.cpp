#include "sdg/exact/side_of_line.hpp"

#include "sdg/testing/random_points.hpp"

#include <catch2/catch.hpp>

#include <vector>

using namespace sdg;

TEST_CASE("SideOfLine: strictly on b's side of the line ap, exactly (points on the dividing plane are not)",
          "[exact]") {
  testing::RandomPoints random(7);
  std::vector<Point3> points = random.blobs(50, 1);
  for (const Point3& p : testing::RandomPoints::grid(3, 3, 3)) points.push_back(p);  // on the dividing plane too
  std::size_t on = 0, off = 0, plane = 0;
  for (int i = 0; i < 2000; ++i) {
    const auto pick = [&] { return std::size_t(random.integer(0, long(points.size()) - 1)); };
    std::size_t a = pick(), p = pick(), b = pick();
    if (i % 3 == 0) a = 50, p = 52, b = 50 + 3 * std::size_t(random.integer(1, 2));  // grid: the line along one axis
    if (a == p) continue;
    const SideOfLine side(points[a], points[p], points[b]);
    const Vector3 u = points[p] - points[a], ab = points[b] - points[a];
    for (int k = 0; k < 5; ++k) {
      const Point3& x = points[pick()];
      // the sign of (x − a)·w, w = ab − t·u, times |u|² > 0
      const int s = sgn(dot(x - points[a], ab) * squared_length(u) - dot(ab, u) * dot(x - points[a], u));
      CHECK(side.on_b_side(x) == (s > 0));
      (s > 0 ? on : s < 0 ? off : plane)++;
    }
  }
  CHECK(on > 500);
  CHECK(off > 500);
  CHECK(plane > 100);
}
