// See close_pairs.hpp.
#include "close_pairs.hpp"

#include <CGAL/Bbox_3.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace sdg::verify {
namespace {

using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::uint32_t>;

CGAL::Bbox_3 enclosing_box(const IntervalVector3& p) {
  return {p.x.inf(), p.y.inf(), p.z.inf(), p.x.sup(), p.y.sup(), p.z.sup()};
}

// sign(|u|² − |v|²), exact, filtered.
int compare_lengths(const ExactVector& u, const ExactVector& v, const IntervalVector3& iu, const IntervalVector3& iv) {
  if (const std::optional<int> s = certain_sign(dot(iu, iu) - dot(iv, iv)); s && *s != 0) return *s;
  return sgn(squared_length(u) - squared_length(v));
}

// What the points near one pair show.
struct Evidence {
  bool a_has_nearer = false;  // a point other than b at most |ab| from a
  bool b_has_nearer = false;
  bool fair = false;          // a point x with no angle of the triangle abx below θ
};

// Has the triangle with corner p and the other corners q, r its angle at p at θ or more?
bool angle_at_least(const AngleThreshold& theta, const ExactPoint& p, const ExactPoint& q, const ExactPoint& r,
                    const IntervalVector3& ip, const IntervalVector3& iq, const IntervalVector3& ir) {
  std::optional<int> s = theta.compare(iq - ip, ir - ip);
  if (!s) s = theta.compare(q - p, r - p);
  return *s >= 0;
}

}  // namespace

std::vector<bool> close_pairs(const std::vector<ExactPoint>& point_set,
                              const std::vector<std::pair<ExactPoint, ExactPoint>>& pairs, const AngleThreshold& theta) {
  std::vector<bool> close(pairs.size(), false);
  if (pairs.empty()) return close;
  // The distinct positions of P.
  std::vector<ExactPoint> points = point_set;
  std::sort(points.begin(), points.end(), lexicographically_less);
  points.erase(std::unique(points.begin(), points.end()), points.end());
  auto in_set = [&](const ExactPoint& p) { return std::binary_search(points.begin(), points.end(), p, lexicographically_less); };
  std::vector<IntervalVector3> enclosure;
  enclosure.reserve(points.size());
  for (const ExactPoint& p : points) enclosure.push_back(enclose(p));

  // Every point within |ab|·max(1, 1/(2 tan(θ/2))) of the pair's box, rounded up generously.
  const double degrees = theta.degrees().get_d() * (1 - 1e-9);
  const double factor =
      degrees <= 0 ? std::numeric_limits<double>::infinity()
                   : std::max(1.0, 1.0 / (2 * std::tan(degrees * M_PI / 360.0))) * (1 + 1e-6);
  std::vector<Box> pair_boxes, point_boxes;
  std::vector<bool> candidate(pairs.size(), false);
  for (std::uint32_t i = 0; i < pairs.size(); ++i) {
    const auto& [a, b] = pairs[i];
    if (a == b || !in_set(a) || !in_set(b)) continue;
    candidate[i] = true;
    const IntervalVector3 ia = enclose(a), ib = enclose(b), d = ib - ia;
    const double length = std::sqrt(dot(d, d).sup()) * (1 + 1e-6);
    const double r = std::isinf(factor) ? std::numeric_limits<double>::max() / 4 : length * factor + 1e-300;
    const CGAL::Bbox_3 box = enclosing_box(ia) + enclosing_box(ib);
    pair_boxes.emplace_back(CGAL::Bbox_3(box.xmin() - r, box.ymin() - r, box.zmin() - r, box.xmax() + r,
                                         box.ymax() + r, box.zmax() + r),
                            i);
  }
  for (std::uint32_t p = 0; p < points.size(); ++p) point_boxes.emplace_back(enclosing_box(enclosure[p]), p);

  std::vector<Evidence> evidence(pairs.size());
  auto test = [&](std::uint32_t i, std::uint32_t p) {
    Evidence& e = evidence[i];
    if (e.fair || (e.a_has_nearer && e.b_has_nearer)) return;  // already not close
    const auto& [a, b] = pairs[i];
    const ExactPoint& x = points[p];
    if (x == a || x == b) return;
    const IntervalVector3 ia = enclose(a), ib = enclose(b), ix = enclosure[p];
    const ExactVector ab = b - a, ax = x - a, bx = x - b;
    const IntervalVector3 iab = ib - ia, iax = ix - ia, ibx = ix - ib;
    if (compare_lengths(ax, ab, iax, iab) <= 0) e.a_has_nearer = true;
    if (compare_lengths(bx, ab, ibx, iab) <= 0) e.b_has_nearer = true;
    // A degenerate triangle (x on the line ab) has an angle 0 and is thin.
    if (angle_at_least(theta, x, a, b, ix, ia, ib) && angle_at_least(theta, a, b, x, ia, ib, ix) &&
        angle_at_least(theta, b, a, x, ib, ia, ix))
      e.fair = true;
  };
  CGAL::box_intersection_d(pair_boxes.begin(), pair_boxes.end(), point_boxes.begin(), point_boxes.end(),
                           [&](const Box& pair, const Box& point) { test(pair.info(), point.info()); });
  for (std::size_t i = 0; i < pairs.size(); ++i)
    close[i] = candidate[i] && !evidence[i].fair && !(evidence[i].a_has_nearer && evidence[i].b_has_nearer);
  return close;
}

}  // namespace sdg::verify
