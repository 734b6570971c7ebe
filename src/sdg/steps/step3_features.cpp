#include "sdg/steps/step3_features.hpp"

#include "sdg/defs/def1_ring.hpp"
#include "sdg/defs/def2_path.hpp"
#include "sdg/spatial/angle_filter.hpp"
#include "sdg/spatial/edge_length_order.hpp"
#include "sdg/steps/step3_continuations.hpp"

#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <set>
#include <string>

namespace sdg {
namespace {

Decision feature_decision(const char* rule, std::vector<std::size_t> candidate, bool accepted, std::string note) {
  Decision d;
  d.step = 3;
  d.rule = rule;
  d.candidate = std::move(candidate);
  d.accepted = accepted;
  d.note = std::move(note);
  return d;
}

// ring_turn_holds (Definition 1, condition 4) behind an interval filter.
bool ring_turn_holds_filtered(const std::vector<Point3>& points, const std::vector<Box>& boxes, std::size_t p0,
                              std::size_t p1, std::size_t p2, std::size_t p3) {
  using Interval = CGAL::Interval_nt<true>;
  auto at = [&](std::size_t i, int k) { return Interval(boxes[i].lo[k], boxes[i].hi[k]); };
  Interval e1[3], e2[3], e3[3];
  for (int k = 0; k < 3; ++k) {
    e1[k] = at(p1, k) - at(p0, k);
    e2[k] = at(p2, k) - at(p1, k);
    e3[k] = at(p3, k) - at(p2, k);
  }
  auto cross = [](const Interval* a, const Interval* b, Interval* out) {
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
  };
  Interval c12[3], c13[3];
  cross(e1, e2, c12);
  cross(e1, e3, c13);
  const Interval s = c12[0] * c13[0] + c12[1] * c13[1] + c12[2] * c13[2];
  if (s.inf() > 0) return true;
  if (s.sup() <= 0) return false;
  return ring_turn_holds(points[p0], points[p1], points[p2], points[p3]);
}

// Rotates a cycle to start at its smallest vertex, then orients it so that the
// second vertex is smaller than the last.
std::vector<std::size_t> canonical_cycle(std::vector<std::size_t> c) {
  std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
  if (c.size() > 2 && c[1] > c.back()) std::reverse(c.begin() + 1, c.end());
  return c;
}

// Every maximal extension of `path` at its back end by straight continuations
// not on the path; done(path) for each. Returns false when the budget ran out.
template <class Done>
bool extend_back(const Continuations& straight, std::vector<std::size_t>& path, std::vector<char>& on_path,
                 std::size_t& budget, Done&& done) {
  struct Frame {
    std::vector<std::size_t> ext;
    std::size_t next = 0;
  };
  const std::size_t base = path.size();
  auto frame_at_back = [&] {
    Frame f;
    for (std::size_t w : straight.after(path[path.size() - 2], path.back()))
      if (!on_path[w]) f.ext.push_back(w);
    return f;
  };
  std::vector<Frame> frames{frame_at_back()};
  bool complete = true;
  auto pop = [&] {
    frames.pop_back();
    if (path.size() > base) {
      on_path[path.back()] = 0;
      path.pop_back();
    }
  };
  while (!frames.empty() && complete) {
    Frame& f = frames.back();
    if (f.ext.empty()) {  // a maximal end
      complete = done(path);
      pop();
    } else if (f.next == f.ext.size()) {
      pop();
    } else if (budget == 0) {
      complete = false;
    } else {
      --budget;
      const std::size_t w = f.ext[f.next++];
      path.push_back(w);
      on_path[w] = 1;
      frames.push_back(frame_at_back());
    }
  }
  while (path.size() > base) {
    on_path[path.back()] = 0;
    path.pop_back();
  }
  return complete;
}

}  // namespace

std::vector<Ring> find_rings(const Context& context, const Sdg& graph, std::size_t& truncated, Trace& trace) {
  const auto& points = context.points.points;
  const Def1 def(context.params);
  const std::vector<Box> boxes = point_boxes(points);
  const AngleFilter angle(points, boxes, def.angle_min);  // = ring_angle_holds, filtered
  const Continuations turn(graph, [&](std::size_t u, std::size_t v, std::size_t w) {
    return angle.compare(u, v, w) != CGAL::SMALLER;
  });
  const ContinuationComponents components(turn);
  const std::size_t n = graph.vertex_count();
  std::vector<char> on_path(n, 0);
  std::vector<Ring> rings;
  truncated = 0;
  // A component that is a single directed cycle has exactly one closed walk:
  // the cycle itself, read off in linear time (no search from each of its vertices).
  std::set<std::vector<std::size_t>> cycles_seen;
  std::vector<char> component_done(components.size.size(), 0);
  std::vector<std::size_t> vertex_of(components.first.back());
  for (std::size_t v = 0; v < n; ++v)
    for (std::size_t k = 0; k < turn.nb[v].size(); ++k) vertex_of[components.first[v] + k] = v;
  for (std::size_t x = 0; x < vertex_of.size(); ++x) {
    const std::size_t c = components.component[x];
    if (components.size[c] < 2 || !components.single_cycle[c] || component_done[c]) continue;
    component_done[c] = 1;
    std::vector<std::size_t> cycle;
    std::size_t y = x;
    do {
      cycle.push_back(vertex_of[y]);
      y = components.head[y];
    } while (y != x);
    std::vector<std::size_t> sorted = cycle;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) continue;  // not a simple cycle
    if (cycle.size() > kRingLengthMax) {
      ++truncated;
      trace.record(feature_decision("ring_search_bound", {*std::min_element(cycle.begin(), cycle.end())}, false,
                                    "a cycle longer than kRingLengthMax was not examined"));
      continue;
    }
    cycle = canonical_cycle(cycle);
    if (!cycles_seen.insert(cycle).second) continue;  // the reverse direction
    const RingCheck check = check_ring(points, cycle, def);
    if (check.failed_condition == 0) rings.push_back(check.ring);
    trace.record(feature_decision("def1_ring", cycle, check.failed_condition == 0,
                                  check.failed_condition == 0
                                      ? "a ring"
                                      : "condition " + std::to_string(check.failed_condition) + " fails"));
  }
  for (std::size_t s = 0; s < n; ++s) {
    std::size_t expansions = 0;
    bool out_of_budget = false, too_long = false;
    for (std::size_t v1 : turn.nb[s]) {
      if (v1 < s || out_of_budget) continue;
      const std::size_t component = components.component[components.node(turn, s, v1)];
      if (components.size[component] < 2 || component_done[component]) continue;  // no walk needed
      std::vector<std::size_t> path{s, v1};
      on_path[s] = on_path[v1] = 1;
      std::vector<std::size_t> cursor{0};
      while (!cursor.empty()) {
        const std::size_t cur = path.back(), prev = path[path.size() - 2];
        const auto& candidates = turn.after(prev, cur);
        if (cursor.back() == candidates.size()) {
          on_path[cur] = 0;
          path.pop_back();
          cursor.pop_back();
          continue;
        }
        const std::size_t w = candidates[cursor.back()++];
        if (++expansions > kRingSearchExpansionsMax) {
          out_of_budget = true;
          break;
        }
        if (w == s) {
          if (path.size() >= 3 && path[1] < path.back() && turn.allows(cur, s, v1)) {
            const RingCheck check = check_ring(points, path, def);
            if (check.failed_condition == 0) rings.push_back(check.ring);
            trace.record(feature_decision("def1_ring", path, check.failed_condition == 0,
                                          check.failed_condition == 0
                                              ? "a ring"
                                              : "condition " + std::to_string(check.failed_condition) + " fails"));
          }
          continue;
        }
        if (w < s || on_path[w] || components.component[components.node(turn, cur, w)] != component) continue;
        if (path.size() >= 3 && !ring_turn_holds_filtered(points, boxes, path[path.size() - 3], prev, cur, w))
          continue;
        if (path.size() >= kRingLengthMax) {  // do not extend this walk; search on
          too_long = true;
          continue;
        }
        path.push_back(w);
        on_path[w] = 1;
        cursor.push_back(0);
      }
      for (std::size_t v : path) on_path[v] = 0;
    }
    if (out_of_budget || too_long) {
      ++truncated;
      trace.record(feature_decision("ring_search_bound", {s}, false,
                                    "ring search from this vertex hit kRingSearchExpansionsMax or kRingLengthMax; "
                                    "rings through it may be missed"));
    }
  }
  std::sort(rings.begin(), rings.end(), [](const Ring& a, const Ring& b) { return a.vertices < b.vertices; });
  return rings;
}

