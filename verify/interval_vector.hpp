// Interval enclosures of the exact coordinates, for filters: a sign is taken
// from the interval only when the interval excludes zero; otherwise the caller
// falls back to the exact rationals. No decision is taken on a double.
#pragma once

#include "sdg/exact/rational.hpp"

#include <CGAL/Interval_nt.h>
#include <CGAL/mpq_class.h>

#include <optional>

namespace sdg::verify {

using Interval = CGAL::Interval_nt<true>;  // protects the rounding mode itself

struct IntervalVector3 {
  Interval x, y, z;
};

inline Interval enclose(const Rational& q) { return Interval(CGAL::to_interval(q)); }
inline IntervalVector3 enclose(const Point3& p) { return {enclose(p.x), enclose(p.y), enclose(p.z)}; }

inline IntervalVector3 operator-(const IntervalVector3& a, const IntervalVector3& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline Interval dot(const IntervalVector3& a, const IntervalVector3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline IntervalVector3 cross(const IntervalVector3& a, const IntervalVector3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// The sign of the enclosed number when the interval decides it.
inline std::optional<int> certain_sign(const Interval& i) {
  if (i.inf() > 0) return 1;
  if (i.sup() < 0) return -1;
  if (i.inf() == 0 && i.sup() == 0) return 0;
  return std::nullopt;
}

}  // namespace sdg::verify
