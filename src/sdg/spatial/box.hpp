// Conservative axis-aligned boxes in doubles around exact geometry, the only
// floating-point objects of the spatial indices (docs/spec/exact.md,
// "Filters"; the type itself is exact/box.hpp).
//
// Every box returned here CONTAINS the exact rational set it stands for: its
// bounds come from CGAL interval arithmetic (directed rounding) on the exact
// coordinates, so "the boxes of X and Y do not intersect" proves that X and
// Y are disjoint. Indices use boxes only to discard; every decision that
// remains is taken by an exact predicate.
#pragma once

#include "sdg/exact/box.hpp"
#include "sdg/exact/rational.hpp"

namespace sdg {

inline bool boxes_intersect(const Box& a, const Box& b) {
  for (int k = 0; k < 3; ++k)
    if (a.hi[k] < b.lo[k] || b.hi[k] < a.lo[k]) return false;
  return true;
}

// A box containing every point within distance factor·|ab| of the segment ab
// (factor >= 0; a == b gives the point itself).
Box segment_reach_box(const Point3& a, const Point3& b, const Rational& factor);
// The same from enclosures of a and b (point_box, or a stored table).
Box segment_reach_box(const Box& a, const Box& b, const Rational& factor);

// A box containing the closed ball of radius factor·|ab| around c.
Box ball_box(const Point3& c, const Point3& a, const Point3& b, const Rational& factor);
// The same from enclosures of c, a and b.
Box ball_box(const Box& c, const Box& a, const Box& b, const Rational& factor);

// A box containing the closed ball of radius factor·|ab| around the midpoint
// of ab (the midpoint enclosed from the points, never computed exactly).
Box midpoint_ball_box(const Point3& a, const Point3& b, const Rational& factor);

}  // namespace sdg

namespace sdg {

// A rational t with t > tan(degrees), certified by the exact angle predicate
// (atan t > θ). Precondition: 0 <= degrees < 90.
Rational tan_upper_bound(const Rational& degrees);

}  // namespace sdg
