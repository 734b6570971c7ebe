// The canonical point set of an input (core/point_set.hpp, docs/spec/input.md):
// every fraction canonicalized, the points sorted lexicographically, exact
// duplicates merged and counted.
#pragma once

#include "sdg/core/point_set.hpp"

#include <string>
#include <vector>

namespace sdg {

// Throws InputError (naming `source`) for fewer than `minimum_distinct`
// distinct points.
PointSet make_point_set(std::vector<Point3> input, const std::string& source,
                        std::size_t minimum_distinct = 3);

}  // namespace sdg
