#include "sdg/steps/step7_mesh_topology.hpp"

#include "sdg/exact/signed_volume.hpp"
#include "sdg/graph/face_orientation.hpp"
#include "sdg/graph/partition.hpp"

#include <utility>

namespace sdg {

MeshTopology mesh_topology(std::size_t vertex_count, const std::vector<Face>& faces) {
  MeshTopology t;
  const FacesAtEdges at_edge = faces_at_edges(faces);
  std::vector<bool> used(vertex_count, false);
  for (const Face& f : faces)
    for (std::size_t v : f) used[v] = true;
  for (bool u : used) t.vertices_without_face += u ? 0 : 1;

  // Corner 3·id + k is face id at its vertex faces[id][k]; corners at one vertex
  // are joined when their faces share an edge through it: the classes are the fans.
  auto corner = [&](std::size_t id, std::size_t v) {
    for (std::size_t k = 0; k < 3; ++k)
      if (faces[id][k] == v) return 3 * id + k;
    return 3 * id;  // unreachable: v is a corner of face id
  };
  Partition fans(3 * faces.size());
  for (const auto& [e, ids] : at_edge) {
    for (std::size_t i = 1; i < ids.size(); ++i) {
      fans.unite(corner(ids[0], e.first), corner(ids[i], e.first));
      fans.unite(corner(ids[0], e.second), corner(ids[i], e.second));
    }
    if (ids.size() > 2) ++t.non_manifold_edges;
  }
  std::vector<std::size_t> fan_of_vertex(vertex_count, 3 * faces.size());  // the first fan seen, or none
  std::vector<bool> bowtie(vertex_count, false);
  for (std::size_t c = 0; c < 3 * faces.size(); ++c) {
    const std::size_t v = faces[c / 3][c % 3], fan = fans.find(c);
    if (fan_of_vertex[v] == 3 * faces.size()) fan_of_vertex[v] = fan;
    else if (fan_of_vertex[v] != fan) bowtie[v] = true;
  }
  for (bool b : bowtie) t.bowtie_vertices += b ? 1 : 0;
  // Boundary loops: the boundary edges join the fans at their ends.
  Partition loops(3 * faces.size());
  std::vector<bool> on_boundary(3 * faces.size(), false);
  for (const auto& [e, ids] : at_edge) {
    if (ids.size() != 1) continue;
    ++t.boundary_edges;
    const std::size_t a = fans.find(corner(ids[0], e.first)), b = fans.find(corner(ids[0], e.second));
    on_boundary[a] = on_boundary[b] = true;
    loops.unite(a, b);
  }
  for (std::size_t c = 0; c < 3 * faces.size(); ++c)
    if (on_boundary[c] && loops.find(c) == c) ++t.boundary_loops;

  FaceOrientation orientation = orient_faces(faces, at_edge);
  t.oriented = std::move(orientation.oriented);
  t.component_of_face = std::move(orientation.component_of_face);
  t.components = orientation.components;
  t.closed.assign(t.components, true);
  for (std::size_t id = 0; id < faces.size(); ++id)
    for (int k = 0; k < 3; ++k)
      if (at_edge.at(edge_key(faces[id][k], faces[id][(k + 1) % 3])).size() != 2) t.closed[t.component_of_face[id]] = false;
  for (std::size_t c = 0; c < t.components; ++c)
    if (!orientation.orientable[c]) ++t.non_orientable_components, t.non_orientable.push_back(c);
  return t;
}

MeshTopology mesh_topology(const std::vector<Point3>& points, const std::vector<Face>& faces) {
  MeshTopology t = mesh_topology(points.size(), faces);
  std::vector<bool> outward = t.closed;  // the closed orientable components are turned outward
  for (std::size_t c : t.non_orientable) outward[c] = false;
  // Six times the signed volume of each component that is turned outward (the
  // others keep their orientation).
  std::vector<std::size_t> group_of(faces.size(), t.components);
  for (std::size_t id = 0; id < faces.size(); ++id)
    if (outward[t.component_of_face[id]]) group_of[id] = t.component_of_face[id];
  const std::vector<int> volume_sign = volume_signs(points, t.oriented, group_of, t.components);
  for (std::size_t id = 0; id < faces.size(); ++id)
    if (volume_sign[t.component_of_face[id]] < 0) std::swap(t.oriented[id][0], t.oriented[id][1]);
  return t;
}

}  // namespace sdg
