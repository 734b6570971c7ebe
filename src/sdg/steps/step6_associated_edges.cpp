#include "sdg/steps/step6_associated_edges.hpp"

#include "sdg/parallel.hpp"

#include "sdg/rules/feature_connection.hpp"
#include "sdg/rules/new_edge_rules.hpp"
#include "sdg/rules/rule06_quadrilateral.hpp"
#include "sdg/rules/rule08_object.hpp"
#include "sdg/spatial/edge_length_order.hpp"

#include <CGAL/Interval_nt.h>
#include <CGAL/mpq_class.h>

#include <algorithm>
#include <string>

namespace sdg {
namespace {

Point3 midpoint(const Point3& a, const Point3& b) { return {(a.x + b.x) / 2, (a.y + b.y) / 2, (a.z + b.z) / 2}; }

std::vector<Point3> midpoints_of(const std::vector<Point3>& points, const std::vector<EdgeKey>& edges) {
  std::vector<Point3> out;
  out.reserve(edges.size());
  for (const EdgeKey& e : edges) out.push_back(midpoint(points[e.first], points[e.second]));
  return out;
}

Box bounds_of(const std::vector<Point3>& points) {
  Box b{{0, 0, 0}, {0, 0, 0}};
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Box p = point_box(points[i]);
    for (int k = 0; k < 3; ++k) {
      b.lo[k] = i == 0 ? p.lo[k] : std::min(b.lo[k], p.lo[k]);
      b.hi[k] = i == 0 ? p.hi[k] : std::max(b.hi[k], p.hi[k]);
    }
  }
  return b;
}

using Interval = CGAL::Interval_nt<true>;

// An interval containing the squared distance of any two points of the boxes p and q.
Interval squared_distance_enclosure(const Box& p, const Box& q) {
  Interval s(0);
  for (int k = 0; k < 3; ++k) s += CGAL::square(Interval(p.lo[k], p.hi[k]) - Interval(q.lo[k], q.hi[k]));
  return s;
}

std::vector<Box> boxes_of(const std::vector<Point3>& points) {
  std::vector<Box> out;
  out.reserve(points.size());
  for (const Point3& p : points) out.push_back(point_box(p));
  return out;
}

bool covers(const Box& outer, const Box& inner) {
  for (int k = 0; k < 3; ++k)
    if (outer.lo[k] > inner.lo[k] || outer.hi[k] < inner.hi[k]) return false;
  return true;
}

// An edge in the trace's numbering (input indices, docs/spec/trace.md).
std::string edge_text(const PointSet& points, const EdgeKey& e) {
  return "[" + std::to_string(points.input_index[e.first]) + "," + std::to_string(points.input_index[e.second]) + "]";
}

}  // namespace

MidpointIndex::MidpointIndex(const std::vector<Point3>& points, std::vector<EdgeKey> edge_list)
    : edges(std::move(edge_list)),
      midpoints(midpoints_of(points, edges)),
      boxes(boxes_of(midpoints)),
      tree(midpoints),
      bounds(bounds_of(midpoints)) {}

bool is_associated(const std::vector<Point3>& points, const EdgeKey& e, const EdgeKey& e1,
                   const AssociatedEdgeSearch& search) {
  if (e1.first == e.first || e1.first == e.second || e1.second == e.first || e1.second == e.second) return false;
  return almost_parallel(points[e.second] - points[e.first], points[e1.second] - points[e1.first], search.def4) &&
         (!search.search_space || in_search_space(points, e, e1, search.rule07));
}

std::optional<EdgeKey> nearest_associated_edge(const std::vector<Point3>& points, const MidpointIndex& index,
                                               const EdgeKey& e, const AssociatedEdgeSearch& search, bool brute) {
  const Point3 m = midpoint(points[e.first], points[e.second]);
  const Box m_box = point_box(m);
  std::optional<std::size_t> best;
  Rational best_squared;
  double best_sup = 0;  // upper bound of best_squared
  // Candidates j with squared midpoint distance <= limit (no limit when limit < 0).
  // limit_sup: an upper bound of limit.
  auto consider = [&](std::size_t j, const Rational& limit, double limit_sup) {
    const Interval enclosure = squared_distance_enclosure(index.boxes[j], m_box);
    if (sgn(limit) >= 0 && enclosure.inf() > limit_sup) return;  // certainly beyond
    if (best && enclosure.inf() > best_sup) return;                                    // certainly farther
    const Rational d = squared_distance(index.midpoints[j], m);
    if (sgn(limit) >= 0 && d > limit) return;
    if (best && (d > best_squared || (d == best_squared && index.edges[j] > index.edges[*best]))) return;
    if (!is_associated(points, e, index.edges[j], search)) return;
    best = j;
    best_squared = d;
    best_sup = enclosure.sup();
  };
  if (brute) {
    for (std::size_t j = 0; j < index.edges.size(); ++j) consider(j, Rational(-1), 0);
  } else {
    const Rational length_squared = squared_distance(points[e.first], points[e.second]);
    std::vector<std::size_t> near;
    for (Rational factor = 1;; factor *= 2) {
      const Box box = ball_box(m, points[e.first], points[e.second], factor);
      const bool exhaustive = covers(box, index.bounds);
      near.clear();
      index.tree.points_in_box(box, near);
      const Rational limit = exhaustive ? Rational(-1) : Rational(factor * factor * length_squared);
      const double limit_sup = CGAL::to_interval(limit).second;
      for (std::size_t j : near) consider(j, limit, limit_sup);
      if (best || exhaustive) break;
    }
  }
  if (!best) return std::nullopt;
  return index.edges[*best];
}

