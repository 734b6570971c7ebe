#include "sdg/steps/step5_path_connection.hpp"

#include "sdg/rules/new_edge_rules.hpp"
#include "sdg/rules/rule01_overlaying_edges.hpp"
#include "sdg/rules/step_rules.hpp"
#include "sdg/spatial/box.hpp"
#include "sdg/spatial/point_kd_tree.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>

namespace sdg {
namespace {

// The runs of consecutive surviving edges of one path (vertex lists, >= 2 edges).
void surviving_runs(const Path& path, const Sdg& graph, std::vector<std::vector<std::size_t>>& runs) {
  std::vector<std::size_t> v = path.vertices;
  const std::size_t m = v.size();
  auto alive = [&](std::size_t i, std::size_t j) { return graph.has_edge(v[i], v[j]); };
  if (path.closed) {
    // Start the walk just after a deleted edge; an intact closed path has no ends.
    std::size_t cut = m;
    for (std::size_t i = 0; i < m && cut == m; ++i)
      if (!alive(i, (i + 1) % m)) cut = i;
    if (cut == m) return;
    std::rotate(v.begin(), v.begin() + std::ptrdiff_t((cut + 1) % m), v.end());
  }
  std::vector<std::size_t> run{v[0]};
  auto flush = [&] {
    if (run.size() >= 3) runs.push_back(run);
    run.clear();
  };
  for (std::size_t i = 0; i + 1 < m; ++i) {
    if (alive(i, i + 1)) {
      run.push_back(v[i + 1]);
    } else {
      flush();
      run.push_back(v[i + 1]);
    }
  }
  flush();
}

// Candidates in increasing exact squared length, ties by the edge, then by the
// pair of path ends; each length is computed once (not in the comparator).
void sort_candidates(const std::vector<Point3>& points, std::vector<std::pair<PathEnd, PathEnd>>& pairs) {
  std::vector<Rational> length(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k)
    length[k] = squared_distance(points[pairs[k].first.point], points[pairs[k].second.point]);
  std::vector<std::size_t> order(pairs.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
    const int c = cmp(length[i], length[j]);
    if (c != 0) return c < 0;
    const auto& x = pairs[i];
    const auto& y = pairs[j];
    const auto kx = edge_key(x.first.point, x.second.point), ky = edge_key(y.first.point, y.second.point);
    if (kx != ky) return kx < ky;
    return x < y;
  });
  std::vector<std::pair<PathEnd, PathEnd>> sorted;
  sorted.reserve(pairs.size());
  for (std::size_t k : order) sorted.push_back(pairs[k]);
  pairs = std::move(sorted);
}

}  // namespace

std::vector<PathEnd> path_ends(const Features& features, const Sdg& graph) {
  std::vector<PathEnd> ends;
  for (const Path& path : features.paths) {
    std::vector<std::vector<std::size_t>> runs;
    surviving_runs(path, graph, runs);
    for (const auto& run : runs) {
      ends.push_back({run.front(), run[1]});
      ends.push_back({run.back(), run[run.size() - 2]});
    }
  }
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  return ends;
}

std::vector<std::pair<PathEnd, PathEnd>> path_connection_candidates(const Context& context, const Sdg& graph,
                                                                    const std::vector<PathEnd>& ends) {
  const auto& points = context.points.points;
  const Rule05 rule(context.params);
  std::vector<std::pair<PathEnd, PathEnd>> out;
  auto consider = [&](const PathEnd& p, const PathEnd& c) {
    if (p.point == c.point || graph.has_edge(p.point, c.point)) return;
    if (!rule05_length_holds(points, p, c, rule)) return;
    out.push_back(c < p ? std::make_pair(c, p) : std::make_pair(p, c));
  };
  if (context.brute) {
    for (std::size_t i = 0; i < ends.size(); ++i)
      for (std::size_t j = i + 1; j < ends.size(); ++j) consider(ends[i], ends[j]);
  } else {
    std::vector<Point3> end_points;
    for (const PathEnd& e : ends) end_points.push_back(points[e.point]);
    const PointKdTree index(end_points);
    std::vector<std::size_t> near;
    for (const PathEnd& p : ends) {
      near.clear();
      index.points_in_box(ball_box(points[p.point], points[p.point], points[p.inner], rule.factor), near);
      for (std::size_t j : near) consider(p, ends[j]);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }
  sort_candidates(points, out);
  return out;
}

Sdg step5_path_connection(const Context& context, Sdg graph, const Features& features, Trace& trace) {
  const auto& points = context.points.points;
  const Rule05 rule05(context.params);
  Rule01Index overlay_index(context, graph);
  StepInputs inputs{5, context, context.rules, context.readings, graph};
  inputs.points_index = context.point_index();
  inputs.rule01_index = &overlay_index;
  const StepRules<EdgeCandidate> rules = edge_rules_of_step(inputs);
  // The note of a join: Rule 5, decided first, and the rules in force.
  std::vector<std::string> holding = paper_rules_in(rules);
  holding.insert(holding.begin(), "rule05");
  const std::string joined_note =
      "path ends joined: " + rules_in_words(holding) + (holding.size() == 1 ? " holds" : " hold");
  const std::vector<PathEnd> ends = path_ends(features, graph);
  std::set<std::size_t> joined;  // end points that are no longer path ends
  for (const auto& [p, c] : path_connection_candidates(context, graph, ends)) {
    Decision d;
    d.step = 5;
    d.candidate = {p.point, c.point};
    if (joined.count(p.point) || joined.count(c.point)) {
      d.rule = "step5_path_connection";
      d.note = "an end point was already joined to another path end";
      trace.record(std::move(d));
      continue;
    }
    if (graph.has_edge(p.point, c.point)) continue;  // both ends of an earlier pair on this edge
    const Verdict rule5 = rule05_path_connection(points, p, c, rule05);
    if (!rule5.accepted) {
      d.rule = trace_name("rule05", 5);
      d.witness_kind = rule5.witness_kind;
      d.witness = rule5.witness;
      d.note = rule5.witness.empty() ? "longer than path_conn_factormax * max end edge"
                                     : "Definition 2 fails at the witness end edge";
      trace.record(std::move(d));
      continue;
    }
    const EdgeKey candidate = edge_key(p.point, c.point);
    decide_new_edge(rules, {5, graph, candidate, std::nullopt}, d);
    if (d.accepted) {
      d.rule = "step5_path_connection";
      d.note = joined_note;
      graph.add_edge(p.point, c.point, 5);
      overlay_index.edge_added(candidate);
      joined.insert(p.point);
      joined.insert(c.point);
    }
    trace.record(std::move(d));
  }
  return graph;
}

}  // namespace sdg
