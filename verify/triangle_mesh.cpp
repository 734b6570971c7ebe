// Structure check: non-triangles, out-of-range and repeated
// indices, collinear corners, duplicate faces; then the edge index.
#include "triangle_mesh.hpp"

#include <algorithm>
#include <map>

namespace sdg::verify {

void add_witness(Violation& violation, nlohmann::json witness, const CheckOptions& options) {
  ++violation.count;
  if (violation.witnesses.size() < options.max_witnesses) violation.witnesses.push_back(std::move(witness));
}

namespace {

void push_if_any(std::vector<Violation>& violations, Violation v) {
  if (v.count > 0) violations.push_back(std::move(v));
}

void index_edges(TriangleMesh& m) {
  struct Incidence { std::size_t a, b; std::uint32_t triangle, corner; };
  std::vector<Incidence> inc;
  inc.reserve(3 * m.triangles.size());
  for (std::uint32_t t = 0; t < m.triangles.size(); ++t)
    for (std::uint32_t k = 0; k < 3; ++k) {
      std::size_t a = m.triangles[t].v[k], b = m.triangles[t].v[(k + 1) % 3];
      if (a > b) std::swap(a, b);
      inc.push_back({a, b, t, k});
    }
  std::sort(inc.begin(), inc.end(), [](const Incidence& x, const Incidence& y) {
    if (x.a != y.a) return x.a < y.a;
    if (x.b != y.b) return x.b < y.b;
    return x.triangle < y.triangle;
  });
  m.triangle_edges.assign(3 * m.triangles.size(), 0);
  m.edge_triangles.reserve(inc.size());
  for (std::size_t i = 0; i < inc.size();) {
    std::size_t j = i;
    const auto e = static_cast<std::uint32_t>(m.edges.size());
    m.edges.push_back({inc[i].a, inc[i].b, static_cast<std::uint32_t>(m.edge_triangles.size()), 0});
    for (; j < inc.size() && inc[j].a == inc[i].a && inc[j].b == inc[i].b; ++j) {
      m.edge_triangles.push_back(inc[j].triangle);
      m.triangle_edges[3 * inc[j].triangle + inc[j].corner] = e;
    }
    m.edges.back().count = static_cast<std::uint32_t>(j - i);
    i = j;
  }
}

}  // namespace

TriangleMesh build_triangle_mesh(const RawMesh& mesh, const CheckOptions& options,
                                 std::vector<Violation>& violations) {
  TriangleMesh m;
  m.vertices = to_exact_points(mesh.vertices);
  if (mesh.faces.empty()) {
    Violation empty{"empty_mesh"};  // a file without faces is no surface
    add_witness(empty, {{"faces", 0}}, options);
    violations.push_back(std::move(empty));
  }
  Violation non_triangle{"non_triangle_face"}, out_of_range{"index_out_of_range"},
      degenerate{"degenerate_face"}, duplicate{"duplicate_face"};
  std::vector<std::pair<std::array<std::size_t, 3>, std::size_t>> sorted_corners;  // for duplicates
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& face = mesh.faces[f];
    if (face.size() != 3) {
      add_witness(non_triangle, {{"face", f}, {"corners", face.size()}}, options);
      continue;
    }
    if (std::any_of(face.begin(), face.end(), [&](std::size_t i) { return i >= mesh.vertices.size(); })) {
      add_witness(out_of_range, {{"face", f}}, options);
      continue;
    }
    if (face[0] == face[1] || face[1] == face[2] || face[0] == face[2]) {
      add_witness(degenerate, {{"face", f}, {"reason", "repeated_index"}}, options);
      continue;
    }
    const ExactPoint &a = m.vertices[face[0]], &b = m.vertices[face[1]], &c = m.vertices[face[2]];
    if (is_zero(cross(b - a, c - a))) {
      add_witness(degenerate, {{"face", f}, {"reason", "collinear_corners"}}, options);
      continue;
    }
    std::array<std::size_t, 3> key{face[0], face[1], face[2]};
    std::sort(key.begin(), key.end());
    sorted_corners.push_back({key, m.triangles.size()});
    m.triangles.push_back({{face[0], face[1], face[2]}, f});
  }
  // Duplicates: the first occurrence stays, later ones are reported and dropped.
  std::sort(sorted_corners.begin(), sorted_corners.end());
  std::vector<bool> drop(m.triangles.size(), false);
  std::vector<std::pair<std::size_t, std::size_t>> duplicate_pairs;
  for (std::size_t i = 1; i < sorted_corners.size(); ++i) {
    std::size_t j = i;
    while (j > 0 && sorted_corners[j - 1].first == sorted_corners[i].first) --j;
    if (j == i) continue;
    drop[sorted_corners[i].second] = true;
    duplicate_pairs.push_back({m.triangles[sorted_corners[j].second].face, m.triangles[sorted_corners[i].second].face});
  }
  std::sort(duplicate_pairs.begin(), duplicate_pairs.end(),
            [](auto x, auto y) { return std::make_pair(x.second, x.first) < std::make_pair(y.second, y.first); });
  for (auto [first, later] : duplicate_pairs) add_witness(duplicate, {{"faces", {first, later}}}, options);
  if (!duplicate_pairs.empty()) {
    std::vector<Triangle> kept;
    for (std::size_t t = 0; t < m.triangles.size(); ++t)
      if (!drop[t]) kept.push_back(m.triangles[t]);
    m.triangles.swap(kept);
  }
  for (auto* v : {&non_triangle, &out_of_range, &degenerate, &duplicate}) push_if_any(violations, std::move(*v));
  index_edges(m);
  m.enclosures.reserve(m.vertices.size());
  for (const ExactPoint& p : m.vertices) m.enclosures.push_back(enclose(p));
  return m;
}

}  // namespace sdg::verify