std::vector<Path> find_paths(const Context& context, const Sdg& graph, std::size_t& truncated, Trace& trace) {
  const auto& points = context.points.points;
  const Def2 def(context.params);
  const std::vector<Box> boxes = point_boxes(points);
  const AngleFilter angle(points, boxes, def.angle_min);  // = path_angle_holds, filtered
  const Continuations straight(graph, [&](std::size_t u, std::size_t v, std::size_t w) {
    return angle.compare(u, v, w) != CGAL::SMALLER;
  });
  const std::size_t n = graph.vertex_count();
  std::set<std::vector<std::size_t>> open, closed;
  std::set<EdgeKey> covered;
  std::vector<char> on_path(n, 0);
  truncated = 0;

  auto record = [&](const std::vector<std::size_t>& p) {
    const std::size_t k = p.size() - 1;  // edges
    if (k < 2) return true;
    if (straight.allows(p[k - 1], p[k], p[0]) && straight.allows(p[k], p[0], p[1])) {
      closed.insert(canonical_cycle(p));
      covered.insert(edge_key(p[k], p[0]));
    } else {
      open.insert(p.front() < p.back() ? p : std::vector<std::size_t>(p.rbegin(), p.rend()));
    }
    for (std::size_t i = 0; i < k; ++i) covered.insert(edge_key(p[i], p[i + 1]));
    return true;
  };
  // Every maximal path through the seed edge a → b (both ends grown).
  auto grow = [&](std::size_t a, std::size_t b) {
    std::size_t budget = kPathSearchExpansionsMax;
    std::vector<std::size_t> path{a, b};
    on_path[a] = on_path[b] = 1;
    const bool complete = extend_back(straight, path, on_path, budget, [&](std::vector<std::size_t>& p) {
      std::vector<std::size_t> reversed(p.rbegin(), p.rend());
      return extend_back(straight, reversed, on_path, budget, record);
    });
    on_path[a] = on_path[b] = 0;
    if (!complete) {
      ++truncated;
      trace.record(feature_decision("path_search_bound", {a, b}, false,
                                    "path growth from this edge hit kPathSearchExpansionsMax; paths may be missed"));
    }
  };
  auto is_path_edge = [&](std::size_t a, std::size_t b) {
    return !straight.after(a, b).empty() || !straight.after(b, a).empty();
  };
  // Seeds: free ends first (no straight continuation behind a), then uncovered path edges.
  // A covered edge is skipped, so which paths are found depends on the seed
  // order: shortest edge first, ties by index, an order that rotations keep.
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b : straight.nb[a])
      if (straight.after(b, a).empty() && !straight.after(a, b).empty()) grow(a, b);
  std::vector<EdgeKey> seeds = graph.edges();
  sort_by_length(points, seeds);
  for (const EdgeKey& e : seeds)
    if (is_path_edge(e.first, e.second) && !covered.count(e)) grow(e.first, e.second);

  std::vector<Path> paths;
  for (const auto& p : open) paths.push_back({p, false});
  for (const auto& p : closed) paths.push_back({p, true});
  std::sort(paths.begin(), paths.end(), [](const Path& x, const Path& y) { return x.vertices < y.vertices; });
  for (const Path& p : paths)
    trace.record(feature_decision("def2_path", p.vertices, true, p.closed ? "a closed path" : "a maximal path"));
  return paths;
}

Sdg step3_features(const Context& context, Sdg graph, Features& features, Trace& trace) {
  features = Features{};
  // The definitions the rule set disables classify nothing (docs/spec/rules.md).
  if (context.rules.enabled("def1")) features.rings = find_rings(context, graph, features.ring_searches_truncated, trace);
  if (context.rules.enabled("def2")) features.paths = find_paths(context, graph, features.path_searches_truncated, trace);
  for (const Ring& r : features.rings)
    for (std::size_t i = 0; i < r.vertices.size(); ++i)
      graph.info(r.vertices[i], r.vertices[(i + 1) % r.vertices.size()]).features |= kRing;
  for (const Path& p : features.paths) {
    const std::size_t m = p.vertices.size();
    for (std::size_t i = 0; i + 1 < m; ++i) graph.info(p.vertices[i], p.vertices[i + 1]).features |= kPath;
    if (p.closed) graph.info(p.vertices[m - 1], p.vertices[0]).features |= kPath;
  }
  return graph;
}

}  // namespace sdg
