#include "sdg/rules/rule02_thin_triangle.hpp"

#include "sdg/exact/interval.hpp"

#include <algorithm>

namespace sdg {
namespace {

// False when p is certainly not beside the segment ab, i.e. an angle at a or b
// is certainly >= 90° (intervals); the exact test decides everything else.
bool may_be_beside(const Point3& a, const Point3& b, const Point3& p) {
  const FastIntervalVector3 ia = unprotected_interval_of(a), ib = unprotected_interval_of(b),
                            ip = unprotected_interval_of(p);
  const FastInterval::Protector upward;
  return dot(ib - ia, ip - ia).sup() > 0 && dot(ia - ib, ip - ib).sup() > 0;
}

// makes_thin_triangle for p distinct from a and b.
bool thin_with_distinct_point(const Point3& a, const Point3& b, const Point3& p, const Rule02& rule) {
  if (!may_be_beside(a, b, p)) return false;  // filter
  const Vector3 ab = b - a, ap = p - a, ba = a - b, bp = p - b;
  // Beside the segment: both angles at a and b below 90°.
  if (sgn(dot(ab, ap)) <= 0 || sgn(dot(ba, bp)) <= 0) return false;
  return compare_angle(ab, ap, rule.thin) == CGAL::SMALLER || compare_angle(ba, bp, rule.thin) == CGAL::SMALLER;
}

// makes_thin_triangle for the point with index p (the points are distinct, so
// the candidate's own points are told by index).
bool makes_thin_triangle_at(const std::vector<Point3>& points, const EdgeKey& candidate, std::size_t p,
                            const Rule02& rule) {
  return p != candidate.first && p != candidate.second &&
         thin_with_distinct_point(points[candidate.first], points[candidate.second], points[p], rule);
}

}  // namespace

Rule02::Rule02(const Params& params)
    : thin(params.thin_triangle_anglemin),
      bounded(params.thin_triangle_anglemin < 90),
      reach(bounded ? tan_upper_bound(params.thin_triangle_anglemin) : Rational(0)) {}

bool makes_thin_triangle(const Point3& a, const Point3& b, const Point3& p, const Rule02& rule) {
  return p != a && p != b && thin_with_distinct_point(a, b, p, rule);
}

Verdict rule02_thin_triangle_brute(const std::vector<Point3>& points, const EdgeKey& candidate, const Rule02& rule) {
  for (std::size_t p = 0; p < points.size(); ++p)
    if (makes_thin_triangle_at(points, candidate, p, rule)) return Verdict::rejected_by_point(p);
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
    if (makes_thin_triangle_at(points, candidate, p, rule)) return Verdict::rejected_by_point(p);
  return Verdict::accept();
}

bool forced_by_short_edge(const std::vector<Point3>& points, const Sdg& graph, const EdgeKey& candidate,
                          std::size_t p, const Rule02& rule) {
  const auto [a, b] = candidate;
  const Point3 &pa = points[a], &pb = points[b], &pp = points[p];
  const bool thin_at_a = compare_angle(pb - pa, pp - pa, rule.thin) == CGAL::SMALLER;
  const bool thin_at_b = compare_angle(pa - pb, pp - pb, rule.thin) == CGAL::SMALLER;
  if (thin_at_a == thin_at_b) return false;
  return thin_at_b ? graph.has_edge(a, p) : graph.has_edge(b, p);
}

Verdict rule02_thin_triangle_unforced(const Context& context, const Sdg& graph, const EdgeKey& candidate,
                                      const Rule02& rule, const PointKdTree* index) {
  const auto& points = context.points.points;
  auto violates = [&](std::size_t p) {
    return makes_thin_triangle_at(points, candidate, p, rule) && !forced_by_short_edge(points, graph, candidate, p, rule);
  };
  if (context.brute || index == nullptr || !rule.bounded) {
    for (std::size_t p = 0; p < points.size(); ++p)
      if (violates(p)) return Verdict::rejected_by_point(p);
    return Verdict::accept();
  }
  std::vector<std::size_t> near;
  index->points_in_box(segment_reach_box(points[candidate.first], points[candidate.second], rule.reach), near);
  for (std::size_t p : near)
    if (violates(p)) return Verdict::rejected_by_point(p);
  return Verdict::accept();
}

Verdict rule02_thin_triangle_neighbours(const std::vector<Point3>& points, const Sdg& graph, const EdgeKey& candidate,
                                        const Rule02& rule) {
  std::vector<std::size_t> near = graph.neighbours(candidate.first);
  for (std::size_t p : graph.neighbours(candidate.second)) near.push_back(p);
  std::sort(near.begin(), near.end());
  near.erase(std::unique(near.begin(), near.end()), near.end());
  for (std::size_t p : near)
    if (makes_thin_triangle_at(points, candidate, p, rule)) return Verdict::rejected_by_point(p);
  return Verdict::accept();
}

Verdict rule02_induced_triangle(const std::vector<Point3>& points, std::size_t p, std::size_t a, std::size_t b,
                                const Rule02& rule) {
  const Point3 &pa = points[a], &pb = points[b], &pp = points[p];
  if (compare_angle(pb - pa, pp - pa, rule.thin) == CGAL::SMALLER ||
      compare_angle(pa - pb, pp - pb, rule.thin) == CGAL::SMALLER)
    return Verdict::rejected_by_point(p);
  return Verdict::accept();
}

Verdict rule02_thin_triangle(const Context& context, const EdgeKey& candidate, const Rule02& rule,
                             const PointKdTree* index) {
  const auto& points = context.points.points;
  return context.brute || index == nullptr ? rule02_thin_triangle_brute(points, candidate, rule)
                                           : rule02_thin_triangle_indexed(points, candidate, rule, *index);
}

}  // namespace sdg
