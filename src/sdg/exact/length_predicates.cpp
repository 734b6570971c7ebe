#include "sdg/exact/length_predicates.hpp"

#include "sdg/exact/interval.hpp"

#include <CGAL/CORE_Expr.h>
#include <CGAL/mpq_class.h>

#include <algorithm>

namespace sdg {
namespace {

CORE::Expr exact(const Rational& r) { return CORE::Expr(CORE::BigRat(r.get_mpq_t())); }

// Enclosures of |pq|² and |pq| from enclosures of the points (no exact
// subtraction), under one rounding guard per call.
Interval squared_distance_enclosure(const Point3& p, const Point3& q) {
  const FastIntervalVector3 ip = unprotected_interval_of(p), iq = unprotected_interval_of(q);
  const FastInterval::Protector upward;
  const FastIntervalVector3 d = ip - iq;
  return protected_interval(CGAL::square(d.x) + CGAL::square(d.y) + CGAL::square(d.z));
}

Interval distance_enclosure(const Point3& p, const Point3& q) {
  const FastIntervalVector3 ip = unprotected_interval_of(p), iq = unprotected_interval_of(q);
  const FastInterval::Protector upward;
  const FastIntervalVector3 d = ip - iq;
  return protected_interval(CGAL::sqrt(CGAL::square(d.x) + CGAL::square(d.y) + CGAL::square(d.z)));
}

}  // namespace

ClosedBall::ClosedBall(const Point3& centre, const Point3& a, const Point3& b) : centre_(centre), a_(a), b_(b) {
  const Interval r = squared_distance_enclosure(a, b);
  radius_squared_lo_ = r.inf();
  radius_squared_hi_ = r.sup();
}

bool ClosedBall::contains(const Point3& q) const {
  const Interval d = squared_distance_enclosure(q, centre_);
  if (d.sup() <= radius_squared_lo_) return true;
  if (d.inf() > radius_squared_hi_) return false;
  if (!radius_squared_) radius_squared_ = squared_distance(a_, b_);
  return squared_distance(q, centre_) <= *radius_squared_;
}

bool longer(const Point3& u, const Point3& v, const Point3& x, const Point3& y) {
  {  // the squared lengths' enclosures decide when they are apart
    const FastIntervalVector3 iu = unprotected_interval_of(u), iv = unprotected_interval_of(v),
                              ix = unprotected_interval_of(x), iy = unprotected_interval_of(y);
    const FastInterval::Protector upward;
    const FastIntervalVector3 uv = iv - iu, xy = iy - ix;
    const FastInterval l_uv = dot(uv, uv), l_xy = dot(xy, xy);
    if (l_uv.inf() > l_xy.sup()) return true;
    if (l_uv.sup() <= l_xy.inf()) return false;
  }
  return squared_distance(u, v) > squared_distance(x, y);
}

bool within_scaled_longer(const Point3& a, const Point3& b, const Rational& factor, const Point3& c, const Point3& d,
                          const Point3& e, const Point3& f) {
  {  // the same comparison on enclosures of the points
    const FastIntervalVector3 ia = unprotected_interval_of(a), ib = unprotected_interval_of(b),
                              ic = unprotected_interval_of(c), id = unprotected_interval_of(d),
                              ie = unprotected_interval_of(e), if_ = unprotected_interval_of(f);
    const FastInterval k = unprotected_interval_of(factor);
    const FastInterval::Protector upward;
    const FastIntervalVector3 cd = ic - id, ef = ie - if_, ab = ia - ib;
    const FastInterval lhs = dot(ab, ab), rhs = k * k * CGAL::max(dot(cd, cd), dot(ef, ef));
    if (lhs.sup() <= rhs.inf()) return true;
    if (lhs.inf() > rhs.sup()) return false;
  }
  return squared_distance(a, b) <= factor * factor * std::max(squared_distance(c, d), squared_distance(e, f));
}

Comparison compare_scaled_length_sum(const std::vector<Point3>& points, const std::pair<std::size_t, std::size_t>& ab,
                                     const Rational& k,
                                     const std::vector<std::pair<std::size_t, std::size_t>>& segments,
                                     const Rational& factor) {
  using Segment = std::pair<std::size_t, std::size_t>;
  auto squared = [&](const Segment& e) { return squared_distance(points[e.first], points[e.second]); };
  {  // the filter, on enclosures of the points: no exact arithmetic
    auto length = [&](const Segment& e) { return distance_enclosure(points[e.first], points[e.second]); };
    const Interval lhs = interval_of(k) * length(ab);
    Interval sum(0);
    for (const Segment& e : segments) sum += length(e);
    const Interval rhs = interval_of(factor) * sum;
    if (lhs.sup() < rhs.inf()) return CGAL::SMALLER;
    if (lhs.inf() > rhs.sup()) return CGAL::LARGER;
  }
  const CORE::Expr lhs = exact(k) * CORE::sqrt(exact(squared(ab)));
  CORE::Expr sum(0);
  for (const Segment& e : segments) sum += CORE::sqrt(exact(squared(e)));
  const int c = lhs.cmp(exact(factor) * sum);
  return c < 0 ? CGAL::SMALLER : c > 0 ? CGAL::LARGER : CGAL::EQUAL;
}

}  // namespace sdg
