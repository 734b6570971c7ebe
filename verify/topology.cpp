// Topology of the checked faces: components are classes of faces joined by a
// shared edge; per component V, E, F, χ = V − E + F; boundary edges are edges
// with one face and boundary loops the connected pieces they form; orientation
// is propagated across edges with exactly two faces (two faces agree when they
// run through the edge in opposite directions); genus (2 − χ − b)/2 for
// orientable manifold components.
#include "checks.hpp"
#include "disjoint_sets.hpp"

#include <algorithm>
#include <deque>
#include <map>

namespace sdg::verify {
namespace {

// +1 when triangle t runs from a to b, −1 when from b to a.
int direction(const Triangle& t, std::size_t a, std::size_t b) {
  for (std::size_t k = 0; k < 3; ++k)
    if (t.v[k] == a) return t.v[(k + 1) % 3] == b ? 1 : -1;
  return 0;
}

}  // namespace

Topology compute_topology(const TriangleMesh& m) {
  const std::size_t n = m.triangles.size();
  DisjointSets joined(n);
  for (const Edge& e : m.edges)
    for (std::uint32_t i = 1; i < e.count; ++i) joined.unite(m.edge_triangles[e.first], m.edge_triangles[e.first + i]);
  // Components numbered by their first triangle (= smallest face index, triangles keep file order).
  std::vector<std::size_t> component(n);
  std::map<std::size_t, std::size_t> number_of_root;
  for (std::size_t t = 0; t < n; ++t) {
    auto [it, fresh] = number_of_root.try_emplace(joined.find(t), number_of_root.size());
    component[t] = it->second;
  }
  Topology topo;
  topo.components.resize(number_of_root.size());
  for (std::size_t t = 0; t < n; ++t) ++topo.components[component[t]].faces;

  // Edges, boundary loops, manifold edges.
  DisjointSets boundary(m.vertices.size());
  std::vector<std::pair<std::size_t, std::size_t>> boundary_vertex_component;
  for (const Edge& e : m.edges) {
    ComponentTopology& c = topo.components[component[m.edge_triangles[e.first]]];
    ++c.edges;
    if (e.count > 2) c.manifold = false;
    if (e.count == 1) boundary.unite(e.a, e.b);
  }
  for (const Edge& e : m.edges)
    if (e.count == 1) boundary_vertex_component.push_back({boundary.find(e.a), component[m.edge_triangles[e.first]]});
  std::sort(boundary_vertex_component.begin(), boundary_vertex_component.end());
  boundary_vertex_component.erase(std::unique(boundary_vertex_component.begin(), boundary_vertex_component.end()),
                                  boundary_vertex_component.end());
  for (auto [root, c] : boundary_vertex_component) ++topo.components[c].boundary_loops;

  // Vertices per component; a vertex with more than one fan makes every component it touches non-manifold.
  std::vector<std::pair<std::size_t, std::size_t>> vertex_component;
  for (std::size_t t = 0; t < n; ++t)
    for (std::size_t v : m.triangles[t].v) vertex_component.push_back({v, component[t]});
  std::sort(vertex_component.begin(), vertex_component.end());
  vertex_component.erase(std::unique(vertex_component.begin(), vertex_component.end()), vertex_component.end());
  for (auto [v, c] : vertex_component) ++topo.components[c].vertices;
  const std::vector<std::pair<std::size_t, std::size_t>> fans = vertex_fans(m);
  for (std::size_t i = 0; i < fans.size(); ++i) {
    const bool shared_vertex = (i > 0 && fans[i - 1].first == fans[i].first) ||
                               (i + 1 < fans.size() && fans[i + 1].first == fans[i].first);
    if (shared_vertex) topo.components[component[fans[i].second / 3]].manifold = false;
  }

  // Orientation by breadth-first propagation across two-face edges.
  std::vector<int> sign(n, 0);
  for (std::size_t start = 0; start < n; ++start) {
    if (sign[start]) continue;
    sign[start] = 1;
    std::deque<std::size_t> queue{start};
    while (!queue.empty()) {
      const std::size_t t = queue.front();
      queue.pop_front();
      for (std::size_t k = 0; k < 3; ++k) {
        const Edge& e = m.edges[m.triangle_edges[3 * t + k]];
        if (e.count != 2) continue;
        const std::size_t s = m.edge_triangles[e.first] == t ? m.edge_triangles[e.first + 1] : m.edge_triangles[e.first];
        const int dt = direction(m.triangles[t], e.a, e.b), ds = direction(m.triangles[s], e.a, e.b);
        ComponentTopology& c = topo.components[component[t]];
        if (dt == ds) c.oriented = false;  // as given, the two faces disagree
        const int wanted = -sign[t] * dt * ds;
        if (!sign[s]) {
          sign[s] = wanted;
          queue.push_back(s);
        } else if (sign[s] != wanted) {
          c.orientable = false;
        }
      }
    }
  }

  for (ComponentTopology& c : topo.components) {
    c.euler_characteristic = static_cast<long>(c.vertices) - static_cast<long>(c.edges) + static_cast<long>(c.faces);
    c.closed = c.manifold && c.boundary_loops == 0;
    if (!c.orientable) c.oriented = false;
    if (c.orientable && c.manifold) c.genus = (2 - c.euler_characteristic - static_cast<long>(c.boundary_loops)) / 2;
    topo.boundary_loops += c.boundary_loops;
    topo.euler_characteristic += c.euler_characteristic;
  }
  return topo;
}

}  // namespace sdg::verify
