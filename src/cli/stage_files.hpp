// Reading the stage and mesh files of a bundle or of another implementation
// (docs/spec/fixtures.md): a stage as its edges with their groups, a mesh as
// its faces, both by 0-based input indices. Stage files: .obj ("g name", then
// "l a b", 1-based; "v" lines ignored) or .edges ("g name", then "a b",
// 0-based). Mesh files: .obj ("f a b c", 1-based) or .faces ("a b c",
// 0-based); other mesh formats go through read_mesh_file.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace sdg::cli {

using IndexEdge = std::pair<long, long>;  // as written: not reordered

// Edge -> the group it was written under ("" before any "g" line). Throws
// InputError on a line that is neither a comment, a group, a vertex nor an edge.
std::map<IndexEdge, std::string> parse_stage_edges(const std::string& bytes, bool one_based);

// Faces in file order.
std::vector<std::vector<long>> parse_mesh_faces(const std::string& bytes, bool one_based);

}  // namespace sdg::cli
