// Close pairs of a point set P for an angle θ (docs/spec/certificate.md,
// "Forced thin triangles"). The pair {a, b} of distinct points of P is close
// when
//   (i)  b is the strict nearest neighbour of a in P, or a the strict nearest
//        neighbour of b (every other point is farther than |ab|), so ab is an
//        edge of every Euclidean minimum spanning tree of P; and
//   (ii) every triangle abx, x ∈ P ∖ {a, b}, has an angle below θ (a
//        degenerate one, x on the line ab, has the angle 0).
// Exact (squared distances and AngleThreshold on rationals, interval filters
// in front). A triangle abx without an angle below θ has ∠axb ≥ θ, so the
// points that could break (i) or (ii) lie within
// |ab|·max(1, 1/(2 tan(θ/2))) of the box of ab, which bounds the candidates
// (CGAL box_intersection_d on boxes enclosing the exact coordinates).
#pragma once

#include "angle_threshold.hpp"
#include "exact_vector.hpp"

#include <utility>
#include <vector>

namespace sdg::verify {

// For each pair (positions; a pair whose ends are not both points of P is not
// close), whether it is a close pair of `point_set` for `theta`.
std::vector<bool> close_pairs(const std::vector<ExactPoint>& point_set,
                              const std::vector<std::pair<ExactPoint, ExactPoint>>& pairs, const AngleThreshold& theta);

}  // namespace sdg::verify
