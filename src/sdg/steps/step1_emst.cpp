#include "sdg/steps/step1_emst.hpp"

#include "sdg/graph/partition.hpp"
#include "sdg/spatial/delaunay_edges.hpp"
#include "sdg/exact/edge_length_order.hpp"
#include "sdg/exact/enclosed_points.hpp"

#include <vector>

namespace sdg {
namespace {

void record(Trace& trace, const EdgeKey& e, bool accepted) {
  Decision d;
  d.step = 1;
  d.rule = "emst";
  d.candidate = {e.first, e.second};
  d.accepted = accepted;
  if (!accepted) d.witness_kind = WitnessKind::kCycle;
  trace.record(std::move(d));
}

}  // namespace

Sdg step1_emst(const Context& context, Trace& trace) {
  if (context.brute) return step1_emst_brute(context, trace);
  const auto& points = context.points.points;
  std::vector<EdgeKey> candidates = delaunay_edges(points);
  sort_by_length(context.enclosed(), candidates);
  Sdg tree(points.size());
  // Kruskal: an edge joins the tree when its end points lie in different components so far.
  Partition components(points.size());
  for (const EdgeKey& e : candidates) {
    const bool joins = components.unite(e.first, e.second);
    if (joins) tree.add_edge(e.first, e.second, 1);
    record(trace, e, joins);
    if (tree.edge_count() + 1 == points.size()) break;
  }
  return tree;
}

Sdg step1_emst_brute(const Context& context, Trace& trace) {
  const auto& points = context.points.points;
  const std::size_t n = points.size();
  Sdg tree(n);
  if (n == 0) return tree;
  std::vector<bool> in_tree(n, false);
  std::vector<EdgeKey> best(n);          // cheapest known edge from the tree to v
  std::vector<bool> has_best(n, false);
  std::size_t current = 0;
  in_tree[0] = true;
  for (std::size_t added = 1; added < n; ++added) {
    for (std::size_t v = 0; v < n; ++v) {
      if (in_tree[v]) continue;
      const EdgeKey e = edge_key(current, v);
      if (!has_best[v] || shorter_edge(points, e, best[v])) {
        best[v] = e;
        has_best[v] = true;
      }
    }
    std::size_t next = n;
    for (std::size_t v = 0; v < n; ++v)
      if (!in_tree[v] && (next == n || shorter_edge(points, best[v], best[next]))) next = v;
    tree.add_edge(best[next].first, best[next].second, 1);
    record(trace, best[next], true);
    in_tree[next] = true;
    current = next;
  }
  return tree;
}

}  // namespace sdg
