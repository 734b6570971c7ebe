// The exact squared distance between two closed segments (Rule 4 condition 2).
// The closest points have rational parameters, so the squared distance is a
// rational number computed without error (Ericson, Real-Time Collision
// Detection §5.1.9, in exact arithmetic).
#pragma once

#include "sdg/exact/rational.hpp"

namespace sdg {

// Squared distance between segments pq and rs. Degenerate segments (p == q) allowed.
Rational segment_squared_distance(const Point3& p, const Point3& q, const Point3& r, const Point3& s);

}  // namespace sdg
