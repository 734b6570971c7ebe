// Output of graphs and meshes. Vertices are always the input points in input
// order (duplicates included, unreferenced), written as exact decimals, so a
// user can match output vertex i with input line i. Every writer is atomic.
#pragma once

#include "sdg/core/face.hpp"
#include "sdg/core/point_set.hpp"
#include "sdg/graph/sdg.hpp"

#include <string>
#include <vector>

namespace sdg {

// A stage graph: .obj with 'l' elements grouped by the step that added the
// edge and its feature ("g step2", "g ring", "g path", "g ring_path" for an
// edge that is both), or .ply with an edge
// element. Other extensions are an error.
void write_graph(const std::string& path, const PointSet& points, const Sdg& graph);

// A triangle mesh: .off, .ply or .obj by extension.
void write_mesh(const std::string& path, const PointSet& points, const std::vector<Face>& faces);

// "step<k>" and the feature suffix used for an edge's group.
std::string edge_group(const EdgeInfo& info);

}  // namespace sdg
