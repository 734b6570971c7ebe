// Rule 10 (Triangle Intersection Rule), Mencl & Müller: "Triangles may not
// intersect each other."
//
// Reading (docs/spec/rule10.md): two closed triangles of a mesh always meet in
// their common vertex or common edge; that is not an intersection. They
// intersect when they meet anywhere else:
// - no common vertex: the closed triangles meet at all;
// - one common vertex v (f = vab, g = vcd): segment ab meets g or segment cd
//   meets f (T∩G is convex and v is a corner of both, so any other common
//   point drags one of these two segments into the other triangle);
// - a common edge uv (f = uva, g = uvb): a and b are coplanar with uv and on
//   the same side of it (the two faces fold onto each other);
// - the same three vertices: not an intersection (the caller never inserts a
//   face twice).
// The test itself is exact/triangle_intersection.hpp.
//
// Brute form: the candidate against every face of FT. Indexed form: a
// FaceBoxTree over the boxes of the faces of FT; faces with disjoint boxes are
// disjoint. Both test faces in increasing id and report the first violator.
#pragma once

#include "sdg/core/face_set.hpp"
#include "sdg/core/verdict.hpp"
#include "sdg/exact/triangle_intersection.hpp"
#include "sdg/rules/rule_inputs.hpp"
#include "sdg/spatial/face_box_tree.hpp"

#include <vector>

namespace sdg {

Verdict rule10_triangle_intersection_brute(const FaceSet& faces, const Face& candidate,
                                           const TriangleIntersection& test);

// Precondition: every face of `faces` is in `index` under its triangle_box.
Verdict rule10_triangle_intersection_indexed(const EnclosedPoints& points, const FaceSet& faces,
                                             const Face& candidate, const TriangleIntersection& test,
                                             const FaceBoxTree& index);

// The rule as Step 7 applies it to its triangle (registry.cpp): indexed over
// the step's FaceBoxTree when it has one, brute otherwise.
TriangleTest rule10_triangle_form(const StepInputs& inputs);

}  // namespace sdg
