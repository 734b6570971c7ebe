// Exact segment–triangle predicates on mesh vertices (by index), the pieces of
// the checker's face-intersection test (docs/spec/certificate.md, Rule 10).
// Segments and triangles are closed; triangles are non-degenerate; the two end
// points of a segment are distinct positions. Same rounding contract as
// Orientation (call under an upward rounding guard).
#pragma once

#include "orientation.hpp"

#include <cstddef>

namespace sdg::verify {

// Does the closed segment pq meet the closed triangle abc?
bool segment_meets_triangle(const Orientation& o, std::size_t p, std::size_t q, std::size_t a, std::size_t b,
                            std::size_t c);

// For a corner v of the triangle vab and a point q ≠ v: does the segment vq
// contain points of the triangle other than v (it leaves v into the closed
// triangle, along its plane, within the angle between va and vb)?
bool leaves_corner_into_triangle(const Orientation& o, std::size_t v, std::size_t q, std::size_t a, std::size_t b);

}  // namespace sdg::verify
