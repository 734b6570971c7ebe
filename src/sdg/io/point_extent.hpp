// Two properties of a whole point set that the command line checks before a
// reconstruction (docs/spec/input.md, "Degenerate input" and "Scale"):
//
// - whether all points lie on one line (no triangle, hence no surface, is
//   possible) or in one plane (a flat surface may still be built);
// - the power of two that brings the largest coordinate near 1. Multiplying
//   every coordinate by 2^k is exact and multiplies every length by 2^k, so no
//   decision changes (every rule compares angles, or lengths with lengths; the
//   parameters are angles, factors and percentages). It keeps the certified
//   double filters inside the range of doubles, so that the time does not
//   depend on the exponent of the input (1e300 or 1e-300 as fast as 1).
#pragma once

#include "sdg/io/point_set.hpp"

namespace sdg {

bool all_on_one_line(const std::vector<Point3>& points);
bool all_in_one_plane(const std::vector<Point3>& points);

// k such that 2^k · max |coordinate| lies in [1/4, 4], or 0 when it already
// lies in [2^-kKeptExponent, 2^kKeptExponent] (no rescaling: the common case
// keeps its bytes, trace values included) or every coordinate is 0.
constexpr long kKeptExponent = 64;
long rescaling_exponent(const std::vector<Point3>& points);

// The same set with every coordinate multiplied by 2^k (indices unchanged:
// a positive factor keeps the lexicographic order).
PointSet scaled_by_power_of_two(const PointSet& points, long k);

}  // namespace sdg
