#include "sdg/io/writers.hpp"

#include "sdg/io/atomic_file.hpp"
#include "sdg/io/decimal.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace sdg {
namespace {

std::string extension_of(const std::string& path) {
  const auto dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

void write_vertex_coordinates(std::ostream& out, const Point3& p) {
  out << to_decimal(p.x) << ' ' << to_decimal(p.y) << ' ' << to_decimal(p.z) << '\n';
}

const Point3& input_point(const PointSet& points, std::size_t input_index) {
  return points.points[points.canonical_of_input[input_index]];
}

void write_ply_vertex_header(std::ostream& out, const PointSet& points) {
  out << "ply\nformat ascii 1.0\ncomment written by sdg; exact decimal coordinates\n"
      << "element vertex " << points.input_size() << "\n"
      << "property double x\nproperty double y\nproperty double z\n";
}

}  // namespace

std::string edge_group(const EdgeInfo& info) {
  if ((info.features & kRing) && (info.features & kPath)) return "ring_path";
  if (info.features & kRing) return "ring";
  if (info.features & kPath) return "path";
  return "step" + std::to_string(info.step);
}

void write_graph(const std::string& path, const PointSet& points, const Sdg& graph) {
  const std::string ext = extension_of(path);
  if (ext != "obj" && ext != "ply")
    throw std::invalid_argument(path + ": a graph stage can be written as .obj or .ply, not ." + ext);
  const auto edges = graph.edges();
  write_file_atomically(path, [&](std::ostream& out) {
    if (ext == "ply") {
      write_ply_vertex_header(out, points);
      out << "element edge " << edges.size() << "\nproperty int vertex1\nproperty int vertex2\nend_header\n";
      for (std::size_t i = 0; i < points.input_size(); ++i) write_vertex_coordinates(out, input_point(points, i));
      for (const auto& [a, b] : edges) out << points.input_index[a] << ' ' << points.input_index[b] << '\n';
      return;
    }
    out << "# sdg stage graph: " << points.input_size() << " vertices (input order), " << edges.size() << " edges\n";
    for (std::size_t i = 0; i < points.input_size(); ++i) {
      out << "v ";
      write_vertex_coordinates(out, input_point(points, i));
    }
    // Each group lists its edges by input indices, smaller first, in increasing order.
    std::map<std::string, std::vector<EdgeKey>> groups;
    for (const auto& e : edges)
      groups[edge_group(graph.info(e.first, e.second))].push_back(
          edge_key(points.input_index[e.first], points.input_index[e.second]));
    for (auto& [name, group] : groups) {
      std::sort(group.begin(), group.end());
      out << "g " << name << '\n';
      for (const auto& [a, b] : group) out << "l " << a + 1 << ' ' << b + 1 << '\n';
    }
  });
}

void write_mesh(const std::string& path, const PointSet& points, const std::vector<Face>& faces) {
  const std::string ext = extension_of(path);
  if (ext != "off" && ext != "ply" && ext != "obj")
    throw std::invalid_argument(path + ": a mesh can be written as .off, .ply or .obj, not ." + ext);
  auto corner = [&](std::size_t canonical) { return points.input_index[canonical]; };
  write_file_atomically(path, [&](std::ostream& out) {
    if (ext == "off") {
      out << "OFF\n" << points.input_size() << ' ' << faces.size() << " 0\n";
      for (std::size_t i = 0; i < points.input_size(); ++i) write_vertex_coordinates(out, input_point(points, i));
      for (const Face& f : faces) out << "3 " << corner(f[0]) << ' ' << corner(f[1]) << ' ' << corner(f[2]) << '\n';
    } else if (ext == "ply") {
      write_ply_vertex_header(out, points);
      out << "element face " << faces.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
      for (std::size_t i = 0; i < points.input_size(); ++i) write_vertex_coordinates(out, input_point(points, i));
      for (const Face& f : faces) out << "3 " << corner(f[0]) << ' ' << corner(f[1]) << ' ' << corner(f[2]) << '\n';
    } else {
      for (std::size_t i = 0; i < points.input_size(); ++i) {
        out << "v ";
        write_vertex_coordinates(out, input_point(points, i));
      }
      for (const Face& f : faces)
        out << "f " << corner(f[0]) + 1 << ' ' << corner(f[1]) + 1 << ' ' << corner(f[2]) + 1 << '\n';
    }
  });
}

}  // namespace sdg
