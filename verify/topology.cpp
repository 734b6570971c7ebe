// The mesh counts of docs/spec/mesh_counts.md on the checked faces.
// Components: classes of faces joined by a shared edge. The split mesh has one
// vertex per fan; boundary loops are the connected pieces of its boundary
// edges (a loop through a bow-tie vertex stays in the fan it came by), traced
// as cycles from their smallest (vertex, fan) towards the smaller neighbour.
// Orientation is propagated across edges with exactly two faces (two faces
// agree when they run through the edge in opposite directions); genus
// (2 − χ′ − b)/2 for orientable components without an edge of > 2 faces, with
// χ′ = fans − edges + faces.
#include "checks.hpp"

#include <boost/pending/disjoint_sets.hpp>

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

std::size_t corner_slot(const TriangleMesh& m, std::size_t t, std::size_t vertex) {
  const auto& v = m.triangles[t].v;
  return 3 * t + static_cast<std::size_t>(std::find(v.begin(), v.end(), vertex) - v.begin());
}

// Components numbered by their first triangle (= smallest face index: triangles keep file order).
std::vector<std::size_t> face_components(const TriangleMesh& m, std::size_t& count) {
  const std::size_t n = m.triangles.size();
  boost::disjoint_sets_with_storage<> joined(n);
  for (const Edge& e : m.edges)
    for (std::uint32_t i = 1; i < e.count; ++i) joined.union_set(m.edge_triangles[e.first], m.edge_triangles[e.first + i]);
  std::vector<std::size_t> component(n);
  std::map<std::size_t, std::size_t> number_of_root;
  for (std::size_t t = 0; t < n; ++t) {
    auto [it, fresh] = number_of_root.try_emplace(joined.find_set(t), number_of_root.size());
    component[t] = it->second;
  }
  count = number_of_root.size();
  return component;
}

// The boundary loops of the split mesh: a graph on the fans, one edge per boundary edge.
std::vector<BoundaryLoop> boundary_loops(const TriangleMesh& m, const VertexFans& fans,
                                         const std::vector<std::size_t>& component) {
  const std::size_t nfans = fans.vertex.size();
  std::vector<std::vector<std::size_t>> neighbours(nfans);
  boost::disjoint_sets_with_storage<> pieces(nfans);
  for (const Edge& e : m.edges) {
    if (e.count != 1) continue;
    const std::size_t t = m.edge_triangles[e.first];
    const std::size_t fa = fans.of_corner[corner_slot(m, t, e.a)], fb = fans.of_corner[corner_slot(m, t, e.b)];
    neighbours[fa].push_back(fb);
    neighbours[fb].push_back(fa);
    pieces.union_set(fa, fb);
  }
  // Fans of each piece, in fan order (so the first is the piece's start).
  std::map<std::size_t, std::vector<std::size_t>> fans_of_piece;
  for (std::size_t f = 0; f < nfans; ++f)
    if (!neighbours[f].empty()) fans_of_piece[pieces.find_set(f)].push_back(f);
  std::vector<std::pair<std::size_t, BoundaryLoop>> loops;  // (start fan, loop)
  for (const auto& [root, members] : fans_of_piece) {
    BoundaryLoop loop;
    const std::size_t start = members.front();
    loop.component = component[fans.triangle[start]];
    loop.cycle = std::all_of(members.begin(), members.end(), [&](std::size_t f) { return neighbours[f].size() == 2; });
    if (loop.cycle) {
      const auto& n0 = neighbours[start];
      std::size_t previous = start;
      std::size_t current = fans.vertex[n0[0]] < fans.vertex[n0[1]] ? n0[0] : n0[1];
      loop.vertices.push_back(fans.vertex[start]);
      while (current != start) {
        loop.vertices.push_back(fans.vertex[current]);
        const auto& n = neighbours[current];
        const std::size_t next = n[0] == previous ? n[1] : n[0];
        previous = current;
        current = next;
      }
    } else {
      for (std::size_t f : members) loop.vertices.push_back(fans.vertex[f]);
      std::sort(loop.vertices.begin(), loop.vertices.end());
      loop.vertices.erase(std::unique(loop.vertices.begin(), loop.vertices.end()), loop.vertices.end());
    }
    loops.push_back({start, std::move(loop)});
  }
  std::sort(loops.begin(), loops.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<BoundaryLoop> out;
  for (auto& [start, loop] : loops) out.push_back(std::move(loop));
  return out;
}

std::vector<BowTie> bow_ties(const TriangleMesh& m, const VertexFans& fans) {
  std::vector<BowTie> out;
  std::vector<std::size_t> index_of_fan(fans.vertex.size(), SIZE_MAX);  // into out[..].fans, for bow-tie fans
  for (std::size_t f = 0; f < fans.vertex.size(); ++f) {
    if (fans.of_vertex[f] < 2) continue;
    if (fans.number[f] == 0) out.push_back({fans.vertex[f], {}});
    index_of_fan[f] = out.size() - 1;
    out.back().fans.emplace_back();
  }
  for (std::size_t c = 0; c < fans.of_corner.size(); ++c) {  // triangle order: faces ascending
    const std::size_t f = fans.of_corner[c];
    if (index_of_fan[f] != SIZE_MAX) out[index_of_fan[f]].fans[fans.number[f]].push_back(m.triangles[c / 3].face);
  }
  return out;
}

}  // namespace

