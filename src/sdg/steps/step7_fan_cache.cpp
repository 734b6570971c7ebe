#include "sdg/steps/step7_fan_cache.hpp"

#include <algorithm>

namespace sdg::step7 {

TriangulationAroundPoint& FanCache::fan(std::size_t p, bool neighbours_from_graph) {
  auto& f = fans_[p];
  if (!f) {
    f = std::make_unique<TriangulationAroundPoint>(points_, p, graph_.neighbours(p), intersection_);
    fan_faces_[p] = std::size_t(-1);
  } else if (neighbours_from_graph && f->neighbours().size() != graph_.degree(p)) {
    f->set_neighbours(graph_.neighbours(p));
    fan_faces_[p] = std::size_t(-1);
  }
  if (fan_faces_[p] != faces_.at_vertex(p).size()) {
    std::vector<EdgeKey> kept;
    for (std::size_t id : faces_.at_vertex(p)) {
      const Face& t = faces_.faces()[id];
      std::size_t others[2], k = 0;
      for (std::size_t v : t)
        if (v != p) others[k++] = v;
      kept.push_back({others[0], others[1]});
    }
    f->set_kept(kept);
    fan_faces_[p] = faces_.at_vertex(p).size();
  }
  return *f;
}

TriangulationAroundPoint& FanCache::fan_with(std::size_t x, std::size_t y) {
  TriangulationAroundPoint& f = fan(x);
  if (graph_.has_edge(x, y)) return f;
  std::vector<std::size_t> n = graph_.neighbours(x);
  n.insert(std::upper_bound(n.begin(), n.end(), y), y);
  f.set_neighbours(n);
  fan_faces_[x] = std::size_t(-1);
  return fan(x, false);
}

void FanCache::release_closed_fan(std::size_t x) {
  if (!fans_[x] || faces_.at_vertex(x).size() < graph_.degree(x)) return;
  for (std::size_t y : graph_.neighbours(x))
    if (faces_.at_edge(x, y).size() < 2) return;
  fans_[x].reset();
}

}  // namespace sdg::step7
