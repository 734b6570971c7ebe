#include "sdg/steps/step2_leaf_extension.hpp"

#include "sdg/rules/new_edge_rules.hpp"
#include "sdg/rules/rule01_overlaying_edges.hpp"
#include "sdg/rules/step_rules.hpp"
#include "sdg/spatial/box.hpp"
#include "sdg/spatial/point_kd_tree.hpp"

#include <algorithm>
#include <utility>

namespace sdg {

LeafSearch::LeafSearch(const Params& params, const std::vector<Point3>& points)
    : boxes(point_boxes(points)),
      opposite_angle(180 - params.leaf_search_cone_angle / 2),
      in_cone(points, boxes, opposite_angle),
      length_factor(params.leaf_srch_len_factmax) {}

std::optional<std::size_t> closest_in_search_cone(const std::vector<Point3>& points, std::size_t leaf,
                                                  std::size_t neighbour, const LeafSearch& search,
                                                  const PointKdTree* index, std::optional<EdgeKey> reference) {
  const Point3& l = points[leaf];
  const EdgeKey bound_edge = reference ? *reference : edge_key(leaf, neighbour);
  const Rational max_squared = search.length_factor * search.length_factor *
                               squared_distance(points[bound_edge.first], points[bound_edge.second]);
  const DoubleBounds max_enclosure = double_bounds(max_squared);
  const Box& lb = search.boxes[leaf];
  // The best point so far, bounds of its squared distance and, once needed, the exact value.
  std::optional<std::size_t> best;
  double best_lo = 0, best_hi = 0;
  std::optional<Rational> best_squared;
  auto consider = [&](std::size_t p) {
    if (p == leaf) return;
    const Box& pb = search.boxes[p];
    const double lo = squared_distance_lower_bound(pb, lb), hi = squared_distance_upper_bound(pb, lb);
    if (lo > max_enclosure.hi) return;  // certainly beyond the length bound
    if (best && lo > best_hi) return;      // certainly farther than the best
    std::optional<Rational> d;
    auto exact = [&]() -> const Rational& {
      if (!d) d = squared_distance(points[p], l);
      return *d;
    };
    if (!(hi <= max_enclosure.lo) && exact() > max_squared) return;
    if (best && !(hi < best_lo)) {  // ties: the smaller index, seen first
      if (!best_squared) best_squared = squared_distance(points[*best], l);
      if (exact() >= *best_squared) return;
    }
    if (search.in_cone.compare(neighbour, leaf, p) == CGAL::SMALLER) return;
    best = p;
    best_lo = lo;
    best_hi = hi;
    best_squared = std::move(d);
  };
  if (index == nullptr) {
    for (std::size_t p = 0; p < points.size(); ++p) consider(p);
  } else {
    std::vector<std::size_t> near;
    index->points_in_box(
        ball_box(lb, search.boxes[bound_edge.first], search.boxes[bound_edge.second], search.length_factor), near);
    for (std::size_t p : near) consider(p);
  }
  return best;
}

namespace {

// The leaves of SDG(1) in increasing exact squared length of their edge, ties
// by the smaller canonical index: an order that rotations keep (step2.md).
std::vector<std::size_t> leaves_by_edge_length(const std::vector<Point3>& points, const Sdg& graph) {
  std::vector<std::pair<Rational, std::size_t>> leaves;
  for (std::size_t v = 0; v < graph.vertex_count(); ++v)
    if (graph.degree(v) == 1) leaves.emplace_back(squared_distance(points[v], points[graph.neighbours(v).front()]), v);
  std::sort(leaves.begin(), leaves.end());
  std::vector<std::size_t> out;
  out.reserve(leaves.size());
  for (const auto& l : leaves) out.push_back(l.second);
  return out;
}

// The longest edge at v (exact squared lengths; ties: the smaller edge).
EdgeKey longest_edge_at(const std::vector<Point3>& points, const Sdg& graph, std::size_t v) {
  std::optional<EdgeKey> best;
  Rational best_squared;
  for (std::size_t x : graph.neighbours(v)) {
    const Rational d = squared_distance(points[v], points[x]);
    if (!best || d > best_squared) {
      best = edge_key(v, x);
      best_squared = d;
    }
  }
  return *best;
}

Decision leaf_decision(std::size_t leaf) {
  Decision d;
  d.step = 2;
  d.candidate = {leaf};
  return d;
}

}  // namespace

Sdg step2_leaf_extension(const Context& context, Sdg graph, Trace& trace) {
  const auto& points = context.points.points;
  const LeafSearch search(context.params, points);
  Rule01Index overlay_index(context, graph);
  const PointKdTree* points_index = context.point_index();
  StepInputs inputs{2, context, context.rules, context.readings, graph};
  inputs.points_index = points_index;
  inputs.rule01_index = &overlay_index;
  const StepRules<EdgeCandidate> rules = edge_rules_of_step(inputs);
  // The note of an insertion: the search's length bound and the rules in force.
  std::vector<std::string> holding = paper_names(paper_rules_in(rules));
  holding.insert(holding.begin(), "length");
  const std::string inserted_note =
      "closest cone point; " + and_list(holding) + (holding.size() == 1 ? " holds" : " hold");

  const bool neighbour_reference = context.readings.is("step2_length_reference", "neighbour_edges");
  for (std::size_t leaf : leaves_by_edge_length(points, graph)) {
    Decision d = leaf_decision(leaf);
    if (graph.degree(leaf) != 1) {
      d.rule = "leaf";
      d.note = "no longer a leaf: an earlier leaf was connected to it";
      trace.record(std::move(d));
      continue;
    }
    const std::size_t neighbour = graph.neighbours(leaf).front();
    const auto add = closest_in_search_cone(points, leaf, neighbour, search, points_index,
                                            neighbour_reference ? std::optional(longest_edge_at(points, graph, neighbour))
                                                                : std::nullopt);
    if (!add) {
      d.rule = "search_cone";
      d.note = "no point in the search cone within leaf_srch_len_factmax * |e_leaf|";
      trace.record(std::move(d));
      continue;
    }
    const EdgeKey candidate = edge_key(leaf, *add);
    d.candidate = {leaf, *add};
    decide_new_edge(rules, {2, graph, candidate, std::nullopt}, d);
    if (d.accepted) {
      d.rule = "step2_leaf_extension";
      d.note = inserted_note;
      graph.add_edge(leaf, *add, 2);
      overlay_index.edge_added(candidate);
    }
    trace.record(std::move(d));
  }
  return graph;
}

}  // namespace sdg
