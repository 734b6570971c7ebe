#include "sdg/exact/side_of_line.hpp"

#include "sdg/exact/interval.hpp"

namespace sdg {

SideOfLine::SideOfLine(const Point3& a, const Point3& p, const Point3& b)
    : a_(a), p_(p), b_(b), ia_(box_of(interval_of(a))), ip_(box_of(interval_of(p))), ib_(box_of(interval_of(b))) {}

bool SideOfLine::on_b_side(const Point3& x) const {
  {
    const FastIntervalVector3 ix = unprotected_interval_of(x), ia = unprotected(ia_), ip = unprotected(ip_),
                              ib = unprotected(ib_);
    const FastInterval::Protector upward;
    const FastIntervalVector3 u = ip - ia, ab = ib - ia, xa = ix - ia;
    const FastInterval s = dot(xa, ab) * dot(u, u) - dot(ab, u) * dot(xa, u);
    if (s.inf() > 0) return true;
    if (s.sup() <= 0) return false;
  }
  if (!w_) {
    const Vector3 u = p_ - a_, ab = b_ - a_;
    const Rational t = dot(ab, u) / squared_length(u);
    w_ = Vector3{ab.x - t * u.x, ab.y - t * u.y, ab.z - t * u.z};
  }
  return sgn(dot(x - a_, *w_)) > 0;
}

}  // namespace sdg
