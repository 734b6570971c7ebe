// The total order on point pairs used wherever edges are ranked by length:
// exact squared length first, then the canonical indices (smaller end, then
// larger end). With it the EMST is unique (docs/spec/step1.md). An edge is
// the pair of its point indices, smaller first (core/edge_key.hpp's EdgeKey).
#pragma once

#include "sdg/exact/rational.hpp"

#include <cstddef>
#include <utility>
#include <vector>

namespace sdg {

class EnclosedPoints;

// Sorts edges by the order above. Squared lengths are compared by interval
// arithmetic first and exactly (GMP) only when the intervals overlap.
void sort_by_length(const std::vector<Point3>& points, std::vector<std::pair<std::size_t, std::size_t>>& edges);
// The same, the intervals from the points' stored enclosures.
void sort_by_length(const EnclosedPoints& points, std::vector<std::pair<std::size_t, std::size_t>>& edges);

// true when edge a comes before edge b in the order above (exact).
bool shorter_edge(const std::vector<Point3>& points, const std::pair<std::size_t, std::size_t>& a,
                  const std::pair<std::size_t, std::size_t>& b);

}  // namespace sdg
