// The checks of the certificate, one source file each. Each appends a
// Violation (only when it found something) with witnesses in canonical order.
#pragma once

#include "certificate.hpp"
#include "triangle_mesh.hpp"

#include <optional>
#include <vector>

namespace sdg::verify {

// Rule 9: edges with more than two faces ("edge_multiple_faces") and vertices
// whose faces form more than one fan ("non_manifold_vertex").
// (vertex, fan) pairs, sorted, one per fan; a fan is named by one of its corner
// slots 3·triangle + corner. More than one pair for a vertex: not a manifold vertex.
std::vector<std::pair<std::size_t, std::size_t>> vertex_fans(const TriangleMesh& mesh);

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

// Rule 2's angle: triangle angles below thin_triangle_anglemin ("thin_triangle").
void check_thin_triangles(const TriangleMesh& mesh, const CheckOptions& options, std::vector<Violation>& out);

// Rule 11 (with --points): a face over an input point that is not one of its
// corners ("overlaying_face"); reading in docs/spec/certificate.md.
void check_overlaying_faces(const TriangleMesh& mesh, const std::vector<ExactPoint>& points,
                            const CheckOptions& options, std::vector<Violation>& out);

// Interpolation (with --points): every distinct input point is a vertex of some
// face ("interpolation_missing_point"), every face vertex is an input point
// ("interpolation_extra_vertex"), exactly.
Interpolation check_interpolation(const TriangleMesh& mesh, const std::vector<ExactPoint>& points,
                                  const CheckOptions& options, std::vector<Violation>& out);

// Components (faces joined by edges), boundary loops, Euler characteristic,
// orientability and genus.
Topology compute_topology(const TriangleMesh& mesh);

}  // namespace sdg::verify
