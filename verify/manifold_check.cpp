// Rule 9 (paper: an edge belongs to at most two triangles; the faces around a
// point form one fan). A vertex's fans are the classes of its incident faces
// under "share an edge that contains the vertex"; more than one class is a
// non-manifold vertex (bow-tie). A fin (3 faces on one edge) is one class at
// its end points, so it is reported once, as an edge.
#include "checks.hpp"

#include <boost/pending/disjoint_sets.hpp>

#include <algorithm>

namespace sdg::verify {

VertexFans vertex_fans(const TriangleMesh& m) {
  // Corner slots 3t+k; the slots of one vertex are joined through each edge at it.
  auto corner_of = [&](std::uint32_t t, std::size_t vertex) {
    const auto& v = m.triangles[t].v;
    return 3 * static_cast<std::size_t>(t) + static_cast<std::size_t>(std::find(v.begin(), v.end(), vertex) - v.begin());
  };
  boost::disjoint_sets_with_storage<> joined(3 * m.triangles.size());
  for (const Edge& e : m.edges) {
    const std::uint32_t t0 = m.edge_triangles[e.first];
    for (std::uint32_t i = 1; i < e.count; ++i) {
      const std::uint32_t t = m.edge_triangles[e.first + i];
      joined.union_set(corner_of(t0, e.a), corner_of(t, e.a));
      joined.union_set(corner_of(t0, e.b), corner_of(t, e.b));
    }
  }
  // (vertex, smallest triangle, root) per class: the smallest triangle is the first slot met in slot order.
  const std::size_t slots = 3 * m.triangles.size();
  std::vector<std::size_t> first_slot_of_root(slots, slots);
  for (std::size_t c = 0; c < slots; ++c) {
    const std::size_t r = joined.find_set(c);
    if (first_slot_of_root[r] == slots) first_slot_of_root[r] = c;
  }
  std::vector<std::size_t> firsts;  // the first slot of each fan
  for (std::size_t r = 0; r < slots; ++r)
    if (first_slot_of_root[r] != slots) firsts.push_back(first_slot_of_root[r]);
  auto vertex_of_slot = [&](std::size_t c) { return m.triangles[c / 3].v[c % 3]; };
  std::sort(firsts.begin(), firsts.end(), [&](std::size_t x, std::size_t y) {
    return std::make_pair(vertex_of_slot(x), x) < std::make_pair(vertex_of_slot(y), y);
  });
  VertexFans fans;
  std::vector<std::size_t> fan_of_root(slots);
  for (std::size_t f = 0; f < firsts.size(); ++f) {
    fan_of_root[joined.find_set(firsts[f])] = f;
    fans.vertex.push_back(vertex_of_slot(firsts[f]));
    fans.triangle.push_back(firsts[f] / 3);
    fans.number.push_back(f > 0 && fans.vertex[f - 1] == fans.vertex[f] ? fans.number[f - 1] + 1 : 0);
  }
  fans.of_vertex.assign(firsts.size(), 0);
  for (std::size_t f = firsts.size(); f-- > 0;)
    fans.of_vertex[f] = f + 1 < firsts.size() && fans.vertex[f + 1] == fans.vertex[f] ? fans.of_vertex[f + 1] : fans.number[f] + 1;
  fans.of_corner.resize(slots);
  for (std::size_t c = 0; c < slots; ++c) fans.of_corner[c] = fan_of_root[joined.find_set(c)];
  return fans;
}

void check_manifold(const TriangleMesh& m, const CheckOptions& options, std::vector<Violation>& out) {
  Violation edges{"edge_multiple_faces"}, vertices{"non_manifold_vertex"};
  for (const Edge& e : m.edges) {
    if (e.count <= 2) continue;
    nlohmann::json faces = nlohmann::json::array();
    for (std::uint32_t i = 0; i < e.count; ++i) faces.push_back(m.triangles[m.edge_triangles[e.first + i]].face);
    add_witness(edges, {{"edge", {e.a, e.b}}, {"faces", faces}}, options);
  }
  const VertexFans fans = vertex_fans(m);
  for (std::size_t f = 0; f < fans.vertex.size(); ++f)
    if (fans.number[f] == 0 && fans.of_vertex[f] > 1)
      add_witness(vertices, {{"vertex", fans.vertex[f]}, {"fans", fans.of_vertex[f]}}, options);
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
