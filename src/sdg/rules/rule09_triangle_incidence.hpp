// Rule 9 (Triangle Incidence Rule), Mencl & Müller: "At most two triangles may
// be incident to an edge." A candidate face is refused when one of its three
// edges already carries two faces of FT; the witness is that edge.
// Precondition: the candidate is not yet in FT.
#pragma once

#include "sdg/core/face_set.hpp"
#include "sdg/core/verdict.hpp"
#include "sdg/rules/rule_inputs.hpp"

namespace sdg {

Verdict rule09_triangle_incidence(const FaceSet& faces, const Face& candidate);

// The rule as Step 7 applies it to its triangle (registry.cpp).
TriangleTest rule09_triangle_form(const StepInputs& inputs);

}  // namespace sdg
