// The input points in canonical order (docs/spec/input.md).
//
// Points are sorted lexicographically by their exact coordinates before any
// step, so that no result depends on the order of the input lines; every tie
// in the algorithm is broken by this canonical index. Exact duplicates are
// merged: the canonical point keeps the input index of its first occurrence.
// Built by make_point_set (io/point_set.hpp).
#pragma once

#include "sdg/exact/rational.hpp"

#include <cstddef>
#include <vector>

namespace sdg {

struct PointSet {
  std::vector<Point3> points;                    // canonical order, pairwise distinct
  std::vector<std::size_t> input_index;          // canonical -> first input index
  std::vector<std::size_t> canonical_of_input;   // input index -> canonical
  std::size_t duplicates_merged = 0;             // input points dropped as exact copies

  std::size_t size() const { return points.size(); }
  std::size_t input_size() const { return canonical_of_input.size(); }
};

}  // namespace sdg
