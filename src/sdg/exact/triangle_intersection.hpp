// The exact test of Rule 10 (docs/spec/rule10.md) for two closed triangles of
// a fixed point set: they intersect when they meet outside their common
// vertices and edge.
// - no common vertex: the closed triangles meet at all;
// - one common vertex v (f = vab, g = vcd): segment ab meets g or segment cd
//   meets f;
// - a common edge uv (f = uva, g = uvb): a and b are coplanar with uv and on
//   the same side of it;
// - the same three vertices: no intersection.
// Every test is an exact CGAL predicate (filtered, exact fallback). Definition
// 5 uses the same test for the triangles around a point.
#pragma once

#include "sdg/exact/rational.hpp"

#include <array>
#include <cstddef>
#include <memory>
#include <vector>

namespace sdg {

// The exact intersection test over a fixed point set (its CGAL points kept
// once). The test is invariant under a uniform positive scaling, so it runs on
// the exact double images of the points with Epick when they exist
// (exact/exact_doubles.hpp), else on the rationals with Epeck; `lazy_exact`
// forces the second (the tests compare the two).
class TriangleIntersection {
 public:
  using Triangle = std::array<std::size_t, 3>;  // = Face (core/face.hpp)
  enum class Route { automatic, lazy_exact };
  explicit TriangleIntersection(const std::vector<Point3>& points, Route route = Route::automatic);
  ~TriangleIntersection();
  TriangleIntersection(const TriangleIntersection&) = delete;
  TriangleIntersection& operator=(const TriangleIntersection&) = delete;

  // True when the closed triangles f and g meet outside their common
  // vertices and edge. Precondition: f and g are non-degenerate.
  bool intersect(const Triangle& f, const Triangle& g) const;
  // True when the Epick route on exact double images was taken.
  bool on_double_images() const;

 private:
  struct Points;
  std::unique_ptr<Points> points_;
};

}  // namespace sdg
