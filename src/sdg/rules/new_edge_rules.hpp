// Rules 1 and 2 for an edge about to be added to the graph, as Steps 2 and 5
// apply them: the Overlaying Edges Rule first, then the Thin Triangle Rule.
// The decision records the rule that decided and its witness.
#pragma once

#include "sdg/graph/trace.hpp"
#include "sdg/rules/rule01_overlaying_edges.hpp"
#include "sdg/rules/rule02_thin_triangle.hpp"

namespace sdg {

// Sets d.rule, d.accepted, d.witness_kind and d.witness. A null index means the brute form.
void decide_rules01_02(const Context& context, const Sdg& graph, const EdgeKey& candidate, const Rule01& rule01,
                       const SegmentGrid* overlay_index, const Rule02& rule02, const PointKdTree* points_index,
                       Decision& d);

}  // namespace sdg
