// Rules 1 and 2 for an edge about to be added to the graph, as Steps 2, 5 and
// 6 apply them (bound to the step's indices; the step passes them with its
// other built-in rules to bind_step_rules, step_rules.hpp): the Overlaying
// Edges Rule, which in Step 6 also holds between the two new sides of a
// quadrilateral (EdgeCandidate::partner), and the Thin Triangle Rule.
#pragma once

#include "sdg/graph/trace.hpp"
#include "sdg/rules/rule01_overlaying_edges.hpp"
#include "sdg/rules/rule02_thin_triangle.hpp"
#include "sdg/rules/step_rules.hpp"

namespace sdg {

// A null index means the brute form. The references must outlive the rules.
std::vector<BuiltinRule<EdgeCandidate>> rules01_02(const RuleContext& context, const Rule01& rule01,
                                                   const EdgeBoxTree* overlay_index, const Rule02& rule02,
                                                   const PointKdTree* points_index);

// Applies `rules` to the candidate: d.accepted, and for a refusal d.rule (the
// rule that refused), d.witness_kind and d.witness.
void decide_new_edge(const StepRules<EdgeCandidate>& rules, const EdgeCandidate& candidate, Decision& d);

}  // namespace sdg
