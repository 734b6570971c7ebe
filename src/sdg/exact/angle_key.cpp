#include "sdg/exact/angle_key.hpp"

#include "sdg/exact/interval.hpp"

namespace sdg {

Rational angle_key(const Rational& d, const Rational& norms) {
  Rational key = d * d / norms;
  if (sgn(d) < 0) key = -key;
  return key;
}

Rational angle_key(const Vector3& u, const Vector3& v) {
  return angle_key(dot(u, v), squared_length(u) * squared_length(v));
}

Rational angle_key_at(const Point3& p, const Point3& a, const Point3& b) { return angle_key(a - p, b - p); }

AngleKeyBounds angle_key_bounds_at(const Point3& p, const Point3& a, const Point3& b) {
  return angle_key_bounds_at(point_box(p), point_box(a), point_box(b));
}

AngleKeyBounds angle_key_bounds_at(const Box& p, const Box& a, const Box& b) {
  const FastIntervalVector3 ip = unprotected(p), ia = unprotected(a), ib = unprotected(b);
  Interval key;
  {
    const FastInterval::Protector upward;
    const FastIntervalVector3 u = ia - ip, v = ib - ip;
    const FastInterval d = dot(u, v);
    key = protected_interval(d * CGAL::abs(d) / (dot(u, u) * dot(v, v)));
  }
  return {key.inf(), key.sup()};
}

}  // namespace sdg
