// What Step 7's triangle set FT is, as a surface: its objects (connected
// components through shared edges), its boundary loops, and a consistent
// orientation of the faces of every orientable component (docs/spec/step7.md).
//
// Orientation (graph/face_orientation.hpp): breadth-first over the faces of
// a component, starting from its smallest face id in canonical (sorted)
// corner order; across an edge with exactly two faces the neighbour is turned
// so that it runs the edge the other way. A conflict makes the component
// non-orientable (Möbius strip); its faces keep the orientation the search
// gave them. Edges with more than two faces (impossible under Rule 9) do not
// propagate orientation. With the points given, every closed orientable
// component is turned outward: its signed volume Σ det(a, b, c) / 6 (exact)
// is made positive.
//
// Defects (the counts `sdg verify` gives, defined in docs/spec/mesh_counts.md;
// counted here independently of the checker): a vertex's fans are its faces
// joined through the edges at it; a bow-tie vertex has more than one fan.
// Boundary loops are counted after splitting every vertex into its fans: the
// connected pieces of the boundary edges (one face), where two boundary edges
// meet only at the same fan of a vertex.
#pragma once

#include "sdg/core/face.hpp"
#include "sdg/exact/rational.hpp"

#include <vector>

namespace sdg {

struct MeshTopology {
  std::vector<Face> oriented;             // the faces in input order, turned per component
  std::vector<std::size_t> component_of_face;
  std::size_t components = 0;             // connected through shared edges
  std::vector<bool> closed;               // per component: every edge of it has exactly two faces
  std::size_t non_orientable_components = 0;
  std::vector<std::size_t> non_orientable;  // their component ids
  std::size_t boundary_edges = 0;         // edges with one face
  std::size_t boundary_loops = 0;         // pieces of the boundary edges, bow-tie vertices split into fans
  std::size_t bowtie_vertices = 0;        // vertices with more than one fan
  std::size_t non_manifold_edges = 0;     // edges with more than two faces
  std::size_t vertices_without_face = 0;  // among the vertex_count points
};

MeshTopology mesh_topology(std::size_t vertex_count, const std::vector<Face>& faces);
MeshTopology mesh_topology(const std::vector<Point3>& points, const std::vector<Face>& faces);

}  // namespace sdg
