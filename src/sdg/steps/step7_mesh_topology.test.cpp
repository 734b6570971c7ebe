#include "sdg/steps/step7_mesh_topology.hpp"

#include <catch2/catch.hpp>

namespace sdg {

TEST_CASE("Mesh defects: two triangles touching at one vertex are a bow-tie with two boundary loops", "[step7]") {
  // 0-1-2 and 0-3-4 share only vertex 0; vertex 5 is in no face.
  const MeshTopology t = mesh_topology(6, {{0, 1, 2}, {0, 3, 4}});
  CHECK(t.components == 2);
  CHECK(t.bowtie_vertices == 1);
  CHECK(t.boundary_loops == 2);  // split at the bow-tie: one loop per triangle
  CHECK(t.boundary_edges == 6);
  CHECK(t.vertices_without_face == 1);
}

TEST_CASE("Mesh defects: a closed fan is no bow-tie, an open one has one loop", "[step7]") {
  // An octahedron: closed, no boundary.
  const std::vector<Face> octahedron = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                        {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  const MeshTopology closed = mesh_topology(6, octahedron);
  CHECK(closed.bowtie_vertices == 0);
  CHECK(closed.boundary_loops == 0);
  CHECK(closed.closed == std::vector<bool>{true});
  // Without its two faces at vertex 5 on one side it is open: one loop.
  const MeshTopology open = mesh_topology(6, {octahedron.begin(), octahedron.begin() + 6});
  CHECK(open.bowtie_vertices == 0);
  CHECK(open.boundary_loops == 1);
}

TEST_CASE("Mesh defects: two fans of one edge-connected piece meeting at a vertex", "[step7]") {
  // A strip of four faces whose end faces (0,1,2) and (3,0,4) meet again at
  // vertex 0 without sharing an edge there: one piece, vertex 0 has two fans.
  const MeshTopology t = mesh_topology(5, {{0, 1, 2}, {1, 3, 2}, {2, 3, 4}, {3, 0, 4}});
  CHECK(t.components == 1);
  CHECK(t.bowtie_vertices == 1);
}

}  // namespace sdg
