// The orientation of closed surfaces by their enclosed volume (the mesh
// writer turns each closed orientable component outward, docs/spec/step7.md):
// the sign of six times the signed volume of a group of oriented triangles,
// Σ a·(b × c) over its triangles (a, b, c). Decided exactly; the sum is
// filtered first on enclosures of the points (docs/spec/exact.md, "Filters"),
// and summed exactly only for a group whose enclosure holds 0.
#pragma once

#include "sdg/exact/rational.hpp"

#include <array>
#include <cstddef>
#include <vector>

namespace sdg {

// Per group 0 .. groups − 1: the sign (−1, 0, +1) of the sum over the
// triangles in it; group_of[id] is the group of triangles[id], or `groups`
// for a triangle in none. A group without triangles has sign 0.
std::vector<int> volume_signs(const std::vector<Point3>& points, const std::vector<std::array<std::size_t, 3>>& triangles,
                              const std::vector<std::size_t>& group_of, std::size_t groups);

}  // namespace sdg
