#include "sdg/steps/step7_fan_cache.hpp"

#include "sdg/exact/angle_predicates.hpp"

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
  const bool kept_changed = fan_faces_[p] != faces_.at_vertex(p).size();
  if (kept_changed || admits_) {
    std::vector<EdgeKey> kept;
    for (std::size_t id : faces_.at_vertex(p)) {
      const Face& t = faces_.faces()[id];
      std::size_t others[2], k = 0;
      for (std::size_t v : t)
        if (v != p) others[k++] = v;
      kept.push_back({std::min(others[0], others[1]), std::max(others[0], others[1])});
    }
    if (kept_changed) {
      f->set_kept(kept);
      fan_faces_[p] = faces_.at_vertex(p).size();
    }
    if (admits_) exclude_refused(p, *f, kept);
  }
  return *f;
}

void FanCache::exclude_refused(std::size_t p, TriangulationAroundPoint& f, std::vector<EdgeKey> kept) const {
  std::sort(kept.begin(), kept.end());
  const std::vector<std::size_t>& n = f.neighbours();
  std::vector<int> degree(n.size(), 0);
  auto local = [&](std::size_t x) { return std::size_t(std::lower_bound(n.begin(), n.end(), x) - n.begin()); };
  for (const auto& [x, y] : kept) ++degree[local(x)], ++degree[local(y)];
  std::vector<EdgeKey> refused;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (degree[i] >= 2) continue;
    for (std::size_t j = i + 1; j < n.size(); ++j) {
      if (degree[j] >= 2) continue;
      const EdgeKey xy{n[i], n[j]};
      if (std::binary_search(kept.begin(), kept.end(), xy)) continue;
      if (collinear(points_, p, n[i], n[j])) continue;  // never admissible (Definition 5)
      if (!admits_(p, n[i], n[j])) refused.push_back(xy);
    }
  }
  f.set_excluded(std::move(refused));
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
