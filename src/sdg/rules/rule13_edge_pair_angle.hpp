// Rule 13 (Edge Pair/Angle Rule), Mencl & Müller: "The angle enclosed by a
// triangle-inducing pair of incident edges must not exceed a given constant
// bound edgepair_anglemax" (120°; 180° disables border detection).
//
// The pair pa, pb at p passes when angle(a − p, b − p) <= edgepair_anglemax
// (docs/spec/rule13.md). A refusal has no witness: the pair itself is too open.
#pragma once

#include "sdg/core/verdict.hpp"
#include "sdg/exact/angle_predicates.hpp"

#include <vector>

namespace sdg {

Verdict rule13_edge_pair_angle(const std::vector<Point3>& points, std::size_t p, std::size_t a, std::size_t b,
                               const AngleThreshold& edgepair_anglemax);

}  // namespace sdg
