// Rules 1 and 2 for an edge about to be added to the graph, as Steps 2, 5, 6
// and 7 apply them (bound to the step's indices; the step passes them with its
// other built-in rules to bind_step_rules, step_rules.hpp): the Overlaying
// Edges Rule, which in Step 6 also holds between the two new sides of a
// quadrilateral (EdgeCandidate::partner), and the Thin Triangle Rule. Step 7
// applies them, and the user-defined edge rules, to the closing edge of its
// triangle (ClosingEdge).
#pragma once

#include "sdg/graph/trace.hpp"
#include "sdg/rules/rule01_overlaying_edges.hpp"
#include "sdg/rules/rule02_thin_triangle.hpp"
#include "sdg/rules/step_rules.hpp"

#include <optional>

namespace sdg {

// A null index means the brute form. The references must outlive the rules.
std::vector<BuiltinRule<EdgeCandidate>> rules01_02(const RuleContext& context, const Rule01& rule01,
                                                   const EdgeBoxTree* overlay_index, const Rule02& rule02,
                                                   const PointKdTree* points_index);

// Step 7's lift of an edge rule: the closing edge ab of the triangle pab when
// it is not yet in G (pa and pb are); nothing, so the rule holds, when it is.
struct ClosingEdge {
  std::optional<EdgeCandidate> operator()(const TriangleCandidate& t) const {
    if (t.graph.has_edge(t.a, t.b)) return std::nullopt;
    return EdgeCandidate{7, t.graph, edge_key(t.a, t.b), std::nullopt};
  }
};

// Applies `rules` to the candidate: d.accepted, and for a refusal d.rule (the
// rule that refused), d.witness_kind and d.witness.
void decide_new_edge(const StepRules<EdgeCandidate>& rules, const EdgeCandidate& candidate, Decision& d);

}  // namespace sdg
