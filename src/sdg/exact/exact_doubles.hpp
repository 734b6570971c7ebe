// Exact double images of the canonical points (docs/spec/step1.md, "Route").
//
// Predicates that are invariant under a uniform positive scaling (Delaunay,
// orientation, triangle intersection) may run on the points multiplied by any
// s > 0. When every coordinate times the common denominator D of all
// coordinates is an integer of magnitude < 2^53 (every decimal scan with a
// fixed number of digits), those integers are exact doubles; otherwise, when
// every coordinate is itself a double (binary PLY), s = 1 works. Then CGAL's
// Epick kernel (exact predicates on doubles, static filters, exact fallback)
// decides exactly without building lazy rational objects.
#pragma once

#include "sdg/exact/rational.hpp"

#include <array>
#include <optional>
#include <vector>

namespace sdg {

// The coordinates times D (or times 1), each an exact double; nullopt when
// neither scaling gives exact doubles.
std::optional<std::vector<std::array<double, 3>>> exact_double_images(const std::vector<Point3>& points);

}  // namespace sdg
