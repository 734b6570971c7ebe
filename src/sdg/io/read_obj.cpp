// .obj: "v x y z [w]" vertices and "f a b c ..." faces, where a corner may be
// "i", "i/t", "i//n" or "i/t/n" and negative indices count from the end.
// Other statements (vn, vt, l, g, o, s, usemtl, mtllib) are ignored.
#include "sdg/io/raw_mesh.hpp"
#include "sdg/io/text_lines.hpp"

namespace sdg {
namespace {

std::size_t obj_index(const TextLines& lines, std::string_view corner, std::size_t vertex_count) {
  const std::string_view head = corner.substr(0, corner.find('/'));
  bool negative = !head.empty() && head[0] == '-';
  const std::string_view digits = negative ? head.substr(1) : head;
  if (digits.empty() || digits.size() > 18 || digits.find_first_not_of("0123456789") != std::string_view::npos)
    throw lines.error("not a valid face corner: '" + std::string(corner) + "'");
  const std::size_t n = std::stoull(std::string(digits));
  if (n == 0 || n > vertex_count)
    throw lines.error("vertex index " + std::string(head) + " out of range (" + std::to_string(vertex_count) +
                      " vertices so far)");
  return negative ? vertex_count - n : n - 1;
}

}  // namespace

RawMesh read_obj(const std::string& name, const std::string& bytes) {
  TextLines lines(name, bytes);
  RawMesh mesh;
  while (lines.next()) {
    const auto& t = lines.tokens();
    if (t[0] == "v") {
      if (t.size() < 4) throw lines.error("expected a vertex 'v x y z'");
      mesh.vertices.push_back({lines.number(1), lines.number(2), lines.number(3)});
    } else if (t[0] == "f") {
      if (t.size() < 4) throw lines.error("a face needs at least 3 corners");
      std::vector<std::size_t> face;
      for (std::size_t k = 1; k < t.size(); ++k) face.push_back(obj_index(lines, t[k], mesh.vertices.size()));
      mesh.faces.push_back(std::move(face));
    }
  }
  return mesh;
}

}  // namespace sdg
