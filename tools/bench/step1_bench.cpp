// sdg-bench-step1 FILE: times reading, canonical ordering, the exact Delaunay
// triangulation and Kruskal separately, for the Step 1 benchmark (bench/step1.sh).
#include "sdg/io/point_set.hpp"
#include "sdg/io/raw_mesh.hpp"
#include "sdg/spatial/delaunay_edges.hpp"
#include "sdg/steps/step1_emst.hpp"

#include <chrono>
#include <cstdio>

namespace {
double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: sdg-bench-step1 POINTS\n");
    return 2;
  }
  auto t = std::chrono::steady_clock::now();
  const sdg::RawMesh raw = sdg::read_mesh_file(argv[1]);
  const double read = seconds_since(t);
  t = std::chrono::steady_clock::now();
  const sdg::PointSet points = sdg::make_point_set(raw.vertices, argv[1]);
  const double canonical = seconds_since(t);
  t = std::chrono::steady_clock::now();
  const auto edges = sdg::delaunay_edges(points.points);
  const double delaunay = seconds_since(t);
  const sdg::Params params;
  sdg::Trace trace;
  t = std::chrono::steady_clock::now();
  const sdg::Sdg tree = sdg::step1_emst({points, params, false}, trace);
  const double step1 = seconds_since(t);
  std::printf("points %zu read %.2f canonical %.2f delaunay_alone %.2f delaunay_edges %zu step1_total %.2f "
              "step1_non_delaunay %.2f tree_edges %zu\n",
              points.size(), read, canonical, delaunay, edges.size(), step1, step1 - delaunay, tree.edge_count());
  return 0;
}
