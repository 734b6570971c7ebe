// .off: "OFF" (optionally with the counts on the same line), then
// "nV nF nE", nV vertex lines "x y z", nF face lines "k i1 ... ik" (extra
// tokens after the indices, such as colours, are ignored).
#include "sdg/io/raw_mesh.hpp"
#include "sdg/io/text_lines.hpp"

namespace sdg {

RawMesh read_off(const std::string& name, const std::string& bytes) {
  TextLines lines(name, bytes);
  if (!lines.next()) throw InputError(name + ": empty file");
  if (lines.tokens()[0] != "OFF") throw lines.error("expected the header 'OFF'");
  std::size_t header_offset = 1;
  if (lines.tokens().size() == 1) {
    if (!lines.next()) throw lines.error_at_end("expected the counts 'vertices faces edges'");
    header_offset = 0;
  }
  const auto& h = lines.tokens();
  if (h.size() < header_offset + 2) throw lines.error("expected the counts 'vertices faces edges'");
  const std::size_t nv = lines.count(header_offset), nf = lines.count(header_offset + 1);

  if (nv > bytes.size() || nf > bytes.size())  // every vertex and face needs at least one byte
    throw lines.error("the header declares more vertices or faces than the file can hold");
  RawMesh mesh;
  mesh.vertices.reserve(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    if (!lines.next())
      throw lines.error_at_end("the header declares " + std::to_string(nv) + " vertices, found " + std::to_string(i));
    if (lines.tokens().size() < 3) throw lines.error("expected a vertex 'x y z'");
    mesh.vertices.push_back({lines.number(0), lines.number(1), lines.number(2)});
  }
  mesh.faces.reserve(nf);
  for (std::size_t f = 0; f < nf; ++f) {
    if (!lines.next())
      throw lines.error_at_end("the header declares " + std::to_string(nf) + " faces, found " + std::to_string(f));
    const std::size_t k = lines.count(0);
    if (lines.tokens().size() < k + 1) throw lines.error("face declares " + std::to_string(k) + " corners");
    std::vector<std::size_t> face(k);
    for (std::size_t c = 0; c < k; ++c) {
      face[c] = lines.count(c + 1);
      if (face[c] >= nv) throw lines.error("vertex index " + std::to_string(face[c]) + " out of range");
    }
    mesh.faces.push_back(std::move(face));
  }
  return mesh;
}

}  // namespace sdg