std::pair<EdgeKey, EdgeKey> quadrilateral_sides(const std::vector<Point3>& points, const EdgeKey& e,
                                                const EdgeKey& e1) {
  const auto [a, b] = e;
  const auto [c, d] = e1;
  if (sgn(dot(points[b] - points[a], points[d] - points[c])) > 0) return {edge_key(a, c), edge_key(b, d)};
  return {edge_key(a, d), edge_key(b, c)};
}

Sdg step6_associated_edges(const Context& context, Sdg graph, const Features& features,
                           const Clustering& clustering, Trace& trace) {
  const auto& points = context.points.points;
  const AssociatedEdgeSearch search(context.params, context.rules.enabled("rule07"));
  const Rule01 rule01(context.params);
  const Rule02 rule02(context.params);
  const Rule06 rule06(context.params);
  const FeatureIndex feature_index(features, graph.vertex_count());
  const Rule08 rule08{component_labels(graph), clustering.separated_rings, &feature_index};
  std::optional<PointKdTree> kd_tree;
  std::optional<SegmentGrid> overlay_index;
  if (!context.brute) {
    kd_tree.emplace(points);
    overlay_index = rule01_index(points, graph, rule01);
  }
  const MidpointIndex partners(points, graph.edges());
  // The nearest associated edge of every e reads only the fixed SDG(5) index:
  // computed for all edges first (in parallel, one slot per edge), then used in order.
  std::vector<std::optional<EdgeKey>> nearest(partners.edges.size());
  for_each_index(context.threads, nearest.size(), [&](std::size_t k) {
    nearest[k] = nearest_associated_edge(points, partners, partners.edges[k], search, context.brute);
  });
  std::vector<BuiltinRule<EdgeCandidate>> builtins = {
      {"rule08", {"rule08_object", [&](const EdgeCandidate& c) { return rule08_object(rule08, c.edge); }}},
      {"rule06",
       {"rule06_quadrilateral", [&](const EdgeCandidate& c) { return rule06_quadrilateral(points, graph, c.edge, rule06); }}},
  };
  for (auto& r : rules01_02(context, rule01, overlay_index ? &*overlay_index : nullptr, rule02,
                            kd_tree ? &*kd_tree : nullptr))
    builtins.push_back(std::move(r));
  const StepRules<EdgeCandidate> rules = bind_step_rules(context, 6, std::move(builtins), context.rules.edge_rules());

  // e in increasing exact squared length, ties by (smaller, larger) index: an
  // order that rotations keep (step6.md). partners.edges is sorted by key.
  std::vector<EdgeKey> visiting_order = partners.edges;
  sort_by_length(points, visiting_order);
  for (const EdgeKey& e : visiting_order) {
    const std::size_t k = std::size_t(
        std::lower_bound(partners.edges.begin(), partners.edges.end(), e) - partners.edges.begin());
    Decision d;
    d.step = 6;
    d.candidate = {e.first, e.second};
    const std::optional<EdgeKey>& e1 = nearest[k];
    if (!e1) {
      d.rule = "rule07_search_space";
      d.note = "no almost parallel edge (Definition 4) without a common point in the search space of e";
      trace.record(std::move(d));
      continue;
    }
    const auto [ea, eb] = quadrilateral_sides(points, e, *e1);
    const std::string about = "quadrilateral of e = " + edge_text(context.points, e) + " and e1 = " +
                              edge_text(context.points, *e1);
    std::vector<EdgeKey> fresh;
    for (const EdgeKey& side : {ea, eb})
      if (!graph.has_edge(side.first, side.second)) fresh.push_back(side);
    if (fresh.empty()) {
      d.rule = "step6_associated_edges";
      d.note = about + ": both sides already in the graph";
      trace.record(std::move(d));
      continue;
    }
    // The first rule that refuses a new side (Rules 8, 6, 1 — also between ea and eb — and 2).
    bool valid = true;
    for (std::size_t k = 0; k < fresh.size() && valid; ++k) {
      const EdgeCandidate side{6, graph, fresh[k], k == 1 ? std::optional<EdgeKey>(fresh[0]) : std::nullopt};
      const auto [failed, v] = first_failure(rules, side);
      if (!failed) continue;
      d.rule = failed->name;
      d.candidate = {fresh[k].first, fresh[k].second};
      d.witness_kind = v.witness_kind;
      d.witness = v.witness;
      d.note = about;
      trace.record(std::move(d));
      valid = false;
    }
    if (!valid) continue;
    for (const EdgeKey& side : fresh) {
      graph.add_edge(side.first, side.second, 6);
      if (overlay_index) overlay_index->insert(side, rule01_reach_box(points, side, rule01));
      Decision ins;
      ins.step = 6;
      ins.rule = "step6_associated_edges";
      ins.candidate = {side.first, side.second};
      ins.accepted = true;
      ins.note = about + ": Rules 1, 2, 6 and 8 hold";
      trace.record(std::move(ins));
    }
  }
  return graph;
}

}  // namespace sdg
