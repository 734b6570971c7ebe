#include "sdg/spatial/segment_distance.hpp"

namespace sdg {
namespace {

Rational clamp01(const Rational& x) {
  if (sgn(x) < 0) return 0;
  if (x > 1) return 1;
  return x;
}

}  // namespace

Rational segment_squared_distance(const Point3& p, const Point3& q, const Point3& r, const Point3& s) {
  const Vector3 d1 = q - p, d2 = s - r, w = p - r;
  const Rational a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, w);
  Rational sp, tp;  // parameters of the closest points p + sp·d1 and r + tp·d2
  if (sgn(a) == 0 && sgn(e) == 0) return squared_length(w);
  if (sgn(a) == 0) {
    sp = 0;
    tp = clamp01(f / e);
  } else {
    const Rational c = dot(d1, w);
    if (sgn(e) == 0) {
      tp = 0;
      sp = clamp01(-c / a);
    } else {
      const Rational b = dot(d1, d2), denom = a * e - b * b;
      sp = sgn(denom) != 0 ? clamp01((b * f - c * e) / denom) : Rational(0);
      tp = (b * sp + f) / e;
      if (sgn(tp) < 0) {
        tp = 0;
        sp = clamp01(-c / a);
      } else if (tp > 1) {
        tp = 1;
        sp = clamp01((b - c) / a);
      }
    }
  }
  const Vector3 between = (w + sp * d1) - tp * d2;
  return squared_length(between);
}

}  // namespace sdg
