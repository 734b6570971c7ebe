#include "sdg/steps/step4_spike_objects.hpp"

#include "sdg/graph/partition.hpp"

#include <algorithm>
#include <set>

namespace sdg {

std::vector<bool> spike_edges_kept(const std::vector<Point3>& points, const Sdg& graph,
                                   const std::vector<Step4Deletion>& deleted) {
  std::set<EdgeKey> gone;
  for (const Step4Deletion& d : deleted) gone.insert(d.edge);
  Partition parts(points.size());
  for (const EdgeKey& e : graph.edges())
    if (!gone.count(e)) parts.unite(e.first, e.second);
  // Each part's points as a list threaded through `next`, from its root's
  // `first` to its `last` (one array per run: no allocation per point).
  constexpr std::size_t kEnd = static_cast<std::size_t>(-1);
  std::vector<std::size_t> next(points.size(), kEnd), first(points.size(), kEnd), last(points.size(), kEnd),
      size(points.size(), 0);
  for (std::size_t v = 0; v < points.size(); ++v) {
    const std::size_t r = parts.find(v);
    (first[r] == kEnd ? first[r] : next[last[r]]) = v;
    last[r] = v;
    ++size[r];
  }

  auto within_reach = [&](std::size_t a, const Rational& reach2) {
    for (std::size_t v = first[parts.find(a)]; v != kEnd; v = next[v])
      if (squared_distance(points[v], points[a]) > reach2) return false;
    return true;
  };
  auto spans_no_triangle = [&](std::size_t a) { return size[parts.find(a)] < 3; };
  std::vector<bool> kept(deleted.size(), false);
  for (std::size_t i = 0; i < deleted.size(); ++i) {
    if (!deleted[i].by_rule03) continue;
    const auto [a, b] = deleted[i].edge;
    const std::size_t ra = parts.find(a), rb = parts.find(b);
    if (ra == rb) continue;  // its parts are joined through another edge: deleting it separates nothing
    const std::optional<std::size_t>& end = deleted[i].spike_end;
    const bool spike = end && within_reach(*end, squared_distance(points[a], points[b]));
    if (!spike && !spans_no_triangle(a) && !spans_no_triangle(b)) continue;
    kept[i] = true;
    parts.unite(a, b);
    const std::size_t root = parts.find(a), other = root == ra ? rb : ra;
    next[last[root]] = first[other];  // the other part's list after the root's
    last[root] = last[other];
    size[root] += size[other];
  }
  return kept;
}

}  // namespace sdg
