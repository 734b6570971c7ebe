// Approximate numbers for the trace's "values" (docs/spec/trace.md): lengths
// and angles in double precision, for a reader of an explanation. They are
// computed from exact quantities after a decision has been taken and never
// take part in one.
#pragma once

#include "sdg/exact/rational.hpp"

#include <algorithm>
#include <cmath>

namespace sdg {

inline double approx(const Rational& r) { return r.get_d(); }

inline double approx_length(const Vector3& v) { return std::sqrt(approx(squared_length(v))); }

// The angle between u and v in degrees, 0..180 (0 when one of them is zero).
inline double approx_angle_degrees(const Vector3& u, const Vector3& v) {
  const double n = approx_length(u) * approx_length(v);
  if (n == 0) return 0;
  const double c = std::clamp(approx(dot(u, v)) / n, -1.0, 1.0);
  return std::acos(c) * 180.0 / M_PI;
}

}  // namespace sdg
