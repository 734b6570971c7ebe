#include "sdg/steps/step6_associated_edges.hpp"

#include "sdg/exact/edge_length_order.hpp"
#include "sdg/exact/enclosed_points.hpp"
#include "sdg/rules/feature_connection.hpp"
#include "sdg/rules/rule01_overlaying_edges.hpp"
#include "sdg/rules/step_rules.hpp"
#include "sdg/steps/parallel.hpp"

#include <CGAL/mpq_class.h>

#include <algorithm>
#include <limits>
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

// Bounds of the squared distance of any two points of the boxes p and q.
struct DistanceEnclosure {
  double lo, hi;
};
DistanceEnclosure squared_distance_enclosure(const Box& p, const Box& q) {
  return {squared_distance_lower_bound(p, q), squared_distance_upper_bound(p, q)};
}

std::vector<Box> boxes_of(const std::vector<Point3>& points) {
  std::vector<Box> out;
  out.reserve(points.size());
  for (const Point3& p : points) out.push_back(point_box(p));
  return out;
}

SegmentEnclosure enclosure_of(const std::vector<Point3>& points, const EdgeKey& e) {
  return SegmentEnclosure(points[e.first], points[e.second]);
}

// is_associated, with Definition 4 and Rule 7 first decided on the enclosures
// of the two edges; the exact predicates run only when a filter is undecided.
bool associated(const std::vector<Point3>& points, const EdgeKey& e, const SegmentEnclosure& ie, const EdgeKey& e1,
                const SegmentEnclosure& ie1, const AssociatedEdgeSearch& search) {
  if (e1.first == e.first || e1.first == e.second || e1.second == e.first || e1.second == e.second) return false;
  if (search.parallel_after_nearest) {
    if (!search.search_space) return true;
    const std::optional<bool> beside = in_search_space_filtered(ie, ie1, search.rule07);
    return beside ? *beside : in_search_space(points, e, e1, search.rule07);
  }
  const std::optional<bool> parallel = almost_parallel_filtered(ie, ie1, search.def4);
  if (parallel ? !*parallel
               : !almost_parallel(points[e.second] - points[e.first], points[e1.second] - points[e1.first], search.def4))
    return false;
  if (!search.search_space) return true;
  const std::optional<bool> beside = in_search_space_filtered(ie, ie1, search.rule07);
  return beside ? *beside : in_search_space(points, e, e1, search.rule07);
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
      tree(midpoints) {
  enclosures.reserve(edges.size());
  for (const EdgeKey& e : edges) enclosures.push_back(enclosure_of(points, e));
}

bool is_associated(const std::vector<Point3>& points, const EdgeKey& e, const EdgeKey& e1,
                   const AssociatedEdgeSearch& search) {
  return associated(points, e, enclosure_of(points, e), e1, enclosure_of(points, e1), search);
}

std::optional<EdgeKey> nearest_associated_edge(const std::vector<Point3>& points, const MidpointIndex& index,
                                               const EdgeKey& e, const AssociatedEdgeSearch& search, bool brute,
                                               std::size_t* visited) {
  const Point3 m = midpoint(points[e.first], points[e.second]);
  const Box m_box = point_box(m);
  const SegmentEnclosure ie = enclosure_of(points, e);
  // The best qualifying candidate so far: its index, an enclosure of its
  // squared midpoint distance and, once needed, the exact value.
  std::optional<std::size_t> best;
  DistanceEnclosure best_enclosure{0, 0};
  std::optional<Rational> best_squared;
  auto exact_distance = [&](std::size_t j) { return squared_distance(index.midpoints[j], m); };
  auto consider = [&](std::size_t j) {
    if (visited) ++*visited;
    const DistanceEnclosure enclosure = squared_distance_enclosure(index.boxes[j], m_box);
    if (best && enclosure.lo > best_enclosure.hi) return;  // certainly farther
    if (!associated(points, e, ie, index.edges[j], index.enclosures[j], search)) return;
    std::optional<Rational> d;
    if (best && !(enclosure.hi < best_enclosure.lo)) {  // not certainly nearer: decide exactly
      d = exact_distance(j);
      if (!best_squared) best_squared = exact_distance(*best);
      const int c = cmp(*d, *best_squared);
      if (c > 0 || (c == 0 && index.edges[j] > index.edges[*best])) return;
    }
    best = j;
    best_enclosure = enclosure;
    best_squared = std::move(d);
  };
  if (brute) {
    for (std::size_t j = 0; j < index.edges.size(); ++j) consider(j);
  } else {
    index.tree.visit_nearest_first(m_box, [&](std::size_t j) {
      consider(j);
      return best ? best_enclosure.hi : std::numeric_limits<double>::infinity();
    });
  }
  if (!best) return std::nullopt;
  return index.edges[*best];
}

std::pair<EdgeKey, EdgeKey> quadrilateral_sides(const std::vector<Point3>& points, const EdgeKey& e,
                                                const EdgeKey& e1) {
  const auto [a, b] = e;
  const auto [c, d] = e1;
  if (sign_dot(points[a], points[b], points[c], points[d]) > 0) return {edge_key(a, c), edge_key(b, d)};
  return {edge_key(a, d), edge_key(b, c)};
}

Sdg step6_associated_edges(const Context& context, Sdg graph, const Features& features,
                           const Clustering& clustering, Trace& trace) {
  const auto& points = context.points.points;
  const AssociatedEdgeSearch search(context.params, context.rules.enabled("rule07"),
                                    context.readings.is("step6_partner", "nearest_in_search_space"));
  const FeatureIndex feature_index(features, graph.vertex_count());
  Rule01Index overlay_index(context, graph);
  const MidpointIndex partners(points, graph.edges());
  // The nearest associated edge of every e reads only the fixed SDG(5) index:
  // computed for all edges first (in parallel, one slot per edge), then used in order.
  std::vector<std::optional<EdgeKey>> nearest(partners.edges.size());
  for_each_index(context.threads, nearest.size(), [&](std::size_t k) {
    nearest[k] = nearest_associated_edge(points, partners, partners.edges[k], search, context.brute);
  });
  StepInputs inputs{6, context, context.rules, context.readings, graph};
  inputs.points_index = context.point_index();
  inputs.rule01_index = &overlay_index;
  inputs.features = &feature_index;
  inputs.separated_rings = &clustering.separated_rings;
  const StepRules<EdgeCandidate> rules = edge_rules_of_step(inputs);
  // The note of an inserted side: the rules in force.
  const std::vector<std::string> holding = paper_rules_in(rules);
  const std::string holding_text =
      holding.empty() ? "no rule in force" : rules_in_words(holding) + (holding.size() == 1 ? " holds" : " hold");

  // e in increasing exact squared length, ties by (smaller, larger) index: an
  // order that rotations keep (step6.md). partners.edges is sorted by key.
  std::vector<EdgeKey> visiting_order = partners.edges;
  sort_by_length(context.enclosed(), visiting_order);
  for (const EdgeKey& e : visiting_order) {
    const std::size_t k = std::size_t(
        std::lower_bound(partners.edges.begin(), partners.edges.end(), e) - partners.edges.begin());
    Decision d;
    d.step = 6;
    d.candidate = {e.first, e.second};
    const std::optional<EdgeKey>& e1 = nearest[k];
    if (!e1) {
      d.rule = trace_name("rule07", 6);
      d.note = "no almost parallel edge (Definition 4) without a common point in the search space of e";
      trace.record(std::move(d));
      continue;
    }
    if (search.parallel_after_nearest &&
        !almost_parallel(points[e.second] - points[e.first], points[e1->second] - points[e1->first], search.def4)) {
      d.rule = trace_name("def4", 6);
      d.witness_kind = WitnessKind::kEdge;
      d.witness = {e1->first, e1->second};
      d.note = "the nearest edge in the search space of e, " + edge_text(context.points, *e1) +
               ", is not almost parallel to e (Definition 4)";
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
      overlay_index.edge_added(side);
      Decision ins;
      ins.step = 6;
      ins.rule = "step6_associated_edges";
      ins.candidate = {side.first, side.second};
      ins.accepted = true;
      ins.note = about + ": " + holding_text;
      trace.record(std::move(ins));
    }
  }
  return graph;
}

}  // namespace sdg
