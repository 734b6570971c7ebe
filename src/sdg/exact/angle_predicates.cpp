// Certified angle predicates; see angle_predicates.hpp for the mathematics.
#include "sdg/exact/angle_predicates.hpp"

#include "sdg/exact/enclosed_points.hpp"

#include "sdg/exact/interval.hpp"

#include <mpfr.h>

#include <optional>

#include <stdexcept>
#include <string>

namespace sdg {
namespace {

constexpr mpfr_prec_t kFirstPrecision = 128;
constexpr mpfr_prec_t kMaxPrecision = mpfr_prec_t(1) << 24;

Comparison from_sign(int s) { return s < 0 ? CGAL::SMALLER : (s > 0 ? CGAL::LARGER : CGAL::EQUAL); }
Comparison reversed(Comparison c) { return from_sign(-int(c)); }

// 2θ mod 360 for θ = p/q degrees, as the rational in [0, 360).
Rational twice_mod_360(const Rational& degrees) {
  Rational t = 2 * degrees;
  mpz_class k = t.get_num() / (360 * t.get_den());  // floor for t >= 0
  Rational r = t - Rational(k * 360);
  r.canonicalize();
  return r;
}

// cos²θ when it is rational: cos 2θ ∈ {0, ±1/2, ±1} (Niven), else nothing.
bool rational_cos_squared_of(const Rational& degrees, Rational& out) {
  const Rational r = twice_mod_360(degrees);
  if (r.get_den() != 1) return false;
  const long a = r.get_num().get_si();
  switch (a) {
    case 0: out = 1; return true;
    case 60: case 300: out = Rational(3, 4); return true;
    case 90: case 270: out = Rational(1, 2); return true;
    case 120: case 240: out = Rational(1, 4); return true;
    case 180: out = 0; return true;
    default: return false;
  }
}

}  // namespace

// An enclosure lo <= cos²θ <= hi with rational end points.
struct AngleThreshold::Bounds {
  Rational lo, hi;
};

namespace {

// Encloses cos²θ for θ = p/q degrees at the given precision: θ in radians is
// enclosed with directed rounding (p/q and π bounded below and above), cos is
// decreasing on [0, π] so its bounds come from the opposite ends, and the
// square of the enclosure is taken exactly in rationals.
AngleThreshold::Bounds* enclose_cos_squared(const Rational& degrees, mpfr_prec_t prec) {
  mpfr_t lo, hi, pi;
  mpfr_inits2(prec + 16, lo, hi, pi, static_cast<mpfr_ptr>(nullptr));
  mpfr_set_q(lo, degrees.get_mpq_t(), MPFR_RNDD);
  mpfr_set_q(hi, degrees.get_mpq_t(), MPFR_RNDU);
  mpfr_const_pi(pi, MPFR_RNDD);
  mpfr_mul(lo, lo, pi, MPFR_RNDD);
  mpfr_const_pi(pi, MPFR_RNDU);
  mpfr_mul(hi, hi, pi, MPFR_RNDU);
  mpfr_div_ui(lo, lo, 180, MPFR_RNDD);  // θ_lo <= θ in radians
  mpfr_div_ui(hi, hi, 180, MPFR_RNDU);  // θ_hi >= θ
  mpfr_const_pi(pi, MPFR_RNDU);
  if (mpfr_cmp(hi, pi) > 0) mpfr_set(hi, pi, MPFR_RNDU);
  if (mpfr_sgn(lo) < 0) mpfr_set_zero(lo, 1);
  mpfr_cos(pi, lo, MPFR_RNDU);  // cos θ <= cos θ_lo
  mpfr_cos(lo, hi, MPFR_RNDD);  // cos θ >= cos θ_hi
  Rational cos_lo, cos_hi;
  mpfr_get_q(cos_lo.get_mpq_t(), lo);
  mpfr_get_q(cos_hi.get_mpq_t(), pi);
  mpfr_clears(lo, hi, pi, static_cast<mpfr_ptr>(nullptr));
  auto* b = new AngleThreshold::Bounds;
  const Rational sq_lo = cos_lo * cos_lo, sq_hi = cos_hi * cos_hi;
  b->hi = std::max(sq_lo, sq_hi);
  b->lo = sgn(cos_lo) == sgn(cos_hi) ? std::min(sq_lo, sq_hi) : Rational(0);
  return b;
}

}  // namespace

AngleThreshold::AngleThreshold(const Rational& degrees) : degrees_(degrees) {
  degrees_.canonicalize();
  if (degrees_ < 0 || degrees_ > 180)
    throw std::invalid_argument("angle threshold must lie in [0, 180] degrees, got " + degrees_.get_str());
  cos_sign_ = degrees_ < 90 ? 1 : (degrees_ == 90 ? 0 : -1);
  rational_cos_squared_ = rational_cos_squared_of(degrees_, cos_squared_);
  if (!rational_cos_squared_) first_bounds_.reset(enclose_cos_squared(degrees_, kFirstPrecision));
  const Interval lo = interval_of(rational_cos_squared_ ? cos_squared_ : first_bounds_->lo);
  const Interval hi = interval_of(rational_cos_squared_ ? cos_squared_ : first_bounds_->hi);
  cos_squared_lo_ = lo.inf();
  cos_squared_hi_ = hi.sup();
}

AngleThreshold::~AngleThreshold() = default;

AngleThreshold::AngleThreshold(const AngleThreshold& other)
    : degrees_(other.degrees_),
      cos_sign_(other.cos_sign_),
      rational_cos_squared_(other.rational_cos_squared_),
      cos_squared_(other.cos_squared_),
      cos_squared_lo_(other.cos_squared_lo_),
      cos_squared_hi_(other.cos_squared_hi_),
      first_bounds_(other.first_bounds_ ? new Bounds(*other.first_bounds_) : nullptr) {}

AngleThreshold& AngleThreshold::operator=(const AngleThreshold& other) {
  if (this != &other) {
    AngleThreshold copy(other);
    std::swap(degrees_, copy.degrees_);
    std::swap(cos_sign_, copy.cos_sign_);
    std::swap(rational_cos_squared_, copy.rational_cos_squared_);
    std::swap(cos_squared_, copy.cos_squared_);
    std::swap(cos_squared_lo_, copy.cos_squared_lo_);
    std::swap(cos_squared_hi_, copy.cos_squared_hi_);
    std::swap(first_bounds_, copy.first_bounds_);
  }
  return *this;
}

Comparison AngleThreshold::compare_with_cos_squared(const Rational& r) const {
  if (rational_cos_squared_) return from_sign(cmp(r, cos_squared_));
  // cos²θ is irrational, so r != cos²θ: refine until the enclosure excludes r.
  if (r < first_bounds_->lo) return CGAL::SMALLER;
  if (r > first_bounds_->hi) return CGAL::LARGER;
  for (mpfr_prec_t prec = 2 * kFirstPrecision; prec <= kMaxPrecision; prec *= 2) {
    std::unique_ptr<Bounds> b(enclose_cos_squared(degrees_, prec));
    if (r < b->lo) return CGAL::SMALLER;
    if (r > b->hi) return CGAL::LARGER;
  }
  throw std::logic_error("angle comparison undecided at 2^24 bits (threshold " + degrees_.get_str() + ")");
}

namespace {

// Sign of an interval when certain, else kUnknown.
constexpr int kUnknown = 2;
template <class I>
int certain_sign(const I& x) {
  return x.inf() > 0 ? 1 : (x.sup() < 0 ? -1 : (x.inf() == 0 && x.sup() == 0 ? 0 : kUnknown));
}

// The filter of compare_angle: the same decision on enclosures of u and v;
// nullopt when the intervals do not decide it. The caller holds a
// FastInterval::Protector.
std::optional<Comparison> filtered_compare_angle(const FastIntervalVector3& u, const FastIntervalVector3& v,
                                                 const AngleThreshold& theta) {
  const FastInterval d = dot(u, v);
  const int sd = certain_sign(d);
  if (sd == kUnknown) return std::nullopt;
  const int sc = theta.cos_sign();
  if (sd != sc) return reversed(from_sign(sd - sc));
  if (sd == 0) return CGAL::EQUAL;
  const FastInterval r = CGAL::square(d) / (dot(u, u) * dot(v, v));
  Comparison squares;
  if (r.sup() < theta.cos_squared_lo()) squares = CGAL::SMALLER;
  else if (r.inf() > theta.cos_squared_hi()) squares = CGAL::LARGER;
  else return std::nullopt;
  return reversed(sd > 0 ? squares : reversed(squares));
}

}  // namespace

std::optional<Comparison> compare_angle_filtered(const IntervalVector3& u, const IntervalVector3& v,
                                                 const AngleThreshold& theta) {
  const FastIntervalVector3 iu = unprotected(u), iv = unprotected(v);
  const FastInterval::Protector upward;
  return filtered_compare_angle(iu, iv, theta);
}

// cos(angle(u, v)) = d / sqrt(n) compared with cos θ; the angle compares the other way.
Comparison compare_angle(const Vector3& u, const Vector3& v, const AngleThreshold& theta) {
  {
    const FastIntervalVector3 iu = unprotected_interval_of(u), iv = unprotected_interval_of(v);
    const FastInterval::Protector upward;
    if (const auto filtered = filtered_compare_angle(iu, iv, theta)) return *filtered;
  }
  const Rational d = dot(u, v);
  const int sd = sgn(d);
  const int sc = theta.cos_sign();
  Comparison cos_cmp;  // cos(angle) vs cos θ
  if (sd != sc) {
    cos_cmp = from_sign(sd - sc);
  } else if (sd == 0) {
    cos_cmp = CGAL::EQUAL;
  } else {
    const Rational r = d * d / (squared_length(u) * squared_length(v));
    const Comparison squares = theta.compare_with_cos_squared(r);
    cos_cmp = sd > 0 ? squares : reversed(squares);
  }
  return reversed(cos_cmp);
}

Comparison compare_angle_at(const Point3& p, const Point3& a, const Point3& b, const AngleThreshold& theta) {
  {
    const FastIntervalVector3 ip = unprotected_interval_of(p), ia = unprotected_interval_of(a),
                              ib = unprotected_interval_of(b);
    const FastInterval::Protector upward;
    if (const auto filtered = filtered_compare_angle(ia - ip, ib - ip, theta)) return *filtered;
  }
  return compare_angle(a - p, b - p, theta);
}

int sign_dot(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  {
    const FastIntervalVector3 ia = unprotected_interval_of(a), ib = unprotected_interval_of(b),
                              ic = unprotected_interval_of(c), id = unprotected_interval_of(d);
    const FastInterval::Protector upward;
    const FastInterval s = dot(ib - ia, id - ic);
    if (s.inf() > 0) return 1;
    if (s.sup() < 0) return -1;
  }
  return sgn(dot(b - a, d - c));
}

namespace {

// Precondition: ip, ia, ib enclose p, a, b, converted before the protector.
bool collinear_given(const Point3& p, const Point3& a, const Point3& b, const FastIntervalVector3& ip,
                     const FastIntervalVector3& ia, const FastIntervalVector3& ib) {
  {
    const FastInterval::Protector upward;
    if (certainly_nonzero(cross(ia - ip, ib - ip))) return false;
  }
  return is_zero(cross(a - p, b - p));
}

}  // namespace

bool collinear(const Point3& p, const Point3& a, const Point3& b) {
  return collinear_given(p, a, b, unprotected_interval_of(p), unprotected_interval_of(a), unprotected_interval_of(b));
}

bool collinear(const EnclosedPoints& points, std::size_t p, std::size_t a, std::size_t b) {
  return collinear_given(points[p], points[a], points[b], unprotected(points.box(p)), unprotected(points.box(a)),
                         unprotected(points.box(b)));
}

Comparison compare_angles(const Vector3& u1, const Vector3& v1, const Vector3& u2, const Vector3& v2) {
  {  // the filter: the same decision in intervals
    const FastIntervalVector3 iu1 = unprotected_interval_of(u1), iv1 = unprotected_interval_of(v1),
                              iu2 = unprotected_interval_of(u2), iv2 = unprotected_interval_of(v2);
    const FastInterval::Protector upward;
    const FastInterval d1 = dot(iu1, iv1), d2 = dot(iu2, iv2);
    const int s1 = certain_sign(d1), s2 = certain_sign(d2);
    if (s1 != kUnknown && s2 != kUnknown) {
      if (s1 != s2) return reversed(from_sign(s1 - s2));
      if (s1 == 0) return CGAL::EQUAL;
      const int s = certain_sign(CGAL::square(d1) * dot(iu2, iu2) * dot(iv2, iv2) -
                                 CGAL::square(d2) * dot(iu1, iu1) * dot(iv1, iv1));
      if (s == 1 || s == -1) return reversed(s1 > 0 ? from_sign(s) : reversed(from_sign(s)));
    }
  }
  const Rational d1 = dot(u1, v1), d2 = dot(u2, v2);
  const int s1 = sgn(d1), s2 = sgn(d2);
  Comparison cos_cmp;  // cos(angle1) vs cos(angle2)
  if (s1 != s2) {
    cos_cmp = from_sign(s1 - s2);
  } else if (s1 == 0) {
    cos_cmp = CGAL::EQUAL;
  } else {
    const Rational lhs = d1 * d1 * squared_length(u2) * squared_length(v2);
    const Rational rhs = d2 * d2 * squared_length(u1) * squared_length(v1);
    const Comparison squares = from_sign(cmp(lhs, rhs));
    cos_cmp = s1 > 0 ? squares : reversed(squares);
  }
  return reversed(cos_cmp);
}

Comparison compare_dihedral_angle(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                                  const AngleThreshold& theta) {
  {
    const FastIntervalVector3 ia = unprotected_interval_of(a), ib = unprotected_interval_of(b),
                              ic = unprotected_interval_of(c), id = unprotected_interval_of(d);
    const FastInterval::Protector upward;
    const FastIntervalVector3 iab = ib - ia;
    if (const auto filtered = filtered_compare_angle(cross(iab, ic - ia), cross(iab, id - ia), theta)) return *filtered;
  }
  const Vector3 ab = b - a;
  return compare_angle(cross(ab, c - a), cross(ab, d - a), theta);
}

}  // namespace sdg
