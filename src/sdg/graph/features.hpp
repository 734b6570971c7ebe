// The features of Step 3 (Definitions 1 and 2) as values that later steps read:
// Step 4 (Rules 3, 4) needs ring membership, ring normals and centroids; Step 5
// (Rule 5) needs path end points and end edges.
#pragma once

#include "sdg/exact/rational.hpp"

#include <cstddef>
#include <vector>

namespace sdg {

struct Ring {
  std::vector<std::size_t> vertices;  // the cycle v0 v1 .. v(m-1) (edge v(m-1) v0 closes it);
                                      // v0 is the smallest index, v1 < v(m-1)
  Vector3 normal;                     // Newell normal Σ (vi − g) × (vi+1 − g), exact, non-zero
  Point3 centroid;                    // g, the centre of gravity of the ring points, exact
};

struct Path {
  std::vector<std::size_t> vertices;  // x0 .. xk, k >= 2 edges; open: x0 < xk, end points x0 and xk
  bool closed = false;                // a straight cycle (every angle, also at x0, >= the minimum):
                                      // then the edge xk x0 belongs to it and it has no end points
};

struct Features {
  std::vector<Ring> rings;            // sorted by vertex list
  std::vector<Path> paths;            // sorted by vertex list
  std::size_t ring_searches_truncated = 0;  // ring searches that hit a bound (docs/spec/step3.md)
  std::size_t path_searches_truncated = 0;
};

}  // namespace sdg
