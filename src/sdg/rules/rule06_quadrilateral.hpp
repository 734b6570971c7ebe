// Rule 6 (Quadrilateral Rule), Mencl & Müller: "An edge e is valid iff each
// of its end points satisfies the following condition: There is no edge at
// this point which is enclosing a smaller angle than quadri_edge_anglemin
// with e. If e already exists in the graph it is valid by default."
//
// Reading (docs/spec/rule06.md): for e = xy not in the graph, every graph edge
// xw at x (w != y) must enclose angle(y − x, w − x) >= quadri_edge_anglemin,
// and the same at y. The graph is the current one (with the edges Step 6 has
// inserted so far). Local: only the edges at x and y are looked at, so brute
// and indexed forms coincide.
#pragma once

#include "sdg/core/params.hpp"
#include "sdg/core/verdict.hpp"
#include "sdg/exact/angle_predicates.hpp"
#include "sdg/graph/sdg.hpp"
#include "sdg/rules/rule_inputs.hpp"

#include <vector>

namespace sdg {

struct Rule06 {
  explicit Rule06(const Params& params);
  AngleThreshold angle_min;  // quadri_edge_anglemin
};

// Accepted, or rejected with the first edge (x, w) (x = e.first before e.second,
// w increasing) that encloses a smaller angle with e.
Verdict rule06_quadrilateral(const std::vector<Point3>& points, const Sdg& graph, const EdgeKey& e,
                             const Rule06& rule);

// The rule as Step 6 applies it to a new side (registry.cpp).
EdgeTest rule06_edge_form(const StepInputs& inputs);

}  // namespace sdg
