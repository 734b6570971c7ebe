// Certified double enclosures of exact rationals, for the interval filters in
// front of the exact predicates (docs/spec/exact.md, "Filters").
//
// interval_of(q) returns [lo, hi] with lo <= q <= hi, lo and hi adjacent or
// equal doubles. Fast path, when numerator and denominator fit in 53 bits
// (every decimal coordinate with up to 15 significant digits; read as single
// limbs, no GMP call): both convert to doubles exactly, x = n/d is one IEEE
// division, and the sign of the residual x·d − n, computed exactly by one
// fused multiply-add (the remainder of a correctly rounded division is a
// representable double), tells on which side of q the double x lies.
// Otherwise CGAL's MPFR-based conversion.
#pragma once

#include "sdg/exact/box.hpp"
#include "sdg/exact/rational.hpp"

#include <CGAL/Interval_nt.h>
#include <CGAL/mpq_class.h>

#include <cmath>
#include <cstdint>
#include <cstring>

namespace sdg {

using Interval = CGAL::Interval_nt<true>;

inline Interval interval_of(const Rational& q) {
  const mpz_srcptr n = q.get_num_mpz_t(), d = q.get_den_mpz_t();
  // One limb each (mpz_size, mpz_getlimbn and mpz_sgn are inline in gmp.h).
  constexpr mp_limb_t k53 = mp_limb_t(1) << 53;
  const mp_limb_t n_limb = mpz_getlimbn(n, 0), d_limb = mpz_getlimbn(d, 0);
  if (mpz_size(n) <= 1 && mpz_size(d) == 1 && n_limb < k53 && d_limb < k53) {
    const double nd = mpz_sgn(n) < 0 ? -double(n_limb) : double(n_limb), dd = double(d_limb);  // exact
    const double x = nd / dd;
    const double r = std::fma(x, dd, -nd);  // = x·d − n exactly
    if (r == 0) return Interval(x);
    // Here x is a normal double, 2^-53 <= |x| <= 2^53: its neighbours are one
    // unit in the last place away, i.e. its bit pattern ± 1 (std::nextafter).
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    const bool up_is_plus = x > 0;  // the pattern + 1 moves away from 0
    std::uint64_t above = up_is_plus ? bits + 1 : bits - 1, below = up_is_plus ? bits - 1 : bits + 1;
    double next_up, next_down;
    std::memcpy(&next_up, &above, sizeof above);
    std::memcpy(&next_down, &below, sizeof below);
    return r > 0 ? Interval(next_down, x) : Interval(x, next_up);
  }
  return Interval(CGAL::to_interval(q));
}

// Interval_nt<false>: the same outward-rounded operations without saving and
// restoring the rounding mode at each one. Valid only while a
// FastInterval::Protector lives (it sets rounding upward); convert with
// unprotected() BEFORE creating the protector (interval_of needs rounding to
// nearest), and back with protected_interval() after.
using FastInterval = CGAL::Interval_nt<false>;

template <class I>
struct BasicIntervalVector3 {
  I x, y, z;
};
using IntervalVector3 = BasicIntervalVector3<Interval>;
using FastIntervalVector3 = BasicIntervalVector3<FastInterval>;

inline IntervalVector3 interval_of(const Point3& p) { return {interval_of(p.x), interval_of(p.y), interval_of(p.z)}; }
inline IntervalVector3 interval_of(const Vector3& v) { return {interval_of(v.x), interval_of(v.y), interval_of(v.z)}; }

inline FastInterval unprotected(const Interval& i) { return FastInterval(i.inf(), i.sup()); }
inline FastIntervalVector3 unprotected(const IntervalVector3& v) {
  return {unprotected(v.x), unprotected(v.y), unprotected(v.z)};
}
inline Interval protected_interval(const FastInterval& i) { return Interval(i.inf(), i.sup()); }
// interval_of, then unprotected: call before creating the protector.
inline FastInterval unprotected_interval_of(const Rational& q) { return unprotected(interval_of(q)); }
inline FastIntervalVector3 unprotected_interval_of(const Point3& p) { return unprotected(interval_of(p)); }
inline FastIntervalVector3 unprotected_interval_of(const Vector3& v) { return unprotected(interval_of(v)); }

// A vector enclosure kept as a Box (its [inf, sup] per coordinate) and back.
template <class I>
Box box_of(const BasicIntervalVector3<I>& v) {
  return {{v.x.inf(), v.y.inf(), v.z.inf()}, {v.x.sup(), v.y.sup(), v.z.sup()}};
}
inline IntervalVector3 interval_of(const Box& b) {
  return {Interval(b.lo[0], b.hi[0]), Interval(b.lo[1], b.hi[1]), Interval(b.lo[2], b.hi[2])};
}
inline FastIntervalVector3 unprotected(const Box& b) {
  return {FastInterval(b.lo[0], b.hi[0]), FastInterval(b.lo[1], b.hi[1]), FastInterval(b.lo[2], b.hi[2])};
}

template <class I>
BasicIntervalVector3<I> operator-(const BasicIntervalVector3<I>& a, const BasicIntervalVector3<I>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
// dot and cross are always inlined: GCC otherwise emits a call per use, and
// the filters spend more on passing six intervals than on the products.
template <class I>
[[gnu::always_inline]] inline I dot(const BasicIntervalVector3<I>& a, const BasicIntervalVector3<I>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class I>
[[gnu::always_inline]] inline BasicIntervalVector3<I> cross(const BasicIntervalVector3<I>& a, const BasicIntervalVector3<I>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
// True when some component certainly differs from 0 (then the exact vector is non-zero).
template <class I>
bool certainly_nonzero(const BasicIntervalVector3<I>& v) {
  return v.x.inf() > 0 || v.x.sup() < 0 || v.y.inf() > 0 || v.y.sup() < 0 || v.z.inf() > 0 || v.z.sup() < 0;
}

}  // namespace sdg
