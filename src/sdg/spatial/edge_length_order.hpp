// The total order on point pairs used wherever edges are ranked by length:
// exact squared length first, then the canonical indices (smaller end, then
// larger end). With it the EMST is unique (DESIGN §3, docs/spec/step1.md).
#pragma once

#include "sdg/core/edge_key.hpp"
#include "sdg/exact/rational.hpp"

#include <vector>

namespace sdg {

// Sorts edges by the order above. Squared lengths are compared by interval
// arithmetic first and exactly (GMP) only when the intervals overlap.
void sort_by_length(const std::vector<Point3>& points, std::vector<EdgeKey>& edges);

// true when edge a comes before edge b in the order above (exact).
bool shorter_edge(const std::vector<Point3>& points, const EdgeKey& a, const EdgeKey& b);

}  // namespace sdg
