#include "sdg/exact/signed_volume.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <vector>

using namespace sdg;

TEST_CASE("volume_signs: the sign of each group's enclosed volume, 0 for a flat or empty group", "[exact]") {
  // A tetrahedron oriented outward (positive volume), the same turned inward,
  // and a closed flat pair (zero volume, the exact sum decides).
  const Rational tiny(1, 1000000000000000);
  const std::vector<Point3> points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1},
                                      {5, 5, 5}, {6, 5, 5}, {5, 6, 5}, {5 + tiny, 5 + tiny, 5}};
  using T = std::array<std::size_t, 3>;
  const std::vector<T> out = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  std::vector<T> triangles = out;
  for (const T& f : out) triangles.push_back({f[0], f[2], f[1]});
  triangles.push_back({4, 5, 6});
  triangles.push_back({4, 6, 5});
  triangles.push_back({4, 5, 7});
  std::vector<std::size_t> group_of = {0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 4};
  CHECK(volume_signs(points, triangles, group_of, 4) == std::vector<int>{1, -1, 0, 0});
  group_of.back() = 2;  // the sliver 4 5 7 makes group 2's volume non-zero, far below the interval's width
  const Rational v = dot(Vector3{5, 5, 5}, cross(Vector3{6, 5, 5}, Vector3{5 + tiny, 5 + tiny, 5}));
  CHECK(volume_signs(points, triangles, group_of, 4)[2] == sgn(v));
  CHECK(sgn(v) != 0);
}
