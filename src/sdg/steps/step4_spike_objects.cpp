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
  std::vector<std::vector<std::size_t>> members(points.size());
  for (std::size_t v = 0; v < points.size(); ++v) members[parts.find(v)].push_back(v);

  auto within_reach = [&](std::size_t a, const Rational& reach2) {
    for (std::size_t v : members[parts.find(a)])
      if (squared_distance(points[v], points[a]) > reach2) return false;
    return true;
  };
  auto spans_no_triangle = [&](std::size_t a) { return members[parts.find(a)].size() < 3; };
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
    if (members[root].size() < members[other].size()) members[root].swap(members[other]);
    members[root].insert(members[root].end(), members[other].begin(), members[other].end());
    members[other].clear();
  }
  return kept;
}

}  // namespace sdg
