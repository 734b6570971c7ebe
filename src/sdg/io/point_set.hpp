// The input points in canonical order (DESIGN §3).
//
// Points are sorted lexicographically by their exact coordinates before any
// step, so that no result depends on the order of the input lines; every tie
// in the algorithm is broken by this canonical index. Exact duplicates are
// merged: the canonical point keeps the input index of its first occurrence,
// and the number merged is reported (docs/spec/input.md).
#pragma once

#include "sdg/exact/rational.hpp"

#include <cstddef>
#include <string>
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

// Canonicalizes every fraction, sorts and merges. Throws InputError (naming
// `source`) for fewer than `minimum_distinct` distinct points.
PointSet make_point_set(std::vector<Point3> input, const std::string& source,
                        std::size_t minimum_distinct = 3);

}  // namespace sdg
