#include "sdg/spatial/box.hpp"

#include "sdg/exact/interval.hpp"

namespace sdg {
namespace {

struct IntervalPoint {
  Interval c[3];
};

IntervalPoint to_interval(const Point3& p) {
  return {{interval_of(p.x), interval_of(p.y), interval_of(p.z)}};
}

// An interval containing |ab| (sqrt of an interval is rounded outward).
Interval length(const IntervalPoint& a, const IntervalPoint& b) {
  Interval s(0);
  for (int k = 0; k < 3; ++k) s += CGAL::square(a.c[k] - b.c[k]);
  return CGAL::sqrt(s);
}

Box inflate(const IntervalPoint& a, const IntervalPoint& b, const Interval& margin) {
  Box box;
  for (int k = 0; k < 3; ++k) {
    box.lo[k] = (Interval(std::min(a.c[k].inf(), b.c[k].inf())) - margin).inf();
    box.hi[k] = (Interval(std::max(a.c[k].sup(), b.c[k].sup())) + margin).sup();
  }
  return box;
}

}  // namespace

Box point_box(const Point3& p) {
  const IntervalPoint q = to_interval(p);
  return inflate(q, q, Interval(0));
}

Box segment_reach_box(const Point3& a, const Point3& b, const Rational& factor) {
  const IntervalPoint ia = to_interval(a), ib = to_interval(b);
  return inflate(ia, ib, interval_of(factor) * length(ia, ib));
}

Box ball_box(const Point3& c, const Point3& a, const Point3& b, const Rational& factor) {
  const IntervalPoint ic = to_interval(c);
  return inflate(ic, ic, interval_of(factor) * length(to_interval(a), to_interval(b)));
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
