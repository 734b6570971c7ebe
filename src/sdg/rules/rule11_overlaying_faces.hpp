// Rule 11 (Overlaying Faces Rule), Mencl & Müller: "For all triangles abc and
// all points p whose orthogonal projections fall into the triangle, all of the
// angles between the triangles abp, bcp, acp and the triangle abc exceed a
// constant bound overlay_anglemin" (45°).
//
// Reading (docs/spec/rule11.md): the angle between abp and abc is the interior
// dihedral angle at ab (angle_predicates.hpp: folded shut 0°, flat 180°), so a
// point just above abc makes a small angle and refuses abc. "Fall into" is the
// closed triangle (its boundary included). p ranges over P without a, b, c. A
// point p collinear with an edge xy of abc and projecting into abc lies on that
// edge: the angle is taken as 0° and p refuses the triangle. The candidate passes
// when every such angle is > overlay_anglemin (strict: "exceed").
//
// Brute form: every point of P. Indexed form (overlay_anglemin < 90°): a
// violator p projects to q in abc at height h <= tan θ · dist(q, xy) <= tan θ · L
// (L the longest edge), so p lies in the box of abc grown by tan θ · L; the
// kd-tree returns every point in that box. Both test points in increasing
// index and report the first violator.
#pragma once

#include "sdg/core/edge_key.hpp"
#include "sdg/core/face.hpp"
#include "sdg/core/params.hpp"
#include "sdg/core/verdict.hpp"
#include "sdg/exact/angle_predicates.hpp"
#include "sdg/exact/enclosed_points.hpp"
#include "sdg/rules/rule_inputs.hpp"
#include "sdg/spatial/point_kd_tree.hpp"

#include <vector>

namespace sdg {

struct Rule11 {
  explicit Rule11(const Params& params);
  AngleThreshold overlay;  // overlay_anglemin
  bool bounded;            // overlay_anglemin < 90°
  Rational reach;          // a rational > tan overlay_anglemin, when bounded
};

// True when p violates Rule 11 for the triangle abc (exact). Precondition: abc non-degenerate.
bool overlays_face(const Point3& a, const Point3& b, const Point3& c, const Point3& p, const Rule11& rule);

Verdict rule11_overlaying_faces_brute(const EnclosedPoints& points, const Face& candidate, const Rule11& rule);

// Falls back to the brute form when the rule is unbounded (overlay_anglemin >= 90°).
Verdict rule11_overlaying_faces_indexed(const EnclosedPoints& points, const Face& candidate,
                                        const Rule11& rule, const PointKdTree& index);

// The rule as Step 7 applies it to its triangle (registry.cpp): indexed over
// the points' kd-tree when the step has one, brute otherwise.
TriangleTest rule11_triangle_form(const StepInputs& inputs);

}  // namespace sdg
