// Rule 13 (Edge Pair/Angle Rule), Mencl & Müller: "The angle enclosed by a
// triangle-inducing pair of incident edges must not exceed a given constant
// bound edgepair_anglemax" (120°; 180° disables border detection).
//
// The pair pa, pb at p passes when angle(a − p, b − p) <= edgepair_anglemax
// (docs/spec/rule13.md). A refusal has no witness: the pair itself is too open.
//
// Which pairs the bound judges is the reading rule13_scope
// (docs/spec/readings.md#rule13_scope), resolved once by Rule13Scope.
#pragma once

#include "sdg/core/face_set.hpp"
#include "sdg/core/readings.hpp"
#include "sdg/core/verdict.hpp"
#include "sdg/exact/angle_predicates.hpp"
#include "sdg/rules/rule_inputs.hpp"

#include <vector>

namespace sdg {

Verdict rule13_edge_pair_angle(const std::vector<Point3>& points, std::size_t p, std::size_t a, std::size_t b,
                               const AngleThreshold& edgepair_anglemax);

// The pairs the bound judges (reading rule13_scope):
//   every_pair        every triangle-inducing pair;
//   border_pairs      a pair of border edges, each with exactly one face;
//   fan_border_pairs  a pair of consecutive border edges: the two border edges
//                     of one fan at p (walking the faces at p from pa's face
//                     across edges at p with two faces reaches pb).
// A pair out of scope passes Rule 13. Combinatorial only: no arithmetic.
class Rule13Scope {
 public:
  explicit Rule13Scope(const ReadingSet& readings);
  bool judges(const FaceSet& faces, std::size_t p, std::size_t a, std::size_t b) const;

 private:
  enum class Kind { every_pair, border_pairs, fan_border_pairs } kind_;
};

// The rule as Step 7 applies it to its edge pair (registry.cpp): the pairs
// the reading rule13_scope judges; the others hold.
TriangleTest rule13_triangle_form(const StepInputs& inputs);

}  // namespace sdg
