// Rule 12 (Face Pair/Angle Rule), Mencl & Müller: "The angle between two faces
// at their incident edge must not be less than a given constant bound
// facepair_anglemin" (60°).
//
// Reading (docs/spec/rule12.md): the angle is the interior dihedral angle at the
// common edge (angle_predicates.hpp: folded onto each other 0°, flat 180°), so
// a fold-over is refused. For each edge xy of the candidate and every face of
// FT at xy, the angle between the candidate and that face must be >=
// facepair_anglemin. The witness is the first offending face (edges in
// canonical order, faces in increasing id).
#pragma once

#include "sdg/core/face_set.hpp"
#include "sdg/core/verdict.hpp"
#include "sdg/exact/angle_predicates.hpp"
#include "sdg/rules/rule_inputs.hpp"

#include <vector>

namespace sdg {

Verdict rule12_face_pair_angle(const std::vector<Point3>& points, const FaceSet& faces, const Face& candidate,
                               const AngleThreshold& facepair_anglemin);

// The rule as Step 7 applies it to its triangle (registry.cpp).
TriangleTest rule12_triangle_form(const StepInputs& inputs);

}  // namespace sdg
