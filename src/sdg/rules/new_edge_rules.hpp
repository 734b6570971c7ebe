// An edge about to be added to the graph, as Steps 2, 5, 6 and 7 decide it
// by their edge rules (step_rules.hpp): the lift by which Step 7 applies the
// edge forms (Rules 1 and 2, user-defined edge rules) to the closing edge of
// its triangle (ClosingEdge), and the record of the first refusal.
#pragma once

#include "sdg/graph/trace.hpp"
#include "sdg/rules/rule_set.hpp"

#include <optional>

namespace sdg {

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
