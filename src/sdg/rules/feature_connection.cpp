#include "sdg/rules/feature_connection.hpp"

#include <algorithm>

namespace sdg {
namespace {

std::vector<EdgeKey> cycle_edges(const std::vector<std::size_t>& v, bool closed) {
  std::vector<EdgeKey> out;
  for (std::size_t i = 0; i + 1 < v.size(); ++i) out.push_back(edge_key(v[i], v[i + 1]));
  if (closed && v.size() > 2) out.push_back(edge_key(v.back(), v.front()));
  std::sort(out.begin(), out.end());
  return out;
}

bool contains(const std::vector<EdgeKey>& edges, std::size_t a, std::size_t b) {
  return std::binary_search(edges.begin(), edges.end(), edge_key(a, b));
}

}  // namespace

FeatureIndex::FeatureIndex(const Features& features, std::size_t vertex_count)
    : features_(&features), rings_at_(vertex_count), paths_at_(vertex_count) {
  for (std::size_t r = 0; r < features.rings.size(); ++r) {
    for (std::size_t v : features.rings[r].vertices) rings_at_[v].push_back(r);
    ring_edges_.push_back(cycle_edges(features.rings[r].vertices, true));
  }
  for (std::size_t p = 0; p < features.paths.size(); ++p) {
    for (std::size_t v : features.paths[p].vertices) paths_at_[v].push_back(p);
    path_edges_.push_back(cycle_edges(features.paths[p].vertices, features.paths[p].closed));
  }
}

bool FeatureIndex::is_ring_edge(std::size_t ring, std::size_t a, std::size_t b) const {
  return contains(ring_edges_[ring], a, b);
}

bool FeatureIndex::is_path_edge(std::size_t path, std::size_t a, std::size_t b) const {
  return contains(path_edges_[path], a, b);
}

std::vector<std::pair<std::size_t, std::size_t>> FeatureIndex::connected_rings(std::size_t a, std::size_t b) const {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t r1 : rings_at_[a]) {
    if (is_ring_edge(r1, a, b)) continue;
    for (std::size_t r2 : rings_at_[b])
      if (r2 != r1 && !is_ring_edge(r2, a, b)) out.emplace_back(std::min(r1, r2), std::max(r1, r2));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

bool FeatureIndex::connects_ring_and_path(std::size_t a, std::size_t b) const {
  auto one_way = [&](std::size_t ring_end, std::size_t path_end) {
    bool ring = false, path = false;
    for (std::size_t r : rings_at_[ring_end]) ring = ring || !is_ring_edge(r, a, b);
    for (std::size_t p : paths_at_[path_end]) path = path || !is_path_edge(p, a, b);
    return ring && path;
  };
  return one_way(a, b) || one_way(b, a);
}

Verdict rejected_by_rings(const FeatureIndex& features, const std::pair<std::size_t, std::size_t>& rings) {
  std::vector<std::size_t> witness = features.features().rings[rings.first].vertices;
  const auto& second = features.features().rings[rings.second].vertices;
  witness.insert(witness.end(), second.begin(), second.end());
  return Verdict::rejected_by(WitnessKind::kRings, std::move(witness));
}

}  // namespace sdg
