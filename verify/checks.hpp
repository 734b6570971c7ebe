// The checks of the certificate, one source file each. Each appends a
// Violation (only when it found something) with witnesses in canonical order.
#pragma once

#include "certificate.hpp"
#include "triangle_mesh.hpp"

#include <optional>
#include <vector>

namespace sdg::verify {

// The fans of the vertices (docs/spec/mesh_counts.md): the classes of a
// vertex's triangles under "share an edge that contains the vertex". Fans are
// numbered in the order of (vertex, smallest triangle), so the fans of one
// vertex are consecutive and `number` counts them 0, 1, … per vertex.
struct VertexFans {
  std::vector<std::size_t> of_corner;  // per corner slot 3·triangle + k: its fan
  std::vector<std::size_t> vertex;     // per fan: its vertex
  std::vector<std::size_t> triangle;   // per fan: its smallest triangle
  std::vector<std::size_t> number;     // per fan: its number among the fans of its vertex
  std::vector<std::size_t> of_vertex;  // per fan: how many fans its vertex has
};
VertexFans vertex_fans(const TriangleMesh& mesh);

// Rule 9: edges with more than two faces ("edge_multiple_faces") and vertices
// whose faces form more than one fan ("non_manifold_vertex").
void check_manifold(const TriangleMesh& mesh, const CheckOptions& options, std::vector<Violation>& out);

// Used vertices at the same position under different indices ("coincident_vertices").
void check_coincident_vertices(const TriangleMesh& mesh, const CheckOptions& options, std::vector<Violation>& out);

// Rule 10: faces meeting other than in their shared vertex or shared edge
// ("face_intersection"). Indexed by boxes, or all pairs when options.brute_force.
void check_intersections(const TriangleMesh& mesh, const CheckOptions& options, std::vector<Violation>& out);

// Rule 12: interior dihedral angles below facepair_anglemin at edges with two
// faces ("dihedral_angle"); returns the smallest dihedral angle found.
std::optional<nlohmann::json> check_dihedral_angles(const TriangleMesh& mesh, const CheckOptions& options,
                                                    std::vector<Violation>& out);

// Rule 2's angle: faces with an angle below thin_triangle_anglemin. A face whose
// every such corner lies opposite a close pair of `point_set` (close_pairs.hpp)
// is "thin_triangle_forced" (appended to `allowed` when
// options.allow_forced_thin, else to `out`); the others are "thin_triangle".
void check_thin_triangles(const TriangleMesh& mesh, const std::vector<ExactPoint>& point_set,
                          const CheckOptions& options, std::vector<Violation>& out, std::vector<Violation>& allowed);

// Rule 11 (with --points): a face over an input point that is not one of its
// corners ("overlaying_face"); reading in docs/spec/certificate.md.
void check_overlaying_faces(const TriangleMesh& mesh, const std::vector<ExactPoint>& points,
                            const CheckOptions& options, std::vector<Violation>& out);

// Interpolation (with --points): every distinct input point is a vertex of some
// face ("interpolation_missing_point"), every face vertex is an input point
// ("interpolation_extra_vertex"), exactly.
Interpolation check_interpolation(const TriangleMesh& mesh, const std::vector<ExactPoint>& points,
                                  const CheckOptions& options, std::vector<Violation>& out);

// The mesh counts of docs/spec/mesh_counts.md: components, boundary loops of
// the split mesh, bow-tie vertices with their fans, Euler characteristics,
// orientability and genus after splitting. unused_points is left 0 (see
// count_unused_points).
Topology compute_topology(const TriangleMesh& mesh);

// Distinct positions of the mesh's vertex list at which no triangle has a vertex.
std::size_t count_unused_points(const TriangleMesh& mesh);

}  // namespace sdg::verify
