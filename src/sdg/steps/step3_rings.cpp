// Step 3's ring search (Definition 1): depth-first walks over the
// continuation graph that keep condition 1's angle and condition 4's turn
// orientation, each ring found from its smallest vertex; single-cycle
// components read off directly (docs/spec/step3.md, step3_features.hpp).
#include "sdg/steps/step3_features.hpp"

#include "sdg/defs/def1_ring.hpp"
#include "sdg/exact/angle_filter.hpp"
#include "sdg/exact/enclosed_points.hpp"
#include "sdg/exact/turn_predicate.hpp"
#include "sdg/rules/registry.hpp"
#include "sdg/steps/step3_continuations.hpp"
#include "sdg/steps/step3_search.hpp"

#include <algorithm>
#include <set>
#include <string>

namespace sdg {

using step3::canonical_cycle;
using step3::feature_decision;

std::vector<Ring> find_rings(const Context& context, const Sdg& graph, std::size_t& truncated, Trace& trace) {
  const auto& points = context.points.points;
  const Def1 def(context.params);
  const std::vector<Box>& boxes = context.enclosed().boxes();
  const Continuations turn = continuations_with_angle_at_least(graph, points, boxes, def.angle_min);  // ring_angle_holds
  const ContinuationComponents components(turn);
  const std::size_t n = graph.vertex_count();
  std::vector<char> on_path(n, 0);
  std::vector<Ring> rings;
  truncated = 0;
  // Definition 1 on a closed walk, traced; a ring when it holds.
  auto examine = [&](const std::vector<std::size_t>& cycle) {
    const RingCheck check = check_ring(points, cycle, def);
    if (check.failed_condition == 0) rings.push_back(check.ring);
    trace.record(feature_decision(trace_name("def1", 3), cycle, check.failed_condition == 0,
                                  check.failed_condition == 0
                                      ? "a ring"
                                      : "condition " + std::to_string(check.failed_condition) + " fails"));
  };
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
    examine(cycle);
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
          if (path.size() >= 3 && path[1] < path.back() && turn.allows(cur, s, v1)) examine(path);
          continue;
        }
        if (w < s || on_path[w] || components.component[components.node(turn, cur, w)] != component) continue;
        if (path.size() >= 3 && !turns_agree(points, boxes, path[path.size() - 3], prev, cur, w))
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

}  // namespace sdg
