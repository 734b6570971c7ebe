// Interval enclosures of the exact coordinates, for filters: a sign is taken
// from the interval only when the interval excludes zero; otherwise the caller
// falls back to the exact rationals. No decision is taken on a double.
#pragma once

#include "exact_vector.hpp"

#include <CGAL/Interval_nt.h>
#include <CGAL/mpq_class.h>

#include <optional>

namespace sdg::verify {

using Interval = CGAL::Interval_nt<true>;  // protects the rounding mode itself, per operation
// For hot loops: valid only while a CGAL::Protect_FPU_rounding<true> guard is alive.
using UnprotectedInterval = CGAL::Interval_nt<false>;

template <class I>
struct BasicIntervalVector3 {
  I x, y, z;
};
using IntervalVector3 = BasicIntervalVector3<Interval>;
using UnprotectedIntervalVector3 = BasicIntervalVector3<UnprotectedInterval>;

inline Interval enclose(const Rational& q) { return Interval(CGAL::to_interval(q)); }
inline IntervalVector3 enclose(const ExactPoint& p) { return {enclose(p.x), enclose(p.y), enclose(p.z)}; }
inline UnprotectedIntervalVector3 unprotected(const IntervalVector3& v) {
  return {UnprotectedInterval(v.x.pair()), UnprotectedInterval(v.y.pair()), UnprotectedInterval(v.z.pair())};
}

template <class I>
BasicIntervalVector3<I> operator-(const BasicIntervalVector3<I>& a, const BasicIntervalVector3<I>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class I>
I dot(const BasicIntervalVector3<I>& a, const BasicIntervalVector3<I>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class I>
BasicIntervalVector3<I> cross(const BasicIntervalVector3<I>& a, const BasicIntervalVector3<I>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// The sign of the enclosed number when the interval decides it.
template <class I>
std::optional<int> certain_sign(const I& i) {
  if (i.inf() > 0) return 1;
  if (i.sup() < 0) return -1;
  if (i.inf() == 0 && i.sup() == 0) return 0;
  return std::nullopt;
}

}  // namespace sdg::verify
