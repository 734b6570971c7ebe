// Rule 9 (paper: an edge belongs to at most two triangles; the faces around a
// point form one fan). A vertex's fans are the classes of its incident faces
// under "share an edge that contains the vertex"; more than one class is a
// non-manifold vertex (bow-tie). A fin (3 faces on one edge) is one class at
// its end points, so it is reported once, as an edge.
#include "checks.hpp"
#include "disjoint_sets.hpp"

#include <algorithm>

namespace sdg::verify {

std::vector<std::pair<std::size_t, std::size_t>> vertex_fans(const TriangleMesh& m) {
  // Corner slots 3t+k; the slots of one vertex are joined through each edge at it.
  auto corner_of = [&](std::uint32_t t, std::size_t vertex) {
    const auto& v = m.triangles[t].v;
    return 3 * static_cast<std::size_t>(t) + static_cast<std::size_t>(std::find(v.begin(), v.end(), vertex) - v.begin());
  };
  DisjointSets fans(3 * m.triangles.size());
  for (const Edge& e : m.edges) {
    const std::uint32_t t0 = m.edge_triangles[e.first];
    for (std::uint32_t i = 1; i < e.count; ++i) {
      const std::uint32_t t = m.edge_triangles[e.first + i];
      fans.unite(corner_of(t0, e.a), corner_of(t, e.a));
      fans.unite(corner_of(t0, e.b), corner_of(t, e.b));
    }
  }
  std::vector<std::pair<std::size_t, std::size_t>> vertex_fan;
  vertex_fan.reserve(3 * m.triangles.size());
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (std::size_t k = 0; k < 3; ++k) vertex_fan.push_back({m.triangles[t].v[k], fans.find(3 * t + k)});
  std::sort(vertex_fan.begin(), vertex_fan.end());
  vertex_fan.erase(std::unique(vertex_fan.begin(), vertex_fan.end()), vertex_fan.end());
  return vertex_fan;
}

void check_manifold(const TriangleMesh& m, const CheckOptions& options, std::vector<Violation>& out) {
  Violation edges{"edge_multiple_faces"}, vertices{"non_manifold_vertex"};
  for (const Edge& e : m.edges) {
    if (e.count <= 2) continue;
    nlohmann::json faces = nlohmann::json::array();
    for (std::uint32_t i = 0; i < e.count; ++i) faces.push_back(m.triangles[m.edge_triangles[e.first + i]].face);
    add_witness(edges, {{"edge", {e.a, e.b}}, {"faces", faces}}, options);
  }
  const std::vector<std::pair<std::size_t, std::size_t>> vertex_fan = vertex_fans(m);
  for (std::size_t i = 0; i < vertex_fan.size();) {
    std::size_t j = i;
    while (j < vertex_fan.size() && vertex_fan[j].first == vertex_fan[i].first) ++j;
    if (j - i > 1) add_witness(vertices, {{"vertex", vertex_fan[i].first}, {"fans", j - i}}, options);
    i = j;
  }
  if (edges.count) out.push_back(std::move(edges));
  if (vertices.count) out.push_back(std::move(vertices));
}

void check_coincident_vertices(const TriangleMesh& m, const CheckOptions& options, std::vector<Violation>& out) {
  std::vector<std::size_t> used;
  for (const Triangle& t : m.triangles) used.insert(used.end(), t.v.begin(), t.v.end());
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  std::stable_sort(used.begin(), used.end(), [&](std::size_t i, std::size_t j) {
    return lexicographically_less(m.point(i), m.point(j));
  });
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 1; i < used.size(); ++i)
    if (m.point(used[i]) == m.point(used[i - 1])) pairs.push_back({used[i - 1], used[i]});
  std::sort(pairs.begin(), pairs.end());
  Violation v{"coincident_vertices"};
  for (auto [a, b] : pairs) add_witness(v, {{"vertices", {a, b}}}, options);
  if (v.count) out.push_back(std::move(v));
}

}  // namespace sdg::verify
