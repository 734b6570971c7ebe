// A conservative axis-aligned box in doubles around exact geometry: every box
// CONTAINS the exact rational set it stands for, its bounds coming from
// interval arithmetic (directed rounding) on the exact coordinates. Filters
// use a point's box as a certified enclosure of the point; the spatial
// indices (spatial/box.hpp) use boxes to discard (docs/spec/exact.md,
// "Filters").
#pragma once

#include "sdg/exact/rational.hpp"

namespace sdg {

struct Box {
  double lo[3], hi[3];
};

// The box of the point set {p}: [inf, sup] of each coordinate's enclosure.
Box point_box(const Point3& p);

// lo <= q <= hi, lo and hi equal or adjacent doubles: a rational's enclosure.
struct DoubleBounds {
  double lo, hi;
};
DoubleBounds double_bounds(const Rational& q);

}  // namespace sdg
