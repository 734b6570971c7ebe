#include "sdg/exact/angle_sum.hpp"

#include "sdg/exact/interval.hpp"

#include <CGAL/CORE_Expr.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/mpq_class.h>
#include <mpfr.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <stdexcept>

namespace sdg {
namespace {

// The enclosure of one angle at `prec` bits: cos = sign(d)·sqrt(d²/N), acos decreasing.
void enclose_angle(const ExactAngle& a, mpfr_prec_t prec, mpfr_t lo, mpfr_t hi) {
  const Rational r = a.dot() * a.dot() / a.norms();
  mpfr_t s_lo, s_hi;
  mpfr_inits2(prec, s_lo, s_hi, static_cast<mpfr_ptr>(nullptr));
  mpfr_set_q(s_lo, r.get_mpq_t(), MPFR_RNDD);
  mpfr_sqrt(s_lo, s_lo, MPFR_RNDD);
  mpfr_set_q(s_hi, r.get_mpq_t(), MPFR_RNDU);
  mpfr_sqrt(s_hi, s_hi, MPFR_RNDU);
  if (mpfr_cmp_ui(s_hi, 1) > 0) mpfr_set_ui(s_hi, 1, MPFR_RNDU);
  if (sgn(a.dot()) >= 0) {  // cos in [s_lo, s_hi]
    mpfr_acos(lo, s_hi, MPFR_RNDD);
    mpfr_acos(hi, s_lo, MPFR_RNDU);
  } else {  // cos in [−s_hi, −s_lo]
    mpfr_neg(s_lo, s_lo, MPFR_RNDN);  // exact
    mpfr_neg(s_hi, s_hi, MPFR_RNDN);
    mpfr_acos(lo, s_lo, MPFR_RNDD);
    mpfr_acos(hi, s_hi, MPFR_RNDU);
  }
  mpfr_clears(s_lo, s_hi, static_cast<mpfr_ptr>(nullptr));
}

// Sign of ΣA − ΣB from MPFR enclosures at `prec` bits; 0 when undecided.
// `width_ok` is set when the enclosure of the difference lies inside (−π/2, π/2).
int mpfr_sign(const std::vector<const ExactAngle*>& a, const std::vector<const ExactAngle*>& b, mpfr_prec_t prec,
              bool& width_ok) {
  mpfr_t lo, hi, x_lo, x_hi;
  mpfr_inits2(prec, lo, hi, x_lo, x_hi, static_cast<mpfr_ptr>(nullptr));
  mpfr_set_zero(lo, 1);
  mpfr_set_zero(hi, 1);
  for (const ExactAngle* x : a) {
    enclose_angle(*x, prec, x_lo, x_hi);
    mpfr_add(lo, lo, x_lo, MPFR_RNDD);
    mpfr_add(hi, hi, x_hi, MPFR_RNDU);
  }
  for (const ExactAngle* x : b) {
    enclose_angle(*x, prec, x_lo, x_hi);
    mpfr_sub(lo, lo, x_hi, MPFR_RNDD);
    mpfr_sub(hi, hi, x_lo, MPFR_RNDU);
  }
  const int s = mpfr_sgn(lo) > 0 ? 1 : (mpfr_sgn(hi) < 0 ? -1 : 0);
  width_ok = mpfr_cmp_d(lo, -1.5) > 0 && mpfr_cmp_d(hi, 1.5) < 0;  // π/2 > 1.5
  mpfr_clears(lo, hi, x_lo, x_hi, static_cast<mpfr_ptr>(nullptr));
  return s;
}

// A certified enclosure of cos y for a double y in [0, π + 2^-50], in interval
// arithmetic (docs/spec/def5.md): cos y = −sin x with x = y − π/2, |x| < 1.6, and
// sin x = x·Σ_{k<=10} (−x²)^k/(2k+1)! (Horner, outward rounding) plus the
// alternating series' remainder, at most |x|^23/23! < 2·10^-18 < 10^-17.
Interval cos_enclosure(double y) {
  // FastInterval under one rounding guard: the same outward-rounded operations
  // without saving and restoring the rounding mode at each one.
  const FastInterval::Protector upward;
  const FastInterval half_pi = FastInterval(3.141592653589793, 3.1415926535897936) / 2;  // π's double neighbours
  const FastInterval x = FastInterval(y) - half_pi, x2 = CGAL::square(x);
  FastInterval s(1);
  for (int k = 10; k >= 1; --k) s = FastInterval(1) - x2 * s / double((2 * k) * (2 * k + 1));
  return protected_interval(-(x * s + FastInterval(-1e-17, 1e-17)));
}

// The first enclosure of an angle, in doubles, from an interval c that contains
// its cosine (d/√N in interval arithmetic, from d and N or from the points):
// candidate end points from the C library's acos moved outward by δ, and each
// candidate certified through cos_enclosure (cos is decreasing on [0, π]:
// lo <= acos(c.sup) iff cos(lo) >= c.sup; hi >= acos(c.inf) iff cos(hi) <= c.inf).
// The library's accuracy is never trusted; false when no δ certifies both ends.
bool enclose_angle_in_doubles(const Interval& c, double& lo, double& hi) {
  constexpr double kPiUp = 3.1415926535897936;  // the double just above π
  const double c_hi = std::min(c.sup(), 1.0), c_lo = std::max(c.inf(), -1.0);
  bool lo_ok = false, hi_ok = false;
  for (const double delta : {0x1p-46, 0x1p-38, 0x1p-28}) {
    if (!lo_ok) {
      lo = std::acos(c_hi) - delta;
      lo_ok = lo <= 0 ? (lo = 0, true) : cos_enclosure(lo).inf() >= c_hi;
    }
    if (!hi_ok) {
      hi = std::acos(c_lo) + delta;
      hi_ok = hi >= kPiUp ? (hi = kPiUp, true) : cos_enclosure(hi).sup() <= c_lo;
    }
    if (lo_ok && hi_ok) return true;
  }
  return false;
}

CORE::Expr expr(const Rational& q) { return CORE::Expr(CORE::BigRat(q.get_mpq_t())); }

// Sign of Im(Π_A z · Π_B conj z), z = d + i·sqrt(N − d²).
int exact_sign(const std::vector<const ExactAngle*>& a, const std::vector<const ExactAngle*>& b) {
  CORE::Expr re(1), im(0);
  auto multiply = [&](const ExactAngle& x, int conj) {
    const CORE::Expr d = expr(x.dot());
    const CORE::Expr s = CORE::sqrt(expr(x.norms() - x.dot() * x.dot())) * conj;
    const CORE::Expr r2 = re * d - im * s;
    im = re * s + im * d;
    re = r2;
  };
  for (const ExactAngle* x : a) multiply(*x, 1);
  for (const ExactAngle* x : b) multiply(*x, -1);
  return im.sign();
}

Comparison from_sign(int s) { return s < 0 ? CGAL::SMALLER : (s > 0 ? CGAL::LARGER : CGAL::EQUAL); }

}  // namespace

ExactAngle::ExactAngle(const Vector3& u, const Vector3& v) {
  const Rational d = sdg::dot(u, v), n = squared_length(u) * squared_length(v);
  exact_.reset(new Exact{d, n, angle_key(d, n)});
  enclose_from_exact();
}

ExactAngle::ExactAngle(const Point3& p, const Point3& x, const Point3& a, const Point3& b)
    : corners_{&p, &x, &a, &b} {
  enclose_dihedral(point_box(p), point_box(x), point_box(a), point_box(b));
}

ExactAngle::ExactAngle(const EnclosedPoints& points, std::size_t p, std::size_t x, std::size_t a, std::size_t b)
    : corners_{&points[p], &points[x], &points[a], &points[b]} {
  enclose_dihedral(points.box(p), points.box(x), points.box(a), points.box(b));
}

void ExactAngle::enclose_dihedral(const Box& p, const Box& x, const Box& a, const Box& b) {
  // cos ∈ (na·nb)/√(|na|²|nb|²) in interval arithmetic on the coordinates'
  // enclosures: every operation rounds outward, so c contains the exact cosine
  // (FastInterval under one rounding guard, as in cos_enclosure).
  Interval c;
  bool positive = false;
  {
    const FastInterval::Protector upward;
    const FastIntervalVector3 fp = unprotected(p), px = unprotected(x) - fp;
    const FastIntervalVector3 na = cross(px, unprotected(a) - fp), nb = cross(px, unprotected(b) - fp);
    auto squared = [](const FastIntervalVector3& n) { return CGAL::square(n.x) + CGAL::square(n.y) + CGAL::square(n.z); };
    const FastInterval norms = squared(na) * squared(nb);
    positive = norms.inf() > 0;
    if (positive) c = protected_interval(sdg::dot(na, nb) / CGAL::sqrt(norms));
  }
  if (positive && enclose_angle_in_doubles(c, lo, hi)) return;
  enclose_from_exact();  // near 0 or π, or tiny normals: from the exact d and N
}

const ExactAngle::Exact& ExactAngle::exact() const {
  if (!exact_) {
    const Point3 &p = *corners_[0], &x = *corners_[1];
    const Vector3 px = x - p, na = cross(px, *corners_[2] - p), nb = cross(px, *corners_[3] - p);
    const Rational d = sdg::dot(na, nb), n = squared_length(na) * squared_length(nb);
    exact_.reset(new Exact{d, n, angle_key(d, n)});
  }
  return *exact_;
}

// The enclosure from the exact d and N: doubles, else MPFR at 64 bits.
void ExactAngle::enclose_from_exact() {
  if (enclose_angle_in_doubles(interval_of(dot()) / CGAL::sqrt(interval_of(norms())), lo, hi)) return;
  mpfr_t l, h;
  mpfr_inits2(64, l, h, static_cast<mpfr_ptr>(nullptr));
  enclose_angle(*this, 64, l, h);
  lo = mpfr_get_d(l, MPFR_RNDD);
  hi = mpfr_get_d(h, MPFR_RNDU);
  mpfr_clears(l, h, static_cast<mpfr_ptr>(nullptr));
}

void AngleSumBounds::add(double lo, double hi) {
  Interval s(lo_, hi_);
  s += Interval(lo, hi);
  lo_ = s.inf();
  hi_ = s.sup();
}

void enclose_angle_sum(const std::vector<const ExactAngle*>& a, double& lo, double& hi) {
  AngleSumBounds s;
  for (const ExactAngle* x : a) s.add(*x);
  lo = s.lo();
  hi = s.hi();
}

Comparison compare_angle_sums(std::vector<const ExactAngle*> a, std::vector<const ExactAngle*> b,
                              AngleSumStats* stats) {
  AngleSumStats ignored;
  AngleSumStats& count = stats ? *stats : ignored;
  double alo, ahi, blo, bhi;
  enclose_angle_sum(a, alo, ahi);
  enclose_angle_sum(b, blo, bhi);
  if (alo > bhi) return ++count.doubles, CGAL::LARGER;
  if (ahi < blo) return ++count.doubles, CGAL::SMALLER;
  // Cancellation. The same angle object on both sides cancels as it is (a
  // completion compared with itself, or sharing angles with the other). Other
  // equal angles have overlapping enclosures (both contain the value), so only
  // such angles are made exact and cancelled by key.
  std::sort(a.begin(), a.end(), std::less<const ExactAngle*>());
  std::sort(b.begin(), b.end(), std::less<const ExactAngle*>());
  std::vector<const ExactAngle*> da, db;
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(da), std::less<const ExactAngle*>());
  std::set_difference(b.begin(), b.end(), a.begin(), a.end(), std::back_inserter(db), std::less<const ExactAngle*>());
  auto overlaps_any = [](const ExactAngle* x, const std::vector<const ExactAngle*>& others) {
    return std::any_of(others.begin(), others.end(), [x](const ExactAngle* y) { return x->lo <= y->hi && y->lo <= x->hi; });
  };
  std::vector<const ExactAngle*> ra, rb, ca, cb;
  for (const ExactAngle* x : da) (overlaps_any(x, db) ? ca : ra).push_back(x);
  for (const ExactAngle* x : db) (overlaps_any(x, da) ? cb : rb).push_back(x);
  auto by_key = [](const ExactAngle* x, const ExactAngle* y) { return x->key() < y->key(); };
  std::sort(ca.begin(), ca.end(), by_key);
  std::sort(cb.begin(), cb.end(), by_key);
  std::size_t i = 0, j = 0;
  while (i < ca.size() || j < cb.size()) {
    if (j == cb.size() || (i < ca.size() && ca[i]->key() < cb[j]->key())) {
      ra.push_back(ca[i++]);
    } else if (i == ca.size() || cb[j]->key() < ca[i]->key()) {
      rb.push_back(cb[j++]);
    } else {
      ++i, ++j;  // equal angles cancel
    }
  }
  if (ra.empty() && rb.empty()) {
    ++count.cancelled;
    return CGAL::EQUAL;
  }
  if (ra.size() + rb.size() < a.size() + b.size()) {  // the cancelled widths are gone: doubles again
    enclose_angle_sum(ra, alo, ahi);
    enclose_angle_sum(rb, blo, bhi);
    if (alo > bhi) return ++count.doubles, CGAL::LARGER;
    if (ahi < blo) return ++count.doubles, CGAL::SMALLER;
  }
  bool width_ok = false;
  for (mpfr_prec_t prec = 128; prec <= 1024; prec *= 2) {
    const int s = mpfr_sign(ra, rb, prec, width_ok);
    if (s != 0) return ++count.mpfr, from_sign(s);
  }
  if (!width_ok) throw std::logic_error("compare_angle_sums: enclosure wider than pi/2 at 1024 bits");
  ++count.exact;
  return from_sign(exact_sign(ra, rb));
}

}  // namespace sdg
