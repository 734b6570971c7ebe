// sdg-pipeline-counts MESH [POINTS]: the counts of a triangle mesh as the
// pipeline computes them for `sdg reconstruct`'s report
// (steps/step7_mesh_topology.hpp), printed as one JSON object — components,
// boundary_loops, bow_tie_vertices, unused_points — so that a test can hold
// them against the checker's counts (`sdg verify`, verify/testdata/counts.json)
// for one definition (docs/spec/mesh_counts.md). Faces share vertices by
// index; unused points are distinct positions of POINTS (default: the mesh's
// vertices) that are no corner of a face. Exit 2 on unreadable input or a face
// that is not a triangle.
#include "sdg/io/input_error.hpp"
#include "sdg/io/point_set.hpp"
#include "sdg/io/raw_mesh.hpp"
#include "sdg/steps/step7_mesh_topology.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2 && argc != 3) {
    std::cerr << "usage: sdg-pipeline-counts MESH [POINTS]\n";
    return 2;
  }
  try {
    const sdg::RawMesh mesh = sdg::read_mesh_file(argv[1]);
    std::vector<sdg::Face> faces;
    for (const auto& f : mesh.faces) {
      if (f.size() != 3) throw sdg::InputError(std::string(argv[1]) + ": a face is not a triangle");
      faces.push_back({f[0], f[1], f[2]});
    }
    const sdg::MeshTopology t = sdg::mesh_topology(mesh.vertices.size(), faces);
    const sdg::PointSet points =
        sdg::make_point_set(argc == 3 ? sdg::read_mesh_file(argv[2]).vertices : mesh.vertices, argv[argc - 1], 1);
    std::vector<bool> used(points.size(), false);
    for (const sdg::Face& f : faces)
      for (std::size_t v : f) {
        const sdg::Point3& p = mesh.vertices[v];
        const auto it = std::lower_bound(points.points.begin(), points.points.end(), p, sdg::lexicographically_less);
        if (it != points.points.end() && *it == p) used[std::size_t(it - points.points.begin())] = true;
      }
    std::cout << nlohmann::json{{"components", t.components},
                                {"boundary_loops", t.boundary_loops},
                                {"bow_tie_vertices", t.bowtie_vertices},
                                {"unused_points", std::count(used.begin(), used.end(), false)}}
                     .dump()
              << '\n';
    return 0;
  } catch (const sdg::InputError& e) {
    std::cerr << "sdg-pipeline-counts: error: " << e.what() << '\n';
    return 2;
  }
}
