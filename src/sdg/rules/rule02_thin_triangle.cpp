#include "sdg/rules/rule02_thin_triangle.hpp"

#include "sdg/exact/interval.hpp"

namespace sdg {
namespace {

// An interval containing (p − o)·(q − o); used only to skip points that are
// certainly not beside the segment (the exact test decides everything else).
FastInterval approximate_dot(const Point3& o, const Point3& p, const Point3& q) {
  const FastIntervalVector3 io = unprotected(interval_of(o)), ip = unprotected(interval_of(p)),
                            iq = unprotected(interval_of(q));
  const FastInterval::Protector upward;
  return dot(ip - io, iq - io);
}

}  // namespace

Rule02::Rule02(const Params& params)
    : thin(params.thin_triangle_anglemin),
      bounded(params.thin_triangle_anglemin < 90),
      reach(bounded ? tan_upper_bound(params.thin_triangle_anglemin) : Rational(0)) {}

bool makes_thin_triangle(const Point3& a, const Point3& b, const Point3& p, const Rule02& rule) {
  if (p == a || p == b) return false;
  if (approximate_dot(a, b, p).sup() <= 0 || approximate_dot(b, a, p).sup() <= 0) return false;  // filter
  const Vector3 ab = b - a, ap = p - a, ba = a - b, bp = p - b;
  // Beside the segment: both angles at a and b below 90°.
  if (sgn(dot(ab, ap)) <= 0 || sgn(dot(ba, bp)) <= 0) return false;
  return compare_angle(ab, ap, rule.thin) == CGAL::SMALLER || compare_angle(ba, bp, rule.thin) == CGAL::SMALLER;
}

Verdict rule02_thin_triangle_brute(const std::vector<Point3>& points, const EdgeKey& candidate, const Rule02& rule) {
  const Point3& a = points[candidate.first];
  const Point3& b = points[candidate.second];
  for (std::size_t p = 0; p < points.size(); ++p)
    if (makes_thin_triangle(a, b, points[p], rule)) return Verdict::rejected_by_point(p);
  return Verdict::accept();
}

Verdict rule02_thin_triangle_indexed(const std::vector<Point3>& points, const EdgeKey& candidate, const Rule02& rule,
                                     const PointKdTree& index) {
  if (!rule.bounded) return rule02_thin_triangle_brute(points, candidate, rule);
  const Point3& a = points[candidate.first];
  const Point3& b = points[candidate.second];
  std::vector<std::size_t> near;
  index.points_in_box(segment_reach_box(a, b, rule.reach), near);
  for (std::size_t p : near)
    if (makes_thin_triangle(a, b, points[p], rule)) return Verdict::rejected_by_point(p);
  return Verdict::accept();
}

Verdict rule02_thin_triangle(const Context& context, const EdgeKey& candidate, const Rule02& rule,
                             const PointKdTree* index) {
  const auto& points = context.points.points;
  return context.brute || index == nullptr ? rule02_thin_triangle_brute(points, candidate, rule)
                                           : rule02_thin_triangle_indexed(points, candidate, rule, *index);
}

}  // namespace sdg
