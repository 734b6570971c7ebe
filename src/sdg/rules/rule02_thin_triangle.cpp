#include "sdg/rules/rule02_thin_triangle.hpp"

#include "sdg/exact/point_filters.hpp"
#include "sdg/exact/side_of_line.hpp"
#include "sdg/rules/rule_set.hpp"

#include <algorithm>
#include <cmath>

namespace sdg {
namespace {

// makes_thin_triangle for p distinct from a and b. Every sign and angle is
// filtered on the points (intervals, exact/point_filters.hpp) before any
// exact subtraction.
bool thin_with_distinct_point(const Point3& a, const Point3& b, const Point3& p, const Rule02& rule) {
  const BesideSegmentFilter beside = beside_segment_filter(a, b, p);
  if (!beside.possible) return false;  // certainly not beside the segment
  // Beside the segment: both angles at a and b below 90°.
  if (!beside.certain_at_a && sgn(dot(b - a, p - a)) <= 0) return false;
  if (!beside.certain_at_b && sgn(dot(a - b, p - b)) <= 0) return false;
  return compare_angle_at(a, b, p, rule.thin) == CGAL::SMALLER || compare_angle_at(b, a, p, rule.thin) == CGAL::SMALLER;
}

// makes_thin_triangle for the point with index p (the points are distinct, so
// the candidate's own points are told by index).
bool makes_thin_triangle_at(const std::vector<Point3>& points, const EdgeKey& candidate, std::size_t p,
                            const Rule02& rule) {
  return p != candidate.first && p != candidate.second &&
         thin_with_distinct_point(points[candidate.first], points[candidate.second], points[p], rule);
}

}  // namespace

namespace {

// A rational K >= cot(θ/2) / 2 (exact check): every point x that sees a segment
// ap under an angle >= θ (< 90°) lies within K·|ap| of its midpoint (the
// inscribed-angle circles through a and p have radius |ap|/(2 sin θ) and their
// centres lie |ap|/(2 tan θ) from the midpoint).
Rational spindle_reach(const Rational& degrees) {
  const AngleThreshold half(degrees / 2);
  double guess = 0.5 / std::tan(degrees.get_d() * 3.14159265358979323846 / 360) * (1 + 1e-9) + 1e-12;
  for (;;) {
    const Rational k(guess);
    // angle((1,0,0), (2K,1,0)) = atan(1/(2K)) <= θ/2 exactly when K >= cot(θ/2)/2.
    if (compare_angle({1, 0, 0}, {2 * k, 1, 0}, half) != CGAL::LARGER) return k;
    guess *= 2;
  }
}

}  // namespace

namespace {

Rule02::PointRange point_range_of(const ReadingSet& readings) {
  const std::string& v = readings.value("rule02_point_range");
  if (v == "neighbours_beside") return Rule02::PointRange::neighbours_beside;
  if (v == "beside_unforced") return Rule02::PointRange::beside_unforced;
  if (v == "beside_except_short_edge") return Rule02::PointRange::beside_except_short_edge;
  if (v == "beside_except_needle") return Rule02::PointRange::beside_except_needle;
  if (v == "beside_except_forced_or_needle") return Rule02::PointRange::beside_except_forced_or_needle;
  return Rule02::PointRange::all_beside;
}

}  // namespace

Rule02::Rule02(const Params& params, const ReadingSet& readings) : Rule02(params, point_range_of(readings)) {}

Rule02::Rule02(const Params& params, PointRange point_range)
    : range(point_range),
      degrees(params.thin_triangle_anglemin),
      thin(params.thin_triangle_anglemin),
      bounded(params.thin_triangle_anglemin < 90),
      reach(bounded ? tan_upper_bound(params.thin_triangle_anglemin) : Rational(0)),
      spindle(bounded ? spindle_reach(params.thin_triangle_anglemin) : Rational(0)) {}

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

bool every_triangle_on_is_thin(const std::vector<Point3>& points, std::size_t a, std::size_t p, std::size_t b,
                               const Rule02& rule, const PointKdTree* index) {
  const Point3 &pa = points[a], &pp = points[p];
  const SideOfLine side(pa, pp, points[b]);  // x on b's side of the line ap
  auto sees_wide = [&](std::size_t x) {
    if (x == a || x == p || !side.on_b_side(points[x])) return false;
    const Point3& px = points[x];
    return compare_angle_at(px, pa, pp, rule.thin) != CGAL::SMALLER &&
           compare_angle_at(pa, pp, px, rule.thin) != CGAL::SMALLER &&
           compare_angle_at(pp, pa, px, rule.thin) != CGAL::SMALLER;
  };
  if (index == nullptr || !rule.bounded) {
    for (std::size_t x = 0; x < points.size(); ++x)
      if (sees_wide(x)) return false;
    return true;
  }
  // Every x that sees ap under an angle >= θ lies in the ball of the spindle
  // reach around the midpoint of ap, so a box containing it holds every x
  // that can answer (the answer does not depend on the box's exact extent).
  std::vector<std::size_t> near;
  index->points_in_box(midpoint_ball_box(pa, pp, rule.spindle), near);
  for (std::size_t x : near)
    if (sees_wide(x)) return false;
  return true;
}

bool short_at_scale_of(const Point3& n, const Point3& p, const Point3& a, const Point3& b, const Rule02& rule) {
  const Rational cos_squared_side = 1 - squared_distance(n, p) / squared_distance(a, b);
  return rule.thin.compare_with_cos_squared(cos_squared_side) != CGAL::SMALLER;
}

bool forced_by_short_edge(const std::vector<Point3>& points, const Sdg& graph, const EdgeKey& candidate,
                          std::size_t p, const Rule02& rule, const PointKdTree* index) {
  const auto [a, b] = candidate;
  const Point3 &pa = points[a], &pb = points[b], &pp = points[p];
  const bool thin_at_a = compare_angle_at(pa, pb, pp, rule.thin) == CGAL::SMALLER;
  const bool thin_at_b = compare_angle_at(pb, pa, pp, rule.thin) == CGAL::SMALLER;
  if (thin_at_a == thin_at_b) return false;
  const std::size_t near_end = thin_at_b ? a : b;  // the end p is close to: the short side is near_end p
  const std::size_t far_end = thin_at_b ? b : a;
  if (!graph.has_edge(near_end, p)) return false;
  auto forced = [&] { return every_triangle_on_is_thin(points, near_end, p, far_end, rule, index); };
  auto needle = [&] { return short_at_scale_of(points[near_end], pp, pa, pb, rule); };
  switch (rule.range) {
    case Rule02::PointRange::beside_except_short_edge: return true;
    case Rule02::PointRange::beside_except_needle: return needle();
    case Rule02::PointRange::beside_except_forced_or_needle: return needle() || forced();
    default: return forced();  // beside_unforced
  }
}

Verdict rule02_thin_triangle_unforced(const RuleContext& context, const Sdg& graph, const EdgeKey& candidate,
                                      const Rule02& rule, const PointKdTree* index) {
  const auto& points = context.points.points;
  auto violates = [&](std::size_t p) {
    return makes_thin_triangle_at(points, candidate, p, rule) &&
           !forced_by_short_edge(points, graph, candidate, p, rule, context.brute ? nullptr : index);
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
  if (compare_angle_at(pa, pb, pp, rule.thin) == CGAL::SMALLER ||
      compare_angle_at(pb, pa, pp, rule.thin) == CGAL::SMALLER)
    return Verdict::rejected_by_point(p);
  return Verdict::accept();
}

Verdict rule02_in_reading(const RuleContext& context, const Sdg& graph, const EdgeKey& candidate, const Rule02& rule,
                          const PointKdTree* index) {
  switch (rule.range) {
    case Rule02::PointRange::all_beside: return rule02_thin_triangle(context, candidate, rule, index);
    case Rule02::PointRange::neighbours_beside:
      return rule02_thin_triangle_neighbours(context.points.points, graph, candidate, rule);
    default: return rule02_thin_triangle_unforced(context, graph, candidate, rule, index);
  }
}

Verdict rule02_thin_triangle(const RuleContext& context, const EdgeKey& candidate, const Rule02& rule,
                             const PointKdTree* index) {
  const auto& points = context.points.points;
  return context.brute || index == nullptr ? rule02_thin_triangle_brute(points, candidate, rule)
                                           : rule02_thin_triangle_indexed(points, candidate, rule, *index);
}

EdgeTest rule02_edge_form(const StepInputs& inputs) {
  const RuleContext& context = inputs.context;
  const PointKdTree* index = inputs.points_index;
  return [&context, rule = Rule02(context.params, inputs.readings), index](const EdgeCandidate& c) {
    return rule02_in_reading(context, c.graph, c.edge, rule, index);
  };
}

TriangleTest rule02_triangle_form(const StepInputs& inputs) {
  if (!inputs.readings.is("rule02_in_step7", "induced_triangle")) return {};
  const std::vector<Point3>& points = inputs.context.points.points;
  return [&points, rule = Rule02(inputs.context.params, inputs.readings)](const TriangleCandidate& t) {
    return rule02_induced_triangle(points, t.p, t.a, t.b, rule);
  };
}

}  // namespace sdg
