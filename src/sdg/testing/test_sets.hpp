// Small builders shared by the unit tests (header-only, test-only).
#pragma once

#include "sdg/graph/features.hpp"
#include "sdg/io/point_set.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

namespace sdg::testing {

// The canonical point set of any points (io/point_set.hpp), for tests of
// layers that do not read input themselves.
inline PointSet point_set(std::vector<Point3> pts, const std::string& name) {
  return make_point_set(std::move(pts), name);
}

// A point set from points already in canonical (lexicographic) order, so that
// the canonical indices are the given ones.
inline PointSet canonical(const std::vector<Point3>& pts) {
  PointSet set = make_point_set(pts, "test");
  for (std::size_t i = 0; i < pts.size(); ++i) REQUIRE(set.canonical_of_input[i] == i);
  return set;
}

// A ring with exact centroid and Newell normal, as Step 3 builds them.
inline Ring make_ring(const std::vector<Point3>& points, std::vector<std::size_t> cycle) {
  Ring r;
  r.vertices = std::move(cycle);
  Rational x = 0, y = 0, z = 0;
  for (std::size_t v : r.vertices) x += points[v].x, y += points[v].y, z += points[v].z;
  const Rational m(static_cast<unsigned long>(r.vertices.size()));
  r.centroid = {x / m, y / m, z / m};
  r.normal = {0, 0, 0};
  for (std::size_t i = 0; i < r.vertices.size(); ++i)
    r.normal = r.normal + cross(points[r.vertices[i]] - r.centroid,
                                points[r.vertices[(i + 1) % r.vertices.size()]] - r.centroid);
  return r;
}

}  // namespace sdg::testing
