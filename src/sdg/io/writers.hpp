// Output of graphs and meshes. Vertices are always the input points in input
// order (duplicates included, unreferenced), written as exact decimals, so a
// user can match output vertex i with input line i. Every writer is atomic.
#pragma once

#include "sdg/graph/sdg.hpp"
#include "sdg/io/point_set.hpp"

#include <array>
#include <string>
#include <vector>

namespace sdg {

using Face = std::array<std::size_t, 3>;  // canonical indices

// The format a graph ("obj", "ply") or a mesh ("off", "ply", "obj", "stl") is
// written in: `format` when given, else the extension of `path`. Throws
// std::invalid_argument naming the formats allowed (path "-", standard output,
// needs `format`).
std::string graph_output_format(const std::string& path, const std::string& format = "");
std::string mesh_output_format(const std::string& path, const std::string& format = "");

// A stage graph: .obj with 'l' elements grouped by the step that added the
// edge and its feature ("g step2", "g ring", "g path", "g ring_path" for an
// edge that is both), or .ply with an edge element. Path "-": standard output.
void write_graph(const std::string& path, const PointSet& points, const Sdg& graph, const std::string& format = "");

// A triangle mesh: .off, .ply, .obj, or ASCII .stl (each facet with its unit
// normal and corners rounded to double: STL holds no exact coordinates and no
// vertex indices). Path "-": standard output.
void write_mesh(const std::string& path, const PointSet& points, const std::vector<Face>& faces,
                const std::string& format = "");

// "step<k>" and the feature suffix used for an edge's group.
std::string edge_group(const EdgeInfo& info);

}  // namespace sdg
