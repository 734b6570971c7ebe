#include "sdg/exact/angle_filter.hpp"

#include <CGAL/Interval_nt.h>
#include <CGAL/mpq_class.h>

#include <cmath>

namespace sdg {
namespace {

using Interval = CGAL::Interval_nt<true>;

Comparison reversed(Comparison c) { return c == CGAL::SMALLER ? CGAL::LARGER : (c == CGAL::LARGER ? CGAL::SMALLER : c); }

// 1: certainly positive, -1: certainly negative, 0: undecided.
int certain_sign(const Interval& x) { return x.inf() > 0 ? 1 : (x.sup() < 0 ? -1 : 0); }

}  // namespace

std::vector<Box> point_boxes(const std::vector<Point3>& points) {
  std::vector<Box> out;
  out.reserve(points.size());
  for (const Point3& p : points) out.push_back(point_box(p));
  return out;
}

AngleFilter::AngleFilter(const std::vector<Point3>& points, const std::vector<Box>& boxes, const AngleThreshold& theta)
    : points_(points), boxes_(boxes), theta_(theta) {
  if (theta.has_rational_cos_squared()) {
    const auto i = CGAL::to_interval(theta.rational_cos_squared());
    cos_squared_lo_ = i.first;
    cos_squared_hi_ = i.second;
    return;
  }
  // A double guess, widened until the exact comparison certifies both ends.
  const double c = std::cos(theta.degrees().get_d() * 3.14159265358979323846 / 180);
  double width = 1e-12;
  for (;;) {
    const double lo = std::max(0.0, c * c - width), hi = std::min(1.0, c * c + width);
    if (theta.compare_with_cos_squared(Rational(lo)) == CGAL::SMALLER &&
        theta.compare_with_cos_squared(Rational(hi)) == CGAL::LARGER) {
      cos_squared_lo_ = lo;
      cos_squared_hi_ = hi;
      return;
    }
    width *= 16;
  }
}

Comparison AngleFilter::compare(std::size_t a, std::size_t o, std::size_t b) const {
  const Box &pa = boxes_[a], &po = boxes_[o], &pb = boxes_[b];
  Interval d(0), nu(0), nv(0);
  for (int k = 0; k < 3; ++k) {
    const Interval ok(po.lo[k], po.hi[k]);
    const Interval u = Interval(pa.lo[k], pa.hi[k]) - ok, v = Interval(pb.lo[k], pb.hi[k]) - ok;
    d += u * v;
    nu += CGAL::square(u);
    nv += CGAL::square(v);
  }
  const int sd = certain_sign(d), sc = theta_.cos_sign();
  if (sd != 0) {
    Comparison cos_cmp;  // cos(angle) vs cos θ
    if (sd != sc) {
      cos_cmp = sd > sc ? CGAL::LARGER : CGAL::SMALLER;
      return reversed(cos_cmp);
    }
    const int squares = certain_sign(CGAL::square(d) - Interval(cos_squared_lo_, cos_squared_hi_) * nu * nv);
    if (squares != 0) {
      const Comparison s = squares > 0 ? CGAL::LARGER : CGAL::SMALLER;
      cos_cmp = sd > 0 ? s : reversed(s);
      return reversed(cos_cmp);
    }
  }
  return compare_angle(points_[a] - points_[o], points_[b] - points_[o], theta_);
}

}  // namespace sdg
