// A PointSet whose indices are NOT the canonical (lexicographic) order, for
// tests that a step does not depend on the order of its points except to break
// exact ties. make_point_set sorts every input first, so feeding it a shuffled
// input hands the steps the very same data; this builds the set in the order
// given instead: point i of the input has index i. The steps then see the same
// geometry under other labels. On inputs without ties (every pair length
// distinct, docs/spec/step2.md, step6.md) each stage must be the same up to
// the relabelling; with ties only tie-broken choices may differ.
// Header-only and test-only: nothing in sdg_core includes it.
#pragma once

#include "sdg/io/point_set.hpp"

#include <stdexcept>

namespace sdg::testing {

// `points` must be pairwise distinct (a duplicate would have no canonical index of its own).
inline PointSet unsorted_point_set(std::vector<Point3> points) {
  PointSet set;
  for (std::size_t i = 0; i < points.size(); ++i) {
    Point3& p = points[i];
    p.x.canonicalize();
    p.y.canonicalize();
    p.z.canonicalize();
    set.input_index.push_back(i);
    set.canonical_of_input.push_back(i);
  }
  if (make_point_set(points, "unsorted").size() != points.size())
    throw std::invalid_argument("unsorted_point_set: the points are not pairwise distinct");
  set.points = std::move(points);
  return set;
}

}  // namespace sdg::testing
