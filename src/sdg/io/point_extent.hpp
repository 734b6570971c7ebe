// Two properties of a whole point set that the command line checks before a
// reconstruction (docs/spec/input.md, "Degenerate input" and "Scale"):
//
// - whether all points lie on one line (no triangle, hence no surface, is
//   possible) or in one plane (a flat surface may still be built);
// - a factor 2^a·5^b for huge or tiny coordinates. Multiplying every
//   coordinate by a positive rational is exact and multiplies every length by
//   it, so no decision changes (every rule compares angles, or lengths with
//   lengths; the parameters are angles, factors and percentages). The factor
//   first removes the powers of 2 and 5 that all coordinates share (the
//   exponent of decimal text: 0.838e300 becomes the integer 838, so exact
//   arithmetic works on short numbers), then a power of two brings the largest
//   coordinate near 1 if it is still huge or tiny (the certified double
//   filters stay inside the range of doubles). So the time does not depend on
//   the exponent of the input: 1e300 or 1e-300 run as fast as 1.
#pragma once

#include "sdg/io/point_set.hpp"

namespace sdg {

bool all_on_one_line(const std::vector<Point3>& points);
bool all_in_one_plane(const std::vector<Point3>& points);

// The factor, or 1 when the largest |coordinate| lies in [2^-kKeptExponent,
// 2^kKeptExponent] (no rescaling: the common case keeps its bytes, trace
// values included) or every coordinate is 0.
constexpr long kKeptExponent = 64;
Rational rescaling_factor(const std::vector<Point3>& points);

// The same set with every coordinate multiplied by `factor` > 0 (indices
// unchanged: a positive factor keeps the lexicographic order).
PointSet scaled_point_set(const PointSet& points, const Rational& factor);

}  // namespace sdg