Topology compute_topology(const TriangleMesh& m) {
  const std::size_t n = m.triangles.size();
  std::size_t count = 0;
  const std::vector<std::size_t> component = face_components(m, count);
  Topology topo;
  topo.components.resize(count);
  for (std::size_t t = 0; t < n; ++t) ++topo.components[component[t]].faces;
  std::vector<bool> has_fin(count, false);
  for (const Edge& e : m.edges) {
    ComponentTopology& c = topo.components[component[m.edge_triangles[e.first]]];
    ++c.edges;
    if (e.count > 2) c.manifold = false, has_fin[component[m.edge_triangles[e.first]]] = true;
  }

  // Vertices and fans per component; a bow-tie vertex counts in every component it touches.
  const VertexFans fans = vertex_fans(m);
  std::vector<std::pair<std::size_t, std::size_t>> vertex_component;  // (vertex, component), then unique
  std::vector<long> split_vertices(count, 0);
  for (std::size_t f = 0; f < fans.vertex.size(); ++f) {
    const std::size_t c = component[fans.triangle[f]];
    ++split_vertices[c];
    vertex_component.push_back({fans.vertex[f], c});
  }
  std::sort(vertex_component.begin(), vertex_component.end());
  vertex_component.erase(std::unique(vertex_component.begin(), vertex_component.end()), vertex_component.end());
  for (auto [v, c] : vertex_component) ++topo.components[c].vertices;
  for (std::size_t f = 0; f < fans.vertex.size(); ++f) {
    if (fans.of_vertex[f] < 2) continue;
    const std::size_t c = component[fans.triangle[f]];
    topo.components[c].manifold = false;
    // Count the vertex once per component: at its first fan in that component.
    bool first_here = true;
    for (std::size_t g = f - fans.number[f]; g < f; ++g) first_here = first_here && component[fans.triangle[g]] != c;
    if (first_here) ++topo.components[c].bow_tie_vertices;
    if (fans.number[f] == 0) ++topo.bow_tie_vertices;
  }

  topo.loops = boundary_loops(m, fans, component);
  for (const BoundaryLoop& loop : topo.loops) ++topo.components[loop.component].boundary_loops;
  topo.bow_ties = bow_ties(m, fans);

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

  for (std::size_t i = 0; i < count; ++i) {
    ComponentTopology& c = topo.components[i];
    const long edges = static_cast<long>(c.edges), faces = static_cast<long>(c.faces);
    c.euler_characteristic = static_cast<long>(c.vertices) - edges + faces;
    c.split_euler_characteristic = split_vertices[i] - edges + faces;
    c.closed = c.manifold && c.boundary_loops == 0;
    if (!c.orientable) c.oriented = false;
    if (c.orientable && !has_fin[i])
      c.genus = (2 - c.split_euler_characteristic - static_cast<long>(c.boundary_loops)) / 2;
    topo.boundary_loops += c.boundary_loops;
    topo.euler_characteristic += c.euler_characteristic;
  }
  return topo;
}

std::size_t count_unused_points(const TriangleMesh& m) {
  std::vector<bool> used(m.vertices.size(), false);
  for (const Triangle& t : m.triangles)
    for (std::size_t v : t.v) used[v] = true;
  std::vector<std::size_t> order(m.vertices.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t i, std::size_t j) { return lexicographically_less(m.point(i), m.point(j)); });
  std::size_t unused = 0;
  for (std::size_t i = 0; i < order.size();) {  // one position at a time
    std::size_t j = i;
    bool any_used = false;
    for (; j < order.size() && m.point(order[j]) == m.point(order[i]); ++j) any_used = any_used || used[order[j]];
    if (!any_used) ++unused;
    i = j;
  }
  return unused;
}

}  // namespace sdg::verify
