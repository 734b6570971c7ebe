#include "sdg/exact/length_predicates.hpp"

#include "sdg/exact/enclosed_points.hpp"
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

namespace {

// Precondition: iu, iv, ix, iy enclose u, v, x, y, converted before the protector.
bool longer_given(const Point3& u, const Point3& v, const Point3& x, const Point3& y, const FastIntervalVector3& iu,
                  const FastIntervalVector3& iv, const FastIntervalVector3& ix, const FastIntervalVector3& iy) {
  {  // the squared lengths' enclosures decide when they are apart
    const FastInterval::Protector upward;
    const FastIntervalVector3 uv = iv - iu, xy = iy - ix;
    const FastInterval l_uv = dot(uv, uv), l_xy = dot(xy, xy);
    if (l_uv.inf() > l_xy.sup()) return true;
    if (l_uv.sup() <= l_xy.inf()) return false;
  }
  return squared_distance(u, v) > squared_distance(x, y);
}

}  // namespace

bool longer(const Point3& u, const Point3& v, const Point3& x, const Point3& y) {
  return longer_given(u, v, x, y, unprotected_interval_of(u), unprotected_interval_of(v), unprotected_interval_of(x),
                      unprotected_interval_of(y));
}

bool longer(const EnclosedPoints& points, std::size_t u, std::size_t v, std::size_t x, std::size_t y) {
  return longer_given(points[u], points[v], points[x], points[y], unprotected(points.box(u)),
                      unprotected(points.box(v)), unprotected(points.box(x)), unprotected(points.box(y)));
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
