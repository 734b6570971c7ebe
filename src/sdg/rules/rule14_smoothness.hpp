// Rule 14 (Smoothness Rule), Mencl & Müller: "A triangle which is induced by an
// edge pair of a point p can be inserted if the triangulation around this
// point stays optimal according to Definition 5."
//
// Reading (docs/spec/rule14.md): with the triangles of FT at p kept, the
// triangulation around p "stays optimal" when inserting p a b keeps an optimal
// completion reachable, i.e. some optimal completion (Definition 5, exact
// value) contains p a b. Ties between optimal completions therefore need no
// order: any triangle of any optimal completion passes. The rule is checked at
// the edge pair's point p only, as the paper says ("p fulfills Rule 14").
// Brute form: exhaustive enumeration of the completions; indexed form: branch
// and bound (def5_optimal_triangulation.hpp). Both give the same verdict.
#pragma once

#include "sdg/core/verdict.hpp"
#include "sdg/defs/def5_optimal_triangulation.hpp"
#include "sdg/rules/rule_inputs.hpp"

namespace sdg {

// `around_p` holds N(p) and the faces of FT at p.
Verdict rule14_smoothness(const TriangulationAroundPoint& around_p, std::size_t a, std::size_t b, bool brute);
// Under def5_completion = admitted_triangles: the completions use only the
// triangles p x y that admits(x, y) accepts.
Verdict rule14_smoothness_admitted(TriangulationAroundPoint& around_p, std::size_t a, std::size_t b, bool brute,
                                   const TriangulationAroundPoint::TriangleAdmits& admits);

// The rule as Step 7 applies it to its triangle (registry.cpp), on the
// step's triangulations around the points: at p, and under the reading
// rule14_scope = all_corners at a and b as well (their neighbours completed
// by the closing edge).
TriangleTest rule14_triangle_form(const StepInputs& inputs);

}  // namespace sdg
