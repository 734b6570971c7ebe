#include "sdg/rules/rule09_triangle_incidence.hpp"

#include "sdg/rules/rule_set.hpp"

namespace sdg {

Verdict rule09_triangle_incidence(const FaceSet& faces, const Face& candidate) {
  // Edges in canonical order (f0 f1, f0 f2, f1 f2), so the witness is deterministic.
  const EdgeKey edges[3] = {{candidate[0], candidate[1]}, {candidate[0], candidate[2]}, {candidate[1], candidate[2]}};
  for (const EdgeKey& e : edges)
    if (faces.at_edge(e.first, e.second).size() >= 2) return Verdict::rejected_by_edge(e.first, e.second);
  return Verdict::accept();
}

TriangleTest rule09_triangle_form(const StepInputs&) {
  return [](const TriangleCandidate& t) { return rule09_triangle_incidence(t.faces, t.face); };
}

}  // namespace sdg
