#include "sdg/spatial/box.hpp"

#include "sdg/exact/interval.hpp"

#include <algorithm>
#include <cmath>

namespace sdg {
namespace {

// Everything below in FastInterval under one rounding guard per box
// (exact/interval.hpp): the coordinates are enclosed before it.
//
// An interval containing |ab| (sqrt of an interval is rounded outward).
FastInterval length(const FastIntervalVector3& a, const FastIntervalVector3& b) {
  const FastIntervalVector3 d = a - b;
  return CGAL::sqrt(dot(d, d));
}

// The enclosure of a box's factor. The factors are thresholds made from
// doubles (tan_upper_bound, the spindle reach: a 53-bit numerator over a power
// of two up to 2^63 or beyond), which interval_of's 53-bit fast path does not
// take; such a one-limb dyadic rational is exactly the double n·2^-k.
FastInterval factor_enclosure(const Rational& factor) {
  const mpz_srcptr n = factor.get_num_mpz_t(), d = factor.get_den_mpz_t();
  const mp_limb_t n_limb = mpz_getlimbn(n, 0), d_limb = mpz_getlimbn(d, 0);
  if (mpz_size(n) <= 1 && mpz_size(d) == 1 && n_limb < (mp_limb_t(1) << 53) && (d_limb & (d_limb - 1)) == 0)
    return FastInterval(std::ldexp(mpz_sgn(n) < 0 ? -double(n_limb) : double(n_limb), -__builtin_ctzll(d_limb)));
  return unprotected_interval_of(factor);
}

Box inflate(const FastIntervalVector3& a, const FastIntervalVector3& b, const FastInterval& margin) {
  const FastInterval ac[3] = {a.x, a.y, a.z}, bc[3] = {b.x, b.y, b.z};
  Box box;
  for (int k = 0; k < 3; ++k) {
    box.lo[k] = (FastInterval(std::min(ac[k].inf(), bc[k].inf())) - margin).inf();
    box.hi[k] = (FastInterval(std::max(ac[k].sup(), bc[k].sup())) + margin).sup();
  }
  return box;
}

}  // namespace

Box segment_reach_box(const Point3& a, const Point3& b, const Rational& factor) {
  return segment_reach_box(point_box(a), point_box(b), factor);
}

Box segment_reach_box(const Box& a, const Box& b, const Rational& factor) {
  const FastIntervalVector3 ia = unprotected(a), ib = unprotected(b);
  const FastInterval f = factor_enclosure(factor);
  const FastInterval::Protector upward;
  return inflate(ia, ib, f * length(ia, ib));
}

Box ball_box(const Point3& c, const Point3& a, const Point3& b, const Rational& factor) {
  return ball_box(point_box(c), point_box(a), point_box(b), factor);
}

Box ball_box(const Box& c, const Box& a, const Box& b, const Rational& factor) {
  const FastIntervalVector3 ic = unprotected(c), ia = unprotected(a), ib = unprotected(b);
  const FastInterval f = factor_enclosure(factor);
  const FastInterval::Protector upward;
  return inflate(ic, ic, f * length(ia, ib));
}

Box midpoint_ball_box(const Point3& a, const Point3& b, const Rational& factor) {
  const FastIntervalVector3 ia = unprotected_interval_of(a), ib = unprotected_interval_of(b);
  const FastInterval f = factor_enclosure(factor);
  const FastInterval::Protector upward;
  const FastInterval half(0.5);
  const FastIntervalVector3 m{(ia.x + ib.x) * half, (ia.y + ib.y) * half, (ia.z + ib.z) * half};
  return inflate(m, m, f * length(ia, ib));
}

}  // namespace sdg

#include "sdg/exact/angle_predicates.hpp"

#include <cmath>
#include <stdexcept>

namespace sdg {

Rational tan_upper_bound(const Rational& degrees) {
  if (degrees < 0 || degrees >= 90) throw std::invalid_argument("tan_upper_bound: need 0 <= degrees < 90");
  const AngleThreshold theta(degrees);
  double guess = std::tan(degrees.get_d() * 3.14159265358979323846 / 180) * (1 + 1e-9) + 1e-12;
  for (;;) {
    const Rational t(guess);  // exact value of the double
    // angle((1,0,0), (1,t,0)) = atan t; it exceeds θ exactly when t > tan θ.
    if (compare_angle({1, 0, 0}, {1, t, 0}, theta) == CGAL::LARGER) return t;
    guess *= 2;
  }
}

}  // namespace sdg
