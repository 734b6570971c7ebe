// Step 3's path growth (Definition 2): every maximal path over straight
// continuations, grown at both ends from each free end and then from each
// path edge not yet covered (docs/spec/step3.md, step3_features.hpp).
#include "sdg/steps/step3_features.hpp"

#include "sdg/defs/def2_path.hpp"
#include "sdg/exact/angle_filter.hpp"
#include "sdg/exact/enclosed_points.hpp"
#include "sdg/exact/edge_length_order.hpp"
#include "sdg/rules/registry.hpp"
#include "sdg/steps/step3_continuations.hpp"
#include "sdg/steps/step3_search.hpp"

#include <set>
#include <vector>

namespace sdg {
namespace {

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

using step3::canonical_cycle;
using step3::feature_decision;

std::vector<Path> find_paths(const Context& context, const Sdg& graph, std::size_t& truncated, Trace& trace) {
  const auto& points = context.points.points;
  const Def2 def(context.params);
  const std::vector<Box>& boxes = context.enclosed().boxes();
  const Continuations straight = continuations_with_angle_at_least(graph, points, boxes, def.angle_min);  // path_angle_holds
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
  sort_by_length(context.enclosed(), seeds);
  for (const EdgeKey& e : seeds)
    if (is_path_edge(e.first, e.second) && !covered.count(e)) grow(e.first, e.second);

  std::vector<Path> paths;
  for (const auto& p : open) paths.push_back({p, false});
  for (const auto& p : closed) paths.push_back({p, true});
  std::sort(paths.begin(), paths.end(), [](const Path& x, const Path& y) { return x.vertices < y.vertices; });
  for (const Path& p : paths)
    trace.record(feature_decision(trace_name("def2", 3), p.vertices, true, p.closed ? "a closed path" : "a maximal path"));
  return paths;
}

}  // namespace sdg
