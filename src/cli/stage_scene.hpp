// What the pictures and the viewer show (docs/spec/explain.md): the input points, the edges
// of every stage SDG(1) .. SDG(6) with the step that added each and its Step 3
// features, and Step 7's faces in insertion order — all by input-file point
// indices, coordinates as doubles (for drawing only; nothing is decided here).
//
// A scene comes from a point file (the pipeline is run) or from the folder
// that `sdg reconstruct --stages-dir` writes (sdg1.obj .. sdg6.obj, mesh.obj).
#pragma once

#include "sdg/graph/sdg.hpp"
#include "sdg/io/point_set.hpp"
#include "sdg/io/writers.hpp"
#include "sdg/pipeline.hpp"

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace sdg::cli {

struct SceneEdge {
  std::size_t a = 0, b = 0;  // input indices, a < b
  int step = 0;              // the step that added it
  unsigned features = 0;     // kRing | kPath (Step 3 on)
};

struct StageScene {
  std::vector<std::array<double, 3>> points;             // input order
  std::vector<std::vector<SceneEdge>> stages;            // stages[k-1] = SDG(k), sorted by (a, b)
  std::vector<std::array<std::size_t, 3>> faces;         // Step 7, input indices, insertion order
  bool has_mesh = false;
};

StageScene scene_from_pipeline(const PointSet& points, const PipelineResult& result);

// The files of `sdg reconstruct --stages-dir DIR`; throws InputError when DIR
// holds no sdg1.obj. An edge whose group is a feature gets the step of its
// unbroken run of earlier stages that contain it.
StageScene scene_from_stages_dir(const std::string& dir);

// The edges of SDG(k-1) that SDG(k) no longer has (Step 4 deletes edges).
std::vector<SceneEdge> deleted_edges(const StageScene& scene, int k);

// Mesh edges with exactly one face (the borders) and with more than two.
std::vector<std::array<std::size_t, 2>> border_edges(const std::vector<std::array<std::size_t, 3>>& faces,
                                                     bool non_manifold = false);

// Mesh vertices whose faces form more than one fan (joined through edges at the vertex).
std::vector<std::size_t> bowtie_vertices(const std::vector<std::array<std::size_t, 3>>& faces);

// Edges of two faces that both run the same way once the faces are oriented
// as sdg orients its mesh (orient_faces, graph/face_orientation.hpp): where a
// non-orientable piece folds (one seam of a Möbius strip; none on an
// orientable piece).
std::vector<std::array<std::size_t, 2>> fold_edges(const std::vector<std::array<std::size_t, 3>>& faces);

}  // namespace sdg::cli
