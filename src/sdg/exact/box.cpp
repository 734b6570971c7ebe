#include "sdg/exact/box.hpp"

#include "sdg/exact/interval.hpp"

namespace sdg {

Box point_box(const Point3& p) {
  const FastIntervalVector3 q = unprotected_interval_of(p);
  return {{q.x.inf(), q.y.inf(), q.z.inf()}, {q.x.sup(), q.y.sup(), q.z.sup()}};
}

DoubleBounds double_bounds(const Rational& q) {
  const Interval i = interval_of(q);
  return {i.inf(), i.sup()};
}

}  // namespace sdg
