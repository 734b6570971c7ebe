// The structure check and the mesh every later check works on.
//
// A mesh without faces is reported as empty. Faces that are not triangles, reference a vertex out of range, repeat an
// index, have collinear corners, or repeat an earlier face (same vertex set, any
// order) are reported and left out of all later checks, so that each planted
// defect is reported once, by the check that names it. Edges are indexed once.
#pragma once

#include "certificate.hpp"
#include "exact_vector.hpp"
#include "interval_vector.hpp"
#include "sdg/io/raw_mesh.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace sdg::verify {

struct Triangle {
  std::array<std::size_t, 3> v;  // vertex indices, in the file's order
  std::size_t face;              // index of the face in the file
};

struct Edge {
  std::size_t a, b;        // a < b
  std::uint32_t first;     // into TriangleMesh::edge_triangles
  std::uint32_t count;     // number of triangles on this edge
};

struct TriangleMesh {
  std::vector<ExactPoint> vertices;            // the file's vertices, exact copies
  std::vector<Triangle> triangles;             // the faces that passed the structure check
  std::vector<Edge> edges;                     // sorted by (a, b)
  std::vector<std::uint32_t> edge_triangles;   // triangle indices, ascending per edge
  std::vector<std::uint32_t> triangle_edges;   // 3 per triangle: edge of corners (k, k+1)
  std::vector<IntervalVector3> enclosures;     // per vertex, for interval filters

  const ExactPoint& point(std::size_t vertex) const { return vertices[vertex]; }
  const IntervalVector3& enclosure(std::size_t vertex) const { return enclosures[vertex]; }
};

// Checks the structure of `mesh` (appending violations) and builds the mesh of
// the faces that pass.
TriangleMesh build_triangle_mesh(const RawMesh& mesh, const CheckOptions& options,
                                 std::vector<Violation>& violations);

// Adds a witness, keeping at most `options.max_witnesses`.
void add_witness(Violation& violation, nlohmann::json witness, const CheckOptions& options);

}  // namespace sdg::verify
