// See angle_threshold.hpp: exact angle-against-threshold and angle-against-angle.
#include "angle_threshold.hpp"

#include <mpfr.h>

#include <cmath>
#include <stdexcept>

namespace sdg::verify {
namespace {

// [lo, hi] ∋ cos²θ for θ = p/q degrees, at `bits` of precision.
std::pair<Rational, Rational> squared_cosine_enclosure(const Rational& degrees, mpfr_prec_t bits) {
  // cos 2θ = cos(2π·x/u) with x = p, u = 180·q.
  const mpz_class p = degrees.get_num();
  const mpz_class q = degrees.get_den();
  const mpz_class u = 180 * q;
  if (!u.fits_ulong_p()) throw std::invalid_argument("angle threshold denominator too large");
  mpfr_t x, lo, hi;
  const mpfr_prec_t x_bits = std::max<mpfr_prec_t>(64, static_cast<mpfr_prec_t>(mpz_sizeinbase(p.get_mpz_t(), 2)) + 1);
  mpfr_init2(x, x_bits);
  mpfr_init2(lo, bits);
  mpfr_init2(hi, bits);
  mpfr_set_z(x, p.get_mpz_t(), MPFR_RNDN);  // exact: x has enough bits
  mpfr_cosu(lo, x, u.get_ui(), MPFR_RNDD);
  mpfr_cosu(hi, x, u.get_ui(), MPFR_RNDU);
  Rational lo_q, hi_q;
  mpfr_get_q(lo_q.get_mpq_t(), lo);
  mpfr_get_q(hi_q.get_mpq_t(), hi);
  mpfr_clears(x, lo, hi, static_cast<mpfr_ptr>(nullptr));
  return {(1 + lo_q) / 2, (1 + hi_q) / 2};
}

// cos 2θ when it is rational (θ in [0, 180], so 2θ in [0, 360]).
std::optional<Rational> rational_cosine_of_double_angle(const Rational& degrees) {
  const Rational twice = 2 * degrees;
  if (twice.get_den() != 1) return std::nullopt;
  const long t = twice.get_num().get_si();
  switch (t) {
    case 0: case 360: return Rational(1);
    case 60: case 300: return Rational(1, 2);
    case 90: case 270: return Rational(0);
    case 120: case 240: return Rational(-1, 2);
    case 180: return Rational(-1);
    default: return std::nullopt;
  }
}

}  // namespace

AngleThreshold::AngleThreshold(const Rational& degrees) : degrees_(degrees) {
  if (degrees < 0 || degrees > 180) throw std::invalid_argument("angle threshold must lie in [0, 180] degrees");
  cosine_sign_ = degrees < 90 ? 1 : (degrees == 90 ? 0 : -1);
  if (auto c2 = rational_cosine_of_double_angle(degrees)) exact_squared_cosine_ = (1 + *c2) / 2;
  if (exact_squared_cosine_) {
    squared_cosine_interval_ = enclose(*exact_squared_cosine_);
  } else {
    enclosures_.push_back(squared_cosine_enclosure(degrees_, 64));
    squared_cosine_interval_ = Interval(enclose(enclosures_[0].first).inf(), enclose(enclosures_[0].second).sup());
  }
}

std::optional<int> AngleThreshold::compare(const IntervalVector3& u, const IntervalVector3& v) const {
  const std::optional<int> d_sign = certain_sign(dot(u, v));
  if (!d_sign) return std::nullopt;
  if (*d_sign != cosine_sign_) return *d_sign > cosine_sign_ ? -1 : 1;
  if (*d_sign == 0) return 0;
  const Interval d = dot(u, v);
  const std::optional<int> c = certain_sign(d * d - squared_cosine_interval_ * (dot(u, u) * dot(v, v)));
  if (!c || *c == 0) return std::nullopt;
  return *d_sign > 0 ? -*c : *c;
}

int AngleThreshold::compare_with_squared_cosine(const Rational& x) const {
  if (exact_squared_cosine_) return sgn(x - *exact_squared_cosine_);
  for (std::size_t k = 0;; ++k) {
    if (k == enclosures_.size()) {
      const mpfr_prec_t bits = static_cast<mpfr_prec_t>(64) << k;
      if (bits > (1 << 24)) throw std::runtime_error("angle threshold comparison did not separate");
      enclosures_.push_back(squared_cosine_enclosure(degrees_, bits));
    }
    const auto& [lo, hi] = enclosures_[k];
    if (x < lo) return -1;
    if (x > hi) return 1;
  }
}

int AngleThreshold::compare(const ExactVector& u, const ExactVector& v) const {
  const Rational d = dot(u, v);
  const int d_sign = sgn(d);
  // s = sign(cos(angle) − cos θ); the result is −s.
  int s;
  if (d_sign != cosine_sign_) {
    s = d_sign > cosine_sign_ ? 1 : -1;
  } else if (d_sign == 0) {
    s = 0;
  } else {
    const Rational squared_cos = d * d / (squared_length(u) * squared_length(v));
    const int c = compare_with_squared_cosine(squared_cos);
    s = d_sign > 0 ? c : -c;
  }
  return -s;
}

int compare_angles(const ExactVector& u1, const ExactVector& v1, const ExactVector& u2, const ExactVector& v2) {
  // sign(cos α1 − cos α2), then negate.
  const Rational d1 = dot(u1, v1), d2 = dot(u2, v2);
  const int s1 = sgn(d1), s2 = sgn(d2);
  int s;
  if (s1 != s2) {
    s = s1 > s2 ? 1 : -1;
  } else if (s1 == 0) {
    s = 0;
  } else {
    const Rational n1 = squared_length(u1) * squared_length(v1);
    const Rational n2 = squared_length(u2) * squared_length(v2);
    const int c = sgn(d1 * d1 * n2 - d2 * d2 * n1);
    s = s1 > 0 ? c : -c;
  }
  return -s;
}

std::optional<int> compare_angles(const IntervalVector3& u1, const IntervalVector3& v1, const IntervalVector3& u2,
                                  const IntervalVector3& v2) {
  const Interval d1 = dot(u1, v1), d2 = dot(u2, v2);
  const std::optional<int> s1 = certain_sign(d1), s2 = certain_sign(d2);
  if (!s1 || !s2) return std::nullopt;
  if (*s1 != *s2) return *s1 > *s2 ? -1 : 1;
  if (*s1 == 0) return 0;
  const std::optional<int> c =
      certain_sign(d1 * d1 * (dot(u2, u2) * dot(v2, v2)) - d2 * d2 * (dot(u1, u1) * dot(v1, v1)));
  if (!c || *c == 0) return std::nullopt;
  return *s1 > 0 ? -*c : *c;
}

double approximate_degrees(const ExactVector& u, const ExactVector& v) {
  const double d = dot(u, v).get_d();
  const double c = std::sqrt(squared_length(cross(u, v)).get_d());
  return std::atan2(c, d) * 180.0 / M_PI;
}

}  // namespace sdg::verify
