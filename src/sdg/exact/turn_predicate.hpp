// Do two consecutive turns of a polyline go the same way? For p0 p1 p2 p3
// with e1 = p1 − p0, e2 = p2 − p1, e3 = p3 − p2: (e1 × e2)·(e1 × e3) > 0
// (Definition 1's condition 4, "consistent turns"; docs/spec/def1.md).
#pragma once

#include "sdg/exact/box.hpp"
#include "sdg/exact/rational.hpp"

#include <cstddef>
#include <vector>

namespace sdg {

// (e1 × e2)·(e1 × e3) > 0, exactly.
bool turns_agree(const Point3& p0, const Point3& p1, const Point3& p2, const Point3& p3);

// The same for points[i0..i3], decided on their boxes (boxes[i] =
// point_box(points[i])) when the interval product is certainly positive or
// certainly not, exactly otherwise.
bool turns_agree(const std::vector<Point3>& points, const std::vector<Box>& boxes, std::size_t i0, std::size_t i1,
                 std::size_t i2, std::size_t i3);

}  // namespace sdg
