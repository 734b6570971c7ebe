// The edges of a stage graph file as `sdg reconstruct` writes them (README:
// .obj "l" elements, ascii .ply "edge" element with vertex1, vertex2), as
// vertex index pairs; for `sdg diff` and the stage pictures. Not the
// pipeline's readers (sdg/io reads vertices and faces only).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace sdg::cli {

struct GraphLine {
  std::string group;              // the .obj group ("step2", "ring", ...); empty for .ply
  std::array<std::size_t, 2> edge;  // 0-based vertex indices, smaller first
};

// Every edge of the file (an .obj polyline "l a b c" gives a-b and b-c). An
// .off, .xyz or a .ply without an edge element has none. Throws InputError on a
// malformed line or an index out of range.
std::vector<GraphLine> read_graph_lines(const std::string& path, std::size_t vertices);

}  // namespace sdg::cli
