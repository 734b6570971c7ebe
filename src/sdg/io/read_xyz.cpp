// .xyz: one point per line, "x y z" followed by optional extra numeric columns
// (normals, colours) that are ignored and named in RawMesh::ignored; CGAL's
// .pwn (x y z nx ny nz) is read the same way. '#' comments and blank lines are
// allowed. Every data line must have the same number of columns (>= 3).
// A first line holding a single integer is read as the point count (as in
// CGAL's data sets) and checked against the number of points.
#include "sdg/io/raw_mesh.hpp"
#include "sdg/io/text_lines.hpp"

#include <optional>

namespace sdg {

RawMesh read_xyz(const std::string& name, const std::string& bytes) {
  TextLines lines(name, bytes);
  RawMesh mesh;
  std::optional<std::size_t> declared_count;
  std::size_t columns = 0;
  bool first = true;
  while (lines.next()) {
    const auto& t = lines.tokens();
    if (first && t.size() == 1) {
      declared_count = lines.count(0);
      first = false;
      continue;
    }
    first = false;
    if (t.size() < 3) throw lines.error("expected at least 3 columns (x y z), found " + std::to_string(t.size()));
    if (columns == 0) columns = t.size();
    if (t.size() != columns)
      throw lines.error("expected " + std::to_string(columns) + " columns as on the first point line, found " +
                        std::to_string(t.size()));
    Rational x = lines.number(0), y = lines.number(1), z = lines.number(2);
    for (std::size_t k = 3; k < t.size(); ++k) lines.number(k);  // extra columns must still be numbers
    mesh.vertices.push_back({std::move(x), std::move(y), std::move(z)});
  }
  if (declared_count && *declared_count != mesh.vertices.size())
    throw InputError(name + ": the first line declares " + std::to_string(*declared_count) + " points, the file has " +
                     std::to_string(mesh.vertices.size()));
  if (columns > 3)
    mesh.ignored = columns == 4 ? "column 4" : "columns 4.." + std::to_string(columns) + (columns == 6 ? " (normals)" : "");
  return mesh;
}

}  // namespace sdg
