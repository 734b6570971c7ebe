#include "sdg/rules/rule01_overlaying_edges.hpp"

#include "sdg/exact/enclosed_points.hpp"
#include "sdg/exact/point_filters.hpp"
#include "sdg/rules/rule_set.hpp"

#include <stdexcept>

namespace sdg {

Rule01::Rule01(const Params& params)
    : flat(180 - params.edge_overlay_anglemin),
      bounded(params.edge_overlay_anglemin < 90),
      reach(bounded ? Rational(tan_upper_bound(params.edge_overlay_anglemin) / 2) : Rational(0)) {}

namespace {

// Once the lines' closest points lie strictly inside ab and cd: whether the
// faces abc, abd or cda, cdb fold nearly flat. No face of abcd is degenerate
// (the lines meet no end point).
bool nearly_flat(const Point3& a, const Point3& b, const Point3& c, const Point3& d, const Rule01& rule) {
  return compare_dihedral_angle(a, b, c, d, rule.flat) == CGAL::LARGER ||
         compare_dihedral_angle(c, d, a, b, rule.flat) == CGAL::LARGER;
}

// edges_overlay once closest_points_may_be_interior has said "maybe".
bool overlay_after_filter(const Point3& a, const Point3& b, const Point3& c, const Point3& d, const Rule01& rule) {
  const Vector3 u = b - a, v = d - c, w = a - c;
  const Vector3 n = cross(u, v);
  if (is_zero(n)) {
    // Parallel. Only collinear edges sharing a stretch of positive length overlay.
    if (!is_zero(cross(w, u))) return false;
    const Rational tc = dot(c - a, u), td = dot(d - a, u), uu = dot(u, u);
    const Rational lo = std::max(Rational(0), std::min(tc, td));
    const Rational hi = std::min(uu, std::max(tc, td));
    return lo < hi;
  }
  // Closest points a + s·u and c + t·v of the two lines: s = s_num/denom, t = t_num/denom.
  const Rational denom = dot(n, n);
  const Rational uu = dot(u, u), uv = dot(u, v), vv = dot(v, v), uw = dot(u, w), vw = dot(v, w);
  const Rational s_num = uv * vw - vv * uw;
  if (sgn(s_num) <= 0 || s_num >= denom) return false;
  const Rational t_num = uu * vw - uv * uw;
  if (sgn(t_num) <= 0 || t_num >= denom) return false;
  return nearly_flat(a, b, c, d, rule);
}

}  // namespace

bool edges_overlay(const Point3& a, const Point3& b, const Point3& c, const Point3& d, const Rule01& rule) {
  return closest_points_may_be_interior(a, b, c, d) && overlay_after_filter(a, b, c, d, rule);
}

Box rule01_reach_box(const EnclosedPoints& points, const EdgeKey& e, const Rule01& rule) {
  return segment_reach_box(points.box(e.first), points.box(e.second), rule.reach);
}

EdgeBoxTree rule01_index(const EnclosedPoints& points, const Sdg& graph, const Rule01& rule) {
  std::vector<std::pair<EdgeKey, Box>> entries;
  for (const EdgeKey& e : graph.edges()) entries.push_back({e, rule01_reach_box(points, e, rule)});
  return EdgeBoxTree(entries);
}

Rule01Index::Rule01Index(const RuleContext& context, const Sdg& graph)
    : points_(context.enclosed()), rule_(context.params) {
  if (!context.brute) tree_.emplace(rule01_index(points_, graph, rule_));
}

void Rule01Index::edge_added(const EdgeKey& e) {
  if (tree_) tree_->insert(e, rule01_reach_box(points_, e, rule_));
}

namespace {

bool violates(const EnclosedPoints& points, const EdgeKey& ab, const EdgeKey& cd, const Rule01& rule) {
  if (cd.first == ab.first || cd.first == ab.second || cd.second == ab.first || cd.second == ab.second)
    return false;  // the rule quantifies over a, b, c, d pairwise distinct
  const Point3 &a = points[ab.first], &b = points[ab.second], &c = points[cd.first], &d = points[cd.second];
  switch (closest_points_interior(points.box(ab.first), points.box(ab.second), points.box(cd.first),
                                  points.box(cd.second))) {
    case ClosestPoints::kNotInterior: return false;
    case ClosestPoints::kInterior: return nearly_flat(a, b, c, d, rule);
    case ClosestPoints::kUndecided: break;
  }
  return overlay_after_filter(a, b, c, d, rule);
}

}  // namespace

Verdict rule01_overlaying_edges_brute(const EnclosedPoints& points, const Sdg& graph, const EdgeKey& candidate,
                                      const Rule01& rule) {
  for (const EdgeKey& cd : graph.edges())
    if (violates(points, candidate, cd, rule)) return Verdict::rejected_by_edge(cd.first, cd.second);
  return Verdict::accept();
}

Verdict rule01_overlaying_edges_indexed(const EnclosedPoints& points, const Sdg& graph,
                                        const EdgeKey& candidate, const Rule01& rule, const EdgeBoxTree& index) {
  if (!rule.bounded) return rule01_overlaying_edges_brute(points, graph, candidate, rule);
  std::vector<EdgeKey> near;
  index.query(rule01_reach_box(points, candidate, rule), near);
  for (const EdgeKey& cd : near)  // the filtered overlay test first: it rejects most, faster than has_edge
    if (violates(points, candidate, cd, rule) && graph.has_edge(cd.first, cd.second))
      return Verdict::rejected_by_edge(cd.first, cd.second);
  return Verdict::accept();
}

Verdict rule01_overlaying_edges(const RuleContext& context, const Sdg& graph, const EdgeKey& candidate,
                                const Rule01& rule, const EdgeBoxTree* index) {
  const EnclosedPoints& points = context.enclosed();
  return context.brute || index == nullptr ? rule01_overlaying_edges_brute(points, graph, candidate, rule)
                                           : rule01_overlaying_edges_indexed(points, graph, candidate, rule, *index);
}

EdgeTest rule01_edge_form(const StepInputs& inputs) {
  if (!inputs.rule01_index) throw std::logic_error("Rule 1 needs the step's Rule01Index");
  const RuleContext& context = inputs.context;
  const Rule01Index* index = inputs.rule01_index;
  return [&context, index](const EdgeCandidate& c) {
    Verdict v = rule01_overlaying_edges(context, c.graph, c.edge, index->rule(), index->get());
    if (v.accepted && c.partner) {
      const auto& points = context.points.points;
      const EdgeKey& e = c.edge;
      const EdgeKey& f = *c.partner;
      if (edges_overlay(points[f.first], points[f.second], points[e.first], points[e.second], index->rule()))
        return Verdict::rejected_by_edge(f.first, f.second);
    }
    return v;
  };
}

}  // namespace sdg
